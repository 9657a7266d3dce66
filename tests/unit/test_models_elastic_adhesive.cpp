// Elastic and adhesive contact models (hertz, linear_spring_dashpot,
// simple_viscoelastic, jkr, popov_jkr, hertz_mindlin_vdw): the laws at
// chosen states against hand computation and closed forms, Newton's third
// law through the pair evaluation, nothing beyond range, and the catalogue
// builders. The physics through the Simulator is in
// tests/validation/test_models_elastic_adhesive.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/models/contact_law.hpp"

using namespace kiesel;
using namespace kiesel::catalog;
using namespace kiesel::models;

namespace {

constexpr real kPi = 3.14159265358979323846;

ContactState state(real overlap, real v_n, real r_eff, real m_eff, const Vec3& v_t = {}) {
    ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = overlap;
    c.rel_velocity = Vec3{0, 0, v_n} + v_t;
    c.r_eff = r_eff;
    c.m_eff = m_eff;
    return c;
}

// Newton's third law through the driver's pair evaluation: j gets -F by
// construction, and the torques balance the moment of the pair of forces, so
// the angular momentum about the origin is conserved up to the rolling couple
// (which is equal and opposite). Then nothing beyond the contact range.
template <class Model>
void check_pair_evaluation(const typename Model::Params& p, real separation, bool expect_force) {
    typename Model::History h;
    contact::PairContactResult r;
    const real ri = 1e-3, rj = 0.6e-3, range = ri + rj + 2e-6;
    const Vec3 dir = Vec3{0.99, 0.12, -0.07} * (1 / norm(Vec3{0.99, 0.12, -0.07}));
    const Vec3 xi{0, 0, 0}, xj = dir * (ri + rj + separation);  // separation < 0: overlap
    const Vec3 vi{0.01, 0, 0}, vj{-0.01, 0.005, 0}, wi{0, 10, 3}, wj{5, 0, 0};
    h.aux = 1;  // adhesive necks formed (ignored by the others)
    const contact::PairBodies b{xi, xj, vi, vj, wi, wj, ri, rj, 4e-6, 1e-6, 0, 0};
    ASSERT_TRUE(contact::evaluate_pair<Model>(p, h, b, range, 1e-8, r));
    if (expect_force) {
        EXPECT_GT(norm(r.force_i), 0);
    }
    const Vec3 l = cross(xi, r.force_i) + cross(xj, -r.force_i) + r.torque_i + r.torque_j;
    EXPECT_LE(norm(l), 1e-12 * norm(r.force_i) * 1e-3);
    contact::PairBodies apart = b;
    apart.xj = dir * (range * (1 + 1e-9));
    typename Model::History h2;
    h2.aux = 1;
    EXPECT_FALSE(contact::evaluate_pair<Model>(p, h2, apart, range, 1e-8, r));
}

// ---------------------------------------------------------------- hertz

TEST(ModelsHertz, ElasticNormalForceWithoutDamping) {
    const Hertz::Params p{1e8, 4e7, 0.3, 0.0};
    Hertz::History h;
    // d = 1e-6 m, R* = 1e-3 m: a = sqrt(1e-9) = 3.16227766e-5 m,
    // F_n = 4/3 * 1e8 * sqrt(1e-3) * (1e-6)^1.5 = 4/3 * 1e8 * 3.16227766e-2 * 1e-9 = 4.21637021e-3 N.
    const ContactForce f = Hertz::evaluate(p, state(1e-6, -0.5, 1e-3, 1e-6), h, 1e-8);
    EXPECT_NEAR(f.normal_force, 4.21637021e-3, 1e-11);
    // No damping: the normal force does not depend on v_n.
    Hertz::History h2;
    EXPECT_EQ(Hertz::evaluate(p, state(1e-6, +0.7, 1e-3, 1e-6), h2, 1e-8).normal_force, f.normal_force);
    EXPECT_EQ(f.force.z, f.normal_force);
    // Apart (in range): nothing, and no tangential memory.
    Hertz::History h3{{1e-4, 0, 0}, 0, {}};
    const ContactForce g = Hertz::evaluate(p, state(-1e-9, -0.5, 1e-3, 1e-6), h3, 1e-8);
    EXPECT_EQ(g.force, Vec3{});
    EXPECT_EQ(h3.tangential, Vec3{});
}

TEST(ModelsHertz, TangentialForceIsIncremental) {
    const Hertz::Params p{1e8, 4e7, 0.3, 0.0};
    Hertz::History h;
    const real dt = 1e-7;
    const Vec3 vt{0.01, 0, 0};
    // k_t = 8 G* a = 8 * 4e7 * 3.16227766e-5 = 1.01192885e4 N/m; increment -k_t v_t dt = -1.01192885e-5 N.
    ContactForce f = Hertz::evaluate(p, state(1e-6, 0, 1e-3, 1e-6, vt), h, dt);
    EXPECT_NEAR(f.force.x, -1.01192885e-5, 1e-13);
    EXPECT_NEAR(h.tangential.x, -1.01192885e-5, 1e-13);  // the history holds the force [N]
    // Overlap x4 doubles a and k_t: the incremental force is -1.0119e-5 - 2 * 1.0119e-5 = -3.0358e-5 N
    // (a total-displacement spring would give -k_t' * 2 v dt = -4.0477e-5 N).
    f = Hertz::evaluate(p, state(4e-6, 0, 1e-3, 1e-6, vt), h, dt);
    EXPECT_NEAR(f.force.x, -3.03578655e-5, 1e-13);
    // Unloading alone (no sliding) leaves the tangential force as it is.
    f = Hertz::evaluate(p, state(2e-6, 0, 1e-3, 1e-6), h, dt);
    EXPECT_NEAR(f.force.x, -3.03578655e-5, 1e-13);
}

TEST(ModelsHertz, CoulombCapAndRotationIntoTheTangentPlane) {
    const Hertz::Params p{1e8, 4e7, 0.3, 0.05};
    Hertz::History h;
    ContactForce f;
    ContactState c = state(1e-6, 0, 1e-3, 1e-6, {0.05, 0, 0});
    c.rel_angular_velocity = {0, 2, 0};
    for (int k = 0; k < 2000; ++k) f = Hertz::evaluate(p, c, h, 1e-7);
    // |F_t| = mu_s F_n = 0.3 * 4.21637021e-3 = 1.264911064e-3 N, opposing the sliding.
    EXPECT_NEAR(f.force.x, -1.264911064e-3, 1e-12);
    // Rolling: -mu_r F_n R* = -0.05 * 4.21637021e-3 * 1e-3 = -2.10818511e-7 N m about y.
    EXPECT_NEAR(f.rolling_torque.y, -2.10818511e-7, 1e-15);
    // The contact turns by 0.1 rad: the stored force is turned into the new plane, length kept.
    ContactState turned = state(1e-6, 0, 1e-3, 1e-6);
    turned.normal = {std::sin(0.1), 0, std::cos(0.1)};
    Hertz::evaluate(p, turned, h, 1e-7);
    EXPECT_NEAR(norm(h.tangential), 1.264911064e-3, 1e-12);
    EXPECT_NEAR(dot(h.tangential, turned.normal), 0.0, 1e-18);
}

TEST(ModelsHertz, NewtonsThirdLawAndNothingBeyondRange) {
    check_pair_evaluation<Hertz>({1e8, 4e7, 0.3, 0.02}, -1e-6, true);
}

// ------------------------------------------------- linear_spring_dashpot

TEST(ModelsLinearSpringDashpot, DampingRatioFromRestitution) {
    // zeta = -ln 0.5 / sqrt(pi^2 + ln^2 0.5) = 0.6931472 / sqrt(9.8696044 + 0.4804530) = 0.21545376
    EXPECT_NEAR(linear_damping_ratio(0.5), 0.21545376, 1e-8);
    EXPECT_EQ(linear_damping_ratio(1.0), 0.0);
    // Its rebound: exp(-pi zeta / sqrt(1 - zeta^2)) = e.
    for (const real e : {0.1, 0.3, 0.6, 0.9}) {
        const real z = linear_damping_ratio(e);
        EXPECT_NEAR(std::exp(-kPi * z / std::sqrt(1 - z * z)), e, 1e-14);
    }
}

TEST(ModelsLinearSpringDashpot, NormalSpringAndDashpot) {
    const LinearSpringDashpot::Params p{1e5, 1e5 * 2 / 7, linear_damping_ratio(0.5), 0.3, 0.0};
    LinearSpringDashpot::History h;
    // m* = 1e-5 kg: c_n = 2 * 0.21545376 * sqrt(1e5 * 1e-5) = 0.43090752 N s/m;
    // d = 1e-5 m, v_n = -0.1 m/s: F_n = 1e5 * 1e-5 + 0.43090752 * 0.1 = 1.043090752 N.
    ContactForce f = LinearSpringDashpot::evaluate(p, state(1e-5, -0.1, 1e-3, 1e-5), h, 1e-8);
    EXPECT_NEAR(f.normal_force, 1.043090752, 1e-9);
    // Leaving at d = 1e-8 m with v_n = +0.1: 1e-3 - 0.043090752 = -0.042090752 N, attractive, not clipped.
    f = LinearSpringDashpot::evaluate(p, state(1e-8, 0.1, 1e-3, 1e-5), h, 1e-8);
    EXPECT_NEAR(f.normal_force, -0.042090752, 1e-9);
    EXPECT_EQ(LinearSpringDashpot::evaluate(p, state(-1e-9, -0.1, 1e-3, 1e-5), h, 1e-8).force, Vec3{});
}

TEST(ModelsLinearSpringDashpot, TangentialSpringDashpotAndCoulombCap) {
    const LinearSpringDashpot::Params p{1e5, 1e5 * 2 / 7, linear_damping_ratio(0.5), 0.3, 0.0};
    LinearSpringDashpot::History h;
    const real dt = 1e-7;
    // k_t = 28571.43 N/m, xi = 0.01 * 1e-7 = 1e-9 m: spring -2.857143e-5 N;
    // c_t = 2 zeta sqrt(k_t 2/7 m*) = 0.43090752 * sqrt(28571.43 * 2/7 * 1e-5) = 0.43090752 * 0.28571429 = 0.12311644;
    // dashpot -0.12311644 * 0.01 = -1.2311644e-3 N; sum -1.2597358e-3 N (under the cap 0.3 * 1 N).
    ContactForce f = LinearSpringDashpot::evaluate(p, state(1e-5, 0, 1e-3, 1e-5, {0.01, 0, 0}), h, dt);
    EXPECT_NEAR(f.force.x, -1.2597358e-3, 1e-10);
    EXPECT_NEAR(h.tangential.x, 1e-9, 1e-22);
    // Sliding on: spring + dashpot capped at mu_s F_n = 0.3 * 1 N, the spring
    // held where the two give the cap: (0.3 - 1.2311644e-3) / k_t = 1.0456909e-5 m.
    for (int k = 0; k < 20000; ++k)
        f = LinearSpringDashpot::evaluate(p, state(1e-5, 0, 1e-3, 1e-5, {0.01, 0, 0}), h, dt);
    EXPECT_NEAR(f.force.x, -0.3, 1e-12);
    EXPECT_NEAR(h.tangential.x, (0.3 - 1.2311644e-3) / (1e5 * 2 / 7), 1e-13);
    // Onset of sliding: the dashpot alone (1.23e-3 N) exceeds a small cap
    // (F_n = 1e5 * 1e-8 = 1e-3 N, cap 3e-4 N): the force is the cap and the
    // spring relaxes to zero rather than turning against the slip (LAMMPS'
    // rule would give (-1.2311644e-3 + 3e-4) / k_t < 0).
    LinearSpringDashpot::History onset;
    f = LinearSpringDashpot::evaluate(p, state(1e-8, 0, 1e-3, 1e-5, {0.01, 0, 0}), onset, dt);
    EXPECT_NEAR(f.force.x, -3e-4, 1e-15);
    EXPECT_EQ(onset.tangential, Vec3{});
    // MUSEN's law caps the spring alone: also held at 0.3 / k_t = 1.05e-5 m.
    LinearSpringDashpot::Params musen = p;
    musen.tangential_law = TangentialLaw::Musen;
    for (int k = 0; k < 20000; ++k)
        f = LinearSpringDashpot::evaluate(musen, state(1e-5, 0, 1e-3, 1e-5, {0.01, 0, 0}), h, dt);
    EXPECT_NEAR(f.force.x, -0.3, 1e-12);
    EXPECT_NEAR(h.tangential.x, 1.05e-5, 1e-15);
}

TEST(ModelsLinearSpringDashpot, NewtonsThirdLawAndNothingBeyondRange) {
    check_pair_evaluation<LinearSpringDashpot>({1e5, 3e4, 0.3, 0.4, 0.02}, -1e-6, true);
}

// --------------------------------------------------- simple_viscoelastic

TEST(ModelsSimpleViscoElastic, NormalOnlyLinearForce) {
    const SimpleViscoElastic::Params p{1e5, 0.2};
    SimpleViscoElastic::History h;
    // F_n = 1e5 * 2e-6 + 0.2 * 0.5 = 0.2 + 0.1 = 0.3 N; the sliding velocity gives nothing.
    const ContactForce f = SimpleViscoElastic::evaluate(p, state(2e-6, -0.5, 1e-3, 1e-5, {3, 1, 0}), h, 1e-8);
    EXPECT_NEAR(f.normal_force, 0.3, 1e-15);
    EXPECT_EQ(f.force.x, 0.0);
    EXPECT_EQ(f.force.y, 0.0);
    EXPECT_EQ(f.rolling_torque, Vec3{});
    EXPECT_EQ(h.tangential, Vec3{});
    // Separating fast near d = 0: 1e5 * 1e-7 - 0.2 * 0.5 = -0.09 N (attractive, as MUSEN's).
    EXPECT_NEAR(SimpleViscoElastic::evaluate(p, state(1e-7, 0.5, 1e-3, 1e-5), h, 1e-8).normal_force, -0.09, 1e-15);
    EXPECT_EQ(SimpleViscoElastic::evaluate(p, state(-1e-9, -0.5, 1e-3, 1e-5), h, 1e-8).force, Vec3{});
}

TEST(ModelsSimpleViscoElastic, NewtonsThirdLawAndNothingBeyondRange) {
    check_pair_evaluation<SimpleViscoElastic>({1e5, 0.2}, -1e-6, true);
}

// ------------------------------------------------------------------- jkr

// JKR closed forms in the dimensionless radius s = a / a_c, a_c^3 = pi w R^2 / (8 E*):
//   d = (a_c^2 / R) (s^2 - 4 sqrt(s)),  F / F_c = s^3 / 9 - (2/3) s^(3/2),  F_c = 1.5 pi w R.
struct JkrCase {
    real e_star = 1e7, w = 0.1, r = 1e-3;
    real a_c() const { return std::cbrt(kPi * w * r * r / (8 * e_star)); }
    real f_c() const { return 1.5 * kPi * w * r; }
    real overlap(real s) const { return a_c() * a_c() / r * (s * s - 4 * std::sqrt(s)); }
    real force(real s) const { return f_c() * (s * s * s / 9 - 2.0 / 3.0 * std::pow(s, 1.5)); }
};

TEST(ModelsJkr, ForceAndContactRadiusMatchTheClosedForm) {
    const JkrCase k;
    // a_c^3 = pi * 0.1 * 1e-6 / 8e7 = 3.926991e-15 m^3, a_c = 1.577684e-5 m; F_c = 1.5 pi 0.1 1e-3 = 4.712389e-4 N.
    EXPECT_NEAR(k.a_c(), 1.577684e-5, 1e-11);
    EXPECT_NEAR(k.f_c(), 4.712389e-4, 1e-10);
    const Jkr::Params p{k.e_star, 4e6, 0.0, 0.5, 0.0, k.w};
    // s = 4: d = (a_c^2/R) (16 - 8) = 8 * 2.4890861e-7 = 1.9912689e-6 m, F = (64/9 - 16/3) F_c = 16/9 F_c = 8.377580e-4
    // N; s = 16^(1/3) (d = 0): F = (16/9 - 8/3) F_c = -8/9 F_c = -4.18879e-4 N; s = 9^(1/3) (the largest pull): F = (1
    // - 2) F_c = -F_c; s = 1.2: near the end of the neck.
    const real cases[] = {4.0, std::cbrt(16.0), std::cbrt(9.0), 1.2, 1.0 + 1e-6, 10.0};
    for (const real s : cases) {
        SCOPED_TRACE(s);
        Jkr::History h;
        h.aux = 1;
        const real d = k.overlap(s);
        const ContactForce f = Jkr::evaluate(p, state(d, 0, k.r, 1e-6), h, 1e-8);
        EXPECT_NEAR(f.normal_force, k.force(s), 1e-7 * k.f_c());
        EXPECT_NEAR(Jkr::contact_radius(d, k.w, k.e_star, k.r), s * k.a_c(), 1e-7 * k.a_c());
    }
    Jkr::History h;
    h.aux = 1;
    EXPECT_NEAR(Jkr::evaluate(p, state(1.9912689e-6, 0, k.r, 1e-6), h, 1e-8).normal_force, 8.377580e-4, 1e-10);
    EXPECT_NEAR(Jkr::evaluate(p, state(0.0, 0, k.r, 1e-6), h, 1e-8).normal_force, -4.188790e-4, 1e-10);
    // Neck break: d_c = -3 a_c^2 / R = -7.467258e-7 m.
    EXPECT_NEAR(Jkr::break_overlap(k.w, k.e_star, k.r), -7.467258e-7, 1e-13);
}

TEST(ModelsJkr, PullOffForceOnTheUnloadingBranch) {
    const JkrCase k;
    const Jkr::Params p{k.e_star, 4e6, 0.0, 0.5, 0.0, k.w};
    Jkr::History h;
    // Quasi-static unloading from 2 um to -1 um in 0.1 nm steps: the smallest force is -F_c,
    // the last force before the neck breaks is the JKR value at d_c, -(5/9) F_c, then 0.
    real f_min = 0, last_d = 0, last_f = 0;
    for (real d = 2e-6; d > -1e-6; d -= 1e-10) {
        const ContactForce f = Jkr::evaluate(p, state(d, 0, k.r, 1e-6), h, 1e-8);
        if (f.normal_force == 0 && h.aux == 0) break;
        f_min = std::min(f_min, f.normal_force);
        last_d = d;
        last_f = f.normal_force;
    }
    EXPECT_NEAR(f_min, -k.f_c(), 0.01 * k.f_c());  // within 1 %, and in fact to 1e-6:
    EXPECT_NEAR(f_min, -k.f_c(), 1e-6 * k.f_c());
    EXPECT_NEAR(last_d, Jkr::break_overlap(k.w, k.e_star, k.r), 1.01e-10);
    EXPECT_NEAR(last_f, -5.0 / 9.0 * k.f_c(), 0.02 * k.f_c());  // sqrt-steep there: 1e-10 m moves F by ~1 %
}

TEST(ModelsJkr, HysteresisNeckFormsOnTouchingAndBreaksAtTheCriticalOverlap) {
    const JkrCase k;
    const Jkr::Params p{k.e_star, 4e6, 0.0, 0.5, 0.0, k.w};
    const real d_c = Jkr::break_overlap(k.w, k.e_star, k.r);
    Jkr::History h;
    // Approach: no force before touching, however close.
    for (const real d : {0.9 * d_c, 0.5 * d_c, 1e-3 * d_c, 0.0}) {
        EXPECT_EQ(Jkr::evaluate(p, state(d, -0.01, k.r, 1e-6), h, 1e-8).force, Vec3{}) << d;
        EXPECT_EQ(h.aux, 0.0);
    }
    // Touching: the neck snaps in with about -(8/9) F_c.
    ContactForce f = Jkr::evaluate(p, state(1e-12, 0, k.r, 1e-6), h, 1e-8);
    EXPECT_EQ(h.aux, 1.0);
    EXPECT_NEAR(f.normal_force, -8.0 / 9.0 * k.f_c(), 1e-4 * k.f_c());
    // Pulled apart: attractive while d > d_c ...
    for (const real d : {-1e-9, 0.5 * d_c, 0.99 * d_c}) {
        f = Jkr::evaluate(p, state(d, 0, k.r, 1e-6), h, 1e-8);
        EXPECT_LT(f.normal_force, -0.5 * k.f_c()) << d;
    }
    // ... then zero, and it does not come back before the next touch.
    for (const real d : {1.01 * d_c, 0.5 * d_c, 0.0}) {
        f = Jkr::evaluate(p, state(d, 0, k.r, 1e-6), h, 1e-8);
        EXPECT_EQ(f.force, Vec3{}) << d;
        EXPECT_EQ(h.aux, 0.0);
    }
}

TEST(ModelsJkr, DampingTangentialCapAndHertzLimit) {
    const JkrCase k;
    const real beta = -0.3;
    const Jkr::Params p{k.e_star, 4e6, beta, 0.5, 0.0, k.w};
    const real s = 4, d = k.overlap(s), a = s * k.a_c(), m = 1e-6;
    Jkr::History h;
    h.aux = 1;
    // Damping: 2 sqrt(5/6) beta v_n sqrt(2 E* a m*), here with v_n = -0.02 m/s.
    const ContactForce f = Jkr::evaluate(p, state(d, -0.02, k.r, m), h, 1e-8);
    const real damping = 2 * std::sqrt(5.0 / 6.0) * beta * (-0.02) * std::sqrt(2 * k.e_star * a * m);
    EXPECT_NEAR(f.normal_force, k.force(s) + damping, 1e-9 * k.f_c());
    EXPECT_GT(damping, 0);
    // Sliding at d = 0 (F_jkr = -8/9 F_c): the cap is mu_s (F_jkr + 2 F_c) = 0.5 * (10/9) F_c.
    Jkr::History hs;
    hs.aux = 1;
    ContactForce g;
    for (int i = 0; i < 5000; ++i) g = Jkr::evaluate(p, state(0.0, 0, k.r, m, {0.05, 0, 0}), hs, 1e-7);
    EXPECT_NEAR(g.force.x, -0.5 * 10.0 / 9.0 * k.f_c(), 1e-9 * k.f_c());
    // Without adhesion JKR is Hertz: F = 4/3 E* sqrt(R) d^1.5 with d = 1e-6: 4/3 1e7 sqrt(1e-3) 1e-9 = 4.21637e-4 N.
    Jkr::History h0;
    const Jkr::Params p0{k.e_star, 4e6, 0.0, 0.5, 0.0, 0.0};
    EXPECT_NEAR(Jkr::evaluate(p0, state(1e-6, 0, k.r, m), h0, 1e-8).normal_force, 4.21637021e-4, 1e-12);
    EXPECT_EQ(Jkr::evaluate(p0, state(-1e-9, 0, k.r, m), h0, 1e-8).force, Vec3{});
}

TEST(ModelsJkr, NewtonsThirdLawAndNothingBeyondRange) {
    check_pair_evaluation<Jkr>({1e7, 4e6, -0.2, 0.4, 0.02, 0.1}, -2e-7, true);
}

// ------------------------------------------------------------- popov_jkr

TEST(ModelsPopovJkr, ValuesAtChosenOverlaps) {
    const real e_star = 1e7, w = 0.1, r = 1e-3;
    const PopovJkr::Params p{e_star, 4e6, 0.0, 0.5, 0.0, w};
    // F_A = 1.5 pi 0.1 1e-3 = 4.712389e-4 N; d_A = (3 pi^2 0.01 1e-3 / (64 1e14))^(1/3) = (4.626377e-20)^(1/3)
    //     = 3.589883e-7 m, the |overlap| of JKR's largest pull (9^(2/3) - 4 9^(1/6) = -1.442250 times a_c^2 / R).
    const JkrCase k;
    EXPECT_NEAR(PopovJkr::pull_off_overlap(w, e_star, r), -k.overlap(std::cbrt(9.0)), 1e-20);
    const real d_a = PopovJkr::pull_off_overlap(w, e_star, r);
    EXPECT_NEAR(d_a, 3.589883e-7, 1e-13);
    const real f_a = 1.5 * kPi * w * r;
    const struct {
        real d, f;
    } cases[] = {
        {0.0, -0.88 * f_a},                                          // -1 + 0.12: -4.146902e-4 N (JKR: -8/9 F_A)
        {-d_a, -f_a},                                                // the largest pull
        {7 * d_a, (-1 + 0.12 * 32) * f_a},                           // (7 + 1)^(5/3) = 32: 2.84 F_A = 1.338318e-3 N
        {-0.5 * d_a, (-1 + 0.12 * std::pow(0.5, 5.0 / 3.0)) * f_a},  // 0.5^(5/3) = 0.31498: -0.962202 F_A
    };
    for (const auto& cs : cases) {
        PopovJkr::History h;
        h.aux = 1;
        EXPECT_NEAR(PopovJkr::evaluate(p, state(cs.d, 0, r, 1e-6), h, 1e-8).normal_force, cs.f, 1e-12) << cs.d;
    }
    PopovJkr::History h;
    h.aux = 1;
    EXPECT_NEAR(PopovJkr::evaluate(p, state(7 * d_a, 0, r, 1e-6), h, 1e-8).normal_force, 1.338318e-3, 1e-9);
}

TEST(ModelsPopovJkr, PullOffForceAndHysteresis) {
    const real e_star = 1e7, w = 0.1, r = 1e-3;
    const PopovJkr::Params p{e_star, 4e6, 0.0, 0.5, 0.0, w};
    const real d_a = PopovJkr::pull_off_overlap(w, e_star, r), f_a = 1.5 * kPi * w * r;
    PopovJkr::History h;
    EXPECT_EQ(PopovJkr::evaluate(p, state(-0.5 * d_a, -0.01, r, 1e-6), h, 1e-8).force, Vec3{});  // before touching
    real f_min = 0, last_d = 0;
    for (real d = 1e-6; d > -1e-6; d -= 1e-10) {
        const ContactForce f = PopovJkr::evaluate(p, state(d, 0, r, 1e-6), h, 1e-8);
        if (h.aux == 0) break;
        f_min = std::min(f_min, f.normal_force);
        last_d = d;
    }
    EXPECT_NEAR(f_min, -f_a, 1e-3 * f_a);  // pull-off force F_A = 1.5 pi w R*
    EXPECT_NEAR(last_d, -d_a, 1.01e-10);   // released at the largest pull
    EXPECT_EQ(PopovJkr::evaluate(p, state(-0.5 * d_a, 0, r, 1e-6), h, 1e-8).force, Vec3{});  // broken
    // Damping on the shifted radius a = sqrt(R (d + d_A)): at d = 0, 2 sqrt(5/6) beta v_n sqrt(2 E* a m*).
    const PopovJkr::Params pd{e_star, 4e6, -0.3, 0.5, 0.0, w};
    PopovJkr::History hd;
    hd.aux = 1;
    const real damping = 2 * std::sqrt(5.0 / 6.0) * -0.3 * -0.01 * std::sqrt(2 * e_star * std::sqrt(r * d_a) * 1e-6);
    EXPECT_NEAR(PopovJkr::evaluate(pd, state(0, -0.01, r, 1e-6), hd, 1e-8).normal_force, -0.88 * f_a + damping, 1e-12);
}

TEST(ModelsPopovJkr, NewtonsThirdLawAndNothingBeyondRange) {
    check_pair_evaluation<PopovJkr>({1e7, 4e6, -0.2, 0.4, 0.02, 0.1}, -1e-7, true);
}

// ----------------------------------------------------- hertz_mindlin_vdw

TEST(ModelsHertzMindlinVdW, AttractionFollowsTheInverseSquareOfTheGap) {
    HertzMindlinVdW::Params p;
    p.mechanical = make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 0.5, 0.3, 0.0);
    p.hamaker = 1e-19;
    p.h_min = 4e-10;
    const real r = 5e-6;
    HertzMindlinVdW::History h;
    // h = 10 nm: A R* / (6 h^2) = 1e-19 * 5e-6 / (6e-16) = 8.333333e-10 N, towards the partner (-n).
    ContactForce f = HertzMindlinVdW::evaluate(p, state(-1e-8, 0, r, 1e-12), h, 1e-9);
    EXPECT_NEAR(f.force.z, -8.333333e-10, 1e-16);
    EXPECT_NEAR(f.normal_force, -8.333333e-10, 1e-16);
    // The h^-2 law at several gaps, and its log-log slope.
    real prev_f = 0, prev_h = 0;
    for (const real gap : {1e-9, 3e-9, 1e-8, 3e-8, 1e-7, 3e-7}) {
        const real fz = -HertzMindlinVdW::evaluate(p, state(-gap, 0, r, 1e-12), h, 1e-9).force.z;
        EXPECT_NEAR(fz, 1e-19 * r / (6 * gap * gap), 1e-12 * fz) << gap;
        if (prev_h > 0) {
            EXPECT_NEAR(std::log(fz / prev_f) / std::log(gap / prev_h), -2.0, 1e-9);
        }
        prev_f = fz;
        prev_h = gap;
    }
    // Below h_min and inside contact it saturates at A R* / (6 h_min^2) = 1e-19 5e-6 / 9.6e-19 = 5.208333e-7 N.
    EXPECT_NEAR(HertzMindlinVdW::evaluate(p, state(-1e-10, 0, r, 1e-12), h, 1e-9).force.z, -5.208333e-7, 1e-13);
    HertzMindlinVdW::History hv, hm;
    const ContactState in_contact = state(2e-9, -0.01, r, 1e-12, {0.001, 0, 0});
    const ContactForce fv = HertzMindlinVdW::evaluate(p, in_contact, hv, 1e-9);
    const ContactForce fm = HertzMindlin::evaluate(p.mechanical, in_contact, hm, 1e-9);
    EXPECT_NEAR(fv.force.z, fm.force.z - 5.208333e-7, 1e-13);
    EXPECT_EQ(fv.force.x, fm.force.x);  // the mechanical part is hertz_mindlin's
    EXPECT_EQ(hv.tangential, hm.tangential);
    // Zero Hamaker constant: hertz_mindlin itself.
    p.hamaker = 0;
    EXPECT_EQ(HertzMindlinVdW::evaluate(p, state(-1e-8, 0, r, 1e-12), h, 1e-9).force, Vec3{});
}

TEST(ModelsHertzMindlinVdW, NewtonsThirdLawAndNothingBeyondRange) {
    HertzMindlinVdW::Params p;
    p.mechanical = make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 0.5, 0.3, 0.02);
    p.hamaker = 1e-19;
    p.h_min = 4e-10;
    check_pair_evaluation<HertzMindlinVdW>(p, 1.5e-6, true);  // apart by 1.5 um, attracted
    check_pair_evaluation<HertzMindlinVdW>(p, 1e-8, true);
    check_pair_evaluation<HertzMindlinVdW>(p, -1e-6, true);  // in contact
}

// ------------------------------------------------------------ catalogue

Material mat(const char* name, real e, real nu, real gamma) {
    Material m;
    m.name = name;
    m.youngs_modulus = e;
    m.poisson_ratio = nu;
    m.density = 2500;
    m.properties["surface_energy"] = gamma;
    return m;
}

TEST(ModelsElasticAdhesiveCatalog, EveryModelIsRegisteredForItsFamilies) {
    for (const char* name :
         {"hertz", "linear_spring_dashpot", "simple_viscoelastic", "jkr", "popov_jkr", "hertz_mindlin_vdw"})
        EXPECT_NE(find_model(Family::ParticleParticle, name), nullptr) << name;
    for (const char* name : {"linear_spring_dashpot", "simple_viscoelastic", "jkr", "popov_jkr"})
        EXPECT_NE(find_model(Family::ParticleWall, name), nullptr) << name;
    EXPECT_EQ(find_model(Family::ParticleWall, "hertz_mindlin_vdw"), nullptr);
    EXPECT_TRUE(find_model(Family::ParticleParticle, "jkr")->uses_aux);
    EXPECT_TRUE(find_model(Family::ParticleWall, "popov_jkr")->uses_aux);
    ASSERT_EQ(find_model(Family::ParticleWall, "jkr")->material_properties.size(), 1u);
    EXPECT_EQ(find_model(Family::ParticleWall, "jkr")->material_properties[0].name, "surface_energy");
}

TEST(ModelsElasticAdhesiveCatalog, BuildersUseBothMaterialsAndTheParameters) {
    const Material a = mat("a", 1e8, 0.25, 0.04), b = mat("b", 2e8, 0.3, 0.09);
    const Interaction in{0.5, 0.3, 0.01};
    const std::map<std::string, real> none;
    {
        PairLaw::Params p;
        find_model(Family::ParticleParticle, "jkr")->build_pair({a, b, in, none}, p);
        EXPECT_EQ(p.kind, PairLaw::Kind::jkr);
        EXPECT_NEAR(p.jkr.w, 0.06, 1e-15);  // sqrt(0.04 * 0.09)
        // E* = 1 / ((1 - 0.0625)/1e8 + (1 - 0.09)/2e8) = 1 / (9.375e-9 + 4.55e-9) = 7.181329e7 Pa
        EXPECT_NEAR(p.jkr.e_star, 7.181329e7, 10);
        EXPECT_NEAR(p.jkr.mu_s, 0.3, 0);
    }
    {
        WallLaw::Params p;
        find_model(Family::ParticleWall, "popov_jkr")->build_wall({a, b, in, none}, p);
        EXPECT_EQ(p.kind, WallLaw::Kind::popov_jkr);
        EXPECT_NEAR(p.popov_jkr.w, 0.06, 1e-15);
        EXPECT_NEAR(p.popov_jkr.e_star, 7.181329e7, 10);  // the wall's material enters as b
        Material bare = b;
        bare.properties["surface_energy"] = 0;
        EXPECT_THROW(find_model(Family::ParticleWall, "popov_jkr")->build_wall({a, bare, in, none}, p),
                     std::invalid_argument);
    }
    {
        WallLaw::Params p;
        const std::map<std::string, real> v{{"normal_stiffness", 2e5}, {"tangential_stiffness_ratio", 0.5}};
        find_model(Family::ParticleWall, "linear_spring_dashpot")->build_wall({a, b, in, v}, p);
        EXPECT_EQ(p.kind, WallLaw::Kind::linear_spring_dashpot);
        EXPECT_EQ(p.linear_spring_dashpot.k_n, 2e5);
        EXPECT_EQ(p.linear_spring_dashpot.k_t, 1e5);
        EXPECT_NEAR(p.linear_spring_dashpot.zeta, 0.2154537, 1e-7);
        EXPECT_EQ(p.linear_spring_dashpot.mu_r, 0.01);
    }
    {
        PairLaw::Params p;
        const std::map<std::string, real> v{{"normal_force_coefficient", 3e4}, {"normal_damping_coefficient", 0.1}};
        find_model(Family::ParticleParticle, "simple_viscoelastic")->build_pair({a, b, in, v}, p);
        EXPECT_EQ(p.kind, PairLaw::Kind::simple_viscoelastic);
        EXPECT_EQ(p.simple_viscoelastic.k_n, 3e4);
        EXPECT_EQ(p.simple_viscoelastic.c_n, 0.1);
    }
    {
        PairLaw::Params p;
        const std::map<std::string, real> v{{"hamaker_constant", 2e-20}, {"minimal_distance", 3e-10}};
        find_model(Family::ParticleParticle, "hertz_mindlin_vdw")->build_pair({a, b, in, v}, p);
        EXPECT_EQ(p.kind, PairLaw::Kind::hertz_mindlin_vdw);
        EXPECT_EQ(p.hertz_mindlin_vdw.hamaker, 2e-20);
        EXPECT_EQ(p.hertz_mindlin_vdw.h_min, 3e-10);
        EXPECT_NEAR(p.hertz_mindlin_vdw.mechanical.e_star, 7.181329e7, 10);
    }
    {
        PairLaw::Params p;
        find_model(Family::ParticleParticle, "hertz")->build_pair({a, b, in, none}, p);
        EXPECT_EQ(p.kind, PairLaw::Kind::hertz);
        EXPECT_NEAR(p.hertz.e_star, 7.181329e7, 10);
        // The composite law dispatches to it: F = 4/3 E* sqrt(R) d^1.5 at d = 1e-6, R = 1e-3.
        ContactState c = state(1e-6, 0, 1e-3, 1e-6);
        PairHistory h;
        EXPECT_NEAR(PairLaw::evaluate(p, c, h, 1e-8).normal_force, 4.0 / 3.0 * 7.181329e7 * std::sqrt(1e-3) * 1e-9,
                    1e-9);
    }
}

}  // namespace
