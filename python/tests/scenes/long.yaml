# 32 beads falling onto a floor for 10 s of simulated time (2 million steps): only ever ended by a stop.
simulation: {time_step: 5.0e-6, end_time: 10.0, save_interval: 2.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [4, 4, 2]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
