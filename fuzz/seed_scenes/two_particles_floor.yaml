# two_particles_floor: 2 particles, a floor, 3 frames
simulation: {time_step: 1.0e-5, end_time: 2.0e-4, save_interval: 1.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - list: {material: glass, radius: 1e-3, items: [{position: [0, 0, 1.0e-3]}, {position: [3e-3, 0, 2e-3], velocity: [0, 0, -1]}]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
