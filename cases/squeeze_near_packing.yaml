# Squeeze filtration near packing, where the bulk viscosity matters most: 1 µm silica at
# phi0 = 0.55 between filters 20 µm apart, closing at 20 nm/s to 92 % of the gap (mean
# phi 0.598). kappa and eta_p grow like (phi_rcp - phi)^-1..-2 while the drag falls, so
# delta = sqrt(lambda/beta) reaches a few radii and the load differs from diffusive flux.
scene: squeeze_filtration
title: "Squeeze near packing, silica a = 1 um, phi0 = 0.55, 20 nm/s"
suspension:
  particle_radius_m: 1.0e-6
  solvent_viscosity_Pa_s: 8.9e-4
  temperature_K: 298.15
  phi0: 0.55
geometry:
  height_m: 20.0e-6
piston:
  speed_m_s: 2.0e-8
end:
  compression_ratio: 0.92
numerics:
  cells: 80
  grading: 4.0
  n_outputs: 6
