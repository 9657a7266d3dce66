# no_particles: materials only, 2 frames
simulation: {time_step: 1.0e-5, end_time: 1.0e-4, save_interval: 1.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
