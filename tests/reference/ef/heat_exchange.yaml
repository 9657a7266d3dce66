# Reference data for the external-field field model heat_exchange (models::HeatExchange): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# h = 10 W/(m^2 K), emissivity 0.8, environment ramped from 300 K to 1300 K over 10 s.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: heat_exchange
family: ef
role: field
epsilon: 1.0e-12
dt: 1.0e-06
params:
  h: 10
  emissivity: 0.8
  t_start_env: 300
  t_end_env: 1300
  time_start: 0
  time_end: 10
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
      force: [0, 0, 0]
      torque: [0, 0, 0]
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
      force: [0, 0, 0]
      torque: [0, 0, 0]
      heat: -0.09673988880349482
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
      force: [0, 0, 0]
      torque: [0, 0, 0]
      heat: -1.234388552992538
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
      force: [0, 0, 0]
      torque: [0, 0, 0]
      heat: 0.004478693789062303
