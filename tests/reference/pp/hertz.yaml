# Reference data for the particle-particle contact model hertz (models::Hertz): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# The tangential history is the tangential force itself (N).
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: hertz
family: pp
role: contact
epsilon: 1.0e-12
dt: 1.0e-07
params:
  e_star: 32812500000
  g_star: 7291666666.666666
  mu_s: 0.5
  mu_r: 0.01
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
    history:
      tangential: [0, 0, 0]
      aux: 0
    expected:
      force: [-0.0013043729868748772, 0, 0.9782797401561579]
      rolling_torque: [0, 0, 0]
      normal_force: 0.9782797401561579
      heat: 0
      history:
        tangential: [-0.0013043729868748772, 0, 0]
        aux: 0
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
    history:
      tangential: [1.0e-07, 2.0e-07, -7.5e-08]
      aux: 0
    expected:
      force: [1.6569492665239596, 0.003689523936863109, 2.2160292409161952]
      rolling_torque: [-6.038073644245599e-06, 1.2076147288491199e-05, -3.0190368221227996e-06]
      normal_force: 2.766992952647332
      heat: 0
      history:
        tangential: [-0.003246505064439537, 0.003689523936863109, 0.0024348787983296525]
        aux: 0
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
    history:
      tangential: [5.0e-05, 0, 0]
      aux: 1
    expected:
      force: [-0.04606654921078886, -0.027669929526473316, 0.3458741190809165]
      rolling_torque: [-0, -1.7293705954045824e-06, -0]
      normal_force: 0.3458741190809165
      heat: 0
      history:
        tangential: [-0.04606654921078886, -0.027669929526473316, 0]
        aux: 1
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 320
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 300
      temperature_j: 300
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
      r_eff: 0.0005
      m_eff: 5.235987755982989e-06
      radius_i: 0.001
      radius_j: 0.001
      temperature_i: 1200
      temperature_j: 1300
    history:
      tangential: [0, 0, 0]
      aux: 1
    expected:
      force: [42.002146666666675, 52.50560000000001, 55.993140000000004]
      rolling_torque: [-0, -0.0004150489428970998, 0.0001383496476323666]
      normal_force: 87.50000000000001
      heat: 0
      history:
        tangential: [0.002146666666666666, 0.005599999999999998, -0.00686]
        aux: 1
