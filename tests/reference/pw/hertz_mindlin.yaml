# Reference data for the particle-wall contact model hertz_mindlin (models::HertzMindlin): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# The wall is the rigid partner: r_eff = R, m_eff = m, radius_j = 0, temperature_j = 0.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: hertz_mindlin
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
      force: [-0.014723251455584693, 0, 1.5200945457009225]
      rolling_torque: [0, 0, 0]
      normal_force: 1.5200945457009225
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
      force: [2.0028187797434995, -0.4859010823038079, 3.279635323673794]
      rolling_torque: [-1.7078251276599332e-05, 3.4156502553198664e-05, -8.539125638299666e-06]
      normal_force: 3.8253995267851346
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
      force: [-0.24456619546199423, -0.0013524652474766208, 0.5006263527650703]
      rolling_torque: [-0, -4.89139870078079e-06, -0]
      normal_force: 0.5006263527650703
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
      force: [59.457171450918594, 74.33920655364253, 79.21708780124384]
      rolling_torque: [-0, -0.0011739356881873898, 0.00039131189606246325]
      normal_force: 123.8419024214225
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
