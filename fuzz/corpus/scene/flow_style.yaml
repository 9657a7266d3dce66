simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4, seed: 7, device: device-host}
gravity: [0, 0, -9.81]
materials: [{name: a, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3, properties: {x: 1}}, {name: b, density: 1000, youngs_modulus: 1.0e6, poisson_ratio: -0.5}]
interactions: {default: {restitution: 1, sliding_friction: 0, rolling_friction: 0}, pairs: [{materials: [a, b], restitution: 0.9}]}
models: {particle_particle: {name: hertz_mindlin, parameters: {}}, particle_wall: hertz_mindlin}
contact_detection: {skin: 0.1}
domain: {min: [-1, -1, -1], max: [1, 1, 1]}
particles:
  - list: {material: a, radius: 1e-3, items: [&p {position: [0, 0, 0.1]}, *p, {position: [1e-2, 0, 0.1], material: b, radius: +2e-3, orientation: [0, 1, 0, 0]}]}
  - lattice: {material: b, radius: 1e-3, contact_radius: 1.1e-3, origin: [0, 0, 0.2], spacing: [3e-3, 3e-3, 3e-3], count: [2, 1, 3], jitter: 1e-4, velocity_jitter: 0.1, seed: 3}
walls:
  - {name: floor, material: a, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 1, subdivisions: 3}}
  - {material: b, box: {min: [-1, -1, 0], max: [1, 1, 1], open_top: yes}, velocity: [0, 0, 1]}
  - {material: a, cylinder: {base: [0, 0, 0], axis: [0, 0, 2], radius: 0.5, height: 1, segments: 8, top_cap: true}, angular_velocity: [0, 0, 3], rotation_center: [0, 0, 0]}
  - {material: b, stl: {file: bad.stl}}
