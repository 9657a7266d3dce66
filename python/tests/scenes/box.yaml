# 64 beads settling in a box with friction (contacts with springs, so frames hold a contact
# history): 4,000 steps, a frame every 200 (21 frames). The run library's test scene (tests/run).
simulation: {time_step: 5.0e-6, end_time: 0.02, save_interval: 1.0e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.02}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [1.2e-3, 1.2e-3, 1.2e-3], spacing: 2.1e-3, count: [4, 4, 4],
              jitter: 0.05e-3, velocity_jitter: 0.05, seed: 3}
walls:
  - name: box
    material: glass
    box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}
