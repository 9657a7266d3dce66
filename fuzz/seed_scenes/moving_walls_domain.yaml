# moving_walls_domain: 2 materials, a domain, a moving plane, a rotating 4-segment cylinder
simulation: {time_step: 1.0e-5, end_time: 1.0e-4, save_interval: 5.0e-5}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}, {name: steel, density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.29}]
domain: {min: [-1, -1, -1], max: [1, 1, 1]}
particles:
  - list: {material: steel, radius: 1e-3, items: [{position: [0, 0, 0.01]}]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}, velocity: [0, 0, 0.1]}
  - {name: drum, material: steel, cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 0.02, height: 0.02, segments: 4}, angular_velocity: [0, 0, 1]}
