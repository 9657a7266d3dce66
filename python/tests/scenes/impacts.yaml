# Two beads meeting head on above a plate, then (after that contact has ended, so that the plate's
# friction leaves its restitution alone) striking it: collision records of both kinds (docs/scene.md
# "collisions"). 2,000 steps, a frame every 500.
simulation: {time_step: 1.0e-6, end_time: 2.0e-3, save_interval: 5.0e-4}
gravity: [0, 0, 0]
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
interactions:
  default: {restitution: 0.5, sliding_friction: 0.3}
collisions: {contacts: all}
particles:
  - list:
      material: glass
      radius: 1.0e-3
      items:
        - {position: [-1.05e-3, 0, 1.3e-3], velocity: [1.0, 0, -1.0]}
        - {position: [1.05e-3, 0, 1.3e-3], velocity: [-1.0, 0, -1.0]}
walls:
  - name: plate
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.02}
