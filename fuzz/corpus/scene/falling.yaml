simulation:
  time_step: 5.0e-6
  end_time: 5.0e-3
  save_interval: 1.5e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [2, 2, 1]
      velocity: [0, 0, -0.5]
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
