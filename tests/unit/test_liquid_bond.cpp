// The capillary-viscous liquid bond (src/kiesel/models/lb) against hand
// values from its closed forms (docs/models.md, "Liquid bonds") and against
// the bridge of the contact model hertz_mindlin_liquid, whose formulas it
// shares (models/parts/liquid_bridge.hpp). These tests call the law directly;
// through the engines it is checked in tests/io/test_scene_bonds.cpp.
//
// The bond of most tests: two spheres of R = 1 mm (R* = 5e-4 m), a water
// bridge of V = 1e-11 m^3, gamma = 0.072 N/m, theta = 0 (cos = 1),
// eta = 1e-3 Pa s, h_min = 1e-6 m. Then V / (pi R*) = 6.366197723675813e-9 m^2
// and s_r = (1 + 0/2) V^(1/3) = 2.1544346900318848e-4 m. Particle i sits at
// +z of j, so the axis n = (x_i - x_j) / L is +z.
#include <gtest/gtest.h>

#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/models/lb/liquid_bond.hpp"
#include "kiesel/models/lb/liquid_bond_state.hpp"
#include "kiesel/models/pp/hertz_mindlin_liquid.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"

using namespace kiesel;
using namespace kiesel::models;

namespace {

constexpr real kR = 1e-3;
constexpr real kRStar = 5e-4;
constexpr real kVolume = 1e-11;
constexpr real kGamma = 0.072;
constexpr real kEta = 1e-3;
constexpr real kMinGap = 1e-6;

LiquidBond::Params water(real theta = 0, real eta = kEta) {
    return make_liquid_bond_params(kGamma, theta, eta, kMinGap);
}

// i at (0, 0, 2R + gap) above j at the origin, i moving with v_i, j at rest.
BondKinematics apart_along_z(real gap, const Vec3& v_i = {}) {
    return bond_kinematics({0, 0, 2 * kR + gap}, v_i, {}, {}, {}, 1e-6);
}

// hertz_mindlin_liquid's force on i at the same gap with a formed bridge and
// no motion, less its dry part (zero apart: the dry contact needs overlap).
real contact_model_capillary_z(real gap, real theta) {
    HertzMindlinLiquid::Params p;
    p.solid = make_hertz_mindlin_params(1e8, 0.3, 1e8, 0.3, 0.5, 0.5, 0.0);
    p.bridge_volume = kVolume;
    p.surface_tension = kGamma;
    p.cos_contact_angle = std::cos(theta);
    p.rupture_distance = (1 + 0.5 * theta) * std::cbrt(kVolume);
    p.viscosity = kEta;
    p.min_gap = kMinGap;
    ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = 2 * kR - (2 * kR + gap);  // as the pair driver: R_i + R_j - L
    c.r_eff = kR * kR / (2 * kR);
    c.m_eff = 1e-6;
    c.radius_i = c.radius_j = kR;
    PairHistory h;
    h.aux = 1;
    const ContactForce dry = HertzMindlin::evaluate(p.solid, c, h, 1e-6);
    h.aux = 1;
    return HertzMindlinLiquid::evaluate(p, c, h, 1e-6).force.z - dry.force.z;
}

}  // namespace

TEST(LiquidBond, StateIsPlainDataAndStartsIntact) {
    const LiquidBondState s = new_liquid_bond_state(kVolume);
    EXPECT_EQ(s.volume, kVolume);
    EXPECT_EQ(s.ruptured, 0);
}

TEST(LiquidBond, CapillaryForceAtGapsAgainstClosedFormAndContactModel) {
    const LiquidBond::Params p = water();
    // F_cap = 4 pi R* gamma (1 - s / sqrt(s^2 + V/(pi R*))), 4 pi R* gamma = 4.523893421169302e-4 N:
    //   s = 2e-5: sqrt(4e-10 + 6.3662e-9) = 8.225690e-5, bracket 0.7568593 -> 3.4239508317876515e-4 N
    //   s = 5e-5: sqrt(2.5e-9 + 6.3662e-9) = 9.416049e-5, bracket 0.4689917 -> 2.1216685281724417e-4 N
    //   s = 1e-4: sqrt(1e-8 + 6.3662e-9) = 1.2793044e-4, bracket 0.2183252 -> 9.876800013632955e-5 N
    //   s = 2e-4: sqrt(4e-8 + 6.3662e-9) = 2.1532812e-4, bracket 0.0711849 -> 3.220330266687256e-5 N
    // Attractive: on i (above j) along -z. Tolerance 1e-9 relative: the gap is L - 2R in binary.
    const real gaps[] = {2e-5, 5e-5, 1e-4, 2e-4};
    const real expected[] = {3.4239508317876515e-4, 2.1216685281724417e-4, 9.876800013632955e-5, 3.220330266687256e-5};
    for (int n = 0; n < 4; ++n) {
        LiquidBondState s = new_liquid_bond_state(kVolume);
        const BondForce f = LiquidBond::evaluate(p, kR, kR, apart_along_z(gaps[n]), s);
        EXPECT_NEAR(f.force_i.z, -expected[n], 1e-9 * expected[n]) << "gap " << gaps[n];
        EXPECT_EQ(f.force_i.x, 0.0);
        EXPECT_EQ(f.force_i.y, 0.0);
        EXPECT_NEAR(f.normal_force, expected[n], 1e-9 * expected[n]) << "> 0: the bridge pulls";
        EXPECT_EQ(norm(f.torque_i), 0.0) << "no torque from the normal part";
        EXPECT_EQ(norm(f.torque_j), 0.0);
        EXPECT_EQ(f.broke, 0);
        EXPECT_EQ(s.ruptured, 0);
        // The same bridge through the contact model (same V, theta, gamma, radii): 1e-12 relative.
        EXPECT_NEAR(f.force_i.z, contact_model_capillary_z(gaps[n], 0), 1e-12 * expected[n]) << "gap " << gaps[n];
    }
    // theta = 30 deg: cos = 0.8660254037844387 scales the force; the contact model agrees.
    const real theta = kPi / 6;
    LiquidBondState s = new_liquid_bond_state(kVolume);
    const BondForce f = LiquidBond::evaluate(water(theta), kR, kR, apart_along_z(5e-5), s);
    EXPECT_NEAR(f.force_i.z, -0.8660254037844387 * 2.1216685281724417e-4, 1e-9 * 2.1216685281724417e-4);
    EXPECT_NEAR(f.force_i.z, contact_model_capillary_z(5e-5, theta), 1e-12 * 2.1216685281724417e-4);
}

TEST(LiquidBond, InContactTheCapillaryForceKeepsItsContactValue) {
    const LiquidBond::Params p = water(0, 0);  // no viscosity: the capillary part alone
    // gap <= 0: s = 0, F_cap = 4 pi R* gamma = 4 pi 5e-4 0.072 = 4.523893421169302e-4 N, at any overlap.
    for (const real gap : {0.0, -1e-6, -2e-5}) {
        LiquidBondState s = new_liquid_bond_state(kVolume);
        const BondForce f = LiquidBond::evaluate(p, kR, kR, apart_along_z(gap), s);
        EXPECT_NEAR(f.force_i.z, -4.523893421169302e-4, 1e-12 * 4.523893421169302e-4) << "gap " << gap;
        EXPECT_NEAR(f.force_i.z, contact_model_capillary_z(gap, 0), 1e-12 * 4.523893421169302e-4);
        EXPECT_EQ(s.ruptured, 0);
    }
}

TEST(LiquidBond, ViscousForcesAtAKnownVelocity) {
    // i approaches j at v_n = -0.01 m/s and slides at v_t = 0.02 m/s along x, gap h = 5e-5 m:
    //   F_vn = 6 pi eta R*^2 v_n / h = 6 pi 1e-3 2.5e-7 / 5e-5 (-0.01) = -9.42477796076938e-7 N,
    //     on i: -F_vn along n = +9.42477796076938e-7 N along +z (the film resists the approach);
    //   F_vt = 6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t = 2.0610532e-5 N s/m * 0.02 m/s
    //        = 4.1221064337300855e-7 N along -x (against the sliding);
    //   torque on both: -half x F_t, half = (0, 0, L/2), L = 2R + h = 2.05e-3 m:
    //        -(0, 0, 1.025e-3) x (-4.1221064e-7, 0, 0) = (0, 4.2251591e-10, 0) N m.
    // The viscous part is the difference to the same bond without viscosity.
    // Tolerance 1e-9 relative (the gap is L - 2R in binary).
    const Vec3 v_i{0.02, 0, -0.01};
    LiquidBondState s_wet = new_liquid_bond_state(kVolume), s_dry = s_wet;
    const BondForce f = LiquidBond::evaluate(water(), kR, kR, apart_along_z(5e-5, v_i), s_wet);
    const BondForce f0 = LiquidBond::evaluate(water(0, 0), kR, kR, apart_along_z(5e-5, v_i), s_dry);
    EXPECT_NEAR(f0.force_i.z, -2.1216685281724417e-4, 1e-9 * 2.1216685281724417e-4);
    EXPECT_NEAR(f.force_i.z - f0.force_i.z, 9.42477796076938e-7, 1e-9 * 9.42477796076938e-7);
    EXPECT_NEAR(f.normal_force - f0.normal_force, -9.42477796076938e-7, 1e-9 * 9.42477796076938e-7);
    EXPECT_NEAR(f.force_i.x, -4.1221064337300855e-7, 1e-9 * 4.1221064337300855e-7);
    EXPECT_EQ(f.force_i.y, 0.0);
    const real arm = 0.5 * (2 * kR + 5e-5);
    EXPECT_NEAR(f.torque_i.y, arm * 4.1221064337300855e-7, 1e-9 * arm * 4.1221064337300855e-7);
    EXPECT_EQ(f.torque_i.x, 0.0);
    EXPECT_EQ(f.torque_i.z, 0.0);
    EXPECT_EQ(f.torque_j, f.torque_i) << "the force acts at the middle: -half x F on both";

    // In contact the film stays h_min = 1e-6 m:
    //   F_vn = 6 pi 1e-3 2.5e-7 / 1e-6 (-0.01) = -4.7123889803846906e-5 N, on i +z.
    LiquidBondState s_c = new_liquid_bond_state(kVolume), s_c0 = s_c;
    const BondForce c = LiquidBond::evaluate(water(), kR, kR, apart_along_z(-2e-6, v_i), s_c);
    const BondForce c0 = LiquidBond::evaluate(water(0, 0), kR, kR, apart_along_z(-2e-6, v_i), s_c0);
    EXPECT_NEAR(c.force_i.z - c0.force_i.z, 4.7123889803846906e-5, 1e-9 * 4.7123889803846906e-5);
}

TEST(LiquidBond, RupturesExactlyAtTheLianDistanceAndStaysRuptured) {
    // theta = 30 deg = pi/6 rad: s_r = (1 + pi/12) V^(1/3) = 1.2617993877991494 * 2.1544346900318848e-4
    //   = 2.7184643729354823e-4 m. Just below it the bridge still pulls with
    //   F_cap(s_r) = 4 pi R* gamma cos(theta) (1 - s_r / sqrt(s_r^2 + V/(pi R*))) = 1.5857588509191487e-5 N.
    const real theta = kPi / 6;
    const real s_r = 2.7184643729354823e-4;
    const LiquidBond::Params p = water(theta, 0);
    LiquidBondState s = new_liquid_bond_state(kVolume);

    BondForce f = LiquidBond::evaluate(p, kR, kR, apart_along_z(s_r * (1 - 1e-9)), s);
    EXPECT_NEAR(f.force_i.z, -1.5857588509191487e-5, 1e-6 * 1.5857588509191487e-5) << "just below s_r";
    EXPECT_EQ(s.ruptured, 0);
    EXPECT_EQ(f.broke, 0);

    f = LiquidBond::evaluate(p, kR, kR, apart_along_z(s_r * (1 + 1e-9)), s);
    EXPECT_EQ(s.ruptured, 1) << "just above s_r";
    EXPECT_EQ(f.broke, 1) << "ruptured in this step";
    EXPECT_EQ(norm(f.force_i), 0.0);
    EXPECT_EQ(norm(f.torque_i) + norm(f.torque_j), 0.0);
    EXPECT_EQ(f.normal_force, 0.0);

    // Back within range and even in contact: a ruptured bond acts no more.
    for (const real gap : {0.5 * s_r, -1e-6}) {
        f = LiquidBond::evaluate(water(theta), kR, kR, apart_along_z(gap, {0.01, 0, -0.01}), s);
        EXPECT_EQ(s.ruptured, 1);
        EXPECT_EQ(f.broke, 0) << "it broke once";
        EXPECT_EQ(norm(f.force_i), 0.0);
        EXPECT_EQ(norm(f.torque_i) + norm(f.torque_j), 0.0);
    }
}

TEST(LiquidBond, ForceOnJIsMinusForceOnIAndAngularMomentumIsKept) {
    // Unequal spheres along a skew axis, moving and spinning; the law evaluated
    // for (i, j) and for (j, i) must give opposite forces (1e-12 relative), the
    // torques exchanged, and the pair's torque about the origin must vanish:
    // x_i x F + x_j x (-F) + T_i + T_j = 0 (to 1e-12 of |F| times the lever ~1e-3 m).
    const real ri = 1e-3, rj = 0.6e-3, gap = 4e-5;
    const Vec3 dir{0.8, 0.36, -0.48};  // unit
    const Vec3 xj{0.1e-3, -0.2e-3, 0.05e-3};
    const Vec3 xi = xj + dir * (ri + rj + gap);
    const Vec3 vi{0.01, -0.02, 0.005}, vj{-0.01, 0.03, 0.0};
    const Vec3 wi{0, 10, 3}, wj{5, 0, -2};
    const LiquidBond::Params p = water(kPi / 9);
    LiquidBondState s_ij = new_liquid_bond_state(kVolume), s_ji = s_ij;
    const BondForce a = LiquidBond::evaluate(p, ri, rj, bond_kinematics(xi - xj, vi, vj, wi, wj, 1e-6), s_ij);
    const BondForce b = LiquidBond::evaluate(p, rj, ri, bond_kinematics(xj - xi, vj, vi, wj, wi, 1e-6), s_ji);
    const real scale = norm(a.force_i);
    ASSERT_GT(scale, 0);
    ASSERT_GT(norm(a.torque_i), 0) << "the state must slide, so that the tangential part acts";
    EXPECT_LE(norm(a.force_i + b.force_i), 1e-12 * scale);
    EXPECT_LE(norm(a.torque_i - b.torque_j), 1e-12 * norm(a.torque_i));
    EXPECT_LE(norm(a.torque_j - b.torque_i), 1e-12 * norm(a.torque_i));
    EXPECT_NEAR(a.normal_force, b.normal_force, 1e-12 * scale);
    const Vec3 l = cross(xi, a.force_i) + cross(xj, -a.force_i) + a.torque_i + a.torque_j;
    EXPECT_LE(norm(l), 1e-12 * scale * 1e-3);
}
