# Reference data for the external-field field model viscous_drag (models::ViscousDrag): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Water (1000 kg/m^3, 1 mPa s) with buoyancy under g = 9.81 m/s^2; glass spheres.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: viscous_drag
family: ef
role: field
epsilon: 1.0e-12
dt: 1.0e-06
params:
  density: 1000
  viscosity: 0.001
  stokes_only: false
  rotational: true
  buoyancy: [0, 0, 9810]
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
      force: [0, 0, 4.1092031908954495e-05]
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
      force: [-2.689545739100286e-08, 5.379091478200572e-08, 4.107858418025899e-05]
      torque: [-2.5132741228718348e-11, -0, 5.0265482457436696e-11]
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
      force: [-0.0008243254171809828, 0.0019783810012343585, -0.0032562096368149765]
      torque: [-1.2566370614359174e-09, 5.02654824574367e-10, -2.513274122871835e-10]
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
      force: [1.2542679428660631e-08, -3.762803828598189e-08, 5.136503988619312e-09]
      torque: [-0, -1.5707963267948967e-14, -0]
      heat: 0
