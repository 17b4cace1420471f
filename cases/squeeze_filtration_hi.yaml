# Squeeze filtration (thesis Fig. 7.1): 0.5 µm silica spheres in water between two filters
# 50 µm apart; the upper filter closes at 0.2 µm/s until the gap is 60 % of its start.
# Same scene as squeeze_filtration.yaml, but the bulk viscosity is the thesis's closure WITH
# hydrodynamic interactions: kappa_B + kappa_H (eqs. 5.32, 5.44, 6.16-6.17) with the full
# dilute Pe dependence from micro.dilute's shipped table; compare with the no-HI default.
scene: squeeze_filtration
title: "Squeeze filtration with hydrodynamic interactions in the bulk viscosity (scaled-hi)"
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
closures:
  bulk_viscosity: {model: scaled-hi, pe_dependence: table}
