# Reference data for the particle-wall contact model popov_jkr (models::PopovJkr): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# Work of adhesion w = 0.05 J/m^2; aux: 1 once the neck formed.
# The wall is the rigid partner: r_eff = R, m_eff = m, radius_j = 0, temperature_j = 0.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: popov_jkr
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
      force: [-0.014727491993374439, 0, 2.8581848566245083]
      rolling_torque: [0, 0, 0]
      normal_force: 2.8581848566245083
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
      force: [4.834990120400965, -0.48602939747303514, 7.056012551354208]
      rolling_torque: [-3.768189153205837e-05, 7.536378306411674e-05, -1.8840945766029185e-05]
      normal_force: 8.545804113323944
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
      force: [-0.42949709537717834, -0.002374069709561214, 0.8700284347295935]
      rolling_torque: [-0, -8.590073134599468e-06, -0]
      normal_force: 0.8700284347295935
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
      force: [-0.00010026340718241162, -0, -0.0021509012825190444]
      rolling_torque: [0, 0, 0]
      normal_force: -0.0021509012825190444
      heat: 0
      history:
        tangential: [1.1000000000000001e-09, 0, 0]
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
      force: [192.26961338359976, 240.35475924943077, 256.3003427783628]
      rolling_torque: [-0, -0.0037988765059777116, 0.0012662921686592372]
      normal_force: 400.53448935193853
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
