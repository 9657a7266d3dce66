# Three-point bending of a bonded beam: a punch pressed down at 5 cm/s into the middle of a beam
# on two supports until the beam breaks (examples/three_point_bending/README.md).
simulation:
  time_step: 1.0e-6
  end_time: 0.015
  save_interval: 1.0e-4
  seed: 3
gravity: [0, 0, 0]
materials:
  - name: grain
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
  - name: cement
    density: 2000
    youngs_modulus: 1.0e8
    poisson_ratio: 0.25
    properties: {tensile_strength: 1.0e6, shear_strength: 1.0e6}
interactions:
  default: {restitution: 0.3, sliding_friction: 0.3, rolling_friction: 0.0}
models:
  particle_particle: hertz_mindlin
  particle_wall: hertz_mindlin
  solid_bond: elastic
# A beam 40 x 4 x 4 mm of R = 0.5 mm grains on a simple cubic lattice of spacing 1 mm (touching),
# centred on x = 0: x from -19.5 to 19.5 mm, y from 0.5 to 3.5 mm, z from 0.5 to 3.5 mm.
particles:
  - lattice:
      material: grain
      radius: 0.5e-3
      origin: [-19.5e-3, 0.5e-3, 0.5e-3]
      spacing: 1.0e-3
      count: [40, 4, 4]
# Axis neighbours (gap 0) and face diagonals (gap sqrt(2) - 1 = 0.414 mm) are bonded, body
# diagonals (gap 0.732 mm) are not: a beam that resists shear.
bonds:
  - generate:
      material: cement
      max_distance: 0.5e-3
      diameter_fraction: 0.5
walls:
  # Supports 30 mm apart, 4 mm wide squares under the beam (its bottom is at z = 0).
  - name: support_left
    material: steel
    plane: {center: [-15.0e-3, 2.0e-3, 0], normal: [0, 0, 1], size: 4.0e-3}
  - name: support_right
    material: steel
    plane: {center: [15.0e-3, 2.0e-3, 0], normal: [0, 0, 1], size: 4.0e-3}
  # The punch: a 4 mm square facing down, 0.05 mm above the beam's top (z = 4 mm), moving down.
  - name: punch
    material: steel
    plane: {center: [0, 2.0e-3, 4.05e-3], normal: [0, 0, -1], size: 4.0e-3}
    velocity: [0, 0, -0.05]
