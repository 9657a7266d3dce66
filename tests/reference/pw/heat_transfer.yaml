# Reference data for the particle-wall additive model heat_transfer (models::HeatTransfer): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# A wall at 400 K, f h = 1e4 W/(m^2 K); R = 1 mm.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: heat_transfer
family: pw
role: additive
epsilon: 1.0e-12
dt: 1.0e-07
params:
  wall_temperature: 400
  coefficient: 10000
states:
  - name: loading
    contact:
      normal: [0, 0, 1]
      overlap: 1.0e-06
      rel_velocity: [0.01, 0, -0.1]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 300
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0.003141592653589793
  - name: unloading_with_spring
    contact:
      normal: [0.6, 0, 0.8]
      overlap: 2.0e-06
      rel_velocity: [0.05, -0.02, 0.03]
      rel_angular_velocity: [1, -2, 0.5]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 900
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: -0.03141592653589793
  - name: sliding
    contact:
      normal: [0, 0, 1]
      overlap: 5.0e-07
      rel_velocity: [0.5, 0.3, -0.01]
      rel_angular_velocity: [0, 4, 0]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 300
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0.0015707963267948964
  - name: apart_formed
    contact:
      normal: [0, 1, 0]
      overlap: -2.0e-07
      rel_velocity: [0, 0.01, 0.002]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 300
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
  - name: apart_far
    contact:
      normal: [0, 1, 0]
      overlap: -2.0e-05
      rel_velocity: [0, -0.05, 0]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 300
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
  - name: neck_stretched
    contact:
      normal: [0, 0, 1]
      overlap: -1.0e-09
      rel_velocity: [0.001, 0, 0.02]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 300
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
  - name: deep_oblique_hot
    contact:
      normal: [0.48, 0.6, 0.64]
      overlap: 2.0e-05
      rel_velocity: [-0.02, -0.03, -0.01]
      rel_angular_velocity: [0, 3, -1]
      r_eff: 0.001
      m_eff: 1.0471975511965977e-05
      radius_i: 0.001
      radius_j: 0
      temperature_i: 1200
      temperature_j: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: -0.5026548245743669
