# Brownian-dynamics compression of hard spheres without HI (thesis §6.3-6.4, Tables 6.1-6.3):
# N = 1000, 200 realisations per Pe, dt = 2e-4 after phi = 0.09 (1e-3 before), phi targets
# 0.10 ... 0.55, Pe rows -6Pe = 1000, 316, 100, 31.6, 10, 1 (Pe = -166.7 ... -0.1667).
#
# Size: 6 Pe x 20 chunks = 120 points of 10 realisations.  One N = 1000 realisation takes
# 3.9e6 particle steps for |Pe| >= 1 (the solver divides dt by |Pe|) and 5.5x that at
# Pe = -0.1667; measured 230-280 s per realisation on a loaded 2-core development box (about
# 1.5e4 particle steps/s, ~4 runnable jobs per core), i.e. roughly 60-120 s on an idle
# workstation core.  Total ~10.5 x 200 = 2100 realisation-equivalents = 1.3e5-2.5e5 core-s:
# one night (~8-10 h) on 8-16 cores.  Each point (10 realisations) takes ~10-40 min, so an
# interruption loses at most one point per worker; rerun the same command to resume.
#   python -m micro sweep cases/sweeps/bd_night.yaml --workers 16
#   python -m micro sweep cases/sweeps/bd_night.yaml --scheduler-file ~/sched.json
source: bd
name: bd_night
description: BD compression kappa_P/eta and Pi/nkT on (phi, Pe), N = 1000, 200 realisations
grid:
  phi: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55]
  pe: [-166.666666667, -52.7046276695, -16.6666666667, -5.27046276695, -1.66666666667,
       -0.166666666667]
numerics:
  n: 1000
  runs: 200
  runs_per_point: 10
  dt: 2.0e-4
  dt_initial: 1.0e-3
  phi_switch: 0.09
  phi_start: 0.01
  window: 0.01
output:
  table: output/bd_night.h5   # relative to this file; point files in output/bd_night.points/
