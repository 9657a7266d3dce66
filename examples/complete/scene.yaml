# The complete example of docs/scene.md ("Complete example"): every section of a scene file once.
# tests/cli/test_docs_example.cpp checks that this file is the one in the docs and that it runs.
# Run it: kiesel run examples/complete/scene.yaml -o out/complete.h5
simulation:
  time_step: 1.0e-6
  end_time: 0.02
  save_interval: 1.0e-3
  seed: 12345
  orientations: true         # false: every orientation stays as given, a step is cheaper
gravity: [0, 0, -9.81]
library: materials           # the shipped library (data/libraries/materials.yaml); or a path, or a list
materials:
  - name: glass
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
    properties:
      surface_energy: 0.05
      # A temperature law (docs/scene.md, "Temperature laws"), evaluated at initial_temperature:
      heat_capacity: {law: linear, a: 420, b: 1.3, range: [200, 900]}      # J/(kg K)
  - name: steel_soft         # not "steel": the library has a steel, and the scene's own would hide it
    density: 7800
    youngs_modulus: 2.0e8    # reduced from 2e11: a common DEM choice that allows a larger time step
    poisson_ratio: 0.29
  - soda_lime_glass_soft     # a plain name: the library's material (and its glass-glass pair)
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.0}
  pairs:
    - materials: [glass, steel_soft]
      restitution: 0.6
      sliding_friction: 0.3
      rolling_friction: 0.01
models:
  particle_particle: hertz_mindlin
  particle_wall: {name: hertz_mindlin}
contact_detection:
  skin: auto
  skin_start: 0.1
domain:
  min: [-0.01, -0.01, -0.01]
  max: [0.11, 0.11, 0.2]
  periodic: [x, y]           # particles leaving through an x or y face come back through the other
  # strain_rate: [-0.5, 0, 0]                                 # or: the x length shrinks at 0.5 1/s
  # lees_edwards: {shear_rate: 10, shear: x, gradient: y}     # or: simple shear (sliding y faces)
volumes:
  - {name: bed, box: {min: [0.02, 0.02, 0.001], max: [0.08, 0.08, 0.02]}}
  - {name: feed, cylinder: {base: [0.05, 0.05, 0.185], axis: [0, 0, 1], radius: 0.01, height: 0.01}}
  # - {name: ball, sphere: {center: [0.05, 0.05, 0.05], radius: 0.01}}
  # - {name: part, stl: {file: part.stl, scale: 1.0e-3}}     # a closed mesh
mixtures:
  - name: beads
    fractions: mass
    components:
      - {material: soda_lime_glass_soft, fraction: 0.8, size: {distribution: lognormal, median: 1.0e-3, sigma: 0.1, min: 0.8e-3, max: 1.3e-3}}
      - {material: steel_soft, fraction: 0.2, size: {diameter: 1.2e-3}}
particles:
  - list:
      material: glass
      radius: 0.5e-3
      items:
        - {position: [0.05, 0.05, 0.15], velocity: [0, 0, -1]}
        - {position: [0.06, 0.05, 0.15], radius: 1e-3, material: steel_soft}
  - csv:
      file: particles.csv
      material: glass
      radius: 0.5e-3
  - lattice:
      material: glass
      radius: 0.5e-3
      origin: [0.6e-3, 0.6e-3, 0.6e-3]
      spacing: 1.2e-3
      count: [10, 10, 10]
      jitter: 0.05e-3
  - generate: {volume: bed, mixture: beads, count: 200, seed: 7}   # a packing, made when the scene is read
walls:
  - name: container
    material: steel_soft
    box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1], open_top: true}
  - name: funnel
    material: steel_soft
    stl: {file: funnel.stl, scale: 1.0e-3, offset: [0.05, 0.05, 0.1]}
    rotation_center: [0.05, 0.05, 0]
    # angular_velocity: [0, 0, 1]          # constant motion from t = 0 (instead of a motion program)
    motion:                                # exactly one program of the four
      intervals:                           # turn, rest, turn back (for ever: the last has no end)
        - {end: 0.01, angular_velocity: [0, 0, 1]}
        - {start: 0.015, angular_velocity: [0, 0, -1]}
      # force_intervals:                   # or: move down until the funnel carries 0.5 N, then up
      #   axis: -z
      #   intervals:
      #     - {velocity: [0, 0, -0.01], until: {force_above: 0.5}}
      #     - {velocity: [0, 0, 0.01]}
      # servo: {axis: -z, target_force: [[0, 0], [0.01, 0.5]], gain: 1.0e-3, max_speed: 0.05}   # or: hold a force
      # free: {mass: 0.2, translate: [z], external_force: [0, 0, 1.5]}                         # or: free along z
inflow:
  - name: feed
    volume: feed
    mixture: beads
    start: 0.0
    end: 0.01
    rate: 1000               # particles per second: 10 in all (or per_step, or total)
    velocity: {mean: [0, 0, -0.5], spread: 0.05}
collisions:                  # collision records of the run (/collisions); none without the section
  contacts: particle-wall    # or all, particle-particle
  min_impact_speed: 0.05     # m/s: only impacts at least this fast
monitors:                    # analyses at every save, into out/complete_monitors.csv
  - {name: speed, target: particles, quantity: velocity, component: magnitude, statistics: [mean, max]}
