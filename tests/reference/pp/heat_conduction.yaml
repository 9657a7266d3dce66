# Reference data for the particle-particle additive model heat_conduction (models::HeatConduction): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Conductivity 1.2 W/(m K) (glass); heat flows with the temperature difference.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: heat_conduction
family: pp
role: additive
epsilon: 1.0e-12
dt: 1.0e-07
params:
  conductivity: 1.2
states:
  - name: loading
    contact:
      normal: [0, 0, 1]
      overlap: 1.0e-06
      rel_velocity: [0.01, 0, -0.1]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 350
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0.0026832815729997475
  - name: unloading_with_spring
    contact:
      normal: [0.6, 0, 0.8]
      overlap: 2.0e-06
      rel_velocity: [0.05, -0.02, 0.03]
      rel_angular_velocity: [1, -2, 0.5]
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 900
      temperature_j: 1000
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0.00758946638440411
  - name: sliding
    contact:
      normal: [0, 0, 1]
      overlap: 5.0e-07
      rel_velocity: [0.5, 0.3, -0.01]
      rel_angular_velocity: [0, 4, 0]
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 300
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
  - name: apart_formed
    contact:
      normal: [0, 1, 0]
      overlap: -2.0e-07
      rel_velocity: [0, 0.01, 0.002]
      rel_angular_velocity: [0, 0, 0]
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 320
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 320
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 300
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 1200
      temperature_j: 1300
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0.024
