// Liquid bridge, lubrication, sintering and heat models at chosen states
// against hand computation, Newton's third law through the pair evaluation,
// no interaction beyond each model's range, and their catalogue entries.
#include <gtest/gtest.h>

#include <cmath>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/sim/law_tables.hpp"

using namespace kiesel;
using namespace kiesel::catalog;
using namespace kiesel::models;

namespace {

ContactState state_z(real overlap, real r_eff, const Vec3& v = {}) {
    ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = overlap;
    c.rel_velocity = v;
    c.r_eff = r_eff;
    c.m_eff = 1e-6;
    c.radius_i = c.radius_j = 2 * r_eff;
    return c;
}

// Water-like bridge between two 1 mm spheres: R* = 5e-4 m, V = 1e-11 m^3, theta = 0.
HertzMindlinLiquid::Params water_bridge() {
    HertzMindlinLiquid::Params p;
    p.solid = make_hertz_mindlin_params(1e8, 0.3, 1e8, 0.3, 0.5, 0.5, 0.0);
    p.bridge_volume = 1e-11;
    p.surface_tension = 0.072;
    p.cos_contact_angle = 1;
    p.rupture_distance = std::cbrt(1e-11);  // (1 + 0/2) V^(1/3) = 2.1544e-4 m
    p.viscosity = 1e-3;
    p.min_gap = 1e-6;
    return p;
}

// Two bodies of unequal size, apart by `gap` along a skew direction, moving and spinning.
contact::PairBodies skew_pair(real gap) {
    const real ri = 1e-3, rj = 0.6e-3;
    const Vec3 dir = Vec3{0.8, 0.36, -0.48};  // unit
    contact::PairBodies b{};
    b.xi = {0.1e-3, -0.2e-3, 0.05e-3};
    b.xj = b.xi + dir * (ri + rj + gap);
    b.vi = {0.01, -0.02, 0.005};
    b.vj = {-0.01, 0.03, 0.0};
    b.wi = {0, 10, 3};
    b.wj = {5, 0, -2};
    b.ri = ri;
    b.rj = rj;
    b.mi = 4e-6;
    b.mj = 1e-6;
    b.ti = 300;
    b.tj = 450;
    return b;
}

contact::PairBodies swapped(const contact::PairBodies& b) {
    return {b.xj, b.xi, b.vj, b.vi, b.wj, b.wi, b.rj, b.ri, b.mj, b.mi, b.tj, b.ti};
}

// Newton's third law of a pair law: j's evaluation (i and j swapped) gives
// -F and -Q, and the contact forces and couples keep the angular momentum.
template <class Law>
void expect_third_law(const typename Law::Params& p, typename Law::History hi, const contact::PairBodies& b,
                      real range) {
    typename Law::History hj = hi;
    contact::PairContactResult ri{}, rj{};
    ASSERT_TRUE(contact::evaluate_pair<Law>(p, hi, b, range, 1e-7, ri));
    ASSERT_TRUE(contact::evaluate_pair<Law>(p, hj, swapped(b), range, 1e-7, rj));
    const real scale = norm(ri.force_i);
    ASSERT_GT(scale + std::fabs(ri.heat), 0) << "the state must give a force or a heat flow";
    EXPECT_LE(norm(ri.force_i + rj.force_i), 1e-12 * scale);
    EXPECT_NEAR(ri.heat, -rj.heat, 1e-12 * std::fabs(ri.heat));
    const Vec3 l = cross(b.xi, ri.force_i) + cross(b.xj, -ri.force_i) + ri.torque_i + ri.torque_j;
    EXPECT_LE(norm(l), 1e-12 * scale * 1e-3);
}

// ---------------------------------------------------------------- hertz_mindlin_liquid

TEST(ModelsLiquidBridge, CapillaryAndViscousForcesAtAGap) {
    const auto p = water_bridge();
    // gap s = 5e-5 m, separating at v_n = 0.01 m/s, sliding at v_t = 0.02 m/s along x.
    ContactState c = state_z(-5e-5, 5e-4, {0.02, 0, 0.01});
    PairHistory h;
    h.aux = 1;  // a bridge formed earlier
    const ContactForce f = HertzMindlinLiquid::evaluate(p, c, h, 1e-6);
    // V/(pi R*) = 1e-11 / (pi 5e-4) = 6.3662e-9 m^2; sqrt(s^2 + 6.3662e-9) = 9.41605e-5 m
    // F_cap = 4 pi 5e-4 0.072 (1 - 5e-5 / 9.41605e-5) = 4.52389e-4 * 0.468985 = 2.121669e-4 N
    // F_vn = 6 pi 1e-3 (5e-4)^2 / 5e-5 * 0.01 = 9.424778e-7 N
    // F_vt = 6 pi 1e-3 5e-4 (8/15 ln(10) + 0.9588) 0.02 = 9.42478e-6 * 2.186845 * 0.02 = 4.122106e-7 N
    EXPECT_NEAR(f.force.z, -2.1216685e-4 - 9.4247780e-7, 1e-10);
    EXPECT_NEAR(f.normal_force, f.force.z, 1e-18);
    EXPECT_NEAR(f.force.x, -4.1221064e-7, 1e-13);
    EXPECT_EQ(f.force.y, 0.0);
    EXPECT_EQ(h.aux, 1.0);
}

TEST(ModelsLiquidBridge, TouchingAddsFullCapillaryForceAndMinGapFilmToHertzMindlin) {
    const auto p = water_bridge();
    const ContactState c = state_z(2e-6, 5e-4, {0.003, 0, -0.01});
    PairHistory h, h_dry;
    const ContactForce f = HertzMindlinLiquid::evaluate(p, c, h, 1e-6);
    const ContactForce dry = HertzMindlin::evaluate(p.solid, c, h_dry, 1e-6);
    // s = 0: F_cap = 4 pi R* gamma = 4 pi 5e-4 0.072 = 4.523893e-4 N (attractive)
    // h = min_gap = 1e-6: F_vn = 6 pi 1e-3 (5e-4)^2 / 1e-6 * (-0.01) = -4.712389e-5 N (resists approach)
    // F_vt = 6 pi 1e-3 5e-4 (8/15 ln(500) + 0.9588) 0.003 = 9.424778e-6 * 4.273258 * 0.003 = 1.2082351e-7 N
    EXPECT_EQ(h.aux, 1.0) << "contact forms the bridge";
    EXPECT_NEAR(f.force.z - dry.force.z, -4.5238934e-4 + 4.7123890e-5, 1e-11);
    EXPECT_NEAR(f.force.x - dry.force.x, -1.2082351e-7, 1e-13);
    EXPECT_NEAR(f.normal_force - dry.normal_force, -4.5238934e-4 + 4.7123890e-5, 1e-11);
    EXPECT_EQ(h.tangential, h_dry.tangential) << "the dry part keeps its spring";
}

TEST(ModelsLiquidBridge, FormsOnContactOnlyAndRupturesBeyondLianDistance) {
    const auto p = water_bridge();
    const real s_r = p.rupture_distance;
    PairHistory h;
    // Entering range apart: no bridge, no force.
    ContactForce f = HertzMindlinLiquid::evaluate(p, state_z(-0.5 * s_r, 5e-4), h, 1e-6);
    EXPECT_EQ(norm(f.force), 0.0);
    EXPECT_EQ(h.aux, 0.0);
    // Touch, then separate to 0.99 s_r: the bridge holds,
    // F_cap = 4.52389e-4 (1 - 2.132890e-4 / sqrt(2.132890e-4^2 + 6.3662e-9)) = 4.52389e-4 * 0.0633897 = 2.867682e-5 N.
    HertzMindlinLiquid::evaluate(p, state_z(1e-7, 5e-4), h, 1e-6);
    EXPECT_EQ(h.aux, 1.0);
    f = HertzMindlinLiquid::evaluate(p, state_z(-0.99 * s_r, 5e-4), h, 1e-6);
    const real s = 0.99 * s_r;
    const real expected = 4 * M_PI * 5e-4 * 0.072 * (1 - s / std::sqrt(s * s + 1e-11 / (M_PI * 5e-4)));
    EXPECT_NEAR(expected, 2.867682e-5, 1e-11);
    EXPECT_NEAR(f.force.z, -expected, 1e-12 * expected);
    // Beyond s_r: ruptured, and it does not form again on the way back.
    f = HertzMindlinLiquid::evaluate(p, state_z(-1.01 * s_r, 5e-4), h, 1e-6);
    EXPECT_EQ(norm(f.force), 0.0);
    EXPECT_EQ(h.aux, 0.0);
    f = HertzMindlinLiquid::evaluate(p, state_z(-0.5 * s_r, 5e-4), h, 1e-6);
    EXPECT_EQ(norm(f.force), 0.0);
}

TEST(ModelsLiquidBridge, NewtonsThirdLawAndNothingBeyondRange) {
    auto p = water_bridge();
    p.viscosity = 0.05;
    PairHistory bridge;
    bridge.aux = 1;
    expect_third_law<HertzMindlinLiquid>(p, bridge, skew_pair(4e-5), 1.6e-3 + 3e-4);
    expect_third_law<HertzMindlinLiquid>(p, PairHistory{}, skew_pair(-3e-6), 1.6e-3 + 3e-4);
    // Beyond the contact spheres the driver does not call the model.
    contact::PairContactResult r{};
    PairHistory h = bridge;
    EXPECT_FALSE(contact::evaluate_pair<HertzMindlinLiquid>(p, h, skew_pair(3.1e-4), 1.6e-3 + 3e-4, 1e-7, r));
}

TEST(ModelsLiquidBridge, CatalogueComputesLianRuptureDistance) {
    for (Family family : {Family::ParticleParticle, Family::ParticleWall}) {
        const ModelInfo* m = find_model(family, "hertz_mindlin_liquid");
        ASSERT_NE(m, nullptr);
        EXPECT_TRUE(m->uses_aux);
        EXPECT_EQ(m->role, Role::Contact);
        Material mat;
        mat.youngs_modulus = 1e8;
        mat.poisson_ratio = 0.3;
        const Interaction inter;
        const std::map<std::string, real> values{{"bridge_volume", 8e-12},
                                                 {"surface_tension", 0.05},
                                                 {"contact_angle", 60},
                                                 {"viscosity", 0.01},
                                                 {"min_gap", 2e-6}};
        HertzMindlinLiquid::Params q;
        if (family == Family::ParticleParticle) {
            PairLaw::Params p;
            m->build_pair({mat, mat, inter, values}, p);
            EXPECT_EQ(p.kind, PairLaw::Kind::hertz_mindlin_liquid);
            q = p.hertz_mindlin_liquid;
        } else {
            WallLaw::Params p;
            m->build_wall({mat, mat, inter, values}, p);
            EXPECT_EQ(p.kind, WallLaw::Kind::hertz_mindlin_liquid);
            q = p.hertz_mindlin_liquid;
        }
        // (1 + (pi/3)/2) (8e-12)^(1/3) = 1.523599 * 2e-4 = 3.047198e-4 m; cos 60 deg = 0.5
        EXPECT_NEAR(q.rupture_distance, 3.0471976e-4, 1e-11);
        EXPECT_NEAR(q.cos_contact_angle, 0.5, 1e-15);
        EXPECT_EQ(q.min_gap, 2e-6);
        EXPECT_NEAR(q.solid.e_star, 1e8 / (2 * 0.91), 1e-3);
    }
}

// ---------------------------------------------------------------- lubrication

TEST(ModelsLubrication, SqueezeAndShearForcesMatchJeffreyOnishi) {
    const Lubrication::Params p{0.1, 1e-7, 1e-4};
    ContactState c = state_z(-1e-5, 0);
    c.radius_i = 1e-3;
    c.radius_j = 2e-3;
    c.r_eff = 1e-3 * 2e-3 / 3e-3;
    c.rel_velocity = {0, 0.03, 0.02};
    const ContactForce f = Lubrication::evaluate(p, c, 1e-6);
    // R* = 6.6667e-4 m, L = ln(3e-3 / (2 1e-5)) = ln(150) = 5.010635
    // X = 6 pi [R*^2/h + 1e-3 2e-3 (1e-6 + 14e-6 + 4e-6) / (5 27e-9) L] = 6 pi [0.0444444 + 2.81481e-4 L] = 0.8643435 m
    // Y = 6 pi 4/15 1e-3 2e-3 (2e-6 + 2e-6 + 8e-6) / 27e-9 L = 6 pi 4/15 8.8889e-4 L = 2.238773e-2 m
    // F_n = -0.1 X 0.02 = -1.7286869e-3 N, F_t = -0.1 Y 0.03 = -6.716320e-5 N
    EXPECT_NEAR(f.force.z, -1.72868695e-3, 1e-11);
    EXPECT_NEAR(f.normal_force, f.force.z, 1e-18);
    EXPECT_NEAR(f.force.y, -6.7163200e-5, 1e-12);
    EXPECT_EQ(f.force.x, 0.0);
    EXPECT_EQ(f.heat, 0.0);
}

TEST(ModelsLubrication, NormalForceScalesAsOneOverGapLikeReynolds) {
    // Equal 1 mm spheres, R* = 5e-4 m, eta = 1 Pa s, approach at 1 mm/s.
    const Lubrication::Params p{1.0, 1e-9, 1e-4};
    auto force_at = [&](real h) {
        ContactState c = state_z(-h, 5e-4, {0, 0, -1e-3});
        return Lubrication::evaluate(p, c, 0).force.z;
    };
    const real reynolds = 6 * M_PI * 1.0 * 5e-4 * 5e-4 * 1e-3;  // 4.712389e-6 N m: F h -> 6 pi eta R*^2 |v_n|
    for (real h : {1e-8, 1e-7, 1e-6}) {
        // The log term adds a_i a_j (a^2 + 7a^2 + a^2)/(5 (2a)^3) L = (9/40) a L = 2.25e-4 ln(1e-3/h) m to
        // R*^2/h = 2.5e-7/h: 0.6 % at h = 1e-6, 0.08 % at 1e-7, 0.01 % at 1e-8.
        const real expected = reynolds / h * (1 + 2.25e-4 * std::log(1e-3 / h) * h / 2.5e-7);
        EXPECT_NEAR(force_at(h), expected, 1e-12 * expected) << h;
        EXPECT_NEAR(force_at(h) * h / reynolds, 1.0, 7e-3) << h;
        EXPECT_GT(force_at(h), 0) << "resists the approach";
    }
    // Log-log slope between 1e-8 and 1e-7: -1 within 0.1 %.
    const real slope = std::log(force_at(1e-7) / force_at(1e-8)) / std::log(10.0);
    EXPECT_NEAR(slope, -1.0, 1e-3);
}

TEST(ModelsLubrication, InnerCutoffHoldsTheGapOuterCutoffEndsTheForce) {
    const Lubrication::Params p{0.5, 2e-6, 5e-5};
    auto fz = [&](real overlap) { return Lubrication::evaluate(p, state_z(overlap, 5e-4, {0, 0, 0.01}), 0).force.z; };
    EXPECT_EQ(fz(-1e-6), fz(-2e-6)) << "below min_gap the film stays at min_gap";
    EXPECT_EQ(fz(3e-6), fz(-2e-6)) << "while touching too";
    EXPECT_LT(fz(-4.99e-5), 0) << "resists separation";
    EXPECT_EQ(fz(-5.01e-5), 0.0);
}

TEST(ModelsLubrication, NewtonsThirdLawAndNothingBeyondRange) {
    PairLaw::Params p;
    p.use_lubrication = true;
    p.lubrication = {0.2, 1e-7, 1e-4};
    expect_third_law<PairLaw>(p, PairHistory{}, skew_pair(3e-5), 1.6e-3 + 2e-4);
    contact::PairContactResult r{};
    PairHistory h;
    ASSERT_TRUE(contact::evaluate_pair<PairLaw>(p, h, skew_pair(1.5e-4), 1.6e-3 + 2e-4, 1e-7, r));
    EXPECT_EQ(norm(r.force_i), 0.0) << "beyond max_gap, within contact range";
    EXPECT_FALSE(contact::evaluate_pair<PairLaw>(p, h, skew_pair(2.1e-4), 1.6e-3 + 2e-4, 1e-7, r));
}

// ---------------------------------------------------------------- sintering

TEST(ModelsSintering, DrivingForceAndNeckViscosity) {
    const Sintering::Params p{1.0, 1e-17, 0.01};
    const ContactState c = state_z(1e-6, 5e-5, {0.02, 0, -0.01});
    PairHistory h;
    const ContactForce f = Sintering::evaluate(p, c, h, 1e-9);
    // a^2 = 4 5e-5 1e-6 = 2e-10 m^2; F_s = 9/4 pi 5e-5 1 = 3.5342917e-4 N
    // c_n = pi (2e-10)^2 / (8e-17) = 1.5707963e-3 N s/m; F_vn = -c_n (-0.01) = +1.5707963e-5 N
    // c_t = 0.01 pi 2e-10 (1e-4)^2 / 8e-17 = 7.853982e-4 N s/m; F_t = -c_t 0.02 = -1.5707963e-5 N
    EXPECT_NEAR(f.force.z, -3.377212103e-4, 1e-13);  // -3.5342917353e-4 + 1.5707963268e-5
    EXPECT_NEAR(f.normal_force, f.force.z, 1e-18);
    EXPECT_NEAR(f.force.x, -1.57079633e-5, 1e-13);
    EXPECT_EQ(Sintering::evaluate(p, state_z(0, 5e-5, {0, 0, -1}), h, 1e-9).force, Vec3{});
    EXPECT_EQ(Sintering::evaluate(p, state_z(-1e-9, 5e-5), h, 1e-9).force, Vec3{});
}

TEST(ModelsSintering, NewtonsThirdLaw) {
    const Sintering::Params p{0.8, 1e-19, 0.05};
    expect_third_law<Sintering>(p, PairHistory{}, skew_pair(-2e-6), 1.6e-3);
}

TEST(ModelsSinteringTemperature, ArrheniusDiffusionAtMeanTemperature) {
    SinteringTemperature::Params p;
    p.solid = make_hertz_mindlin_params(1e9, 0.3, 1e9, 0.3, 0.5, 0.5, 0.0);
    p.surface_energy = 1.0;
    p.grain_boundary_diffusion = 1.3e-8;
    p.atomic_volume = 8.47e-30;
    p.activation_energy = 475000;
    p.min_temperature = 1000;
    p.max_overlap_ratio = 0.2;
    p.viscous_parameter = 0.01;
    // Delta(1300 K) = 8.47e-30 1.3e-8 exp(-475000 / (8.314462618 1300)) / (1.380649e-23 1300)
    //               = 1.1011e-37 * exp(-43.9463) / 1.794844e-20 = 5.040097e-37 m^5/(N s)
    EXPECT_NEAR(SinteringTemperature::diffusion(p, 1300) / 5.040097e-37, 1.0, 1e-6);
    ContactState c = state_z(1e-6, 5e-5, {0.02, 0, -0.01});
    c.temperature_i = 1200;
    c.temperature_j = 1400;  // mean 1300 K
    PairHistory h;
    const ContactForce hot = SinteringTemperature::evaluate(p, c, h, 1e-9);
    const ContactForce ref = Sintering::neck_force(1.0, 5.040097e-37, 0.01, c);
    EXPECT_NEAR(hot.force.z / ref.force.z, 1.0, 1e-6);
    EXPECT_NEAR(hot.force.x / ref.force.x, 1.0, 1e-6);
    EXPECT_EQ(h.aux, 1e-6) << "remembers the sintered overlap";
}

TEST(ModelsSinteringTemperature, FrozenNeckIsHertzMindlinFromTheSinteredOverlap) {
    SinteringTemperature::Params p;
    p.solid = make_hertz_mindlin_params(1e9, 0.3, 1e9, 0.3, 0.5, 0.5, 0.0);
    p.surface_energy = 1.0;
    p.grain_boundary_diffusion = 1.3e-8;
    p.atomic_volume = 8.47e-30;
    p.activation_energy = 475000;
    p.min_temperature = 1000;
    p.max_overlap_ratio = 0.2;
    ContactState c = state_z(1.5e-6, 5e-5, {0, 0, -0.01});
    c.temperature_i = c.temperature_j = 900;  // cold
    PairHistory h;
    h.aux = 1e-6;  // sintered to 1 um earlier
    const ContactForce f = SinteringTemperature::evaluate(p, c, h, 1e-9);
    ContactState shifted = c;
    shifted.overlap = c.overlap - 1e-6;  // 0.5 um beyond the sintered state
    PairHistory hh;
    const ContactForce ref = HertzMindlin::evaluate(p.solid, shifted, hh, 1e-9);
    EXPECT_GT(ref.force.z, 0);
    EXPECT_EQ(f.force, ref.force);
    EXPECT_EQ(h.aux, 1e-6);
    // Resting at the sintered overlap: no force (no spring-back on cooling).
    ContactState rest = c;
    rest.overlap = 1e-6;
    rest.rel_velocity = {};
    EXPECT_EQ(SinteringTemperature::evaluate(p, rest, h, 1e-9).force, Vec3{});
    // Hot but past max_overlap_ratio 2 R* = 0.2 1e-4 = 2e-5 m: frozen as well.
    ContactState deep = c;
    deep.overlap = 2.1e-5;
    deep.temperature_i = deep.temperature_j = 1500;
    const ContactForce fd = SinteringTemperature::evaluate(p, deep, h, 1e-9);
    EXPECT_GT(fd.force.z, 0) << "elastic, not sintering";
    EXPECT_EQ(h.aux, 1e-6);
    // Apart: the neck is gone.
    EXPECT_EQ(SinteringTemperature::evaluate(p, state_z(-1e-9, 5e-5), h, 1e-9).force, Vec3{});
    EXPECT_EQ(h.aux, 0.0);
}

TEST(ModelsSinteringTemperature, NewtonsThirdLaw) {
    PairLaw::Params p;
    p.kind = PairLaw::Kind::sintering_temperature;
    p.sintering_temperature.solid = make_hertz_mindlin_params(1e9, 0.3, 1e9, 0.3, 0.5, 0.5, 0.0);
    p.sintering_temperature.surface_energy = 1.0;
    p.sintering_temperature.grain_boundary_diffusion = 1e10;
    p.sintering_temperature.atomic_volume = 8.47e-30;
    p.sintering_temperature.activation_energy = 1e5;
    p.sintering_temperature.min_temperature = 100;
    p.sintering_temperature.max_overlap_ratio = 0.2;
    p.sintering_temperature.viscous_parameter = 0.1;
    expect_third_law<PairLaw>(p, PairHistory{}, skew_pair(-2e-6), 1.6e-3);
}

// ---------------------------------------------------------------- heat_conduction

TEST(ModelsHeatConduction, HeatThroughTheHertzContactArea) {
    const ModelInfo* m = find_model(Family::ParticleParticle, "heat_conduction");
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->exchanges_heat);
    EXPECT_TRUE(m->uses_temperature);
    EXPECT_EQ(m->role, Role::Additive);
    Material a, b;
    a.properties["thermal_conductivity"] = 50;
    b.properties["thermal_conductivity"] = 20;
    PairLaw::Params p;
    m->build_pair({a, b, Interaction{}, {{"scaling_factor", 1.0}}}, p);
    ASSERT_TRUE(p.use_heat_conduction);
    EXPECT_NEAR(p.heat_conduction.conductivity, 2 * 50 * 20 / 70.0, 1e-12);  // harmonic mean 28.571429
    ContactState c = state_z(1e-6, 5e-4);
    c.temperature_i = 300;
    c.temperature_j = 400;
    // a = sqrt(5e-4 1e-6) = 2.2360680e-5 m; Q = 2 28.571429 2.2360680e-5 100 = 0.12777531 W into i
    const ContactForce f = HeatConduction::evaluate(p.heat_conduction, c, 1e-6);
    EXPECT_NEAR(f.heat, 0.12777531, 1e-8);
    EXPECT_EQ(f.force, Vec3{});
    c.overlap = 0;
    EXPECT_EQ(HeatConduction::evaluate(p.heat_conduction, c, 1e-6).heat, 0.0);
    c.overlap = -1e-7;
    EXPECT_EQ(HeatConduction::evaluate(p.heat_conduction, c, 1e-6).heat, 0.0);
}

TEST(ModelsHeatConduction, HeatFlowIsAntisymmetric) {
    PairLaw::Params p;
    p.use_heat_conduction = true;
    p.heat_conduction.conductivity = 30;
    expect_third_law<PairLaw>(p, PairHistory{}, skew_pair(-1e-6), 1.6e-3);
}

// ---------------------------------------------------------------- heat_transfer (wall)

TEST(ModelsHeatTransfer, HeatFromTheWallThroughTheContactArea) {
    const ModelInfo* m = find_model(Family::ParticleWall, "heat_transfer");
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->exchanges_heat);
    WallLaw::Params p;
    const Material mat;
    m->build_wall({mat,
                   mat,
                   Interaction{},
                   {{"wall_temperature", 500}, {"heat_transfer_coefficient", 1e4}, {"resistivity_factor", 0.5}}},
                  p);
    ASSERT_TRUE(p.use_heat_transfer);
    ContactState c = state_z(1e-6, 1e-3);
    c.radius_j = 0;
    c.temperature_i = 300;
    // Q = 0.5 1e4 pi 1e-3 1e-6 (500 - 300) = 3.1415927e-3 W into the particle
    EXPECT_NEAR(HeatTransfer::evaluate(p.heat_transfer, c, 1e-6).heat, 3.1415927e-3, 1e-10);
    c.overlap = -1e-7;
    EXPECT_EQ(HeatTransfer::evaluate(p.heat_transfer, c, 1e-6).heat, 0.0);
}

// ---------------------------------------------------------------- run flags

TEST(ModelsLiquidSinteringHeat, LawTablesCarryTemperaturesHeatAndAux) {
    Scene s;
    Material m;
    m.name = "m";
    m.density = 2500;
    m.youngs_modulus = 1e8;
    m.poisson_ratio = 0.3;
    m.properties = {{"thermal_conductivity", 1.0}, {"heat_capacity", 800.0}, {"surface_energy", 1.0}};
    s.materials = {m};
    s.particle_particle = {{"hertz_mindlin_liquid", {}}, {"lubrication", {}}, {"heat_conduction", {}}};
    s.particle_wall = {{"hertz_mindlin", {}}, {"heat_transfer", {}}};
    sim::LawTables t = sim::make_law_tables(s);
    EXPECT_TRUE(t.temperatures);
    EXPECT_TRUE(t.heat);
    EXPECT_TRUE(t.aux);
    EXPECT_EQ(t.pair[0].kind, PairLaw::Kind::hertz_mindlin_liquid);
    EXPECT_TRUE(t.pair[0].use_lubrication);
    EXPECT_TRUE(t.pair[0].use_heat_conduction);
    EXPECT_TRUE(t.wall[0].use_heat_transfer);
    EXPECT_EQ(t.wall[0].heat_transfer.wall_temperature, 293.15);  // default
    s.particle_particle = {{"sintering_temperature", {}}};
    s.particle_wall = {{"hertz_mindlin", {}}};
    t = sim::make_law_tables(s);
    EXPECT_TRUE(t.temperatures);
    EXPECT_FALSE(t.heat);
    EXPECT_TRUE(t.aux);
    s.particle_particle = {{"lubrication", {{"min_gap", 1e-4}, {"max_gap", 1e-5}}}, {"hertz_mindlin", {}}};
    EXPECT_THROW(sim::make_law_tables(s), std::exception);
}

// The scene syntax of docs/models.md: defaults applied, properties checked.
TEST(ModelsLiquidSinteringHeat, SceneFileNamesTheModels) {
    const std::string head =
        "simulation: {time_step: 1.0e-6, end_time: 0.01, save_interval: 1.0e-3}\n"
        "materials:\n"
        "  - name: glass\n"
        "    density: 2500\n"
        "    youngs_modulus: 5.0e7\n"
        "    poisson_ratio: 0.3\n";
    const std::string props = "    properties: {thermal_conductivity: 1.0, heat_capacity: 800}\n";
    const std::string models =
        "models:\n"
        "  particle_particle:\n"
        "    - {name: hertz_mindlin_liquid, parameters: {bridge_volume: 2.0e-12, contact_angle: 10}}\n"
        "    - heat_conduction\n"
        "  particle_wall:\n"
        "    - hertz_mindlin_liquid\n"
        "    - {name: heat_transfer, parameters: {wall_temperature: 350, heat_transfer_coefficient: 1.0e4}}\n"
        "particles:\n"
        "  - list: {material: glass, radius: 1.0e-3, contact_radius: 1.1e-3, items: [{position: [0, 0, 0.01]}]}\n";
    const Scene s = io::parse_scene(head + props + models, "wet.yaml", ".");
    ASSERT_EQ(s.particle_particle.size(), 2u);
    EXPECT_EQ(s.particle_particle[0].parameters.at("bridge_volume"), 2e-12);
    EXPECT_EQ(s.particle_particle[0].parameters.at("min_gap"), 1e-6);  // default
    EXPECT_EQ(s.particle_wall[1].parameters.at("resistivity_factor"), 0.2);
    EXPECT_THROW(io::parse_scene(head + models, "wet.yaml", "."), InputError) << "no thermal_conductivity";
}

}  // namespace
