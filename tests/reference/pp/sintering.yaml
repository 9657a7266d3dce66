# Reference data for the particle-particle contact model sintering (models::Sintering): its Params, a few
# states and what one evaluate returns at each (tests/reference/test_reference.cpp).
# Surface energy 1.5 J/m^2, Delta = 1e-25 m^5/(N s), eta = 0.01; R = 1 mm.
# The expected values were written by the code; KIESEL_REGENERATE_REFERENCE=1 rewrites them.
model: sintering
family: pp
role: contact
epsilon: 1.0e-12
dt: 1.0e-07
params:
  surface_energy: 1.5
  diffusion: 1.0e-25
  viscous_parameter: 0.01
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
      force: [-785398.1633974484, 0, 1570796.3214934592]
      rolling_torque: [0, 0, 0]
      normal_force: 1570796.3214934592
      heat: 0
      history:
        tangential: [0, 0, 0]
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
      force: [-4800353.577866067, 3141592.6535897935, -640884.9055734675]
      rolling_torque: [0, 0, 0]
      normal_force: -3392920.0711784144
      heat: 0
      history:
        tangential: [0, 0, 0]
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
      force: [-19634954.08493621, -11780972.450961726, 39269.902868434816]
      rolling_torque: [0, 0, 0]
      normal_force: 39269.902868434816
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
      force: [108322114.69323137, 143256625.0005137, 118249547.4777269]
      rolling_torque: [0, 0, 0]
      normal_force: 213628300.4388045
      heat: 0
      history:
        tangential: [0, 0, 0]
        aux: 1
