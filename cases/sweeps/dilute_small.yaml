# Scaled-dilute bulk viscosity of hard spheres without hydrodynamic interactions,
# kappa_P/eta on (phi, Pe) = phi^2 g0/Dhat * kappa_hat(Pe/Dhat) (thesis eqs 6.10-6.11), from the
# numerical O(phi^2) pair theory (micro.dilute, Richardson-extrapolated finite volumes).
# 14 phi x 26 Pe cells (Pe from -1000 to -1e-5 at three nodes per decade, and 0) from 226
# dilute points of ~1 ms each; a few seconds on two cores.
#   python -m micro sweep cases/sweeps/dilute_small.yaml --workers 2
source: dilute
name: dilute_small
description: scaled-dilute kappa_P/eta (no HI) for 0.05 <= phi <= 0.6, -1000 <= Pe <= 0
grid:
  phi: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.525, 0.55, 0.575, 0.6]
  pe: [-1000.0, -464.158883361, -215.443469003, -100.0, -46.4158883361, -21.5443469003, -10.0,
       -4.64158883361, -2.15443469003, -1.0, -0.464158883361, -0.215443469003, -0.1,
       -0.0464158883361, -0.0215443469003, -0.01, -0.00464158883361, -0.00215443469003, -0.001,
       -0.000464158883361, -0.000215443469003, -0.0001, -4.64158883361e-05, -2.15443469003e-05,
       -1.0e-05, 0.0]
numerics:
  hydrodynamics: none
  r_max: 1000.0
  points_per_decade: 40
  richardson: true
output:
  table: output/dilute_small.h5   # relative to this file; point files in output/dilute_small.points/
