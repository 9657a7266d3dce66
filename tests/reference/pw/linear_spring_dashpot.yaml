# Reference data for the particle-wall contact model linear_spring_dashpot (models::LinearSpringDashpot): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Stiffness 1e4 N/m normal, 8e3 N/m tangential, damping ratio 0.16; R = 1 mm glass.
# The wall is the rigid partner: r_eff = R, m_eff = m, radius_j = 0, temperature_j = 0.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: linear_spring_dashpot
family: pw
role: contact
epsilon: 1.0e-12
dt: 1.0e-07
params:
  k_n: 10000
  k_t: 8000
  zeta: 0.16
  mu_s: 0.5
  mu_r: 0.01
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
    history:
      tangential: [0, 0, 0]
      aux: 0
    expected:
      force: [-0.0005030798590531352, 0, 0.020355338200297064]
      rolling_torque: [0, 0, 0]
      normal_force: 0.020355338200297064
      heat: 0
      history:
        tangential: [1.0e-09, 0, 0]
        aux: 0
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
    history:
      tangential: [1.0e-07, 2.0e-07, -7.5e-08]
      aux: 0
    expected:
      force: [0.006959449871170234, -0.0005938402818937295, 0.012790559311421808]
      rolling_torque: [-8.728715609439697e-08, 1.7457431218879394e-07, -4.3643578047198484e-08]
      normal_force: 0.014408117371839587
      heat: 0
      history:
        tangential: [1.0175999999999999e-07, 1.98e-07, -7.632e-08]
        aux: 0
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
    history:
      tangential: [5.0e-05, 0, 0]
      aux: 1
    expected:
      force: [-0.0024984262938669804, -8.869077806684585e-05, 0.0060355338200297065]
      rolling_torque: [-0, -5.0000000000000004e-08, -0]
      normal_force: 0.0060355338200297065
      heat: 0
      history:
        tangential: [0, 0, 0]
        aux: 1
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
    history:
      tangential: [1.0e-08, 0, 0]
      aux: 1
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
      history:
        tangential: [0, 0, 0]
        aux: 1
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
    history:
      tangential: [0, 0, 0]
      aux: 0
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
      history:
        tangential: [0, 0, 0]
        aux: 0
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
    history:
      tangential: [1.0e-09, 0, 0]
      aux: 1
    expected:
      force: [0, 0, 0]
      rolling_torque: [0, 0, 0]
      normal_force: 0
      heat: 0
      history:
        tangential: [0, 0, 0]
        aux: 1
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
    history:
      tangential: [0, 0, 0]
      aux: 1
    expected:
      force: [0.09787512458242004, 0.12259544565755161, 0.12966169967813815]
      rolling_torque: [-0, -1.8973665961010275e-06, 6.324555320336758e-07]
      normal_force: 0.203520814988101
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
