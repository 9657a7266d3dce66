// Solid-bond models with plasticity and temperature (src/kiesel/models/sb):
// plastic_concrete, aerogel, thermal and heat_conduction through the bond,
// against hand values from their closed forms (docs/models.md, "Solid
// bonds"), plus their catalogue entries. The laws are called directly.
//
// The bond of every test is test_bond_laws.cpp's: d = 2 mm,
// L0 = 2^-8 m = 3.90625 mm, E = 1e8 Pa, G = 4e7 Pa, so
//   A = pi 1e-6 m^2, K = E A = 100 pi = 314.15926535897927 N,
//   G A / L0 = 4e7 pi 1e-6 256 = pi 10240 N/m.
// Strains are powers of two (or short sums of them), so that L = L0 (1 + eps)
// and (L - L0) / L0 are exact in binary. Particle i sits at +x of j: the axis
// is +x, and a tension T pulls i by -T x.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/models/bond_law.hpp"
#include "kiesel/models/sb/aerogel.hpp"
#include "kiesel/models/sb/heat_conduction.hpp"
#include "kiesel/models/sb/plastic_concrete.hpp"
#include "kiesel/models/sb/thermal.hpp"

using namespace kiesel;
using namespace kiesel::models;

namespace {

constexpr real kD = 2e-3;
constexpr real kL0 = 0.00390625;  // 2^-8 m
constexpr real kE = 1e8;
constexpr real kG = 4e7;
constexpr real kA = 3.141592653589793e-6;  // m^2
constexpr real kK = 314.15926535897927;    // N, E A
constexpr real kDt = 1e-6;

struct Motion {
    Vec3 separation{kL0, 0, 0};  // x_i - x_j
    Vec3 v_i, v_j, w_i, w_j;
    real temperature_i = 0, temperature_j = 0;
};

Motion stretched(real eps) {
    Motion m;
    m.separation = Vec3{kL0 * (1 + eps), 0, 0};
    return m;
}

template <class Law>
BondForce step(const typename Law::Params& p, BondState& s, const Motion& m, real dt = kDt) {
    BondInputs in{.geometry = bond_geometry(kD, kL0),
                  .kinematics = bond_kinematics(m.separation, m.v_i, m.v_j, m.w_i, m.w_j, dt),
                  .temperature_i = m.temperature_i,
                  .temperature_j = m.temperature_j,
                  .dt = dt};
    return Law::evaluate(p, in, s);
}

void expect_vec_near(const Vec3& a, const Vec3& b, real tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

Vec3 rotate(const Vec3& v, const Vec3& u, real angle) {
    return std::cos(angle) * v + std::sin(angle) * cross(u, v) + (1 - std::cos(angle)) * dot(u, v) * u;
}

// A pair turning rigidly at omega about the bond's middle for `steps` steps
// of kDt, the separation `length` along the exact rotation of +x: the
// relative velocity and rotation at the bond are zero, so a law must only
// turn what it stores. Returns the last step's force.
template <class Law>
BondForce turn_rigidly(const typename Law::Params& p, BondState& s, real length, const Vec3& omega, int steps) {
    const Vec3 u = omega / norm(omega);
    Motion m;
    m.w_i = omega;
    m.w_j = omega;
    BondForce f;
    for (int n = 1; n <= steps; ++n) {
        m.separation = rotate(Vec3{length, 0, 0}, u, norm(omega) * kDt * n);
        m.v_i = cross(omega, m.separation * 0.5);
        m.v_j = cross(omega, m.separation * -0.5);
        f = step<Law>(p, s, m);
    }
    return f;
}

}  // namespace

// ---------------------------------------------------------------- plastic_concrete

namespace {

// sigma_c = E 2^-9 = 195312.5 Pa, sigma_t = 0.5 sigma_c = 97656.25 Pa
// (yield strain 2^-10), alpha = 0.25, beta = 0.5.
PlasticConcreteBond::Params concrete(bool fracture = true, real softening = 0.25, real shear_yield = 0) {
    PlasticConcreteBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.compressive_yield = 195312.5;
    p.tensile_yield = 97656.25;
    p.softening = softening;
    p.hardening = 0.5;
    p.shear_yield = shear_yield;
    p.fracture = fracture;
    return p;
}

BondForce concrete_at(const PlasticConcreteBond::Params& p, BondState& s, real eps) {
    return step<PlasticConcreteBond>(p, s, stretched(eps));
}

}  // namespace

TEST(BondModelsPlasticConcrete, YieldPointsAreTheStrengths) {
    // Fresh bond at eps = 2^-10 = sigma_t / E: on the tension limit, not past
    // it: sigma = sigma_t exactly in strain, p = 0, F = sigma_t A
    // = 0.3067961575771282 N. A bit further (2^-10 + 2^-14) it yields, p > 0.
    // In compression at eps = -2^-9 = -sigma_c / E: F = -sigma_c A
    // = -0.6135923151542564 N, p = 0; past it p < 0. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    EXPECT_NEAR(concrete_at(concrete(), s, 0.0009765625).normal_force, 0.3067961575771282, 1e-12 * 0.31);
    EXPECT_EQ(s.normal_plastic_strain, 0);
    concrete_at(concrete(), s, 0.0009765625 + 0.00006103515625);
    EXPECT_GT(s.normal_plastic_strain, 0);
    BondState c = new_bond_state(Vec3{1, 0, 0});
    EXPECT_NEAR(concrete_at(concrete(), c, -0.001953125).normal_force, -0.6135923151542564, 1e-12 * 0.62);
    EXPECT_EQ(c.normal_plastic_strain, 0);
    concrete_at(concrete(), c, -0.001953125 - 0.00006103515625);
    EXPECT_LT(c.normal_plastic_strain, 0);
}

TEST(BondModelsPlasticConcrete, LoadingUnloadingPath) {
    // Relative 1e-12 on every force, 1e-15 on every plastic strain.
    const PlasticConcreteBond::Params p = concrete();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    // 1. eps = 2^-11, elastic: F = E A 2^-11 = 0.1533980787885641 N, p = 0.
    BondForce f = concrete_at(p, s, 0.00048828125);
    EXPECT_NEAR(f.normal_force, 0.1533980787885641, 1e-12 * 0.16);
    expect_vec_near(f.force_i, Vec3{-0.1533980787885641, 0, 0}, 1e-12 * 0.16);
    EXPECT_EQ(s.normal_plastic_strain, 0);
    // 2. eps = 2^-9, past the yield strain 2^-10: x = 2^-10,
    //    p = x / (1 - alpha) = 2^-10 / 0.75 = 0.0013020833333333333,
    //    sigma = E (eps - p) = 65104.16666666667 Pa
    //    (= sigma_t - alpha E p = (sigma_t - alpha E eps) / (1 - alpha)),
    //    F = 0.20453077171808548 N.
    f = concrete_at(p, s, 0.001953125);
    EXPECT_NEAR(s.normal_plastic_strain, 0.0013020833333333333, 1e-15);
    EXPECT_NEAR(f.normal_force, 0.20453077171808548, 1e-12 * 0.21);
    EXPECT_EQ(f.strain, 0.001953125);
    // 3. Unloaded to eps = 2^-10: elastic from p, now in compression:
    //    E (2^-10 - p) = -32552.083333333325 Pa, F = -0.10226538585904271 N.
    f = concrete_at(p, s, 0.0009765625);
    EXPECT_NEAR(s.normal_plastic_strain, 0.0013020833333333333, 1e-15);
    EXPECT_NEAR(f.normal_force, -0.10226538585904271, 1e-12 * 0.11);
    // 4. Compressed to eps = -2^-8: y = eps + sigma_c / E = -2^-9,
    //    p = y / (1 + beta) = -0.0013020833333333333 (the tensile p is gone:
    //    perfectly plastic at -sigma_c back to p = 0, then hardening),
    //    sigma = -sigma_c + beta E p = -260416.6666666667 Pa, F = -0.8181230868723419 N.
    f = concrete_at(p, s, -0.00390625);
    EXPECT_NEAR(s.normal_plastic_strain, -0.0013020833333333333, 1e-15);
    EXPECT_NEAR(f.normal_force, -0.8181230868723419, 1e-12 * 0.82);
    // 5. Unloaded to eps = -2^-9: elastic, E (eps - p) = -65104.16666666667 Pa,
    //    F = -0.20453077171808548 N.
    f = concrete_at(p, s, -0.001953125);
    EXPECT_NEAR(s.normal_plastic_strain, -0.0013020833333333333, 1e-15);
    EXPECT_NEAR(f.normal_force, -0.20453077171808548, 1e-12 * 0.21);
    // 6. To eps = 0: the elastic trial E (0 - p) = 130208 Pa exceeds sigma_t,
    //    whose limit a compressive p does not raise (MUSEN's would, by
    //    alpha E |p|): yields at sigma_t, p = eps - sigma_t / E = -2^-10,
    //    F = sigma_t A = 0.3067961575771282 N.
    f = concrete_at(p, s, 0);
    EXPECT_NEAR(s.normal_plastic_strain, -0.0009765625, 1e-15);
    EXPECT_NEAR(f.normal_force, 0.3067961575771282, 1e-12 * 0.31);
    EXPECT_EQ(s.broken, 0);
}

TEST(BondModelsPlasticConcrete, BreaksWhereTheSofteningReachesZeroStress) {
    // The tension branch sigma = (sigma_t - alpha E eps) / (1 - alpha) is zero at
    // eps_f = sigma_t / (alpha E) = 2^-10 / 0.25 = 2^-8.
    // Just before, eps = 2^-8 - 2^-12: sigma = (97656.25 - 0.25e8 0.003662109375)
    // / 0.75 = 8138.020833333333 Pa, F = 0.02556634646476068 N (relative 1e-9:
    // the difference loses digits). At eps_f exactly: zero stress, intact.
    // Past it (2^-8 + 2^-12): broken, nothing on the particles.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    EXPECT_NEAR(concrete_at(concrete(), s, 0.00390625 - 0.000244140625).normal_force, 0.02556634646476068,
                1e-9 * 0.026);
    BondForce f = concrete_at(concrete(), s, 0.00390625);
    EXPECT_EQ(f.broke, 0);
    EXPECT_NEAR(f.normal_force, 0, 1e-12);
    f = concrete_at(concrete(), s, 0.00390625 + 0.000244140625);
    EXPECT_EQ(f.broke, 1);
    EXPECT_EQ(s.broken, 1);
    EXPECT_EQ(f.force_i, Vec3{});
    EXPECT_EQ(f.torque_i, Vec3{});
    // Broken stays broken.
    EXPECT_EQ(concrete_at(concrete(), s, 0).force_i, Vec3{});
}

TEST(BondModelsPlasticConcrete, WithoutFractureItCarriesNoTensionPastZeroAndYieldsAtSigmaCBack) {
    // breakage none, eps = 2^-8 + 2^-12 past eps_f: p = eps (zero stress).
    // Pushed back to eps = 0: trial E (0 - p) = -415039 Pa, past -sigma_c;
    // the compressive limit stays -sigma_c while p > 0 (MUSEN's, -sigma_c +
    // beta E p, would be +12207 Pa: compressive yield at a tensile stress), so
    // p = eps + sigma_c / E = 2^-9 and F = -sigma_c A = -0.6135923151542564 N.
    const PlasticConcreteBond::Params p = concrete(false);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    BondForce f = concrete_at(p, s, 0.004150390625);
    EXPECT_EQ(f.broke, 0);
    EXPECT_EQ(s.normal_plastic_strain, 0.004150390625);
    EXPECT_EQ(f.normal_force, 0);
    f = concrete_at(p, s, 0);
    EXPECT_NEAR(s.normal_plastic_strain, 0.001953125, 1e-15);
    EXPECT_NEAR(f.normal_force, -0.6135923151542564, 1e-12 * 0.62);
}

TEST(BondModelsPlasticConcrete, FullSofteningIsBrittle) {
    // alpha = 1: the tension branch drops vertically; the bond breaks at the
    // first strain past sigma_t / E = 2^-10 and holds at it.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    EXPECT_EQ(concrete_at(concrete(true, 1), s, 0.0009765625).broke, 0);
    EXPECT_EQ(concrete_at(concrete(true, 1), s, 0.0009765625 + 0.000244140625).broke, 1);
}

TEST(BondModelsPlasticConcrete, TangentialYieldAndElasticUnloading) {
    // tau_y = 4882.8125 Pa: the largest elastic shear displacement is
    // tau_y L0 / G = 4882.8125 2^-8 / 4e7 = 2^-21 m. One step of dt = 2^-20 s
    // at v_t = 1 m/s (+y) gives xi = 2^-20 m (tau = G xi / L0 = 9765.625 Pa,
    // twice tau_y): xi_p = 2^-21 m, F_t = -(G A / L0) 2^-21 = -tau_y A
    // = -0.01533980787885641 N (y). Then v_t = -0.25 m/s for one step:
    // xi = 3 2^-22 m, elastic: F_t = -(G A / L0) 2^-22 = -0.007669903939428205 N.
    // The arm term gives both particles (L0/2) |F_t| z. Relative 1e-12.
    const PlasticConcreteBond::Params p = concrete(true, 0.25, 4882.8125);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.v_i = Vec3{0, 1, 0};
    BondForce f = step<PlasticConcreteBond>(p, s, m, 0.00000095367431640625);
    expect_vec_near(s.tangential_plastic, Vec3{0, 0.000000476837158203125, 0}, 1e-12 * 4.8e-7);
    expect_vec_near(f.force_i, Vec3{0, -0.01533980787885641, 0}, 1e-12 * 0.016);
    expect_vec_near(f.torque_i, Vec3{0, 0, 2.9960562263391426e-05}, 1e-12 * 3e-5);
    m.v_i = Vec3{0, -0.25, 0};
    f = step<PlasticConcreteBond>(p, s, m, 0.00000095367431640625);
    expect_vec_near(s.tangential_plastic, Vec3{0, 0.000000476837158203125, 0}, 1e-12 * 4.8e-7);
    expect_vec_near(f.force_i, Vec3{0, -0.007669903939428205, 0}, 1e-12 * 0.008);
    expect_vec_near(f.torque_j, Vec3{0, 0, 1.4980281131695713e-05}, 1e-12 * 1.5e-5);
    // Without a shear yield (MUSEN), the same first step is elastic: 2 x tau_y A.
    BondState e = new_bond_state(Vec3{1, 0, 0});
    m.v_i = Vec3{0, 1, 0};
    f = step<PlasticConcreteBond>(concrete(), e, m, 0.00000095367431640625);
    EXPECT_EQ(e.tangential_plastic, Vec3{});
    expect_vec_near(f.force_i, Vec3{0, -0.03067961575771282, 0}, 1e-12 * 0.031);
}

TEST(BondModelsPlasticConcrete, RigidRotationLeavesTheLoadsUnchanged) {
    // A bond yielded in tension (eps = 2^-9) and in shear (as above), then
    // turned rigidly about z by 1 rad in 1000 steps: the plastic strain and
    // the force's size stay (relative 1e-12; the rotated length is off by a
    // few ulp, which moves p on its branch by ~1e-16), the force and the
    // tangential plastic part turn with the bond (1e-12 of their size).
    const PlasticConcreteBond::Params p = concrete(true, 0.25, 4882.8125);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m = stretched(0.001953125);
    m.v_i = Vec3{0, 1, 0};
    step<PlasticConcreteBond>(p, s, m, 0.00000095367431640625);
    m.v_i = Vec3{};
    const BondForce f0 = step<PlasticConcreteBond>(p, s, m);
    const real p0 = s.normal_plastic_strain;
    ASSERT_NEAR(p0, 0.0013020833333333333, 1e-15);
    const Vec3 xi_p0 = s.tangential_plastic;
    const BondForce f = turn_rigidly<PlasticConcreteBond>(p, s, kL0 * (1 + 0.001953125), Vec3{0, 0, 1000}, 1000);
    EXPECT_NEAR(s.normal_plastic_strain, p0, 1e-12 * p0);
    EXPECT_NEAR(norm(f.force_i), norm(f0.force_i), 1e-12 * norm(f0.force_i));
    EXPECT_NEAR(f.normal_force, f0.normal_force, 1e-12 * f0.normal_force);
    expect_vec_near(f.force_i, rotate(f0.force_i, Vec3{0, 0, 1}, 1), 1e-12 * norm(f0.force_i));
    expect_vec_near(s.tangential_plastic, rotate(xi_p0, Vec3{0, 0, 1}, 1), 1e-12 * norm(xi_p0));
}

// ---------------------------------------------------------------- aerogel

namespace {

// eps_c = 2^-4, eps_t = 2^-5, s_c = -2, s_t = -1, h_c = 1/8, h_t = 1/4, eps_b = 0.5.
AerogelBond::Params aerogel() {
    AerogelBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.compression_yield_strain = 0.0625;
    p.tension_yield_strain = 0.03125;
    p.compression_softness = -2;
    p.tension_softness = -1;
    p.compression_hardness = 0.125;
    p.tension_hardness = 0.25;
    p.break_strain = 0.5;
    return p;
}

BondForce aerogel_at(const AerogelBond::Params& p, BondState& s, real eps) {
    return step<AerogelBond>(p, s, stretched(eps));
}

}  // namespace

TEST(BondModelsAerogel, CompressionPathToCrushing) {
    // F = K (eps - p) and its branches (header of aerogel.hpp); relative 1e-12
    // on the forces, exact plastic strains (binary).
    const AerogelBond::Params p = aerogel();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    // 1. eps = -2^-5, elastic: F = K eps = -9.817477042468102 N (i pushed +x).
    BondForce f = aerogel_at(p, s, -0.03125);
    EXPECT_NEAR(f.normal_force, -9.817477042468102, 1e-12 * 9.9);
    expect_vec_near(f.force_i, Vec3{9.817477042468102, 0, 0}, 1e-12 * 9.9);
    // At the yield strain -eps_c itself still elastic, p = 0.
    aerogel_at(p, s, -0.0625);
    EXPECT_EQ(s.normal_plastic_strain, 0);
    // 2. eps = -0.078125: y = eps + eps_c = -2^-6, p = y (1 - s_c) = -0.046875,
    //    F = K (eps - p) = K (-eps_c + s_c y) = -0.03125 K = -9.817477042468102 N.
    f = aerogel_at(p, s, -0.078125);
    EXPECT_EQ(s.normal_plastic_strain, -0.046875);
    EXPECT_NEAR(f.normal_force, -9.817477042468102, 1e-12 * 9.9);
    // 3. Unloaded to eps = -0.0703125 (still past -eps_c): elastic from p,
    //    F = K (-0.0703125 + 0.046875) = -0.0234375 K = -7.363107781851077 N
    //    (MUSEN's runs back up the branch: -0.046875 K).
    f = aerogel_at(p, s, -0.0703125);
    EXPECT_EQ(s.normal_plastic_strain, -0.046875);
    EXPECT_NEAR(f.normal_force, -7.363107781851077, 1e-12 * 7.4);
    // 4. The branch reaches zero at y = eps_c / s_c = -2^-5 (eps = -0.09375):
    //    at eps = -0.125 the bond is crushed, p = eps, F = 0, model_state -1.
    f = aerogel_at(p, s, -0.125);
    EXPECT_EQ(s.model_state, -1);
    EXPECT_EQ(s.normal_plastic_strain, -0.125);
    EXPECT_EQ(f.normal_force, 0);
    EXPECT_EQ(f.broke, 0);
    // 5. Crushed, compressed further to -0.15625: p follows, no force.
    f = aerogel_at(p, s, -0.15625);
    EXPECT_EQ(s.normal_plastic_strain, -0.15625);
    EXPECT_EQ(f.normal_force, 0);
    // 6. Pulled back to -0.125: F = h_c K (eps - p) = 0.125 0.03125 K
    //    = 1.2271846303085128 N of tension.
    f = aerogel_at(p, s, -0.125);
    EXPECT_NEAR(f.normal_force, 1.2271846303085128, 1e-12 * 1.3);
    EXPECT_EQ(s.model_state, -1);
}

TEST(BondModelsAerogel, TensionPathToTearing) {
    const AerogelBond::Params p = aerogel();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    // 1. eps = 2^-6 elastic: F = K 2^-6 = 4.908738521234051 N.
    BondForce f = aerogel_at(p, s, 0.015625);
    EXPECT_NEAR(f.normal_force, 4.908738521234051, 1e-12 * 5);
    // 2. eps = 0.046875: x = eps - eps_t = 2^-6, p = x (1 - s_t) = 2^-5,
    //    F = K (eps_t + s_t x) = K 2^-6 = 4.908738521234051 N.
    f = aerogel_at(p, s, 0.046875);
    EXPECT_EQ(s.normal_plastic_strain, 0.03125);
    EXPECT_NEAR(f.normal_force, 4.908738521234051, 1e-12 * 5);
    // 3. Unloaded to 0.0390625: elastic, F = K 2^-7 = 2.4543692606170255 N
    //    (MUSEN's branch would give K (eps_t + s_t 2^-7) = 0.0234375 K).
    f = aerogel_at(p, s, 0.0390625);
    EXPECT_NEAR(f.normal_force, 2.4543692606170255, 1e-12 * 2.5);
    // 4. The branch reaches zero at x = eps_t / |s_t| (eps = 0.0625): at
    //    0.078125 the bond is torn, p = eps, F = 0, model_state +1.
    f = aerogel_at(p, s, 0.078125);
    EXPECT_EQ(s.model_state, 1);
    EXPECT_EQ(s.normal_plastic_strain, 0.078125);
    EXPECT_EQ(f.normal_force, 0);
    // 5. Torn, stretched further to 0.09375: p follows, no force.
    f = aerogel_at(p, s, 0.09375);
    EXPECT_EQ(f.normal_force, 0);
    // 6. Pushed back to 0.0625: F = h_t K (0.0625 - 0.09375) = -0.0078125 K
    //    = -2.4543692606170255 N (compression).
    f = aerogel_at(p, s, 0.0625);
    EXPECT_NEAR(f.normal_force, -2.4543692606170255, 1e-12 * 2.5);
    EXPECT_EQ(s.broken, 0);
}

TEST(BondModelsAerogel, BreaksPastTheBreakStrainInEveryState) {
    // With MUSEN's defaults (s_t = 0, eps_t = 0.05) the tension branch is flat
    // at F = 0.05 K; MUSEN compares F / K = 0.05 with 0.5 and never breaks.
    // Here: intact at eps = 0.5 (F = 0.05 K = 15.707963267948964 N), broken
    // at 0.5 + 2^-10.
    const AerogelBond::Params defaults = [] {
        AerogelBond::Params p;
        p.youngs_modulus = kE;
        p.shear_modulus = kG;
        return p;
    }();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    BondForce f = aerogel_at(defaults, s, 0.5);
    EXPECT_EQ(f.broke, 0);
    EXPECT_NEAR(f.normal_force, 15.707963267948964, 1e-12 * 16);
    f = aerogel_at(defaults, s, 0.5009765625);
    EXPECT_EQ(f.broke, 1);
    EXPECT_EQ(f.force_i, Vec3{});
    // A torn bond too.
    BondState t = new_bond_state(Vec3{1, 0, 0});
    aerogel_at(aerogel(), t, 0.078125);
    ASSERT_EQ(t.model_state, 1);
    EXPECT_EQ(aerogel_at(aerogel(), t, 0.5009765625).broke, 1);
}

TEST(BondModelsAerogel, RigidRotationLeavesTheLoadsUnchanged) {
    // Yielded in compression (eps = -0.078125, F = -0.03125 K) with a shear
    // displacement, turned rigidly about (0, 1, 1)/sqrt 2, a pure tilt, by
    // 0.5 rad: p and the force's size stay, the force turns with the bond
    // (relative 1e-12).
    const AerogelBond::Params p = aerogel();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m = stretched(-0.078125);
    m.v_i = Vec3{0, 0, 0.01};
    step<AerogelBond>(p, s, m);
    m.v_i = Vec3{};
    const BondForce f0 = step<AerogelBond>(p, s, m);
    const Vec3 u = Vec3{0, 1, 1} / std::sqrt(2.0);
    const BondForce f = turn_rigidly<AerogelBond>(p, s, kL0 * (1 - 0.078125), u * 1000, 500);
    EXPECT_NEAR(s.normal_plastic_strain, -0.046875, 1e-12 * 0.047);
    EXPECT_EQ(s.model_state, 0);
    expect_vec_near(f.force_i, rotate(f0.force_i, u, 0.5), 1e-12 * norm(f0.force_i));
}

// ---------------------------------------------------------------- thermal

namespace {

// The Kelvin bond of test_bond_laws (no cap) with alpha = 2^-16 1/K.
ThermalBond::Params thermal(real viscosity = 0, BondBreakage breakage = BondBreakage::None, real sigma_max = 0) {
    ThermalBond::Params p;
    p.kelvin.youngs_modulus = kE;
    p.kelvin.shear_modulus = kG;
    p.kelvin.viscosity = viscosity;
    p.kelvin.breakage = breakage;
    p.kelvin.normal_strength = sigma_max;
    p.kelvin.tangential_strength = 1e30;
    p.thermal_expansion = 0.0000152587890625;  // 2^-16 1/K
    return p;
}

constexpr real kRef = 293.15;  // K, the default T_ref

}  // namespace

TEST(BondModelsThermal, RestLengthFollowsTheMeanTemperature) {
    // T_i = T_ref + 96 K, T_j = T_ref + 160 K: mean T_ref + 128 K (to 1e-13 K
    // in binary); L0(T) = L0 (1 + 2^-16 128) = L0 (1 + 2^-9) = 0.00391387939453125 m.
    // Relative 1e-15 (the rounding of T - T_ref, 1e-13 K, times alpha).
    const ThermalBond::Params p = thermal();
    const real l = ThermalBond::rest_length(p, kL0, kRef + 96, kRef + 160);
    EXPECT_NEAR(l, 0.00391387939453125, 1e-15 * l);
    EXPECT_EQ(ThermalBond::rest_length(p, kL0, kRef, kRef), kL0);
    // Cooled by 128 K: L0 (1 - 2^-9).
    EXPECT_NEAR(ThermalBond::rest_length(p, kL0, kRef - 128, kRef - 128), 0.00389862060546875, 1e-15 * kL0);
}

TEST(BondModelsThermal, AHeatedBondAtItsOldLengthIsCompressed) {
    // At L = L0 and T = T_ref + 128 K the mechanical strain is
    // (L0 - L0(T)) / L0(T) = -2^-9 / (1 + 2^-9) = -0.001949317738791423;
    // F = E A 2^-9 / (1 + 2^-9) = 0.61239622876994 N pushing i away (+x).
    // At L = L0(T) it is unloaded. Relative 1e-12 (1e-12 N absolute at zero).
    const ThermalBond::Params p = thermal();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.temperature_i = kRef + 96;
    m.temperature_j = kRef + 160;
    BondForce f = step<ThermalBond>(p, s, m);
    EXPECT_NEAR(f.strain, -0.001949317738791423, 1e-12 * 0.002);
    EXPECT_NEAR(f.normal_force, -0.61239622876994, 1e-12 * 0.62);
    expect_vec_near(f.force_i, Vec3{0.61239622876994, 0, 0}, 1e-12 * 0.62);
    m.separation = Vec3{0.00391387939453125, 0, 0};
    BondState s2 = new_bond_state(Vec3{1, 0, 0});
    f = step<ThermalBond>(p, s2, m);
    EXPECT_NEAR(f.normal_force, 0, 1e-12);
    EXPECT_NEAR(s2.model_state, 0.00391387939453125, 1e-15 * kL0);  // L0(T) kept for the rate
}

TEST(BondModelsThermal, RestLengthDoesNotGrowWithTime) {
    // MUSEN's L0 (1 + dT alpha t) would have grown by 800 K 2^-16 100 s = 122 %
    // by t = 100 s; here at T_ref the bond at L0 is unloaded at any time.
    const ThermalBond::Params p = thermal();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    BondInputs in{.geometry = bond_geometry(kD, kL0),
                  .kinematics = bond_kinematics(Vec3{kL0, 0, 0}, {}, {}, {}, {}, kDt),
                  .temperature_i = kRef,
                  .temperature_j = kRef,
                  .dt = kDt,
                  .time = 100};
    const BondForce f = ThermalBond::evaluate(p, in, s);
    EXPECT_EQ(f.normal_force, 0);
    EXPECT_EQ(f.strain, 0);
}

TEST(BondModelsThermal, KelvinDashpotActsOnTheMechanicalStrainRateOnly) {
    // eta = 1e3 Pa s, c = eta A / L0 = 0.804247719318987 N s/m. At T_ref with
    // i moving away at 0.01 m/s: kelvin's dashpot, 8.04247719318987e-3 N (-x).
    // Relative 1e-12.
    const ThermalBond::Params p = thermal(1e3);
    {
        BondState s = new_bond_state(Vec3{1, 0, 0});
        Motion m;
        m.temperature_i = m.temperature_j = kRef;
        m.v_i = Vec3{0.01, 0, 0};
        step<ThermalBond>(p, s, m);  // first step: no rate of L0 yet
        const BondForce f = step<ThermalBond>(p, s, m);
        expect_vec_near(f.force_i, Vec3{-8.04247719318987e-3, 0, 0}, 1e-12 * 8e-3);
    }
    // Free expansion: one step at T_ref, the next at T_ref + 128 K with the
    // pair at L0(T) and separating at dL0/dt = 2^-17 m / 1e-6 s
    // = 7.62939453125 m/s. The mechanical strain and its rate are zero: no
    // force (1e-12 N; kelvin on the total rate would give c 7.63 = 6.14 N).
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.temperature_i = m.temperature_j = kRef;
    step<ThermalBond>(p, s, m);
    m.temperature_i = m.temperature_j = kRef + 128;
    m.separation = Vec3{0.00391387939453125, 0, 0};
    m.v_i = Vec3{7.62939453125, 0, 0};
    const BondForce f = step<ThermalBond>(p, s, m);
    EXPECT_NEAR(norm(f.force_i), 0, 1e-12);
}

TEST(BondModelsThermal, ACooledBondBreaksAtTheTensileStrength) {
    // Cooled by 128 K and held at L0: strain 2^-9 / (1 - 2^-9)
    // = 0.0019569471624266144, sigma_n = E strain = 195694.71624266144 Pa.
    // Combined criterion: intact with sigma_max 1e-12 above, broken below.
    Motion m;
    m.temperature_i = m.temperature_j = kRef - 128;
    const real sigma = 195694.71624266144;
    BondState s = new_bond_state(Vec3{1, 0, 0});
    EXPECT_EQ(step<ThermalBond>(thermal(0, BondBreakage::Combined, sigma * (1 + 1e-12)), s, m).broke, 0);
    BondState b = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<ThermalBond>(thermal(0, BondBreakage::Combined, sigma * (1 - 1e-12)), b, m);
    EXPECT_EQ(f.broke, 1);
    EXPECT_EQ(f.force_i, Vec3{});
}

// ---------------------------------------------------------------- heat_conduction

namespace {

BondInputs heat_inputs(real length, real t_i, real t_j) {
    return BondInputs{.geometry = bond_geometry(kD, kL0),
                      .kinematics = bond_kinematics(Vec3{length, 0, 0}, {}, {}, {}, {}, kDt),
                      .temperature_i = t_i,
                      .temperature_j = t_j,
                      .dt = kDt};
}

}  // namespace

TEST(BondModelsHeatConduction, HeatFlowsFromHotToCold) {
    // f k = 50 W/(m K), A = pi 1e-6 m^2, L = L0 = 2^-8 m, T_i = 300 K,
    // T_j = 400 K: Q = 50 pi 1e-6 100 / 2^-8 = pi 1.28 = 4.0212385965949355 W
    // into i (> 0: j is hotter). Swapped: -Q. Stretched to 2 L0 (current
    // length, as MUSEN): Q / 2. Relative 1e-14.
    const BondHeatConduction::Params p{.conductivity = 50};
    const real q = 4.0212385965949355;
    EXPECT_NEAR(BondHeatConduction::evaluate(p, heat_inputs(kL0, 300, 400)), q, 1e-14 * q);
    EXPECT_NEAR(BondHeatConduction::evaluate(p, heat_inputs(kL0, 400, 300)), -q, 1e-14 * q);
    EXPECT_NEAR(BondHeatConduction::evaluate(p, heat_inputs(2 * kL0, 300, 400)), q / 2, 1e-14 * q);
    EXPECT_EQ(BondHeatConduction::evaluate(p, heat_inputs(kL0, 350, 350)), 0);
}

TEST(BondModelsHeatConduction, ABrokenBondConductsNothing) {
    // Through the composite law: elastic bond plus heat conduction. Intact:
    // the heat above; already broken, or breaking in this step: none.
    SolidBondLaw::Params p;
    p.kind = SolidBondLaw::Kind::elastic;
    p.elastic.youngs_modulus = kE;
    p.elastic.shear_modulus = kG;
    p.elastic.breakage = BondBreakage::None;
    p.use_heat_conduction = true;
    p.heat_conduction.conductivity = 50;
    const real q = 4.0212385965949355;
    BondState s = new_bond_state(Vec3{1, 0, 0});
    EXPECT_NEAR(SolidBondLaw::evaluate(p, heat_inputs(kL0, 300, 400), s).heat, q, 1e-14 * q);
    s.broken = 1;
    BondForce f = SolidBondLaw::evaluate(p, heat_inputs(kL0, 300, 400), s);
    EXPECT_EQ(f.heat, 0);
    EXPECT_EQ(f.force_i, Vec3{});
    // Stretched by 2^-10 (sigma_n = 97656.25 Pa) past a strength of 9e4 Pa:
    // breaks now, conducts nothing now.
    p.elastic.breakage = BondBreakage::Combined;
    p.elastic.normal_strength = 9e4;
    p.elastic.tangential_strength = 1e30;
    BondState b = new_bond_state(Vec3{1, 0, 0});
    f = SolidBondLaw::evaluate(p, heat_inputs(kL0 * (1 + 0.0009765625), 300, 400), b);
    EXPECT_EQ(f.broke, 1);
    EXPECT_EQ(f.heat, 0);
}

// ---------------------------------------------------------------- catalogue

namespace {

std::map<std::string, real> defaults(const catalog::ModelInfo& m) {
    std::map<std::string, real> values;
    for (const catalog::ParameterInfo& q : m.parameters) values[q.name] = q.default_value;
    return values;
}

SolidBondLaw::Params build(const char* name, const Material& material, std::map<std::string, real> overrides = {}) {
    const catalog::ModelInfo* m = catalog::find_model(catalog::Family::SolidBond, name);
    EXPECT_NE(m, nullptr) << name;
    std::map<std::string, real> values = defaults(*m);
    for (const auto& [k, v] : overrides) values[k] = v;
    SolidBondLaw::Params p;
    m->build_bond(catalog::BondMaterialInputs{material, values}, p);
    return p;
}

Material bond_material() {
    Material m;
    m.name = "cement";
    m.youngs_modulus = 1e8;
    m.poisson_ratio = 0.25;
    m.properties = {{"yield_strength", 1e6}, {"tensile_strength", 2e6},     {"shear_strength", 3e6},
                    {"viscosity", 1e3},      {"thermal_expansion", 1.2e-5}, {"thermal_conductivity", 1.5}};
    return m;
}

}  // namespace

TEST(BondModelsCatalog, EntriesRolesAndFlags) {
    using catalog::Family;
    using catalog::Role;
    const catalog::ModelInfo* hc = catalog::find_model(Family::SolidBond, "heat_conduction");
    ASSERT_NE(hc, nullptr);
    EXPECT_EQ(hc->role, Role::Additive);
    EXPECT_TRUE(hc->uses_temperature);
    EXPECT_TRUE(hc->exchanges_heat);
    const catalog::ModelInfo* th = catalog::find_model(Family::SolidBond, "thermal");
    ASSERT_NE(th, nullptr);
    EXPECT_EQ(th->role, Role::Contact);
    EXPECT_TRUE(th->uses_temperature);
    EXPECT_FALSE(th->exchanges_heat);
    for (const char* name : {"plastic_concrete", "aerogel"}) {
        const catalog::ModelInfo* m = catalog::find_model(Family::SolidBond, name);
        ASSERT_NE(m, nullptr) << name;
        EXPECT_EQ(m->role, Role::Contact) << name;
        EXPECT_FALSE(m->uses_temperature) << name;
    }
    // A scene whose bonds are thermal needs temperatures; without bonds the bond law is unused
    // (and the engines' law tables, which catalog::needs agrees with, build none).
    Scene scene;
    EXPECT_FALSE(catalog::needs(scene).temperatures);
    scene.solid_bond = {{"thermal", {}}};
    EXPECT_FALSE(catalog::needs(scene).temperatures);
    scene.bonds.push_back(BondSpec{});
    EXPECT_TRUE(catalog::needs(scene).temperatures);
    scene.solid_bond = {{"elastic", {}}, {"heat_conduction", {}}};
    EXPECT_TRUE(catalog::needs(scene).temperatures);
}

TEST(BondModelsCatalog, BuildersTakeTheMaterialAndMusensDefaults) {
    const Material mat = bond_material();
    // plastic_concrete: sigma_c = yield_strength, sigma_t = 0.7 of it, alpha
    // 0.3, beta 0.5 (MUSEN's constants), no shear yield, fracture on;
    // G = 1e8 / 2.5 = 4e7 Pa.
    SolidBondLaw::Params p = build("plastic_concrete", mat);
    EXPECT_EQ(p.kind, SolidBondLaw::Kind::plastic_concrete);
    EXPECT_EQ(p.plastic_concrete.compressive_yield, 1e6);
    EXPECT_NEAR(p.plastic_concrete.tensile_yield, 7e5, 1e-9);
    EXPECT_EQ(p.plastic_concrete.softening, 0.3);
    EXPECT_EQ(p.plastic_concrete.hardening, 0.5);
    EXPECT_EQ(p.plastic_concrete.shear_yield, 0);
    EXPECT_TRUE(p.plastic_concrete.fracture);
    EXPECT_EQ(p.plastic_concrete.shear_modulus, 4e7);
    p = build("plastic_concrete", mat, {{"breakage", 0}, {"shear_yield_ratio", 0.5}});
    EXPECT_FALSE(p.plastic_concrete.fracture);
    EXPECT_EQ(p.plastic_concrete.shear_yield, 5e5);
    // aerogel: MUSEN's parameter defaults; a softness ratio >= 1 is refused.
    p = build("aerogel", mat);
    EXPECT_EQ(p.kind, SolidBondLaw::Kind::aerogel);
    EXPECT_EQ(p.aerogel.compression_yield_strain, 0.1);
    EXPECT_EQ(p.aerogel.tension_yield_strain, 0.05);
    EXPECT_EQ(p.aerogel.compression_softness, -2);
    EXPECT_EQ(p.aerogel.tension_softness, 0);
    EXPECT_EQ(p.aerogel.break_strain, 0.5);
    EXPECT_THROW(build("aerogel", mat, {{"tension_softness", 1}}), std::invalid_argument);
    // thermal: kelvin's parts, alpha, T_ref = 293.15 K.
    p = build("thermal", mat);
    EXPECT_EQ(p.kind, SolidBondLaw::Kind::thermal);
    EXPECT_EQ(p.thermal.thermal_expansion, 1.2e-5);
    EXPECT_EQ(p.thermal.reference_temperature, 293.15);
    EXPECT_EQ(p.thermal.kelvin.viscosity, 1e3);
    EXPECT_EQ(p.thermal.kelvin.normal_strength, 2e6);
    // heat_conduction: switched on beside the mechanical model, f k.
    p = build("heat_conduction", mat, {{"scaling_factor", 2}});
    EXPECT_TRUE(p.use_heat_conduction);
    EXPECT_EQ(p.heat_conduction.conductivity, 3.0);
}
