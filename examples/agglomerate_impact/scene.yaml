# A spherical agglomerate of bonded glass beads hits a steel plate at 3 m/s and breaks
# (examples/agglomerate_impact/README.md).
simulation:
  time_step: 1.0e-6
  end_time: 2.5e-3
  save_interval: 5.0e-5
  seed: 7
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
  - name: binder
    density: 1500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    properties: {tensile_strength: 7.5e5, shear_strength: 7.5e5}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.0}
models:
  particle_particle: hertz_mindlin
  particle_wall: hertz_mindlin
  solid_bond: elastic
particles:
  - agglomerate:
      generate:
        sphere_radius: 6.0e-3
        particle_radius: 0.4e-3
        packing: fcc
        max_distance: 0.05e-3
        bond_diameter_fraction: 0.5
      materials: {particle: glass, bond: binder}
      copies:
        - {position: [0, 0, 6.5e-3], velocity: [0, 0, -3]}
walls:
  - name: plate
    material: steel
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.06}
