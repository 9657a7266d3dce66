# Reference data for the particle-wall contact model jkr (models::Jkr): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# Work of adhesion w = 0.05 J/m^2; aux: 1 once the neck formed.
# The wall is the rigid partner: r_eff = R, m_eff = m, radius_j = 0, temperature_j = 0.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: jkr
family: pw
role: contact
epsilon: 1.0e-12
dt: 1.0e-07
params:
  e_star: 32812500000
  g_star: 7291666666.666666
  beta: -0.16049304666428385
  mu_s: 0.5
  mu_r: 0.01
  w: 0.05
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
      force: [-0.014795200881797756, 0, 1.5205299309574258]
      rolling_torque: [0, 0, 0]
      normal_force: 1.5205299309574258
      heat: 0
      history:
        tangential: [1.0e-09, 0, 0]
        aux: 1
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
      force: [2.0011454970752305, -0.4884940297966707, 3.2804103510291394]
      rolling_torque: [-1.7079621202467965e-05, 3.415924240493593e-05, -8.539810601233982e-06]
      normal_force: 3.8250155790684497
      heat: 0
      history:
        tangential: [1.0175999999999999e-07, 1.98e-07, -7.632e-08]
        aux: 1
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
      force: [-0.24472294154997704, -0.0013446716150414485, 0.5005522419578694]
      rolling_torque: [-0, -4.894532715699253e-06, -0]
      normal_force: 0.5005522419578694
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
        aux: 0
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
      force: [-0.00011781887615710584, -0, -0.006686452919181716]
      rolling_torque: [0, 0, 0]
      normal_force: -0.006686452919181716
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
      force: [59.45712511052707, 74.3391586847342, 79.21699249211825]
      rolling_torque: [-0, -0.0011739386681072304, 0.0003913128893690768]
      normal_force: 123.8417904588492
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
