# Reference data for the external-field field model centrifugal_casting (models::CentrifugalCasting): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# A mould spinning at 100 rad/s about y, liquid metal 7000 kg/m^3, 5 mPa s, in the rotating frame.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: centrifugal_casting
family: ef
role: field
epsilon: 1.0e-12
dt: 1.0e-06
params:
  axis_point: [0, 0, 0]
  axis: [0, 1, 0]
  omega: 100
  density: 7000
  viscosity: 0.005
  stokes_only: false
  rotational: true
  rotating_frame: true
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
      force: [-0, -0, -0]
      torque: [-0, -0, -0]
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
      force: [-0.0018861477289300783, 2.898784500118204e-07, -0.0009404558705870476]
      torque: [7.120943348136866e-10, -0, 6.702064327658226e-10]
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
      force: [-0.01938384608582265, 0.013848667008640509, -0.016379047353409292]
      torque: [-1.0471975511965978e-08, 2.5132741228718347e-09, 1.9687313962496042e-08]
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
      force: [4.779156527598022e-06, -2.0030264163999696e-07, -2.358812484070336e-06]
      torque: [-0, -7.853981633974485e-14, -0]
      heat: 0
