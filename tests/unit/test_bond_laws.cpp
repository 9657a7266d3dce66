// Solid-bond laws (src/kiesel/models/sb): the bond cylinder, the kinematics
// and the turning of the stored vectors, and the elastic bond against hand
// values from its closed forms (docs/models.md, "Solid bonds"). These tests
// call the laws directly; tests/validation/test_bonds.cpp runs them in the engines.
//
// The bond of every test: d = 2 mm, L0 = 2^-8 m = 3.90625 mm (a power of two,
// so that L - L0 and the strain are exact in binary), E = 1e8 Pa, nu = 0.25,
// G = E / (2 (1 + nu)) = 4e7 Pa. Then
//   A = pi d^2 / 4  = pi 1e-6     = 3.141592653589793e-6 m^2
//   I = pi d^4 / 64 = pi 2.5e-13  = 7.853981633974483e-13 m^4
//   J = 2 I         = pi 5e-13    = 1.5707963267948966e-12 m^4
// Particle i sits at +x of j unless a test says otherwise, so the axis
// n = (x_i - x_j) / L is +x.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"
#include "kiesel/models/sb/kelvin.hpp"

using namespace kiesel;
using namespace kiesel::models;

namespace {

constexpr real kD = 2e-3;
constexpr real kL0 = 0.00390625;  // 2^-8 m
constexpr real kE = 1e8;
constexpr real kG = 4e7;  // E / (2 (1 + 0.25))
constexpr real kDt = 1e-6;

ElasticBond::Params params(BondBreakage breakage = BondBreakage::None, real sigma_max = 0, real tau_max = 0) {
    ElasticBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.normal_strength = sigma_max;
    p.tangential_strength = tau_max;
    p.breakage = breakage;
    return p;
}

struct Motion {
    Vec3 separation{kL0, 0, 0};  // x_i - x_j
    Vec3 v_i, v_j, w_i, w_j;
};

BondForce step(const ElasticBond::Params& p, BondState& s, const Motion& m, real dt = kDt) {
    const BondGeometry g = bond_geometry(kD, kL0);
    const BondKinematics k = bond_kinematics(m.separation, m.v_i, m.v_j, m.w_i, m.w_j, dt);
    return ElasticBond::evaluate(p, BondInputs{.geometry = g, .kinematics = k, .dt = dt}, s);
}

void expect_vec_near(const Vec3& a, const Vec3& b, real tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Rotation of v by `angle` about the unit vector u (Rodrigues), written here
// independently of the law's rotate_with_bond.
Vec3 rotate(const Vec3& v, const Vec3& u, real angle) {
    return std::cos(angle) * v + std::sin(angle) * cross(u, v) + (1 - std::cos(angle)) * dot(u, v) * u;
}

// The torque about the pair's centre of mass (masses m_i, m_j) from the
// forces and torques of one bond; zero by the balance of angular momentum.
Vec3 torque_about_centre_of_mass(const Vec3& x_i, const Vec3& x_j, real m_i, real m_j, const BondForce& f) {
    const Vec3 c = (m_i * x_i + m_j * x_j) / (m_i + m_j);
    return cross(x_i - c, f.force_i) + cross(x_j - c, -f.force_i) + f.torque_i + f.torque_j;
}

}  // namespace

TEST(BondLaws, GeometryOfTheCylinder) {
    // A, I, J of the header comment; relative 1e-15 (one rounding of pi d^2 / 4 ...).
    const BondGeometry g = bond_geometry(kD, kL0);
    EXPECT_EQ(g.diameter, kD);
    EXPECT_EQ(g.initial_length, kL0);
    EXPECT_NEAR(g.area, 3.141592653589793e-6, 1e-15 * 3.141592653589793e-6);
    EXPECT_NEAR(g.inertia, 7.853981633974483e-13, 1e-15 * 7.853981633974483e-13);
    EXPECT_EQ(g.polar_inertia, 2 * g.inertia);
}

TEST(BondLaws, StateIsPlainData) {
    EXPECT_TRUE(std::is_trivially_copyable_v<BondState>);
    // A new bond: nothing stored, axis along the separation.
    const BondState s = new_bond_state(Vec3{0, 3, 4});
    EXPECT_EQ(s.axis, (Vec3{0, 0.6, 0.8}));
    EXPECT_EQ(s.tangential_displacement, Vec3{});
    EXPECT_EQ(s.broken, 0);
}

TEST(BondLaws, PureTension) {
    // dL = 2^-18 m, strain = dL / L0 = 2^-10 (exact). F = E A strain
    // = 1e8 pi 1e-6 2^-10 = pi 0.09765625 = 0.30679615757712825 N, pulling i
    // towards j (-x); no tangential force, no torque. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.separation = Vec3{kL0 + 0.000003814697265625, 0, 0};
    const BondForce f = step(params(), s, m);
    const real expected = 0.30679615757712825;
    EXPECT_EQ(f.strain, 0.0009765625);
    EXPECT_NEAR(f.normal_force, expected, 1e-12 * expected);
    expect_vec_near(f.force_i, Vec3{-expected, 0, 0}, 1e-12 * expected);
    expect_vec_near(f.torque_i, Vec3{}, 1e-20);
    expect_vec_near(f.torque_j, Vec3{}, 1e-20);
    EXPECT_EQ(f.broke, 0);
}

TEST(BondLaws, Compression) {
    // dL = -2^-17 m, strain = -2^-9; F = E A 2^-9 = pi 0.1953125
    // = 0.6135923151542565 N pushing i away from j (+x); normal_force < 0.
    // Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.separation = Vec3{kL0 - 0.00000762939453125, 0, 0};
    const BondForce f = step(params(), s, m);
    const real expected = 0.6135923151542565;
    EXPECT_EQ(f.strain, -0.001953125);
    EXPECT_NEAR(f.normal_force, -expected, 1e-12 * expected);
    expect_vec_near(f.force_i, Vec3{expected, 0, 0}, 1e-12 * expected);
}

TEST(BondLaws, ShearIncrementAndItsMomentArm) {
    // i moves at v_t = 0.01 m/s along +y for one step dt = 1e-6 s:
    // xi = v_t dt = 1e-8 m, F_t = G A xi / L0 = 4e7 pi 1e-6 1e-8 / 2^-8
    // = pi 1.024e-4 = 3.216990877275948e-4 N against the motion (-y).
    // The force acts at the middle, at -half = -L0/2 x from i's centre and at
    // +half from j's: both get -half x F = (L0/2) F z = pi 2e-7
    // = 6.283185307179586e-7 N m along +z. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.v_i = Vec3{0, 0.01, 0};
    const BondForce f = step(params(), s, m);
    const real force = 3.216990877275948e-4, torque = 6.283185307179586e-7;
    expect_vec_near(s.tangential_displacement, Vec3{0, 1e-8, 0}, 1e-12 * 1e-8);
    expect_vec_near(f.force_i, Vec3{0, -force, 0}, 1e-12 * force);
    expect_vec_near(f.torque_i, Vec3{0, 0, torque}, 1e-12 * torque);
    expect_vec_near(f.torque_j, Vec3{0, 0, torque}, 1e-12 * torque);
    // A second identical step doubles it (incremental spring).
    const BondForce f2 = step(params(), s, m);
    expect_vec_near(f2.force_i, Vec3{0, -2 * force, 0}, 2e-12 * force);
}

TEST(BondLaws, Torsion) {
    // i turns about the axis at 10 rad/s for dt = 1e-6 s: dtheta = 1e-5 rad,
    // M_o = G J dtheta / L0 = 4e7 pi 5e-13 1e-5 / 2^-8 = pi 5.12e-8
    // = 1.6084954386379742e-7 N m against the turn (-x on i, +x on j); no
    // force. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.w_i = Vec3{10, 0, 0};
    const BondForce f = step(params(), s, m);
    const real moment = 1.6084954386379742e-7;
    expect_vec_near(f.torque_i, Vec3{-moment, 0, 0}, 1e-12 * moment);
    expect_vec_near(f.torque_j, Vec3{moment, 0, 0}, 1e-12 * moment);
    expect_vec_near(f.force_i, Vec3{}, 1e-20);
}

TEST(BondLaws, Bending) {
    // i turns at +10 rad/s about z, j at -10 rad/s (no velocity at the middle:
    // (w_i + w_j) x half = 0): dtheta = (w_i - w_j) dt = 2e-5 rad,
    // M_b = E I dtheta / L0 = 1e8 pi 2.5e-13 2e-5 / 2^-8 = pi 1.28e-7
    // = 4.021238596594935e-7 N m (-z on i, +z on j); no force. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.w_i = Vec3{0, 0, 10};
    m.w_j = Vec3{0, 0, -10};
    const BondForce f = step(params(), s, m);
    const real moment = 4.021238596594935e-7;
    expect_vec_near(f.torque_i, Vec3{0, 0, -moment}, 1e-12 * moment);
    expect_vec_near(f.torque_j, Vec3{0, 0, moment}, 1e-12 * moment);
    expect_vec_near(f.force_i, Vec3{}, 1e-20);
}

TEST(BondLaws, PairBalancesForcesAndTorques) {
    // A bond in a general direction, stretched, under every kind of relative
    // motion for 50 steps: j gets -F (by construction) and the torque about
    // the centre of mass is zero, x_i x F - x_j x F + T_i + T_j
    // = 2 half x F - 2 half x F = 0, to round-off: |sum| <= 1e-12 |F| L.
    const Vec3 dir = Vec3{0.6, -0.48, 0.64};  // unit: 0.36 + 0.2304 + 0.4096 = 1
    Vec3 x_j{0.1, 0.2, -0.05};
    Vec3 x_i = x_j + dir * (kL0 * 1.001);
    BondState s = new_bond_state(x_i - x_j);
    Motion m;
    m.v_i = Vec3{0.02, -0.01, 0.03};
    m.v_j = Vec3{-0.01, 0.02, 0.0};
    m.w_i = Vec3{5, -3, 8};
    m.w_j = Vec3{-2, 7, 1};
    for (int n = 0; n < 50; ++n) {
        x_i += m.v_i * kDt;
        x_j += m.v_j * kDt;
        m.separation = x_i - x_j;
        const BondForce f = step(params(), s, m);
        ASSERT_GT(norm(f.force_i), 0);
        const Vec3 t = torque_about_centre_of_mass(x_i, x_j, 3e-5, 1e-5, f);
        EXPECT_LE(norm(t), 1e-12 * norm(f.force_i) * kL0) << "step " << n;
    }
}

namespace {

// A loaded bond (tangential displacement, torsion and bending moments
// stored) whose pair turns rigidly at `omega` about its centre for `steps`
// steps of dt. The positions are the exact rotation of the separation; the
// velocities are the rigid ones at each new position, so that the relative
// velocity at the bond is zero (the law must add nothing) and only the
// turning of the stored vectors acts. Returns the final state; `turned` is
// the initial state's vectors rotated by the whole rotation.
BondState rigid_rotation(const Vec3& omega, int steps, BondState& turned) {
    const Vec3 axis0{1, 0, 0};
    BondState s = new_bond_state(axis0);
    s.tangential_displacement = Vec3{0, 3e-8, -4e-8};  // normal to the axis, |xi| = 5e-8 m
    s.torsion_moment = Vec3{2e-7, 0, 0};
    s.bending_moment = Vec3{0, -1e-7, 5e-8};
    const real w = norm(omega);
    const Vec3 u = omega / w;
    Motion m;
    m.w_i = omega;
    m.w_j = omega;
    for (int n = 1; n <= steps; ++n) {
        m.separation = rotate(axis0 * kL0, u, w * kDt * n);
        const Vec3 half = m.separation * 0.5;
        m.v_i = cross(omega, half);
        m.v_j = cross(omega, -half);
        step(params(), s, m);
    }
    turned = new_bond_state(rotate(axis0, u, w * kDt * steps));
    turned.tangential_displacement = rotate(Vec3{0, 3e-8, -4e-8}, u, w * kDt * steps);
    turned.torsion_moment = rotate(Vec3{2e-7, 0, 0}, u, w * kDt * steps);
    turned.bending_moment = rotate(Vec3{0, -1e-7, 5e-8}, u, w * kDt * steps);
    return s;
}

void expect_turned(const BondState& s, const BondState& turned, real rel_tol) {
    // Lengths kept within 1e-12 relative (exact rotations; the projections
    // remove only round-off) and each vector where the rotation takes it.
    EXPECT_NEAR(norm(s.tangential_displacement), 5e-8, 1e-12 * 5e-8);
    EXPECT_NEAR(norm(s.torsion_moment), 2e-7, 1e-12 * 2e-7);
    EXPECT_NEAR(norm(s.bending_moment), std::sqrt(1.25e-14), 1e-12 * std::sqrt(1.25e-14));
    expect_vec_near(s.tangential_displacement, turned.tangential_displacement, rel_tol * 5e-8);
    expect_vec_near(s.torsion_moment, turned.torsion_moment, rel_tol * 2e-7);
    expect_vec_near(s.bending_moment, turned.bending_moment, rel_tol * 1.2e-7);
    expect_vec_near(s.axis, turned.axis, 1e-12);
}

}  // namespace

TEST(BondLaws, StoredVectorsTurnWithATumblingPair) {
    // The pair turns about z (normal to the axis) by 1000 x 1e-3 = 1 rad: a
    // pure tilt, which the law's tilt rotation follows exactly step by step,
    // so the stored vectors end rotated by 1 rad about z: relative 1e-12
    // (1000 steps of a few ulp).
    BondState turned;
    const BondState s = rigid_rotation(Vec3{0, 0, 1000}, 1000, turned);
    expect_turned(s, turned, 1e-12);
}

TEST(BondLaws, StoredVectorsTurnWithASpinningPair) {
    // The pair spins about its own axis (x) at 1000 rad/s for 1000 steps:
    // no tilt, the spin angle (w_i + w_j)/2 . n dt = 1e-3 rad per step, 1 rad
    // in all; relative 1e-12. (MUSEN's matrix turns them by -1 rad here.)
    BondState turned;
    const BondState s = rigid_rotation(Vec3{1000, 0, 0}, 1000, turned);
    expect_turned(s, turned, 1e-12);
}

TEST(BondLaws, StoredVectorsTurnWithAPairTurningObliquely) {
    // A general rigid rotation, 1e-3 rad per step about (2, -1, 2)/3, 1 rad in
    // all. Tilt then spin about the new axis by w . n dt is the rotation up to
    // O(theta^3) per step (the twist of the swing-twist split is
    // 2 atan(tan(theta/2) u.n) = theta u.n + O(theta^3)), so after N = 1000
    // steps the vectors are off by about N theta^3 / 12 ~ 1e-7 of their
    // length: tolerance 1e-6 relative. The lengths still hold to 1e-12.
    BondState turned;
    const BondState s = rigid_rotation(Vec3{2, -1, 2} * (1000.0 / 3), 1000, turned);
    expect_turned(s, turned, 1e-6);
}

TEST(BondLaws, RigidRotationAddsNoForce) {
    // An unloaded bond on a pair turning rigidly (any axis) stays unloaded:
    // the relative velocity at the middle and the relative angular velocity
    // are exactly zero (v_i - v_j = 2 w x half = (w_i + w_j) x half in binary
    // too), so the stored vectors stay exactly zero. What remains is the
    // normal force of the rounded length: the rotated separation is off L0
    // by a few ulp, strain ~ 1e-15, |F| <= 1e-14 E A = 3.1e-12 N; its moment
    // about the centres, half x F with F along half, is round-off of that:
    // |T| <= 1e-20 N m.
    const Vec3 omega{300, -500, 200};
    const Vec3 u = omega / norm(omega);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.w_i = omega;
    m.w_j = omega;
    for (int n = 1; n <= 200; ++n) {
        m.separation = rotate(Vec3{kL0, 0, 0}, u, norm(omega) * kDt * n);
        m.v_i = cross(omega, m.separation * 0.5);
        m.v_j = cross(omega, m.separation * -0.5);
        const BondForce f = step(params(), s, m);
        ASSERT_EQ(s.tangential_displacement, Vec3{}) << "step " << n;
        ASSERT_EQ(s.torsion_moment, Vec3{}) << "step " << n;
        ASSERT_EQ(s.bending_moment, Vec3{}) << "step " << n;
        ASSERT_LE(norm(f.force_i), 1e-14 * kE * 3.141592653589793e-6) << "step " << n;
        ASSERT_LE(norm(f.torque_i) + norm(f.torque_j), 1e-20) << "step " << n;
    }
}

namespace {

// A bond at rest whose state holds the given loads; evaluates one step with
// no motion, so the stresses are those of the state and the stretch.
BondForce loaded(BondBreakage b, real sigma_max, real tau_max, real stretch, const Vec3& xi, real torsion,
                 real bending) {
    BondState s = new_bond_state(Vec3{1, 0, 0});
    s.tangential_displacement = xi;
    s.torsion_moment = Vec3{torsion, 0, 0};
    s.bending_moment = Vec3{0, bending, 0};
    Motion m;
    m.separation = Vec3{kL0 + stretch, 0, 0};
    const BondForce f = step(params(b, sigma_max, tau_max), s, m);
    EXPECT_EQ(s.broken, f.broke);
    return f;
}

constexpr real kUp = 1 + 1e-12, kDown = 1 - 1e-12;
constexpr real kHuge = 1e30;

}  // namespace

TEST(BondLaws, BreaksInTensionAtTheNormalStrength) {
    // strain 2^-10: sigma_n = E strain = 1e8 2^-10 = 97656.25 Pa (exact up to
    // the rounding of E A strain / A, 2 ulp). Intact with sigma_max 1e-12
    // above it, broken 1e-12 below, in both criteria. A broken bond exerts
    // nothing.
    const real sigma = 97656.25, stretch = 0.000003814697265625;
    for (BondBreakage b : {BondBreakage::Combined, BondBreakage::Separate}) {
        EXPECT_EQ(loaded(b, sigma * kUp, kHuge, stretch, {}, 0, 0).broke, 0);
        const BondForce f = loaded(b, sigma * kDown, kHuge, stretch, {}, 0, 0);
        EXPECT_EQ(f.broke, 1);
        EXPECT_EQ(f.force_i, Vec3{});
        EXPECT_EQ(f.torque_i, Vec3{});
    }
    EXPECT_EQ(loaded(BondBreakage::None, 1, kHuge, stretch, {}, 0, 0).broke, 0);
}

TEST(BondLaws, CompressionNeverBreaksInTheNormalDirection) {
    // strain -2^-9: sigma_n = -195312.5 Pa; only tension counts, so a
    // strength far below |sigma_n| does not break the bond.
    for (BondBreakage b : {BondBreakage::Combined, BondBreakage::Separate}) {
        EXPECT_EQ(loaded(b, 1000, kHuge, -0.00000762939453125, {}, 0, 0).broke, 0);
    }
}

TEST(BondLaws, BreaksInShearAtTheTangentialStrength) {
    // xi = 2^-20 m: tau_t = |F_t| / A = G xi / L0 = 4e7 2^-12 = 9765.625 Pa.
    const real tau = 9765.625;
    const Vec3 xi{0, 0.00000095367431640625, 0};
    for (BondBreakage b : {BondBreakage::Combined, BondBreakage::Separate}) {
        EXPECT_EQ(loaded(b, kHuge, tau * kUp, 0, xi, 0, 0).broke, 0);
        EXPECT_EQ(loaded(b, kHuge, tau * kDown, 0, xi, 0, 0).broke, 1);
    }
}

TEST(BondLaws, BreaksInTorsionAtTheTangentialStrength) {
    // The shear stress at the surface of a twisted solid shaft:
    // tau_o = |M_o| d / (4 I) = 16 M_o / (pi d^3); M_o = 1e-3 N m, d = 2 mm:
    // 16e-3 / (pi 8e-9) = 636619.7723675814 Pa.
    const real tau = 636619.7723675814;
    for (BondBreakage b : {BondBreakage::Combined, BondBreakage::Separate}) {
        EXPECT_EQ(loaded(b, kHuge, tau * kUp, 0, {}, 1e-3, 0).broke, 0);
        EXPECT_EQ(loaded(b, kHuge, tau * kDown, 0, {}, 1e-3, 0).broke, 1);
    }
}

TEST(BondLaws, BendingBreaksAloneOnlyUnderTheCombinedCriterionOrInTension) {
    // The fibre stress of a bent solid beam: sigma_b = |M_b| d / (2 I)
    // = 32 M_b / (pi d^3); M_b = 1e-3 N m: 1273239.5447351627 Pa.
    const real sigma = 1273239.5447351627;
    EXPECT_EQ(loaded(BondBreakage::Combined, sigma * kUp, kHuge, 0, {}, 0, 1e-3).broke, 0);
    EXPECT_EQ(loaded(BondBreakage::Combined, sigma * kDown, kHuge, 0, {}, 0, 1e-3).broke, 1);
    // MUSEN's separate criterion counts bending only while the bond is
    // stretched: at zero strain it holds even 10 % past the strength, with a
    // stretch of 2^-30 m (sigma_n = 2.4 Pa, negligible) it breaks.
    EXPECT_EQ(loaded(BondBreakage::Separate, sigma * 0.9, kHuge, 0, {}, 0, 1e-3).broke, 0);
    EXPECT_EQ(loaded(BondBreakage::Separate, sigma * kDown, kHuge, 9.313225746154785e-10, {}, 0, 1e-3).broke, 1);
    EXPECT_EQ(loaded(BondBreakage::Separate, sigma * kUp, kHuge, 9.313225746154785e-10, {}, 0, 1e-3).broke, 0);
}

TEST(BondLaws, CombinedCriterionAddsTheStresses) {
    // Tension 97656.25 Pa (strain 2^-10) plus bending 1273239.5447351627 Pa
    // (M_b = 1e-3 N m): sigma = 1370895.7947351627 Pa. The combined criterion
    // breaks at the sum; the separate one holds at a strength between the
    // larger part and the sum.
    const real sum = 97656.25 + 1273239.5447351627, stretch = 0.000003814697265625;
    EXPECT_EQ(loaded(BondBreakage::Combined, sum * kUp, kHuge, stretch, {}, 0, 1e-3).broke, 0);
    EXPECT_EQ(loaded(BondBreakage::Combined, sum * kDown, kHuge, stretch, {}, 0, 1e-3).broke, 1);
    EXPECT_EQ(loaded(BondBreakage::Separate, 1.3e6, kHuge, stretch, {}, 0, 1e-3).broke, 0);
    // Shear and torsion likewise: 9765.625 + 636619.7723675814 Pa.
    const real tau = 9765.625 + 636619.7723675814;
    const Vec3 xi{0, 0.00000095367431640625, 0};
    EXPECT_EQ(loaded(BondBreakage::Combined, kHuge, tau * kUp, 0, xi, 1e-3, 0).broke, 0);
    EXPECT_EQ(loaded(BondBreakage::Combined, kHuge, tau * kDown, 0, xi, 1e-3, 0).broke, 1);
}

TEST(BondLaws, BrokenBondStaysBroken) {
    // Once broken, nothing: zero force and torque whatever the motion.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    s.broken = 1;
    Motion m;
    m.separation = Vec3{kL0 * 1.1, 0, 0};
    m.v_i = Vec3{0, 1, 0};
    const BondForce f = step(params(BondBreakage::Combined, 1, 1), s, m);
    EXPECT_EQ(f.force_i, Vec3{});
    EXPECT_EQ(f.torque_i, Vec3{});
    EXPECT_EQ(f.torque_j, Vec3{});
    EXPECT_EQ(f.broke, 0);  // broke earlier, not in this step
}

// ---------------------------------------------------------------- kelvin

namespace {

KelvinBond::Params kelvin_params(real viscosity, real cap) {
    KelvinBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.viscosity = viscosity;
    p.damping_cap = cap;
    p.breakage = BondBreakage::None;
    return p;
}

BondForce kelvin_step(const KelvinBond::Params& p, BondState& s, const Motion& m, real dt = kDt) {
    const BondGeometry g = bond_geometry(kD, kL0);
    return KelvinBond::evaluate(
        p,
        BondInputs{
            .geometry = g, .kinematics = bond_kinematics(m.separation, m.v_i, m.v_j, m.w_i, m.w_j, dt), .dt = dt},
        s);
}

}  // namespace

TEST(BondLaws, KelvinNormalDashpot) {
    // At L0 (no elastic force), i moving away at 0.01 m/s, eta = 1e3 Pa s, no
    // cap: F_n,d = eta A v_n / L0 = 1e3 pi 1e-6 0.01 / 2^-8 = pi 2.56e-3
    // = 8.04247719318987e-3 N against the stretching (-x on i). Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.v_i = Vec3{0.01, 0, 0};
    const BondForce f = kelvin_step(kelvin_params(1e3, 0), s, m);
    const real expected = 8.04247719318987e-3;
    expect_vec_near(f.force_i, Vec3{-expected, 0, 0}, 1e-12 * expected);
    EXPECT_NEAR(f.normal_force, expected, 1e-12 * expected);
    // The cap: with damping_cap 1 and no elastic force there is no damping.
    BondState s2 = new_bond_state(Vec3{1, 0, 0});
    expect_vec_near(kelvin_step(kelvin_params(1e3, 1), s2, m).force_i, Vec3{}, 1e-20);
}

TEST(BondLaws, KelvinDampingIsCappedAtAFractionOfTheElasticForce) {
    // strain 2^-10: elastic 0.30679615757712825 N (PureTension); i moving away
    // at 10 m/s would give a dashpot of 8.04 N, capped at 0.5 of the elastic
    // force: total 1.5 x 0.30679615757712825 = 0.46019423636569234 N (-x on
    // i). Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.separation = Vec3{kL0 + 0.000003814697265625, 0, 0};
    m.v_i = Vec3{10, 0, 0};
    const BondForce f = kelvin_step(kelvin_params(1e3, 0.5), s, m);
    const real expected = 0.46019423636569234;
    expect_vec_near(f.force_i, Vec3{-expected, 0, 0}, 1e-12 * expected);
}

TEST(BondLaws, KelvinTangentialDashpotAndItsMomentArm) {
    // One shear step at v_t = 0.01 m/s (+y), eta = 1e3 Pa s, no cap: elastic
    // 3.216990877275948e-4 N (ShearIncrement...) plus dashpot eta A v_t / L0
    // = 8.04247719318987e-3 N, both -y: 8.364176280917464e-3 N. The whole
    // force acts at the middle: both particles get (L0/2) F = 1.633628179866692e-5
    // N m along +z (MUSEN applies only the elastic part's). Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m;
    m.v_i = Vec3{0, 0.01, 0};
    const BondForce f = kelvin_step(kelvin_params(1e3, 0), s, m);
    const real force = 8.364176280917464e-3, torque = 1.633628179866692e-5;
    expect_vec_near(f.force_i, Vec3{0, -force, 0}, 1e-12 * force);
    expect_vec_near(f.torque_i, Vec3{0, 0, torque}, 1e-12 * torque);
    expect_vec_near(f.torque_j, Vec3{0, 0, torque}, 1e-12 * torque);
    // Capped at the elastic part (cap 1): 2 x 3.216990877275948e-4 N.
    BondState s2 = new_bond_state(Vec3{1, 0, 0});
    const BondForce f2 = kelvin_step(kelvin_params(1e3, 1), s2, m);
    expect_vec_near(f2.force_i, Vec3{0, -6.433981754551896e-4, 0}, 1e-12 * 6.433981754551896e-4);
}

TEST(BondLaws, KelvinBondOscillationDecaysAtItsDampingRatio) {
    // Two particles of 1e-5 kg (m* = 5e-6 kg) on the bond, stretched by 1e-3
    // L0 and let go, no cap. k = E A / L0 = 80424.77 N/m,
    // omega = sqrt(k / m*) = 1.26828e5 rad/s; eta = 2 zeta sqrt(E L0 m* / A)
    // gives zeta = 0.05, so successive peaks of the strain fall by
    // exp(-2 pi zeta / sqrt(1 - zeta^2)): log decrement 0.3145527. Symplectic
    // Euler at omega dt = 1.27e-3 shifts it (measured: 0.3145627, 3.2e-5
    // relative): tolerance 0.1 %.
    const real m = 1e-5, m_eff = 5e-6, zeta = 0.05;
    const real area = 3.141592653589793e-6;
    const real eta = 2 * zeta * std::sqrt(kE * kL0 * m_eff / area);
    const real dt = 1e-8;
    const KelvinBond::Params p = kelvin_params(eta, 0);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Vec3 x_i{kL0 * 0.5005, 0, 0}, x_j{-kL0 * 0.5005, 0, 0}, v_i, v_j;
    real prev2 = 0, prev1 = 0, first_peak = 0, last_peak = 0;
    int peaks = 0;
    for (int n = 0; n < 30000; ++n) {  // about 6 periods of 4.95e-5 s
        Motion mo;
        mo.separation = x_i - x_j;
        mo.v_i = v_i;
        mo.v_j = v_j;
        const BondForce f = kelvin_step(p, s, mo, dt);
        if (n >= 2 && prev1 > prev2 && prev1 > f.strain && prev1 > 0) {
            if (peaks == 0) first_peak = prev1;
            last_peak = prev1;
            ++peaks;
        }
        prev2 = prev1;
        prev1 = f.strain;
        v_i += f.force_i * (dt / m);
        v_j -= f.force_i * (dt / m);
        x_i += v_i * dt;
        x_j += v_j * dt;
    }
    ASSERT_GE(peaks, 5);
    const real decrement = std::log(first_peak / last_peak) / (peaks - 1);
    const real expected = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
    EXPECT_NEAR(decrement, expected, 1e-3 * expected);
}
