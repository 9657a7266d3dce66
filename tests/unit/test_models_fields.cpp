// External-field models at chosen states against hand computation: the
// shared sphere drag, viscous_drag, centrifugal_casting, heat_exchange and
// langevin, their catalogue builders, and the counter-based random stream
// (Philox known answers, moments and correlations of many draws).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/models/ef/counter_rng.hpp"
#include "kiesel/models/ef/sphere_drag.hpp"
#include "kiesel/models/field_law.hpp"
#include "kiesel/sim/simulator.hpp"

using namespace kiesel;
using namespace kiesel::catalog;
using namespace kiesel::models;

namespace {

// Builds FieldLaw::Params through the catalogue, as a scene would.
FieldLaw::Params build(const std::string& name, std::map<std::string, real> values, std::uint64_t seed = 0,
                       const Vec3& gravity = {0, 0, -9.81}) {
    const ModelInfo* info = find_model(Family::ExternalField, name);
    if (!info) throw std::logic_error("no field model " + name);
    std::map<std::string, real> all;
    for (const auto& p : info->parameters) all[p.name] = p.default_value;
    for (const auto& [k, v] : values) all[k] = v;
    FieldLaw::Params p;
    info->build_field(FieldInputs{all, seed, gravity}, p);
    p.any = true;
    return p;
}

FieldState particle(real radius, real mass, const Vec3& x = {}, const Vec3& v = {}) {
    FieldState s;
    s.radius = radius;
    s.mass = mass;
    s.position = x;
    s.velocity = v;
    return s;
}

// ---- counter-based random numbers -----------------------------------------

TEST(ModelsCounterRng, PhiloxKnownAnswers) {
    // Random123 tests/kat_vectors, "philox4x32 10" lines: counter[4] key[2] -> output[4].
    struct Kat {
        rng::Words4 ctr;
        std::uint32_t k0, k1;
        rng::Words4 out;
    } const kats[] = {
        {{{0, 0, 0, 0}}, 0, 0, {{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}}},
        {{{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}},
         0xffffffff,
         0xffffffff,
         {{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}}},
        {{{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}},
         0xa4093822,
         0x299f31d0,
         {{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}}},
    };
    for (const Kat& k : kats) {
        const rng::Words4 r = rng::philox4x32_10(k.ctr, k.k0, k.k1);
        for (int i = 0; i < 4; ++i) EXPECT_EQ(r.w[i], k.out.w[i]) << "word " << i;
    }
}

TEST(ModelsCounterRng, UniformsStayInsideTheOpenInterval) {
    EXPECT_EQ(rng::uniform_open(0, 0), 0x1.0p-53);                        // (0 + 1/2) 2^-52
    EXPECT_EQ(rng::uniform_open(0xffffffff, 0xffffffff), 1 - 0x1.0p-53);  // (2^52 - 1/2) 2^-52 < 1
    EXPECT_EQ(rng::uniform_open(0x80000000, 0), 0.5 + 0x1.0p-53);         // (2^51 + 1/2) 2^-52
    EXPECT_LT(rng::uniform_open(0xffffffff, 0xffffffff), 1.0);
    // Box-Muller at u1 = exp(-1/2) (radius 1), u2 = 1/4 (angle pi/2): (0, 1).
    const rng::NormalPair z = rng::box_muller(std::exp(-0.5), 0.25);
    EXPECT_NEAR(z.z0, 0.0, 1e-15);
    EXPECT_NEAR(z.z1, 1.0, 1e-15);
}

TEST(ModelsCounterRng, PureFunctionOfItsCounter) {
    const auto a = rng::counter_normals(42, 7, 1000, 1, 0);
    const auto b = rng::counter_normals(42, 7, 1000, 1, 0);
    EXPECT_EQ(a.z0, b.z0);
    EXPECT_EQ(a.z1, b.z1);
    // Every word of the counter and the key matters.
    const rng::NormalPair others[] = {rng::counter_normals(43, 7, 1000, 1, 0),
                                      rng::counter_normals(42, 8, 1000, 1, 0),
                                      rng::counter_normals(42, 7, 1001, 1, 0),
                                      rng::counter_normals(42, 7, 1000 + (1ull << 32), 1, 0),
                                      rng::counter_normals(42, 7, 1000, 2, 0),
                                      rng::counter_normals(42, 7, 1000, 1, 1),
                                      rng::counter_normals(42ull | (1ull << 40), 7, 1000, 1, 0)};
    for (const auto& o : others) EXPECT_NE(o.z0, a.z0);
}

TEST(ModelsCounterRng, NormalMomentsAndCorrelations) {
    // 2 x 200000 draws over particle ids and steps, as the langevin field
    // draws them. Tolerances: 5 standard errors of each estimate.
    const int ids = 400, steps = 500;
    const double n = 2.0 * ids * steps;
    double s1 = 0, s2 = 0, s4 = 0, tail = 0, pair = 0, lag_step = 0, lag_id = 0;
    for (int id = 0; id < ids; ++id)
        for (int k = 0; k < steps; ++k) {
            const auto z = rng::counter_normals(12345, id, k, 1, 0);
            const auto next_step = rng::counter_normals(12345, id, k + 1, 1, 0);
            const auto next_id = rng::counter_normals(12345, id + 1, k, 1, 0);
            for (real v : {z.z0, z.z1}) {
                s1 += v;
                s2 += v * v;
                s4 += v * v * v * v;
                tail += std::fabs(v) > 2;
            }
            pair += z.z0 * z.z1;
            lag_step += z.z0 * next_step.z0;
            lag_id += z.z1 * next_id.z1;
        }
    const double mean = s1 / n, var = s2 / n - mean * mean, kurt = s4 / n;
    EXPECT_NEAR(mean, 0.0, 5 / std::sqrt(n));                              // 0.0079
    EXPECT_NEAR(var, 1.0, 5 * std::sqrt(2 / n));                           // 0.011
    EXPECT_NEAR(kurt, 3.0, 5 * std::sqrt(96 / n));                         // var(z^4) = 105 - 9 = 96: 0.077
    EXPECT_NEAR(tail / n, 0.0455003, 5 * std::sqrt(0.0455 * 0.9545 / n));  // P(|z| > 2)
    EXPECT_NEAR(pair / (n / 2), 0.0, 5 / std::sqrt(n / 2));                // the two of one draw
    EXPECT_NEAR(lag_step / (n / 2), 0.0, 5 / std::sqrt(n / 2));            // consecutive steps
    EXPECT_NEAR(lag_id / (n / 2), 0.0, 5 / std::sqrt(n / 2));              // neighbouring particles
}

// ---- shared sphere drag -----------------------------------------------------

TEST(ModelsSphereDrag, CorrectionIsSchillerNaumannThenNewton) {
    EXPECT_EQ(drag::correction(0), 1.0);                           // Stokes
    EXPECT_NEAR(drag::correction(1), 1.15, 1e-15);                 // 1 + 0.15 * 1
    EXPECT_NEAR(drag::correction(100), 4.548879546228639, 1e-12);  // 1 + 0.15 * 100^0.687 = 1 + 0.15 * 23.659
    // Newton's C_d = 0.44: f = 0.44 Re / 24 beyond the crossing at Re = 988.95.
    EXPECT_NEAR(drag::correction(990), 0.44 * 990 / 24, 1e-12);  // 18.15 (Schiller-Naumann: 18.143)
    EXPECT_NEAR(drag::correction(1e4), 183.33333333333334, 1e-10);
    EXPECT_NEAR(drag::correction(988.9), 1 + 0.15 * std::pow(988.9, 0.687), 1e-12);
}

TEST(ModelsSphereDrag, CapStopsTheRelativeMotionInOneStep) {
    // k = 6 pi mu R = 6 pi 1e-3 1e-3 = 1.885e-5 N s/m; m = 1e-9 kg: m/k = 5.3e-5 s.
    const Vec3 u{0.1, -0.2, 0.05};
    const Vec3 f_small = drag::force(u, 1e-3, 1e-9, 1000, 1e-3, true, 1e-6);
    EXPECT_NEAR(f_small.x, 6 * M_PI * 1e-3 * 1e-3 * 0.1, 1e-20);
    const real dt = 1e-3;  // 19 m/k: capped at m/dt
    const Vec3 f = drag::force(u, 1e-3, 1e-9, 1000, 1e-3, true, dt);
    const Vec3 v_after = -u + f * (dt / 1e-9);  // particle velocity -u in a resting fluid
    EXPECT_NEAR(norm(v_after), 0.0, 1e-15);
    const Vec3 m = drag::torque({0, 0, 100}, 1e-3, 1e-9, 1e-3, dt);
    EXPECT_NEAR(m.z, -0.4 * 1e-9 * 1e-6 * 100 / dt, 1e-25);  // -I w / dt
}

// ---- viscous_drag -------------------------------------------------------------

TEST(ModelsViscousDrag, ForceAtReynolds67) {
    // Air (rho 1.2, mu 1.8e-5), R = 1 mm, v = (0.3, 0, -0.4), |v| = 0.5 m/s:
    // Re = 2 1e-3 1.2 0.5 / 1.8e-5 = 66.67, f = 1 + 0.15 Re^0.687 = 3.68607,
    // k = 6 pi 1.8e-5 1e-3 f = 1.25065e-6 N s/m, F = -k v.
    const auto p =
        build("viscous_drag", {{"medium_density", 1.2}, {"medium_viscosity", 1.8e-5}, {"include_buoyancy", 0}});
    const FieldState s = particle(1e-3, 1e-5, {}, {0.3, 0, -0.4});
    const FieldResult r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.x, -3.751957461300993e-07, 1e-18);
    EXPECT_EQ(r.force.y, 0.0);
    EXPECT_NEAR(r.force.z, 5.002609948401323e-07, 1e-18);
    // The same as 1/2 rho C_d pi R^2 |v| v with C_d = 24/Re f = 1.32698.
    const real cd = 24 / 66.66666666666666 * 3.686065285410936;
    EXPECT_NEAR(r.force.x, -0.5 * 1.2 * cd * M_PI * 1e-6 * 0.5 * 0.3, 1e-18);
    EXPECT_EQ(r.heat, 0.0);
}

TEST(ModelsViscousDrag, StokesOnlyRotationAndBuoyancy) {
    // Water (1000, 1e-3), R = 0.1 mm: k = 6 pi 1e-3 1e-4 = 1.88496e-6 N s/m;
    // rotational 8 pi 1e-3 1e-12 = 2.51327e-14 N m s.
    const auto p = build("viscous_drag", {{"medium_density", 1000}, {"medium_viscosity", 1e-3}, {"stokes_only", 1}});
    FieldState s = particle(1e-4, 1e-8, {}, {0, 0, -2});  // Re = 400: Stokes anyway
    s.angular_velocity = {10, 0, 0};
    const FieldResult r = FieldLaw::evaluate(p, s, 1e-7);
    // Buoyancy rho V g = 1000 4/3 pi 1e-12 9.81 = 4.10920e-8 N upwards.
    const real buoyancy = 1000 * 4.0 / 3.0 * M_PI * 1e-12 * 9.81;
    EXPECT_NEAR(r.force.z, 6 * M_PI * 1e-3 * 1e-4 * 2 + buoyancy, 1e-20);
    EXPECT_NEAR(r.torque.x, -8 * M_PI * 1e-3 * 1e-12 * 10, 1e-25);
    // At rest: buoyancy only. Rotational drag and buoyancy off: nothing.
    const auto q = build("viscous_drag", {{"rotational_drag", 0}, {"include_buoyancy", 0}});
    FieldState rest = particle(1e-4, 1e-8);
    rest.angular_velocity = {10, 0, 0};
    EXPECT_NEAR(FieldLaw::evaluate(p, rest, 1e-7).force.z, buoyancy, 1e-22);
    EXPECT_EQ(FieldLaw::evaluate(q, rest, 1e-7).torque, Vec3{});
    EXPECT_EQ(FieldLaw::evaluate(q, rest, 1e-7).force, Vec3{});
    // The buoyancy follows the scene's gravity: g = (3, 0, 4) m/s^2.
    const auto tilted = build("viscous_drag", {{"medium_density", 1000}}, 0, {3, 0, 4});
    const FieldResult b = FieldLaw::evaluate(tilted, rest, 1e-7);
    EXPECT_NEAR(b.force.x, -1000 * 4.0 / 3.0 * M_PI * 1e-12 * 3, 1e-22);
    EXPECT_NEAR(b.force.z, -1000 * 4.0 / 3.0 * M_PI * 1e-12 * 4, 1e-22);
}

TEST(ModelsViscousDrag, BuilderChecksSwitchesAndDuplicates) {
    EXPECT_THROW(build("viscous_drag", {{"stokes_only", 0.5}}), std::invalid_argument);
    FieldLaw::Params p = build("viscous_drag", {});
    const ModelInfo* info = find_model(Family::ExternalField, "viscous_drag");
    std::map<std::string, real> all;
    for (const auto& par : info->parameters) all[par.name] = par.default_value;
    EXPECT_THROW(info->build_field(FieldInputs{all, 0, {}}, p), std::invalid_argument);
}

// ---- centrifugal_casting --------------------------------------------------------

TEST(ModelsCentrifugalCasting, LabFrameForces) {
    // Axis y through (0, 0, 0.2), omega = 10 rad/s; liquid 1000 kg/m^3,
    // 1e-3 Pa s; R = 0.1 mm, m = 1e-8 kg, at x = (0.1, 0.5, 0.2):
    // r_perp = (0.1, 0, 0); liquid velocity Omega x r = (0, 10, 0) x (0.1, 0, 0) = (0, 0, -1).
    const auto p = build("centrifugal_casting", {{"axis_point_z", 0.2},
                                                 {"angular_velocity", 10},
                                                 {"liquid_density", 1000},
                                                 {"liquid_viscosity", 1e-3},
                                                 {"stokes_only", 1}});
    const real displaced = 1000 * 4.0 / 3.0 * M_PI * 1e-12;  // 4.18879e-9 kg
    const real k = 6 * M_PI * 1e-3 * 1e-4;                   // 1.88496e-6 N s/m
    // Co-rotating with the liquid: the inward pressure gradient
    // -rho_f V omega^2 r_perp = -4.18879e-9 100 0.1 = -4.18879e-8 N along x,
    // and a drag of the velocity v(t - dt/2) against the liquid where the
    // particle was then, r_perp - v dt/2 = (0.1, 0, 5e-7) with dt = 1e-6:
    // liquid velocity (0, 10, 0) x (0.1, 0, 5e-7) = (5e-6, 0, -1), relative (5e-6, 0, 0).
    FieldState s = particle(1e-4, 1e-8, {0.1, 0.5, 0.2}, {0, 0, -1});
    FieldResult r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.x, -displaced * 100 * 0.1 + k * 5e-6, 1e-22);
    EXPECT_NEAR(r.force.z, 0.0, 1e-22);
    // At rest in the lab: drag k (0, 0, -1) towards the liquid's motion; the
    // rotational drag spins the particle up towards Omega.
    s.velocity = {};
    r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.x, -displaced * 100 * 0.1, 1e-22);
    r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.z, -k, 1e-20);
    EXPECT_NEAR(r.torque.y, 8 * M_PI * 1e-3 * 1e-12 * 10, 1e-25);
    // On the axis: nothing at rest.
    s.position = {0, 3, 0.2};
    s.angular_velocity = {0, 10, 0};
    r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_EQ(r.force, Vec3{});
    EXPECT_EQ(r.torque, Vec3{});
}

TEST(ModelsCentrifugalCasting, RotatingFrameForces) {
    // As above in the co-rotating frame: the liquid is at rest.
    const auto p = build("centrifugal_casting", {{"axis_point_z", 0.2},
                                                 {"angular_velocity", 10},
                                                 {"liquid_density", 1000},
                                                 {"liquid_viscosity", 1e-3},
                                                 {"stokes_only", 1},
                                                 {"rotating_frame", 1}});
    const real m = 1e-8, displaced = 1000 * 4.0 / 3.0 * M_PI * 1e-12, k = 6 * M_PI * 1e-3 * 1e-4;
    FieldState s = particle(1e-4, m, {0.1, 0.5, 0.2});
    FieldResult r = FieldLaw::evaluate(p, s, 1e-6);
    // (m - rho_f V) omega^2 r_perp = (1e-8 - 4.18879e-9) 100 0.1 = 5.81121e-8 N outwards.
    EXPECT_NEAR(r.force.x, (m - displaced) * 100 * 0.1, 1e-22);
    // Moving with v = (0, 0, 1): Coriolis -2 m Omega x v = -2e-8 (10, 0, 0) and drag -k v.
    s.velocity = {0, 0, 1};
    r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.x, (m - displaced) * 100 * 0.1 - 2 * m * 10, 1e-20);
    EXPECT_NEAR(r.force.z, -k, 1e-20);
    // Spinning with w = (0, 0, 5): drag -8 pi mu R^3 w and Euler's -I Omega x w = -I (50, 0, 0).
    s.angular_velocity = {0, 0, 5};
    r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.torque.z, -8 * M_PI * 1e-3 * 1e-12 * 5, 1e-25);
    EXPECT_NEAR(r.torque.x, -0.4 * m * 1e-8 * 50, 1e-25);
}

TEST(ModelsCentrifugalCasting, TiltedAxisIsNormalisedAndZeroAxisRejected) {
    // Axis (1, 1, 0)/sqrt 2 through the origin, omega = 2: the point (1, 0, 0)
    // lies r_perp = (1/2, -1/2, 0) from it; pressure force -rho_f V 4 r_perp.
    const auto p = build("centrifugal_casting",
                         {{"axis_x", 1}, {"axis_y", 1}, {"axis_z", 0}, {"angular_velocity", 2}, {"stokes_only", 1}});
    EXPECT_NEAR(p.centrifugal_casting.axis.x, std::sqrt(0.5), 1e-15);
    // Liquid velocity Omega x r_perp = sqrt2 (1, 1, 0) x (1/2, -1/2, 0) = (0, 0, -sqrt 2); a particle
    // moving with it was at r_perp + (0, 0, sqrt2 dt/2) half a step earlier, where the liquid moved
    // faster by sqrt2 (1, 1, 0) x (0, 0, sqrt2 5e-7) = (1e-6, -1e-6, 0): drag k times that, with the
    // default viscosity 1.8e-3: k = 6 pi 1.8e-3 1e-4 = 3.39292e-6 N s/m.
    const FieldState s = particle(1e-4, 1e-8, {1, 0, 0}, {0, 0, -std::sqrt(2.0)});
    const FieldResult r = FieldLaw::evaluate(p, s, 1e-6);
    const real displaced = 1000 * 4.0 / 3.0 * M_PI * 1e-12, k = 6 * M_PI * 1.8e-3 * 1e-4;
    EXPECT_NEAR(r.force.x, -displaced * 4 * 0.5 + k * 1e-6, 1e-20);
    EXPECT_NEAR(r.force.y, displaced * 4 * 0.5 - k * 1e-6, 1e-20);
    EXPECT_NEAR(r.force.z, 0.0, 1e-18);
    EXPECT_THROW(build("centrifugal_casting", {{"axis_x", 0}, {"axis_y", 0}, {"axis_z", 0}}), std::invalid_argument);
}

// ---- heat_exchange ----------------------------------------------------------------

TEST(ModelsHeatExchange, EnvironmentRamp) {
    HeatExchange::Params p;
    p.t_start_env = 300;
    p.t_end_env = 900;
    p.time_start = 1;
    p.time_end = 3;
    EXPECT_EQ(HeatExchange::environment(p, 0.0), 300.0);
    EXPECT_EQ(HeatExchange::environment(p, 1.0), 300.0);
    EXPECT_EQ(HeatExchange::environment(p, 1.5), 450.0);  // 300 + 0.25 600
    EXPECT_EQ(HeatExchange::environment(p, 3.0), 900.0);
    EXPECT_EQ(HeatExchange::environment(p, 10.0), 900.0);
    p.time_end = 1;  // a step at t = 1
    EXPECT_EQ(HeatExchange::environment(p, 0.999), 300.0);
    EXPECT_EQ(HeatExchange::environment(p, 1.0), 900.0);
    EXPECT_THROW(build("heat_exchange", {{"time_start", 2}, {"time_end", 1}}), std::invalid_argument);
}

TEST(ModelsHeatExchange, ConvectionAndRadiation) {
    // R = 1 mm: A = 4 pi 1e-6 = 1.25664e-5 m^2; T = 400 K in 300 K.
    FieldState s = particle(1e-3, 1e-5);
    s.temperature = 400;
    s.time = 5;
    // h = 10: Q = 10 A (300 - 400) = -1.25664e-2 W.
    auto p = build(
        "heat_exchange",
        {{"heat_transfer_coefficient", 10}, {"emissivity", 0}, {"temperature_start", 300}, {"temperature_end", 300}});
    EXPECT_NEAR(FieldLaw::evaluate(p, s, 1e-6).heat, -0.012566370614359173, 1e-17);
    // eps = 0.5, h = 0: Q = 0.5 sigma A (300^4 - 400^4) = 0.5 5.670374419e-8 1.25664e-5 (-1.75e10) = -6.23490e-3 W.
    p = build(
        "heat_exchange",
        {{"heat_transfer_coefficient", 0}, {"emissivity", 0.5}, {"temperature_start", 300}, {"temperature_end", 300}});
    EXPECT_NEAR(FieldLaw::evaluate(p, s, 1e-6).heat, -0.006234902316241862, 1e-17);
    // In equilibrium with the environment: nothing; and no force.
    s.temperature = 300;
    EXPECT_EQ(FieldLaw::evaluate(p, s, 1e-6).heat, 0.0);
    EXPECT_EQ(FieldLaw::evaluate(p, s, 1e-6).force, Vec3{});
    // During a ramp the environment of the time counts: 300 -> 500 K over [0, 10] s, at t = 5: 400 K.
    p = build("heat_exchange", {{"heat_transfer_coefficient", 10},
                                {"emissivity", 0},
                                {"temperature_start", 300},
                                {"temperature_end", 500},
                                {"time_end", 10}});
    s.temperature = 400;
    EXPECT_EQ(FieldLaw::evaluate(p, s, 1e-6).heat, 0.0);
    const ModelInfo* info = find_model(Family::ExternalField, "heat_exchange");
    EXPECT_TRUE(info->exchanges_heat);
    EXPECT_TRUE(info->uses_temperature);
}

// ---- langevin ---------------------------------------------------------------------

TEST(ModelsLangevin, DampingAndNoiseFromTheCounterStream) {
    // Water at 300 K, R = 1 um, m = 4.18879e-15 kg (1000 kg/m^3), dt = 1e-7 s:
    // gamma = 6 pi 1e-3 1e-6 = 1.88496e-8 kg/s, gamma dt/(2m) = 0.225,
    // noise amplitude sqrt(2 gamma k_B T/dt) = sqrt(2 1.88496e-8 1.380649e-23 300 / 1e-7)
    //   = sqrt(1.56147e-21) = 3.95155e-11 N.
    const auto p = build("langevin", {{"liquid_viscosity", 1e-3}, {"temperature", 300}}, 99);
    const real m = 1000 * 4.0 / 3.0 * M_PI * 1e-18, dt = 1e-7;
    FieldState s = particle(1e-6, m);
    s.id = 17;
    s.step = 123456;
    const real gamma = 6 * M_PI * 1e-3 * 1e-6;
    const real scale = 1 / (1 + gamma * dt / (2 * m));
    const real amp = std::sqrt(2 * gamma * 1.380649e-23 * 300 / dt);
    EXPECT_NEAR(scale, 1 / 1.2250, 2e-4);
    EXPECT_NEAR(amp, 3.95155e-11, 1e-16);
    const auto a = rng::counter_normals(99, 17, 123456, rng::kStreamLangevinForce, 0);
    const auto b = rng::counter_normals(99, 17, 123456, rng::kStreamLangevinForce, 1);
    const FieldResult at_rest = FieldLaw::evaluate(p, s, dt);
    EXPECT_NEAR(at_rest.force.x, scale * amp * a.z0, 1e-26);
    EXPECT_NEAR(at_rest.force.y, scale * amp * a.z1, 1e-26);
    EXPECT_NEAR(at_rest.force.z, scale * amp * b.z0, 1e-26);
    EXPECT_EQ(at_rest.torque, Vec3{});  // rotational off by default
    // Moving: the same noise plus damping -gamma v scale.
    s.velocity = {1e-3, 0, -2e-3};
    const FieldResult moving = FieldLaw::evaluate(p, s, dt);
    EXPECT_NEAR(moving.force.x - at_rest.force.x, -gamma * 1e-3 * scale, 1e-26);
    EXPECT_NEAR(moving.force.z - at_rest.force.z, gamma * 2e-3 * scale, 1e-26);
    // A particle temperature, when the run carries one, replaces the parameter: 4x T, 2x noise.
    s.velocity = {};
    s.temperature = 1200;
    EXPECT_NEAR(FieldLaw::evaluate(p, s, dt).force.x, 2 * at_rest.force.x, 1e-26);
    // Another step, particle or seed: other numbers.
    s.temperature = 0;
    s.step += 1;
    EXPECT_NE(FieldLaw::evaluate(p, s, dt).force.x, at_rest.force.x);
    s.step -= 1;
    s.id += 1;
    EXPECT_NE(FieldLaw::evaluate(p, s, dt).force.x, at_rest.force.x);
    s.id -= 1;
    EXPECT_NE(FieldLaw::evaluate(build("langevin", {{"temperature", 300}}, 100), s, dt).force.x, at_rest.force.x);
}

TEST(ModelsLangevin, RotationalNoise) {
    // gamma_r = 8 pi mu R^3 = 2.51327e-20 N m s; I = 2/5 m R^2 = 1.67552e-27 kg m^2.
    const auto p = build("langevin", {{"temperature", 300}, {"rotational", 1}}, 5);
    const real m = 1000 * 4.0 / 3.0 * M_PI * 1e-18, dt = 1e-7;
    FieldState s = particle(1e-6, m);
    s.step = 3;
    const real gamma = 8 * M_PI * 1e-3 * 1e-18, inertia = 0.4 * m * 1e-12;
    const real scale = 1 / (1 + gamma * dt / (2 * inertia));
    const auto a = rng::counter_normals(5, 0, 3, rng::kStreamLangevinTorque, 0);
    EXPECT_NEAR(FieldLaw::evaluate(p, s, dt).torque.x, scale * std::sqrt(2 * gamma * 1.380649e-23 * 300 / dt) * a.z0,
                1e-32);
}

// The engines' velocity update v += dt F/m with this force alone is the
// trapezoidal scheme: its stationary variance is k_B T/m at any dt (here
// gamma dt/m = 0.3 and 3, far beyond the plain form's limit 2). 400000
// steps of one particle; tolerance 5 standard errors (correlations counted).
TEST(ModelsLangevin, EquipartitionOfTheDiscreteUpdateAtAnyStep) {
    const real m = 1e-15, gamma = 1e-8, kt = 1.380649e-23 * 300;
    for (const real a : {0.3, 3.0}) {
        const real dt = a * m / gamma;
        FieldLaw::Params p = build("langevin", {{"liquid_viscosity", gamma / (6 * M_PI * 1e-6)}, {"temperature", 300}});
        FieldState s = particle(1e-6, m);
        const int n = 400000;
        double sum = 0;
        for (int k = 0; k < n; ++k) {
            s.step = static_cast<std::uint64_t>(k);
            s.velocity += FieldLaw::evaluate(p, s, dt).force * (dt / m);
            if (k >= 100) sum += s.velocity.x * s.velocity.x;
        }
        const double rho = (1 - a / 2) / (1 + a / 2);  // step-to-step correlation
        const double n_eff = (n - 100) * (1 - rho * rho) / (1 + rho * rho);
        EXPECT_NEAR(sum / (n - 100) / (kt / m), 1.0, 5 * std::sqrt(2 / n_eff)) << "gamma dt/m = " << a;
    }
}

TEST(ModelsFields, CompositeLawAddsTheFields) {
    // Drag (Stokes, water) and convection together: both results appear.
    FieldLaw::Params p =
        build("viscous_drag", {{"medium_density", 1000}, {"medium_viscosity", 1e-3}, {"stokes_only", 1}}, 0, {});
    const FieldLaw::Params h = build("heat_exchange", {{"heat_transfer_coefficient", 10}, {"emissivity", 0}});
    p.use_heat_exchange = true;
    p.heat_exchange = h.heat_exchange;
    FieldState s = particle(1e-3, 1e-5, {}, {1, 0, 0});
    s.temperature = 303.15;
    const FieldResult r = FieldLaw::evaluate(p, s, 1e-6);
    EXPECT_NEAR(r.force.x, -6 * M_PI * 1e-3 * 1e-3, 1e-18);
    EXPECT_NEAR(r.heat, 10 * 4 * M_PI * 1e-6 * (-10), 1e-15);
    // Every field model of the catalogue builds with its defaults and has a device path.
    std::set<std::string> names;
    for (const ModelInfo& m : model_catalog())
        if (m.family == Family::ExternalField && m.device) names.insert(m.name);
    for (const char* n : {"viscous_drag", "centrifugal_casting", "heat_exchange", "langevin"}) {
        EXPECT_TRUE(names.count(n)) << n;
        EXPECT_NO_THROW(build(n, {}));
    }
}

// The example of docs/models.md ("External fields") as a scene file: it
// parses, the fields get their values, and it runs; a switch other than 0/1
// and a missing heat capacity are errors.
const std::string kFieldScene =
    "simulation: {time_step: 1.0e-5, end_time: 1.0e-3, save_interval: 1.0e-3, seed: 7}\n"
    "materials:\n"
    "  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3,\n"
    "     properties: {heat_capacity: 800}}\n"
    "models:\n"
    "  external_fields:\n"
    "    - name: viscous_drag\n"
    "      parameters: {medium_density: 900, medium_viscosity: 0.1}\n"
    "    - name: heat_exchange\n"
    "      parameters: {heat_transfer_coefficient: 50, emissivity: 0.8, temperature_start: 300,\n"
    "                   temperature_end: 600, time_start: 0, time_end: 10}\n"
    "particles:\n"
    "  - list: {material: glass, radius: 1.0e-3, items: [{position: [0, 0, 0.01]}]}\n";

TEST(ModelsFields, DocumentedSceneExampleParsesAndRuns) {
    const Scene s = io::parse_scene(kFieldScene, "fields.yaml", "");
    ASSERT_EQ(s.external_fields.size(), 2u);
    EXPECT_EQ(s.external_fields[0].name, "viscous_drag");
    EXPECT_EQ(s.external_fields[0].parameters.at("medium_viscosity"), 0.1);
    EXPECT_EQ(s.external_fields[1].parameters.at("temperature_end"), 600.0);
    sim::Simulator sim(s);
    for (int k = 0; k < 10; ++k) sim.step();
    const Frame f = sim.frame();
    ASSERT_EQ(f.temperature.size(), 1u);
    EXPECT_GT(f.temperature[0], 293.15) << "the furnace heats the particle";
    EXPECT_LT(f.velocity[0].z, 0.0);

    std::string bad = kFieldScene;
    bad.replace(bad.find("medium_viscosity: 0.1"), 21, "medium_viscosity: 0.1, include_buoyancy: 2");
    EXPECT_THROW(io::parse_scene(bad, "bad.yaml", ""), std::exception);
    std::string no_cp = kFieldScene;
    no_cp.replace(no_cp.find("properties: {heat_capacity: 800}"), 32, "properties: {}");
    EXPECT_THROW(io::parse_scene(no_cp, "bad.yaml", ""), std::exception);
}
}  // namespace
