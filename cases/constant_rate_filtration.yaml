# Constant-rate filtration: 0.5 µm silica, phi0 = 0.20, 50 µm gap, impermeable piston at
# 0.1 µm/s down to half the height. Output: the pressure the piston needs vs time.
scene: constant_rate_filtration
title: "Constant-rate filtration, silica a = 0.5 um, phi0 = 0.20, 0.1 um/s"
suspension:
  particle_radius_m: 0.5e-6
  solvent_viscosity_Pa_s: 8.9e-4
  temperature_K: 298.15
  phi0: 0.20
geometry:
  height_m: 50.0e-6
piston:
  speed_m_s: 0.1e-6
end:
  compression_ratio: 0.5
numerics:
  cells: 120
  grading: 4.0
  n_outputs: 6
