# Reference data for the particle-particle contact model jkr (models::Jkr): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Glass spheres, R = 1 mm (2500 kg/m^3); E = 63 GPa, nu = 0.2, e = 0.6, mu_s = 0.5, mu_r = 0.01,
# moduli and damping as the catalogue builds them from the two materials.
# Work of adhesion w = 0.05 J/m^2; aux: 1 once the neck formed.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: jkr
family: pp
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
      force: [-0.008999530801040625, 0, 1.0597192693961737]
      rolling_torque: [0, 0, 0]
      normal_force: 1.0597192693961737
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
      force: [1.4241939224374303, -0.3485792485861804, 2.325157919944214]
      rolling_torque: [-6.0384161723991044e-06, 1.2076832344798209e-05, -3.0192080861995522e-06]
      normal_force: 2.7146426894178295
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
      force: [-0.17301350775605823, -0.0008176400285796005, 0.3526670513214607]
      rolling_torque: [-0, -1.7301543977712498e-06, -0]
      normal_force: 0.3526670513214607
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
      force: [-5.937985426730433e-05, -0, -0.003615245033885645]
      rolling_torque: [0, 0, 0]
      normal_force: -0.003615245033885645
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
      force: [42.03611486171697, 52.556162615665414, 56.01142302055863]
      rolling_torque: [-0, -0.0004150496878952126, 0.00013834989596507087]
      normal_force: 87.55834343618092
      heat: 0
      history:
        tangential: [-3.679999999999999e-10, -9.599999999999998e-10, 1.176e-09]
        aux: 1
