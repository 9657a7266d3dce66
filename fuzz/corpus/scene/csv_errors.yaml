simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - csv: {file: bad_row.csv, material: glass, radius: 1e-3}
  - csv: {file: bad_header.csv, material: glass}
  - csv: {file: bad_count.csv, radius: 1e-3, columns: [x, y, z, material]}
