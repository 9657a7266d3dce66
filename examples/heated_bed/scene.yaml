# Kiesel heated-bed example: several models at once. 512 damp glass beads
# (liquid bridges between them) fall into a hot steel box (walls at 400 K).
# Heat flows from the walls into the beads they touch and on through the
# contacts between beads, while the air around them, first at 293 K, warms
# to 330 K between 0.1 s and 0.3 s and exchanges heat with every bead by
# convection and radiation. Run from the repository root:
#   build/release/apps/kiesel/kiesel run examples/heated_bed/scene.yaml -o out/heated_bed.h5
#   build/release/apps/kiesel/kiesel export vtk out/heated_bed.h5 out/heated_bed_vtk   # colour by temperature
# Format: docs/scene.md; models and their parameters: docs/models.md, `kiesel models`. SI units.
#
# Time scaling: real beads of this size heat up over minutes. As is usual in
# DEM heat-transfer studies, the heat capacities below are scaled down (by
# 1e-3) so that the heating happens within the simulated 0.4 s; temperatures
# then evolve as in a run 1000 times longer, while the mechanics is unchanged.
simulation:
  time_step: 1.0e-5          # s; Rayleigh time of the beads 6.6e-5 s (limit 0.2 T_R = 1.3e-5 s)
  end_time: 0.4              # s
  save_interval: 0.02        # s
  seed: 3
  initial_temperature: 293.15  # K, beads and air at the start
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 1.0e7      # softened (real glass ~6e10) for a large time step
    poisson_ratio: 0.25
    properties:
      thermal_conductivity: 1.0  # W/(m K)
      heat_capacity: 0.84        # J/(kg K): real 840, scaled by 1e-3 (see above)
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
    properties:
      thermal_conductivity: 45.0
      heat_capacity: 0.46
interactions:
  default: {restitution: 0.4, sliding_friction: 0.4, rolling_friction: 0.01}
models:
  particle_particle:
    - name: hertz_mindlin_liquid   # Hertz-Mindlin + a water bridge at every contact
      parameters: {bridge_volume: 2.0e-13, surface_tension: 0.072, contact_angle: 20, viscosity: 1.0e-3}
    - heat_conduction              # through the contact area, k from the materials
  particle_wall:
    - hertz_mindlin
    - name: heat_transfer          # from the walls, held at 400 K; a metal-glass contact conductance
      parameters: {wall_temperature: 400, heat_transfer_coefficient: 1.0e5}
  external_fields:
    - name: heat_exchange          # convection and radiation with the air
      parameters: {heat_transfer_coefficient: 2, emissivity: 0.5,
                   temperature_start: 293.15, temperature_end: 330, time_start: 0.1, time_end: 0.3}
contact_detection:
  skin: auto
domain:
  min: [-0.002, -0.002, -0.002]
  max: [0.022, 0.022, 0.05]
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      # bridges of 2e-13 m^3 rupture at (1 + theta/2) V^(1/3) = 6.9e-5 m: the contact
      # spheres reach 3.5e-5 m beyond the beads so that the bridges are seen until they break
      contact_radius: 1.035e-3
      origin: [0.002, 0.002, 0.004]
      spacing: 0.0022
      count: [8, 8, 8]
      jitter: 1.0e-4
walls:
  - name: box
    material: steel
    box: {min: [0, 0, 0], max: [0.02, 0.02, 0.04], open_top: true}
