# killed_run: 1 particle, end time 100 s, killed with SIGKILL after 0.3 s (the file is never closed)
simulation: {time_step: 1.0e-5, end_time: 100.0, save_interval: 2.0e-2}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - list: {material: glass, radius: 1e-3, items: [{position: [0, 0, 1.0e-3]}]}
