# The complete example of docs/scene.md ("Complete example"): every section of a scene file once.
# tests/cli/test_docs_example.cpp checks that this file is the one in the docs and that it runs.
# Run it: kiesel run examples/complete/scene.yaml -o out/complete.h5
simulation:
  time_step: 1.0e-6
  end_time: 0.02
  save_interval: 1.0e-3
  seed: 12345
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    properties: {surface_energy: 0.05}
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8    # reduced from 2e11: a common DEM choice that allows a larger time step
    poisson_ratio: 0.29
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.0}
  pairs:
    - materials: [glass, steel]
      restitution: 0.6
      sliding_friction: 0.3
      rolling_friction: 0.01
models:
  particle_particle: hertz_mindlin
  particle_wall: {name: hertz_mindlin}
contact_detection:
  skin: auto
  skin_start: 0.2
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.11, 0.11, 0.2]
particles:
  - list:
      material: glass
      radius: 0.5e-3
      items:
        - {position: [0.05, 0.05, 0.15], velocity: [0, 0, -1]}
        - {position: [0.06, 0.05, 0.15], radius: 1e-3, material: steel}
  - csv:
      file: particles.csv
      material: glass
      radius: 0.5e-3
  - lattice:
      material: glass
      radius: 0.5e-3
      origin: [0.6e-3, 0.6e-3, 0.6e-3]
      spacing: 1.2e-3
      count: [10, 10, 10]
      jitter: 0.05e-3
walls:
  - name: container
    material: steel
    box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1], open_top: true}
  - name: funnel
    material: steel
    stl: {file: funnel.stl, scale: 1.0e-3, offset: [0.05, 0.05, 0.1]}
    angular_velocity: [0, 0, 1]
    rotation_center: [0.05, 0.05, 0]
