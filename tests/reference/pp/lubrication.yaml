# Reference data for the particle-particle additive model lubrication (models::Lubrication): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Water (1 mPa s) between R = 1 mm spheres, h_min = 0.1 um, h_max = 0.1 mm.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: lubrication
family: pp
role: additive
epsilon: 1.0e-12
dt: 1.0e-07
params:
  viscosity: 0.001
  min_gap: 1.0e-07
  max_gap: 0.0001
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
      force: [-2.893513764966186e-07, 0, 0.004716295223967395]
      rolling_torque: [0, 0, 0]
      normal_force: 0.004716295223967395
      heat: 0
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
      force: [-0.0015285889109880697, 5.787027529932372e-07, -0.002037057592936939]
      rolling_torque: [0, 0, 0]
      normal_force: -0.0025467994209423927
      heat: 0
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
      force: [-1.4467568824830929e-05, -8.680541294898557e-06, 0.0004716295223967394]
      rolling_torque: [0, 0, 0]
      normal_force: 0.0004716295223967394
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
      force: [-0, -0.00023598067596528583, -5.3515103118716514e-08]
      rolling_torque: [0, 0, 0]
      normal_force: -0.00023598067596528583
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
      force: [0, 1.2610546285542318e-05, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 1.2610546285542318e-05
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
      force: [-2.8935137649661858e-08, -0, -0.0009432590447934788]
      rolling_torque: [0, 0, 0]
      normal_force: -0.0009432590447934788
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
      force: [0.0007698058618580295, 0.0009624020030107852, 0.001025925563516545]
      rolling_torque: [0, 0, 0]
      normal_force: 0.0016035403761489142
      heat: 0
