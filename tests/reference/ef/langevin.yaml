# Reference data for the external-field field model langevin (models::Langevin): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Water at 300 K (used where the particle carries no temperature), seed 42: the noise is a
# counter-based stream of (seed, id, step).
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: langevin
family: ef
role: field
epsilon: 1.0e-12
dt: 1.0e-06
params:
  viscosity: 0.001
  temperature: 300
  rotational: true
  seed: 42
states:
  - name: at_rest
    field:
      position: [0, 0, 0]
      velocity: [0, 0, 0]
      angular_velocity: [0, 0, 0]
      radius: 0.001
      mass: 1.0471975511965977e-05
      temperature: 300
      time: 0
      step: 0
      id: 0
    expected:
      force: [2.667616821873073e-10, -4.814019104272793e-10, 3.0405314141076954e-10]
      torque: [1.1563640428782194e-13, 1.0637856499336693e-14, -7.792841981642322e-14]
      heat: 0
  - name: slow
    field:
      position: [0.01, -0.02, 0.005]
      velocity: [0.001, -0.002, 0.0005]
      angular_velocity: [1, 0, -2]
      radius: 0.001
      mass: 1.0471975511965977e-05
      temperature: 600
      time: 0.5
      step: 5000
      id: 7
    expected:
      force: [-1.8701399442429063e-08, 3.76356286145356e-08, -8.625353988071683e-09]
      torque: [-2.539423056689405e-11, -9.534824491492788e-13, 5.0972533296098097e-11]
      heat: 0
  - name: fast
    field:
      position: [0.05, 0.1, -0.03]
      velocity: [0.5, -1.2, 2]
      angular_velocity: [50, -20, 10]
      radius: 0.001
      mass: 1.0471975511965977e-05
      temperature: 1200
      time: 2
      step: 20000
      id: 123
    expected:
      force: [-9.427296504398736e-06, 2.261920457912477e-05, -3.7698906157401845e-05]
      torque: [-1.2577214942647734e-09, 5.008886379728275e-10, -2.4895304219752674e-10]
      heat: 0
  - name: small_cold
    field:
      position: [-0.2, 0, 0.1]
      velocity: [-0.01, 0.03, 0]
      angular_velocity: [0, 5, 0]
      radius: 5.0e-05
      mass: 1.3089969389957473e-09
      temperature: 0
      time: 12
      step: 120000
      id: 4000000000
    expected:
      force: [9.39515334710081e-09, -2.821524844098281e-08, 5.9331349059477576e-12]
      torque: [7.960861027202129e-16, -9.30724760928634e-15, 1.6433651999532687e-15]
      heat: 0
