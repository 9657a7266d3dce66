# Reference data for the particle-particle contact model hertz_mindlin_liquid (models::HertzMindlinLiquid): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# Water bridges of 1e-12 m^3, gamma = 0.072 N/m, cos(theta) = 0.9; aux: 1 while a bridge
# exists.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: hertz_mindlin_liquid
family: pp
role: contact
epsilon: 1.0e-12
dt: 1.0e-07
params:
  solid:
    e_star: 32812500000
    g_star: 7291666666.666666
    beta: -0.16049304666428385
    mu_s: 0.5
    mu_r: 0.01
  bridge_volume: 1.0e-12
  surface_tension: 0.072
  cos_contact_angle: 0.9
  rupture_distance: 0.00012255134058981317
  viscosity: 0.001
  min_gap: 1.0e-07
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
      force: [-0.008962546597131794, 0, 1.0638066767281718]
      rolling_torque: [0, 0, 0]
      normal_force: 1.0638066767281718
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
      force: [1.4233884736110538, -0.3470289568612882, 2.3223121757505205]
      rolling_torque: [-6.038073644245599e-06, 1.2076147288491199e-05, -3.0190368221227996e-06]
      normal_force: 2.7118828247670486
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
      force: [-0.1729610320803935, -0.0008371703526300145, 0.3527681110399125]
      rolling_torque: [-0, -1.7293705954045824e-06, -0]
      normal_force: 0.3527681110399125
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
      force: [0, -0.0006395426176578265, -9.672884371854626e-08]
      rolling_torque: [0, 0, 0]
      normal_force: -0.0006395426176578265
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
      force: [-5.184855960375889e-08, 0, -0.001349612067278929]
      rolling_torque: [0, 0, 0]
      normal_force: -0.001349612067278929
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
      force: [42.03671158587894, 52.5569033927323, 56.01223574655986]
      rolling_torque: [-0, -0.0004150489428970998, 0.0001383496476323666]
      normal_force: 87.55959447465958
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
