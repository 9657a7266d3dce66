// The plastic solid-bond laws (src/kiesel/models/sb): linear_plastic,
// elastic_perfectly_plastic, creep and weakening, against hand values from
// their closed forms (docs/models.md, "Solid bonds"), and their catalogue
// entries. These tests call the laws directly; tests/validation/
// test_bond_models.cpp runs them in the engines.
//
// The bond of test_bond_laws.cpp: d = 2 mm, L0 = 2^-8 m, E = 1e8 Pa,
// G = 4e7 Pa (nu = 0.25), A = pi 1e-6 = 3.141592653589793e-6 m^2. Particle
// i sits at +x of j, so the axis n is +x; the strains are powers of two
// where they can be, so that L0 (1 + eps), L - L0 and the strain are exact
// in binary and most hand values are exact products; the tolerances are
// 1e-12 relative unless a test says otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/models/bond_law.hpp"
#include "kiesel/models/ef/counter_rng.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/creep.hpp"
#include "kiesel/models/sb/elastic_perfectly_plastic.hpp"
#include "kiesel/models/sb/linear_plastic.hpp"
#include "kiesel/models/sb/weakening.hpp"

using namespace kiesel;
using namespace kiesel::models;

namespace {

constexpr real kD = 2e-3;
constexpr real kL0 = 0.00390625;  // 2^-8 m
constexpr real kE = 1e8;
constexpr real kG = 4e7;  // E / (2 (1 + 0.25))
constexpr real kArea = 3.141592653589793e-6;
constexpr real kDt = 1e-6;
constexpr real kRel = 1e-12;

struct Motion {
    Vec3 separation{kL0, 0, 0};  // x_i - x_j
    Vec3 v_i, v_j, w_i, w_j;
};

// The pair at rest with the bond at strain eps.
Motion at_strain(real eps) {
    Motion m;
    m.separation = Vec3{kL0 + kL0 * eps, 0, 0};
    return m;
}

// One step of Law on bond `bond` in step `n` of a scene with seed `seed`.
template <class Law>
BondForce step(const typename Law::Params& p, BondState& s, const Motion& m, real dt = kDt, std::uint32_t bond = 0,
               std::uint64_t n = 0, std::uint64_t seed = 0) {
    BondInputs in;
    in.geometry = bond_geometry(kD, kL0);
    in.kinematics = bond_kinematics(m.separation, m.v_i, m.v_j, m.w_i, m.w_j, dt);
    in.dt = dt;
    in.bond = bond;
    in.step = n;
    in.seed = seed;
    return Law::evaluate(p, in, s);
}

void expect_vec_near(const Vec3& a, const Vec3& b, real tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Rotation of v by `angle` about the unit vector u (Rodrigues), written
// independently of the law's rotate_with_bond.
Vec3 rotate(const Vec3& v, const Vec3& u, real angle) {
    return std::cos(angle) * v + std::sin(angle) * cross(u, v) + (1 - std::cos(angle)) * dot(u, v) * u;
}

// Objectivity: a loaded bond left at rest at strain eps for `steps` steps,
// and the same bond on a pair turning rigidly about z at 1000 rad/s (1e-3 rad
// per step, a pure tilt, which the law's turning follows exactly) for as
// many steps, must end with the same loads and plastic parts, the turning
// one's vectors turned by the whole angle. Both use the same bond id, step
// and seed, so a law that draws draws alike. The plastic laws see the same
// stresses in both (creep relaxes both alike), so any difference is the
// rotation's: tolerance `tol` relative to each quantity's size.
template <class Law>
void expect_rotation_invariant(const typename Law::Params& p, const BondState& loaded, real eps, int steps, real tol) {
    BondState rest = loaded, turn = loaded;
    const Vec3 z{0, 0, 1}, omega{0, 0, 1000};
    const Vec3 sep0{kL0 + kL0 * eps, 0, 0};
    BondForce f_rest, f_turn;
    for (int n = 1; n <= steps; ++n) {
        Motion r;
        r.separation = sep0;
        f_rest = step<Law>(p, rest, r, kDt, 7, static_cast<std::uint64_t>(n), 42);
        Motion t;
        t.separation = rotate(sep0, z, 1e-3 * n);
        const Vec3 half = t.separation * 0.5;
        t.v_i = cross(omega, half);
        t.v_j = cross(omega, -half);
        t.w_i = omega;
        t.w_j = omega;
        f_turn = step<Law>(p, turn, t, kDt, 7, static_cast<std::uint64_t>(n), 42);
    }
    const real angle = 1e-3 * steps;
    const real force = norm(f_rest.force_i);
    const real torque = norm(f_rest.torque_i) + norm(f_rest.torque_j);
    ASSERT_GT(force, 0);
    EXPECT_NEAR(f_turn.normal_force, f_rest.normal_force, tol * force);
    expect_vec_near(f_turn.force_i, rotate(f_rest.force_i, z, angle), tol * force);
    expect_vec_near(f_turn.torque_i, rotate(f_rest.torque_i, z, angle), tol * torque);
    expect_vec_near(f_turn.torque_j, rotate(f_rest.torque_j, z, angle), tol * torque);
    EXPECT_NEAR(turn.normal_plastic_strain, rest.normal_plastic_strain, tol * std::fabs(rest.normal_plastic_strain));
    EXPECT_NEAR(turn.model_state, rest.model_state, tol * std::fabs(rest.model_state));
    expect_vec_near(turn.tangential_plastic, rotate(rest.tangential_plastic, z, angle),
                    tol * norm(rest.tangential_plastic));
    expect_vec_near(turn.tangential_displacement, rotate(rest.tangential_displacement, z, angle),
                    tol * norm(rest.tangential_displacement));
}

// A first step that loads a bond every way at once: stretched to eps, i
// moving at 8 m/s along +y for dt = 2^-20 s (xi = 2^-17 m, tau = G xi / L0
// = 78125 Pa), and bent (w_i = -w_j = 10 rad/s about z).
template <class Law>
BondState preloaded(const typename Law::Params& p, real eps) {
    BondState s = new_bond_state(Vec3{1, 0, 0});
    Motion m = at_strain(eps);
    m.v_i = Vec3{0, 8, 0};
    m.w_i = Vec3{0, 0, 10};
    m.w_j = Vec3{0, 0, -10};
    step<Law>(p, s, m, 0.00000095367431640625);  // 2^-20 s
    return s;
}

}  // namespace

// ---------------------------------------------------------------- linear_plastic

namespace {

LinearPlasticBond::Params linear_plastic(real ratio, BondBreakage breakage = BondBreakage::None, real sigma_max = 0) {
    LinearPlasticBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.loading_ratio = ratio;
    p.breakage = breakage;
    p.normal_strength = sigma_max;
    p.tangential_strength = 1e30;
    return p;
}

}  // namespace

TEST(PlasticBonds, LinearPlasticLoadingUnloadingPath) {
    // r = K_l / K_u = 0.5, K_u = E = 1e8 Pa. State (eps_p, sigma_y) starts at 0.
    // 1. eps = 2^-10, first loading: sigma = r E eps = 48828.125 Pa,
    //    eps_p = eps (1 - r) = 2^-11, sigma_y = 48828.125 Pa;
    //    F = sigma A = 0.1533980787885641 N pulling i to j (-x).
    // 2. eps = 2^-9: sigma* = E (2^-9 - 2^-11) = 146484.375, f = 97656.25,
    //    eps_p += f (1 - r) / E = 2^-11 -> 2^-10, sigma_y = sigma = 97656.25.
    // 3. back to eps = 2^-10: sigma = E (2^-10 - 2^-10) = 0, elastic.
    // 4. eps = 0 (the bond at L0): sigma = -E 2^-10 = -97656.25 = -sigma_y,
    //    still elastic (MUSEN jumps to K_l eps = 0 here: its
    //    |K_u (eps - eps_p)| > |K_l eps| reads compression as loading).
    // 5. eps = -2^-11: sigma* = -E 3 2^-11 = -146484.375, f = 48828.125:
    //    reversed yield, eps_p -= f (1 - r) / E = 2^-12 -> 3 2^-12,
    //    sigma_y = 97656.25 + r f = 122070.3125, sigma = -122070.3125
    //    (= E (eps - eps_p) = -E 5 2^-12).
    // 6. eps = 2^-9: sigma = E (8 - 3) 2^-12 = 122070.3125 = sigma_y: elastic.
    // 7. eps = 2^-8: sigma* = E 13 2^-12 = 317382.8125, f = 195312.5,
    //    eps_p += 2^-12 4 -> 7 2^-12, sigma_y = sigma = 219726.5625
    //    (= E 9 2^-12).
    // Every number is exact in binary; relative 1e-12.
    const LinearPlasticBond::Params p = linear_plastic(0.5);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    struct Stage {
        real eps, sigma, eps_p, sigma_y;
    };
    const Stage path[] = {
        {0.0009765625, 48828.125, 0.00048828125, 48828.125},
        {0.001953125, 97656.25, 0.0009765625, 97656.25},
        {0.0009765625, 0, 0.0009765625, 97656.25},
        {0, -97656.25, 0.0009765625, 97656.25},
        {-0.00048828125, -122070.3125, 0.000732421875, 122070.3125},
        {0.001953125, 122070.3125, 0.000732421875, 122070.3125},
        {0.00390625, 219726.5625, 0.001708984375, 219726.5625},
    };
    int stage = 1;
    for (const Stage& st : path) {
        const BondForce f = step<LinearPlasticBond>(p, s, at_strain(st.eps));
        EXPECT_EQ(f.strain, st.eps) << "stage " << stage;
        EXPECT_NEAR(f.normal_force, st.sigma * kArea, kRel * 219726.5625 * kArea) << "stage " << stage;
        expect_vec_near(f.force_i, Vec3{-st.sigma * kArea, 0, 0}, kRel * 219726.5625 * kArea);
        EXPECT_NEAR(s.normal_plastic_strain, st.eps_p, kRel * 0.002) << "stage " << stage;
        EXPECT_NEAR(s.model_state, st.sigma_y, kRel * 219726.5625) << "stage " << stage;
        ++stage;
    }
    EXPECT_NEAR(48828.125 * kArea, 0.1533980787885641, kRel * 0.1533980787885641);
}

TEST(PlasticBonds, LinearPlasticRatioOneIsTheElasticBond) {
    // r = 1: the loading line is the unloading one, no plastic strain:
    // F = E A 2^-10 = 0.3067961575771282 N (BondLaws.PureTension), and back at
    // L0 nothing remains. Relative 1e-12.
    const LinearPlasticBond::Params p = linear_plastic(1);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<LinearPlasticBond>(p, s, at_strain(0.0009765625));
    EXPECT_NEAR(f.normal_force, 0.3067961575771282, kRel * 0.3067961575771282);
    EXPECT_EQ(s.normal_plastic_strain, 0);
    const BondForce back = step<LinearPlasticBond>(p, s, at_strain(0));
    EXPECT_EQ(back.normal_force, 0);
}

TEST(PlasticBonds, LinearPlasticYieldsPastItsLargestStress) {
    // After loading to 2^-9 (sigma_y = 97656.25 Pa, eps_p = 2^-10), a reload
    // to 1e-9 below the old largest strain stays elastic (eps_p unchanged),
    // one 1e-9 above moves eps_p by (1 - r) times its excess strain over the
    // unloading line: dEps = 2^-9 1e-9 E / E (1 - r) = 9.765625e-13;
    // tolerance 1e-3 of that (the rounding of 2^-9 (1 + 1e-9)).
    const LinearPlasticBond::Params p = linear_plastic(0.5);
    BondState s = new_bond_state(Vec3{1, 0, 0});
    step<LinearPlasticBond>(p, s, at_strain(0.001953125));
    step<LinearPlasticBond>(p, s, at_strain(0));
    BondState below = s, above = s;
    step<LinearPlasticBond>(p, below, at_strain(0.001953125 * (1 - 1e-9)));
    EXPECT_EQ(below.normal_plastic_strain, 0.0009765625);
    EXPECT_EQ(below.model_state, 97656.25);
    step<LinearPlasticBond>(p, above, at_strain(0.001953125 * (1 + 1e-9)));
    EXPECT_NEAR(above.normal_plastic_strain - 0.0009765625, 9.765625e-13, 1e-3 * 9.765625e-13);
}

TEST(PlasticBonds, LinearPlasticBreaksOnItsActualStress) {
    // At eps = 2^-10 the stress is r E eps = 48828.125 Pa (not E eps =
    // 97656.25): the combined criterion holds 1e-12 above it and breaks 1e-12
    // below; a strength of 60000 Pa, which the elastic bond would pass, holds.
    const real sigma = 48828.125;
    BondState a = new_bond_state(Vec3{1, 0, 0}), b = a, c = a;
    EXPECT_EQ(step<LinearPlasticBond>(linear_plastic(0.5, BondBreakage::Combined, sigma * (1 + kRel)), a,
                                      at_strain(0.0009765625))
                  .broke,
              0);
    const BondForce f = step<LinearPlasticBond>(linear_plastic(0.5, BondBreakage::Combined, sigma * (1 - kRel)), b,
                                                at_strain(0.0009765625));
    EXPECT_EQ(f.broke, 1);
    EXPECT_EQ(b.broken, 1);
    EXPECT_EQ(f.force_i, Vec3{});
    EXPECT_EQ(
        step<LinearPlasticBond>(linear_plastic(0.5, BondBreakage::Separate, 6e4), c, at_strain(0.0009765625)).broke, 0);
}

TEST(PlasticBonds, LinearPlasticRigidRotationLeavesItsLoads) {
    // Loaded onto the loading line at 2^-9 with shear and bending stored;
    // 1000 steps of a rigid turn by 1 rad in all. Tolerance 1e-11 relative
    // (1000 exact rotations of a few ulp each, and the turned length of the
    // separation a few ulp off L).
    const LinearPlasticBond::Params p = linear_plastic(0.5);
    const BondState s = preloaded<LinearPlasticBond>(p, 0.001953125);
    ASSERT_GT(s.normal_plastic_strain, 0);
    expect_rotation_invariant<LinearPlasticBond>(p, s, 0.001953125, 1000, 1e-11);
}

// ---------------------------------------------------------------- elastic_perfectly_plastic

namespace {

// Y = 5e4 Pa (yield strain Y / E = 5e-4), compressive yield c Y = 1e5 Pa.
ElasticPerfectlyPlasticBond::Params epp(real ratio = 2, std::uint8_t tangential_yield = 1, real fracture_t = 0,
                                        real fracture_c = 0) {
    ElasticPerfectlyPlasticBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.yield_strength = 5e4;
    p.compression_yield_ratio = ratio;
    p.tangential_yield = tangential_yield;
    p.fracture_strain_tension = fracture_t;
    p.fracture_strain_compression = fracture_c;
    return p;
}

}  // namespace

TEST(PlasticBonds, PerfectlyPlasticLoadingUnloadingPath) {
    // Y = 5e4 Pa, c Y = 1e5 Pa, E = 1e8 Pa.
    // 1. eps = 2^-10 = 9.765625e-4 > Y/E: sigma = Y, eps_p = eps - Y/E
    //    = 4.765625e-4; F = Y A = 0.15707963267948966 N (-x on i).
    // 2. eps = 0: sigma = -E eps_p = -47656.25 Pa (elastic, above -c Y).
    // 3. eps = -2^-10: sigma* = E (-9.765625e-4 - 4.765625e-4) = -145312.5
    //    < -c Y: sigma = -1e5, eps_p = eps + c Y / E = 2.34375e-5.
    // 4. eps = 0: sigma = -E eps_p = -2343.75 Pa.
    // Relative 1e-12 of the largest stress, 1e-12 of the plastic strain.
    const ElasticPerfectlyPlasticBond::Params p = epp();
    BondState s = new_bond_state(Vec3{1, 0, 0});
    struct Stage {
        real eps, sigma, eps_p;
    };
    const Stage path[] = {{0.0009765625, 5e4, 4.765625e-4},
                          {0, -47656.25, 4.765625e-4},
                          {-0.0009765625, -1e5, 2.34375e-5},
                          {0, -2343.75, 2.34375e-5}};
    int stage = 1;
    for (const Stage& st : path) {
        const BondForce f = step<ElasticPerfectlyPlasticBond>(p, s, at_strain(st.eps));
        EXPECT_NEAR(f.normal_force, st.sigma * kArea, kRel * 1e5 * kArea) << "stage " << stage;
        expect_vec_near(f.force_i, Vec3{-st.sigma * kArea, 0, 0}, kRel * 1e5 * kArea);
        EXPECT_NEAR(s.normal_plastic_strain, st.eps_p, kRel * 5e-4) << "stage " << stage;
        EXPECT_EQ(f.broke, 0);
        ++stage;
    }
    EXPECT_NEAR(5e4 * kArea, 0.15707963267948966, kRel * 0.15707963267948966);
}

TEST(PlasticBonds, PerfectlyPlasticYieldSwitchPoints) {
    // Tension yields at eps = Y/E = 5e-4: 1e-6 below nothing is plastic; 1e-6
    // above, eps_p = eps - Y/E = 5e-10 (the rounding of
    // L0 (1 + eps): 1e-5 of it). Compression yields at -c Y / E = -1e-3 likewise.
    const ElasticPerfectlyPlasticBond::Params p = epp();
    for (real sign : {1.0, -1.0}) {
        const real yield = sign > 0 ? 5e-4 : 1e-3;
        BondState below = new_bond_state(Vec3{1, 0, 0}), above = below;
        step<ElasticPerfectlyPlasticBond>(p, below, at_strain(sign * yield * (1 - 1e-6)));
        EXPECT_EQ(below.normal_plastic_strain, 0) << sign;
        const BondForce f = step<ElasticPerfectlyPlasticBond>(p, above, at_strain(sign * yield * (1 + 1e-6)));
        EXPECT_NEAR(above.normal_plastic_strain, sign * yield * 1e-6, 1e-5 * yield * 1e-6) << sign;
        EXPECT_NEAR(f.normal_force, sign * yield * kE * kArea, kRel * yield * kE * kArea) << sign;
    }
}

TEST(PlasticBonds, PerfectlyPlasticShearYieldsAtTheYieldStrength) {
    // One shear step xi = 8 m/s 2^-20 s = 2^-17 m: tau* = G xi / L0 = 78125 Pa
    // > Y, so the slip takes the excess: |xi - xi_p| = Y L0 / G = 4.8828125e-6,
    // xi_p = 2^-17 - 4.8828125e-6 = 2.74658203125e-6 m (+y), F_t = Y A
    // = 0.15707963267948966 N (-y). Without tangential yield F_t = tau* A
    // = 0.24543692606170256 N. Moving back by 2^-17 leaves xi = 0 and the
    // elastic part -xi_p: tau = G xi_p / L0 = 28125 Pa, F_t = +28125 A
    // = 0.08835729338221293 N (+y). Relative 1e-12.
    const real dt = 0.00000095367431640625;  // 2^-20 s
    Motion out;
    out.v_i = Vec3{0, 8, 0};
    Motion back;
    back.v_i = Vec3{0, -8, 0};
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<ElasticPerfectlyPlasticBond>(epp(), s, out, dt);
    expect_vec_near(f.force_i, Vec3{0, -0.15707963267948966, 0}, kRel * 0.15707963267948966);
    expect_vec_near(s.tangential_plastic, Vec3{0, 2.74658203125e-6, 0}, kRel * 7.62939453125e-6);
    const BondForce g = step<ElasticPerfectlyPlasticBond>(epp(), s, back, dt);
    expect_vec_near(g.force_i, Vec3{0, 0.08835729338221293, 0}, kRel * 0.15707963267948966);
    expect_vec_near(s.tangential_plastic, Vec3{0, 2.74658203125e-6, 0}, kRel * 7.62939453125e-6);
    BondState e = new_bond_state(Vec3{1, 0, 0});
    const BondForce h = step<ElasticPerfectlyPlasticBond>(epp(2, 0), e, out, dt);
    expect_vec_near(h.force_i, Vec3{0, -0.24543692606170256, 0}, kRel * 0.24543692606170256);
    EXPECT_EQ(e.tangential_plastic, Vec3{});
}

TEST(PlasticBonds, PerfectlyPlasticShearYieldDoesNotFollowTheCompressiveRatio) {
    // Compressed elastically (eps = -2^-12, sigma = -24414.0625 Pa) with
    // c = 2, the same shear step as above still yields at Y: F_t = Y A
    // (MUSEN caps at c Y = 1e5 Pa, raising the stress from 78125 Pa).
    Motion m = at_strain(-0.000244140625);
    m.v_i = Vec3{0, 8, 0};
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<ElasticPerfectlyPlasticBond>(epp(), s, m, 0.00000095367431640625);
    EXPECT_NEAR(f.force_i.y, -0.15707963267948966, kRel * 0.15707963267948966);
    EXPECT_NEAR(f.normal_force, -24414.0625 * kArea, kRel * 24414.0625 * kArea);
}

TEST(PlasticBonds, PerfectlyPlasticFractureStrains) {
    // Fracture strains 0.01 in tension, 0.02 in compression: 1e-9 inside
    // holds, 1e-9 outside breaks (nothing acts, the state is broken); 0 is
    // off: strains of +-0.5 hold.
    const ElasticPerfectlyPlasticBond::Params p = epp(2, 1, 0.01, 0.02);
    const auto broke = [](const ElasticPerfectlyPlasticBond::Params& q, real eps) {
        BondState s = new_bond_state(Vec3{1, 0, 0});
        const BondForce f = step<ElasticPerfectlyPlasticBond>(q, s, at_strain(eps));
        EXPECT_EQ(s.broken, f.broke);
        if (f.broke) {
            EXPECT_EQ(f.force_i, Vec3{});
        }
        return f.broke;
    };
    EXPECT_EQ(broke(p, 0.01 * (1 - 1e-9)), 0);
    EXPECT_EQ(broke(p, 0.01 * (1 + 1e-9)), 1);
    EXPECT_EQ(broke(p, -0.02 * (1 - 1e-9)), 0);
    EXPECT_EQ(broke(p, -0.02 * (1 + 1e-9)), 1);
    EXPECT_EQ(broke(epp(2, 1, 0, 0), 0.5), 0);
    EXPECT_EQ(broke(epp(2, 1, 0, 0), -0.5), 0);
}

TEST(PlasticBonds, PerfectlyPlasticRigidRotationLeavesItsLoads) {
    // Yielded in tension and in shear (slip stored), bent; 1000 steps of a
    // rigid turn by 1 rad. Tolerance as LinearPlasticRigidRotationLeavesItsLoads.
    const ElasticPerfectlyPlasticBond::Params p = epp();
    const BondState s = preloaded<ElasticPerfectlyPlasticBond>(p, 0.0009765625);
    ASSERT_GT(norm(s.tangential_plastic), 0);
    ASSERT_GT(s.normal_plastic_strain, 0);
    expect_rotation_invariant<ElasticPerfectlyPlasticBond>(p, s, 0.0009765625, 1000, 1e-11);
}

// ---------------------------------------------------------------- creep

namespace {

// Norton m = 2, A = 1e-12 1/(s Pa^2); the yield strength out of the way
// (1e9 Pa) unless a test sets it.
CreepBond::Params creep(real a = 1e-12, real m = 2, real yield = 1e9) {
    CreepBond::Params p;
    p.plastic = epp();
    p.plastic.yield_strength = yield;
    p.creep_coefficient = a;
    p.creep_exponent = m;
    return p;
}

}  // namespace

TEST(PlasticBonds, CreepRelaxesTheNormalStressAtNortonsRate) {
    // eps = 2^-12: sigma* = E eps = 24414.0625 Pa. One step of dt = 1e-6 s:
    // d(eps_p) = dt A sigma^2 = 1e-18 596046447.75390625 = 5.960464477539062e-10,
    // sigma = sigma* - E d(eps_p) = 24414.002895355225 Pa,
    // F = sigma A = 0.07669885214076791 N. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<CreepBond>(creep(), s, at_strain(0.000244140625));
    EXPECT_NEAR(s.normal_plastic_strain, 5.960464477539062e-10, kRel * 5.960464477539062e-10);
    EXPECT_NEAR(f.normal_force, 0.07669885214076791, kRel * 0.07669885214076791);
    EXPECT_NEAR(f.normal_force / kArea, 24414.002895355225, kRel * 24414.0625);
    // In compression it creeps the other way: eps_p = -5.96e-10.
    BondState c = new_bond_state(Vec3{1, 0, 0});
    step<CreepBond>(creep(), c, at_strain(-0.000244140625));
    EXPECT_NEAR(c.normal_plastic_strain, -5.960464477539062e-10, kRel * 5.960464477539062e-10);
}

TEST(PlasticBonds, CreepRelaxationFollowsTheClosedForm) {
    // At a fixed strain, d(sigma)/dt = -E A sigma^m; for m = 2,
    // 1/sigma = 1/sigma_0 + E A t. sigma_0 = 24414.0625 Pa, E A = 1e-4 /(Pa s),
    // t = 1000 x 1e-4 s = 0.1 s: sigma = 1/(4.096e-5 + 1e-5) = 19623.233908948194 Pa.
    // Explicit steps relax 2.4e-4 of the stress each: tolerance 1e-3 relative.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    BondForce f;
    for (int n = 0; n < 1000; ++n) f = step<CreepBond>(creep(), s, at_strain(0.000244140625), 1e-4);
    EXPECT_NEAR(f.normal_force / kArea, 19623.233908948194, 1e-3 * 19623.233908948194);
}

TEST(PlasticBonds, CreepRelaxesTheShear) {
    // An elastic tangential displacement of 2^-20 m (tau = G xi / L0
    // = 9765.625 Pa) shrinks in one step of 1e-6 s by
    // L0 dt A tau^2 = 2^-8 1e-6 1e-12 95367431.640625 = 3.7252902984619137e-13 m
    // to 9.536739438772201e-7 m: F_t = (G A / L0) xi_e = 0.030679603773487916 N
    // (-y). The total xi stays; the slip is the creep. Relative 1e-12 (the
    // slip, a difference of two numbers 2.6e6 times its size: 1e-8).
    BondState s = new_bond_state(Vec3{1, 0, 0});
    s.tangential_displacement = Vec3{0, 0.00000095367431640625, 0};
    const BondForce f = step<CreepBond>(creep(), s, Motion{});
    expect_vec_near(f.force_i, Vec3{0, -0.030679603773487916, 0}, kRel * 0.030679603773487916);
    expect_vec_near(s.tangential_plastic, Vec3{0, 3.7252902984619137e-13, 0}, 1e-8 * 3.7252902984619137e-13);
    EXPECT_EQ(s.tangential_displacement, (Vec3{0, 0.00000095367431640625, 0}));
}

TEST(PlasticBonds, CreepStepLongerThanTheRelaxationTimeStopsAtZero) {
    // A = 1 1/(s Pa^2): one step would creep dt A sigma^2 = 596 in strain,
    // far past the elastic strain 2^-12. The stress and the shear relax to
    // exactly zero, not beyond (MUSEN's overlap factor 1 - dt A tau^m L0 / |xi|
    // turns negative and reverses the shear force).
    BondState s = new_bond_state(Vec3{1, 0, 0});
    s.tangential_displacement = Vec3{0, 0.00000095367431640625, 0};
    const BondForce f = step<CreepBond>(creep(1), s, at_strain(0.000244140625));
    EXPECT_EQ(f.normal_force, 0);
    EXPECT_EQ(s.normal_plastic_strain, 0.000244140625);
    EXPECT_EQ(f.force_i, Vec3{});
    EXPECT_EQ(s.tangential_plastic, s.tangential_displacement);
}

TEST(PlasticBonds, CreepOnTopOfYield) {
    // Y = 5e4 Pa, eps = 2^-10: yield to sigma = Y (eps_p = 4.765625e-4), then
    // creep d(eps_p) = dt A Y^2 = 1e-6 1e-12 2.5e9 = 2.5e-9, sigma = Y - E 2.5e-9
    // = 49999.75 Pa. Relative 1e-12.
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<CreepBond>(creep(1e-12, 2, 5e4), s, at_strain(0.0009765625));
    EXPECT_NEAR(s.normal_plastic_strain, 4.765625e-4 + 2.5e-9, kRel * 4.765625e-4);
    EXPECT_NEAR(f.normal_force / kArea, 49999.75, kRel * 5e4);
}

TEST(PlasticBonds, CreepBreaksByStrainAndOptionallyByTheRelaxedStress) {
    // By strain as the EPP bond (0.01 in tension). By stress (breakage
    // combined) on the relaxed stress 24414.002895355225 Pa of
    // CreepRelaxesTheNormalStressAtNortonsRate: a strength 1e-9 below the
    // elastic 24414.0625 Pa (above the relaxed one) holds, 1e-9 below the
    // relaxed one breaks; with breakage none even 1 Pa holds.
    CreepBond::Params p = creep();
    p.plastic.fracture_strain_tension = 0.01;
    BondState a = new_bond_state(Vec3{1, 0, 0});
    EXPECT_EQ(step<CreepBond>(p, a, at_strain(0.01 * (1 + 1e-9))).broke, 1);
    const auto broke = [](BondBreakage b, real sigma_max) {
        CreepBond::Params q = creep();
        q.breakage = b;
        q.normal_strength = sigma_max;
        q.tangential_strength = 1e30;
        BondState s = new_bond_state(Vec3{1, 0, 0});
        return step<CreepBond>(q, s, at_strain(0.000244140625)).broke;
    };
    EXPECT_EQ(broke(BondBreakage::Combined, 24414.0625 * (1 - 1e-9)), 0);
    EXPECT_EQ(broke(BondBreakage::Combined, 24414.002895355225 * (1 - 1e-9)), 1);
    EXPECT_EQ(broke(BondBreakage::None, 1), 0);
}

TEST(PlasticBonds, CreepRigidRotationLeavesItsLoads) {
    // Yielded (Y = 5e4 Pa), slipped, bent, and creeping (A = 1e-12, m = 2)
    // while the pair turns: the turning bond relaxes as the resting one.
    const CreepBond::Params p = creep(1e-12, 2, 5e4);
    const BondState s = preloaded<CreepBond>(p, 0.0009765625);
    ASSERT_GT(norm(s.tangential_plastic), 0);
    expect_rotation_invariant<CreepBond>(p, s, 0.0009765625, 1000, 1e-11);
}

// ---------------------------------------------------------------- weakening

namespace {

WeakeningBond::Params weakening(real fracture_t = 0, real fracture_c = 0) {
    WeakeningBond::Params p;
    p.youngs_modulus = kE;
    p.shear_modulus = kG;
    p.yield_strength = 5e4;
    p.weakening_factor = 0.5;
    p.fracture_strain_tension = fracture_t;
    p.fracture_strain_compression = fracture_c;
    return p;
}

// The draws of bond `bond` in step `n` under `seed`, from the counter layout
// of weakening.hpp written out here: (bond, step low, step high,
// stream 3 << 16), key (seed low, seed high).
WeakeningBond::Draws expected_draws(std::uint64_t seed, std::uint32_t bond, std::uint64_t n) {
    const rng::Words4 r = rng::philox4x32_10(
        rng::Words4{{bond, static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n >> 32), 3u << 16}},
        static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32));
    return {rng::uniform_open(r.w[0], r.w[1]), rng::uniform_open(r.w[2], r.w[3])};
}

}  // namespace

TEST(PlasticBonds, WeakeningStreamIsAPureFunctionOfSeedBondAndStep) {
    // Same inputs, same bits; the stream's layout is the one written out in
    // expected_draws; another bond, step or seed draws other numbers; all in
    // (0, 1). Over 10000 bonds the mean is 1/2 within 0.01 (3.5 standard
    // errors of 0.0029).
    const std::uint64_t seed = 0x123456789abcdefULL;
    const WeakeningBond::Draws a = WeakeningBond::draws(seed, 17, 5);
    const WeakeningBond::Draws b = WeakeningBond::draws(seed, 17, 5);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.tangential, b.tangential);
    const WeakeningBond::Draws e = expected_draws(seed, 17, 5);
    EXPECT_EQ(a.normal, e.normal);
    EXPECT_EQ(a.tangential, e.tangential);
    EXPECT_NE(a.normal, a.tangential);
    EXPECT_NE(WeakeningBond::draws(seed, 18, 5).normal, a.normal);
    EXPECT_NE(WeakeningBond::draws(seed, 17, 6).normal, a.normal);
    EXPECT_NE(WeakeningBond::draws(seed + 1, 17, 5).normal, a.normal);
    EXPECT_NE(WeakeningBond::draws(seed, 17, 5 + (1ULL << 32)).normal, a.normal);
    real sum = 0;
    for (std::uint32_t bond = 0; bond < 10000; ++bond) {
        const WeakeningBond::Draws d = WeakeningBond::draws(seed, bond, 5);
        ASSERT_GT(d.normal, 0);
        ASSERT_LT(d.normal, 1);
        ASSERT_GT(d.tangential, 0);
        ASSERT_LT(d.tangential, 1);
        sum += d.normal;
    }
    EXPECT_NEAR(sum / 10000, 0.5, 0.01);
}

TEST(PlasticBonds, WeakeningLoadingUnloadingPath) {
    // Bond 3, seed 99, w = 0.5, Y = 5e4 Pa; u_n the bond's normal draw of a step.
    // 1. eps = 2^-10: sigma* = 97656.25 Pa > Y, so sigma_1 = w u_n(1) sigma*
    //    (< 48828.125 Pa) and eps_p = eps - sigma_1 / E.
    // 2. Same strain: sigma* = sigma_1 < Y, elastic, nothing changes.
    // 3. eps = 2^-11: sigma = sigma_1 - E 2^-11 = sigma_1 - 48828.125 Pa,
    //    in size below Y: elastic, eps_p kept (full stiffness E on unloading).
    // 4. eps = -2^-11: sigma* = sigma_1 - 146484.375 Pa, past -Y: drops to
    //    sigma_4 = w u_n(4) sigma*, eps_p = -2^-11 - sigma_4 / E.
    // Relative 1e-12 of 97656.25 Pa (forces) and of 2^-10 (plastic strains).
    const WeakeningBond::Params p = weakening();
    const real sigma1 = 0.5 * expected_draws(99, 3, 1).normal * 97656.25;
    const real sigma4 = 0.5 * expected_draws(99, 3, 4).normal * (sigma1 - 146484.375);
    const real tol_f = kRel * 97656.25 * kArea, tol_e = kRel * 0.0009765625;
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f1 = step<WeakeningBond>(p, s, at_strain(0.0009765625), kDt, 3, 1, 99);
    EXPECT_NEAR(f1.normal_force, sigma1 * kArea, tol_f);
    EXPECT_NEAR(s.normal_plastic_strain, 0.0009765625 - sigma1 / kE, tol_e);
    const BondForce f2 = step<WeakeningBond>(p, s, at_strain(0.0009765625), kDt, 3, 2, 99);
    EXPECT_NEAR(f2.normal_force, sigma1 * kArea, tol_f);
    const BondForce f3 = step<WeakeningBond>(p, s, at_strain(0.00048828125), kDt, 3, 3, 99);
    EXPECT_NEAR(f3.normal_force, (sigma1 - 48828.125) * kArea, tol_f);
    EXPECT_NEAR(s.normal_plastic_strain, 0.0009765625 - sigma1 / kE, tol_e);
    const BondForce f4 = step<WeakeningBond>(p, s, at_strain(-0.00048828125), kDt, 3, 4, 99);
    EXPECT_NEAR(f4.normal_force, sigma4 * kArea, tol_f);
    EXPECT_NEAR(s.normal_plastic_strain, -0.00048828125 - sigma4 / kE, tol_e);
    EXPECT_LT(sigma4, 0);
}

TEST(PlasticBonds, WeakeningYieldSwitchPointsAndShear) {
    // |sigma*| 1e-9 below Y: nothing drops; 1e-9 above: the stress drops to
    // w u sigma*, in tension and in compression alike. A shear step to tau*
    // = 78125 Pa > Y (xi = 2^-17 m) keeps w u_t of the elastic displacement:
    // F_t = w u_t tau* A (-y). Relative 1e-12.
    const WeakeningBond::Params p = weakening();
    for (real sign : {1.0, -1.0}) {
        const real eps = sign * 5e-4;
        BondState below = new_bond_state(Vec3{1, 0, 0}), above = below;
        const BondForce fb = step<WeakeningBond>(p, below, at_strain(eps * (1 - 1e-9)), kDt, 0, 1, 5);
        EXPECT_EQ(below.normal_plastic_strain, 0);
        EXPECT_NEAR(fb.normal_force, sign * 5e4 * kArea, 1e-8 * 5e4 * kArea);
        const BondForce fa = step<WeakeningBond>(p, above, at_strain(eps * (1 + 1e-9)), kDt, 0, 1, 5);
        const real u = expected_draws(5, 0, 1).normal;
        EXPECT_NEAR(fa.normal_force, sign * 0.5 * u * 5e4 * kArea, 1e-8 * 5e4 * kArea);
    }
    Motion m;
    m.v_i = Vec3{0, 8, 0};
    BondState s = new_bond_state(Vec3{1, 0, 0});
    const BondForce f = step<WeakeningBond>(p, s, m, 0.00000095367431640625, 0, 1, 5);
    const real u_t = expected_draws(5, 0, 1).tangential;
    const real force = 0.5 * u_t * 0.24543692606170256;
    expect_vec_near(f.force_i, Vec3{0, -force, 0}, kRel * 0.24543692606170256);
    expect_vec_near(s.tangential_plastic, Vec3{0, (1 - 0.5 * u_t) * 7.62939453125e-6, 0}, kRel * 7.62939453125e-6);
}

TEST(PlasticBonds, WeakeningIsTheSameBitsForTheSameBondAndDiffersBetweenBonds) {
    // The same load on the same bond id (and step, seed) twice: the same bits
    // of every state field and force; on bond ids 0 and 1: different drops.
    const WeakeningBond::Params p = weakening();
    const auto load = [&](std::uint32_t bond, BondState& s) {
        Motion m = at_strain(0.0009765625);
        m.v_i = Vec3{0, 8, 0};
        return step<WeakeningBond>(p, s, m, 0.00000095367431640625, bond, 12, 2026);
    };
    BondState a = new_bond_state(Vec3{1, 0, 0}), b = a, c = a;
    const BondForce fa = load(0, a), fb = load(0, b), fc = load(1, c);
    EXPECT_EQ(a.normal_plastic_strain, b.normal_plastic_strain);
    EXPECT_EQ(a.tangential_plastic, b.tangential_plastic);
    EXPECT_EQ(fa.force_i, fb.force_i);
    EXPECT_EQ(fa.torque_i, fb.torque_i);
    EXPECT_NE(a.normal_plastic_strain, c.normal_plastic_strain);
    EXPECT_NE(fa.force_i.y, fc.force_i.y);
}

TEST(PlasticBonds, WeakeningFractureStrains) {
    // 0.01 in tension, 0.02 in compression (MUSEN's 2 x BREAKAGE_STRAIN with
    // COMPRESSIVE_BREAK); 1e-9 inside holds, outside breaks; 0 is off.
    const auto broke = [](const WeakeningBond::Params& q, real eps) {
        BondState s = new_bond_state(Vec3{1, 0, 0});
        return step<WeakeningBond>(q, s, at_strain(eps)).broke;
    };
    EXPECT_EQ(broke(weakening(0.01, 0.02), 0.01 * (1 - 1e-9)), 0);
    EXPECT_EQ(broke(weakening(0.01, 0.02), 0.01 * (1 + 1e-9)), 1);
    EXPECT_EQ(broke(weakening(0.01, 0.02), -0.02 * (1 - 1e-9)), 0);
    EXPECT_EQ(broke(weakening(0.01, 0.02), -0.02 * (1 + 1e-9)), 1);
    EXPECT_EQ(broke(weakening(0, 0), 0.5), 0);
}

TEST(PlasticBonds, WeakeningRigidRotationLeavesItsLoads) {
    // Dropped once in the normal and the shear direction by the preload, then
    // below yield: 1000 steps of a rigid turn by 1 rad.
    const WeakeningBond::Params p = weakening();
    const BondState s = preloaded<WeakeningBond>(p, 0.0009765625);
    ASSERT_GT(norm(s.tangential_plastic), 0);
    ASSERT_GT(s.normal_plastic_strain, 0);
    expect_rotation_invariant<WeakeningBond>(p, s, 0.0009765625, 1000, 1e-11);
}

// ---------------------------------------------------------------- catalogue

namespace {

// A bond material with E = 1e8 Pa, nu = 0.25 and the given properties, and
// the builder of `model` run on it with its defaults under `values`.
SolidBondLaw::Params build(const std::string& model, std::map<std::string, real> properties,
                           std::map<std::string, real> values = {}) {
    const catalog::ModelInfo* info = catalog::find_model(catalog::Family::SolidBond, model);
    if (!info) throw std::logic_error("no solid_bond model " + model);
    Material m;
    m.name = "glue";
    m.youngs_modulus = kE;
    m.poisson_ratio = 0.25;
    m.properties = std::move(properties);
    std::map<std::string, real> parameters;
    for (const catalog::ParameterInfo& p : info->parameters) parameters[p.name] = p.default_value;
    for (const auto& [k, v] : values) parameters[k] = v;
    SolidBondLaw::Params law;
    info->build_bond(catalog::BondMaterialInputs{m, parameters}, law);
    return law;
}

}  // namespace

TEST(PlasticBonds, CatalogueBuildsThePlasticBonds) {
    const std::map<std::string, real> strengths{{"tensile_strength", 1e6}, {"shear_strength", 2e6}};
    const SolidBondLaw::Params lp = build("linear_plastic", strengths, {{"loading_ratio", 0.25}});
    EXPECT_EQ(lp.kind, SolidBondLaw::Kind::linear_plastic);
    EXPECT_EQ(lp.linear_plastic.loading_ratio, 0.25);
    EXPECT_EQ(lp.linear_plastic.shear_modulus, kG);
    EXPECT_EQ(lp.linear_plastic.normal_strength, 1e6);
    EXPECT_THROW(build("linear_plastic", strengths, {{"loading_ratio", 0}}), std::invalid_argument);

    const SolidBondLaw::Params e = build("elastic_perfectly_plastic", {{"yield_strength", 5e4}});
    EXPECT_EQ(e.kind, SolidBondLaw::Kind::elastic_perfectly_plastic);
    EXPECT_EQ(e.elastic_perfectly_plastic.yield_strength, 5e4);
    EXPECT_EQ(e.elastic_perfectly_plastic.fracture_strain_tension, 0.1);  // MUSEN's default
    EXPECT_EQ(e.elastic_perfectly_plastic.tangential_yield, 1);
    EXPECT_THROW(build("elastic_perfectly_plastic", {{"yield_strength", 0}}), std::invalid_argument);
    EXPECT_THROW(build("elastic_perfectly_plastic", {{"yield_strength", 5e4}}, {{"tangential_yield", 0.5}}),
                 std::invalid_argument);

    // creep: no strengths needed while breakage is none (its default); a
    // stress criterion without them is refused.
    const SolidBondLaw::Params c = build("creep", {{"yield_strength", 5e4}}, {{"creep_coefficient", 2e-12}});
    EXPECT_EQ(c.kind, SolidBondLaw::Kind::creep);
    EXPECT_EQ(c.creep.breakage, BondBreakage::None);
    EXPECT_EQ(c.creep.creep_coefficient, 2e-12);
    EXPECT_EQ(c.creep.plastic.yield_strength, 5e4);
    EXPECT_THROW(build("creep", {{"yield_strength", 5e4}}, {{"breakage", 1}}), std::invalid_argument);
    const SolidBondLaw::Params cb = build(
        "creep", {{"yield_strength", 5e4}, {"tensile_strength", 1e6}, {"shear_strength", 2e6}}, {{"breakage", 2}});
    EXPECT_EQ(cb.creep.breakage, BondBreakage::Separate);
    EXPECT_EQ(cb.creep.tangential_strength, 2e6);

    const SolidBondLaw::Params w = build("weakening", {{"yield_strength", 5e4}}, {{"weakening_factor", 0.25}});
    EXPECT_EQ(w.kind, SolidBondLaw::Kind::weakening);
    EXPECT_EQ(w.weakening.weakening_factor, 0.25);
}

TEST(PlasticBonds, CompositeLawDispatchesToTheModel) {
    // SolidBondLaw with kind creep gives the bits of CreepBond::evaluate.
    const SolidBondLaw::Params law = build("creep", {{"yield_strength", 5e4}}, {{"creep_coefficient", 1e-12}});
    BondInputs in;
    in.geometry = bond_geometry(kD, kL0);
    const Motion m = at_strain(0.0009765625);
    in.kinematics = bond_kinematics(m.separation, m.v_i, m.v_j, m.w_i, m.w_j, kDt);
    in.dt = kDt;
    BondState a = new_bond_state(Vec3{1, 0, 0}), b = a;
    const BondForce fa = SolidBondLaw::evaluate(law, in, a);
    const BondForce fb = CreepBond::evaluate(law.creep, in, b);
    EXPECT_EQ(fa.force_i, fb.force_i);
    EXPECT_EQ(fa.normal_force, fb.normal_force);
    EXPECT_EQ(a.normal_plastic_strain, b.normal_plastic_strain);
    EXPECT_GT(a.normal_plastic_strain, 0);
}
