# Kiesel default example: a block of 3,150 glass beads falls into an open box
# and settles. Run from the repository root:
#   build/release/apps/kiesel/kiesel run examples/default/scene.yaml -o out/default.h5
# Format: docs/scene.md. SI units.
simulation:
  time_step: 1.0e-5      # s; the Rayleigh time of these beads is 6.1e-5 s (limit 0.2 T_R = 1.2e-5 s)
  end_time: 0.3          # s
  save_interval: 0.015   # s -> 20 saved frames (plus the initial state)
  seed: 2024
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 2.0e7  # softened from ~6e10 so that the time step stays near 1e-5 s
    poisson_ratio: 0.25
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.01}
  pairs:
    - materials: [glass, steel]
      restitution: 0.6
      sliding_friction: 0.3
      rolling_friction: 0.01
models:
  particle_particle: hertz_mindlin
  particle_wall: hertz_mindlin
contact_detection:
  skin: auto
domain:
  min: [-0.005, -0.005, -0.005]
  max: [0.055, 0.055, 0.08]
particles:
  # 15 x 15 x 14 beads of radius 1 mm on a 2.2 mm grid, 6 mm above the floor,
  # shifted a little at random and thrown with a small random velocity.
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0.0096, 0.0096, 0.006]
      spacing: 2.2e-3
      count: [2, 2, 2]
      jitter: 0.05e-3
      velocity: [0, 0, -0.2]
      velocity_jitter: 0.05
walls:
  - name: box
    material: steel
    box: {min: [0, 0, 0], max: [0.05, 0.05, 0.06], open_top: true}
