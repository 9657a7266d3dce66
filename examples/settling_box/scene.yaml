# Kiesel settling-box example: a polydisperse mixture of two materials settles
# in an open steel box. A layer of small polymer beads (radius 0.7 mm) is
# released below a layer of larger, heavier glass beads (radius 1.0 mm); the
# glass/polymer pair has its own contact coefficients. Run from the repository root:
#   build/release/apps/kiesel/kiesel run examples/settling_box/scene.yaml -o out/settling_box.h5
# Format: docs/scene.md. SI units.
simulation:
  time_step: 8.0e-6      # s; smallest Rayleigh time (polymer beads) 4.06e-5 s (limit 0.2 T_R = 8.1e-6 s)
  end_time: 0.4          # s
  save_interval: 0.02    # s -> 20 saved frames (plus the initial state)
  seed: 11
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 2.0e7  # softened (real glass ~6e10) for a large time step
    poisson_ratio: 0.25
  - name: polymer
    density: 1100
    youngs_modulus: 1.0e7
    poisson_ratio: 0.35
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
interactions:
  # glass/glass and every pair not listed below
  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.01}
  pairs:
    - materials: [polymer, polymer]
      restitution: 0.6
      sliding_friction: 0.5
      rolling_friction: 0.02
    - materials: [glass, polymer]
      restitution: 0.55
      sliding_friction: 0.3
      rolling_friction: 0.015
    - materials: [glass, steel]
      restitution: 0.6
      sliding_friction: 0.3
      rolling_friction: 0.01
    - materials: [polymer, steel]
      restitution: 0.65
      sliding_friction: 0.35
      rolling_friction: 0.02
contact_detection:
  skin: auto
domain:
  min: [-0.005, -0.005, -0.005]
  max: [0.045, 0.045, 0.07]
particles:
  # Lower layer: 22 x 22 x 6 = 2,904 polymer beads, radius 0.7 mm, 1.6 mm grid.
  - lattice:
      material: polymer
      radius: 0.7e-3
      origin: [0.0032, 0.0032, 0.005]
      spacing: 1.6e-3
      count: [22, 22, 6]
      jitter: 0.05e-3
      velocity_jitter: 0.05
      seed: 101
  # Upper layer: 16 x 16 x 5 = 1,280 glass beads, radius 1.0 mm, 2.2 mm grid.
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0.0035, 0.0035, 0.016]
      spacing: 2.2e-3
      count: [16, 16, 5]
      jitter: 0.05e-3
      velocity_jitter: 0.05
      seed: 202
walls:
  - name: box
    material: steel
    box: {min: [0, 0, 0], max: [0.04, 0.04, 0.05], open_top: true}
# Live monitors (docs/analysis.md#monitors): evaluated at every save into
# out/settling_box_monitors.csv (time [s], then one column per value).
monitors:
  - name: speed                  # how fast the bed comes to rest
    target: particles
    quantity: velocity
    statistics: [mean, max]
  - name: glass_height           # the glass layer sinking into the polymer beads
    target: particles
    quantity: position
    component: z
    statistics: [mean, min]
    filter: {materials: glass}
  - name: box                    # the weight on the box (its column: box.box_force_z)
    target: walls
    quantity: force
    component: z
  - name: contacts
    target: contacts_pp
    quantity: number
  - name: mixing                 # Lacey index of the two sizes: 0 segregated, 1 mixed
    target: mixing
    quantity: lacey
    species: {by: size, size_edges: [1.0e-3, 1.7e-3, 2.1e-3]}
    cell_size: 8.0e-3
