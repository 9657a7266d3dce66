# A scene using every section once; tests/io/test_scene_reader.cpp checks the values.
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
    youngs_modulus: 2.0e11
    poisson_ratio: 0.29
interactions:
  default: {restitution: 0.4, sliding_friction: 0.45}
  pairs:
    - materials: [glass, steel]
      restitution: 0.6
      rolling_friction: 0.01
    - materials: [steel, steel]
      sliding_friction: 0.3
models:
  particle_particle: hertz_mindlin
  particle_wall: {name: hertz_mindlin}
contact_detection:
  skin: auto
  skin_start: 0.3
domain:
  min: [-0.1, -0.1, -0.1]
  max: [0.1, 0.1, 0.2]
particles:
  - list:
      material: glass
      radius: 0.5e-3
      contact_radius: 0.6e-3
      items:
        - {position: [0, 0, 0.01], velocity: [0, 0, -1], angular_velocity: [1, 2, 3], orientation: [2, 0, 0, 0]}
        - {position: [0.01, 0, 0.01], radius: 1e-3, contact_radius: 1.2e-3, material: steel}
  - csv:
      file: particles.csv
      material: glass
      radius: 0.5e-3
  - csv:
      file: particles_noheader.csv
      material: steel
      radius: 0.25e-3
      columns: [x, y, z, vx, vy, vz]
  - lattice:
      material: steel
      radius: 0.5e-3
      origin: [0.6e-3, 0.6e-3, 0.6e-3]
      spacing: [1.2e-3, 1.3e-3, 1.4e-3]
      count: [3, 2, 2]
      velocity: [0, 0, -0.5]
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.1, subdivisions: 2}
  - material: steel
    box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1], open_top: true}
  - material: glass
    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 0.05, height: 0.1, segments: 16, bottom_cap: true, top_cap: false}
  - material: steel
    stl: {file: tetra.stl, scale: 1.0e-3, offset: [0, 0, 0.05]}
    velocity: [0, 0, -0.1]
    angular_velocity: [0, 0, 1]
    rotation_center: [0.05, 0.05, 0]
