# Squeeze filtration (thesis Fig. 7.1): 0.5 µm silica spheres in water between two filters
# 50 µm apart; the upper filter closes at 0.2 µm/s until the gap is 60 % of its start.
# Output: load on the moving filter vs time and vs compression ratio, both models.
scene: squeeze_filtration
title: "Squeeze filtration, silica a = 0.5 um, phi0 = 0.30, 0.2 um/s"
suspension:
  particle_radius_m: 0.5e-6
  solvent_viscosity_Pa_s: 8.9e-4     # water, 298 K
  temperature_K: 298.15
  phi0: 0.30
geometry:
  height_m: 50.0e-6                  # initial filter gap
piston:
  speed_m_s: 0.2e-6                  # closing speed of the moving filter
end:
  compression_ratio: 0.6             # final gap / initial gap
model:
  bulk_viscosity: true
  deviatoric_viscosity: true
  baseline: true
numerics:
  cells: 160
  grading: 4.0
  n_outputs: 6
