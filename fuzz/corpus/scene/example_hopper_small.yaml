# Kiesel hopper example: 1,568 glass beads fill the top of a conical steel
# funnel (examples/hopper/funnel.stl, a CAD file in millimetres) and discharge
# through its 12 mm outlet onto a rubber floor; in 1.2 s about 40 % of them
# pass the outlet. Run from the repository root:
#   build/release/apps/kiesel/kiesel run examples/hopper/scene.yaml -o out/hopper.h5
# Format: docs/scene.md. SI units.
simulation:
  time_step: 2.5e-5      # s; Rayleigh time of the beads 1.28e-4 s (limit 0.2 T_R = 2.57e-5 s)
  end_time: 1.2          # s
  save_interval: 0.05    # s -> 24 saved frames (plus the initial state)
  seed: 7
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 1.0e7  # softened (real glass ~6e10) for a large time step
    poisson_ratio: 0.25
  - name: steel
    density: 7800
    youngs_modulus: 1.0e8
    poisson_ratio: 0.29
  - name: rubber           # the floor: damps the bounce and stops the beads rolling away
    density: 1100
    youngs_modulus: 1.0e7
    poisson_ratio: 0.45
interactions:
  default: {restitution: 0.4, sliding_friction: 0.3, rolling_friction: 0.0}
  pairs:
    - materials: [glass, steel]
      restitution: 0.5
      sliding_friction: 0.25
      rolling_friction: 0.0
    - materials: [glass, rubber]
      restitution: 0.2
      sliding_friction: 0.8
      rolling_friction: 0.1
contact_detection:
  skin: auto
domain:
  min: [-0.1, -0.1, -0.01]
  max: [0.1, 0.1, 0.1]
particles:
  # 14 x 14 x 8 beads of radius 1.5 mm on a 3.2 mm grid, centred on the funnel
  # axis. The lowest layer is at z = 67.5 mm, where the cone's radius is 31.5 mm;
  # the block's corners are 29.4 mm from the axis, so every bead starts inside.
  - lattice:
      material: glass
      radius: 1.5e-3
      origin: [-0.0208, -0.0208, 0.0675]
      spacing: 3.2e-3
      count: [2, 2, 2]
      jitter: 0.05e-3
      velocity_jitter: 0.02
walls:
  - name: funnel
    material: steel
    stl: {file: funnel.stl, scale: 1.0e-3}
  - name: floor
    material: rubber
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.2}
