// Physics of the liquid bridge, lubrication, sintering and heat models
// through the Simulator, against closed forms; every backend.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "kiesel/models/pp/sintering_temperature.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// Least-squares line y = a + b x; returns b and sets r2.
real fit_slope(const std::vector<real>& x, const std::vector<real>& y, real& r2) {
    const real n = static_cast<real>(x.size());
    real sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
        syy += y[i] * y[i];
    }
    const real cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
    r2 = cxy * cxy / (cxx * cyy);
    return cxy / cxx;
}

real gap_of(const Frame& f, real sum_r) { return norm(f.position[1] - f.position[0]) - sum_r; }

// ------------------------------------------------------------------ liquid bridge

// Two wet spheres (R = 1 mm, V = 1e-11 m^3, gamma = 0.072 N/m, theta = 0, no
// viscosity) leave a contact at +-v0. The bridge forms on the contact and
// pulls until the gap exceeds s_r = V^(1/3); each sphere loses half the
// capillary work W = 4 pi R* gamma [s_r + sqrt(c) - sqrt(s_r^2 + c)],
// c = V / (pi R*) (the integral of the meniscus force), then flies freely.
TEST(ModelsLiquidBridgePhysics, TwoSpheresSeparatingLoseTheCapillaryWorkUpToRupture) {
    const real r = 1e-3, rho = 2500, v0 = 0.1, volume = 1e-11, gamma = 0.072;
    Scene s = base_scene(1e-6, 1.0);
    s.materials.push_back(material("glass", 1e8, 0.3, rho));
    s.interactions.fallback = {1.0, 0.0, 0.0};  // no damping of the dry contact
    s.particle_particle = {
        {"hertz_mindlin_liquid",
         {{"bridge_volume", volume}, {"surface_tension", gamma}, {"contact_angle", 0}, {"viscosity", 0}}}};
    const real delta0 = 1e-12;  // touching: the bridge forms in the first step
    s.particles.push_back(sphere(r, {-(r - delta0 / 2), 0, 0}, {-v0, 0, 0}));
    s.particles.push_back(sphere(r, {r - delta0 / 2, 0, 0}, {v0, 0, 0}));
    const real s_r = std::cbrt(volume);                            // 2.1544e-4 m
    for (auto& p : s.particles) p.contact_radius = r + 0.6 * s_r;  // >= r + s_r / 2
    sim::Simulator sim(s, options(1));
    Frame f;
    real max_gap_with_force = 0;
    do {
        sim.step();
        f = sim.frame();
        if (norm(f.force[0]) > 0) max_gap_with_force = gap_of(f, 2 * r);
    } while (gap_of(f, 2 * r) < 1.1 * s_r);
    // Ruptured within one step past s_r, and no force since, though within contact range.
    EXPECT_GT(max_gap_with_force, s_r - 2 * v0 * 1e-6);
    EXPECT_LT(max_gap_with_force, s_r + 2 * v0 * 1e-6);
    EXPECT_EQ(norm(f.force[0]), 0.0);
    const real r_eff = r / 2, c = volume / (M_PI * r_eff), m = sphere_mass(rho, r);
    const real work = 4 * M_PI * r_eff * gamma * (s_r + std::sqrt(c) - std::sqrt(s_r * s_r + c));  // 2.963e-8 J
    const real v_expected = std::sqrt(v0 * v0 - work / m);  // (1/2) m v^2 = (1/2) m v0^2 - W / 2
    std::printf("liquid pp: v_final %.6f expected %.6f (v0 %.3f)\n", f.velocity[1].x, v_expected, v0);
    EXPECT_NEAR(f.velocity[1].x / v_expected, 1.0, 1e-3);
    EXPECT_NEAR(f.velocity[0].x, -f.velocity[1].x, 1e-12);
}

// The same for a sphere leaving a wall (R* = R): W = 4 pi R gamma [...] with c = V / (pi R).
TEST(ModelsLiquidBridgePhysics, SphereLeavingAWallLosesTheCapillaryWorkUpToRupture) {
    const real r = 1e-3, rho = 2500, v0 = 0.15, volume = 1e-11, gamma = 0.072;
    Scene s = base_scene(1e-6, 1.0);
    s.materials.push_back(material("glass", 1e8, 0.3, rho));
    s.interactions.fallback = {1.0, 0.0, 0.0};
    s.particle_wall = {
        {"hertz_mindlin_liquid",
         {{"bridge_volume", volume}, {"surface_tension", gamma}, {"contact_angle", 0}, {"viscosity", 0}}}};
    const real s_r = std::cbrt(volume);
    s.particles.push_back(sphere(r, {2e-3, 1e-3, r - 1e-12}, {0, 0, v0}));
    s.particles[0].contact_radius = r + 1.2 * s_r;  // >= r + s_r against a wall
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    sim::Simulator sim(s, options(1));
    Frame f;
    do {
        sim.step();
        f = sim.frame();
    } while (f.position[0].z - r < 1.1 * s_r);
    EXPECT_EQ(norm(f.force[0]), 0.0);
    const real c = volume / (M_PI * r), m = sphere_mass(rho, r);
    const real work = 4 * M_PI * r * gamma * (s_r + std::sqrt(c) - std::sqrt(s_r * s_r + c));  // 4.447e-8 J
    const real v_expected = std::sqrt(v0 * v0 - 2 * work / m);
    std::printf("liquid pw: v_final %.6f expected %.6f (v0 %.3f)\n", f.velocity[0].z, v_expected, v0);
    EXPECT_NEAR(f.velocity[0].z / v_expected, 1.0, 1e-3);
}

// A bridge lives in PairHistory::aux: a run resumed from a frame saved while
// the bridges stretch (apart, so only aux keeps them) ends bitwise like the
// run that never stopped.
TEST(ModelsLiquidBridgePhysics, BridgesSurviveARestartBitwise) {
    const real r = 1e-3, v0 = 0.1, volume = 1e-11;
    Scene s = base_scene(1e-6, 1.0);
    s.materials.push_back(material("glass", 1e8, 0.3, 2500));
    const ModelSpec liquid{"hertz_mindlin_liquid", {{"bridge_volume", volume}, {"viscosity", 0.01}}};
    s.particle_particle = {liquid};
    s.particle_wall = {liquid};
    s.particles.push_back(sphere(r, {-(r - 5e-13), 0, 0.01}, {-v0, 0.01, 0}));
    s.particles.push_back(sphere(r, {r - 5e-13, 0, 0.01}, {v0, 0, 0}));
    s.particles.push_back(sphere(r, {2e-3, 1e-3, r - 1e-12}, {0.01, 0, 2 * v0}));
    for (auto& p : s.particles) p.contact_radius = r + 1.2 * std::cbrt(volume);
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    const int steps = 1500, cut = 600;  // the bridges rupture near steps 1100-1300
    sim::Simulator whole(s, options(1));
    for (int k = 0; k < steps; ++k) whole.step();
    const Frame reference = whole.frame();
    sim::Simulator first(s, options(1));
    for (int k = 0; k < cut; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_GT(gap_of(saved, 2 * r), 5e-5) << "apart at the cut: only aux keeps the bridge";
    ASSERT_GT(norm(saved.force[0]), 0);
    sim::Simulator resumed(s, options(1), saved);
    for (int k = cut; k < steps; ++k) resumed.step();
    const Frame end = resumed.frame();
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(end.position[i], reference.position[i]) << i;
        EXPECT_EQ(end.velocity[i], reference.velocity[i]) << i;
    }
    // The check can fail: without the saved aux the bridges are gone.
    Frame dry = saved;
    ASSERT_EQ(dry.history.pair_aux.size(), dry.history.pair_count());
    ASSERT_EQ(dry.history.wall_aux.size(), dry.history.wall_count());
    for (double& a : dry.history.pair_aux) a = 0;
    for (double& a : dry.history.wall_aux) a = 0;
    sim::Simulator lost(s, options(1), dry);
    for (int k = cut; k < steps; ++k) lost.step();
    EXPECT_GT(lost.frame().velocity[1].x, reference.velocity[1].x * (1 + 1e-3));
    EXPECT_GT(lost.frame().velocity[2].z, reference.velocity[2].z * (1 + 1e-3));
}

// ------------------------------------------------------------------ lubrication

// Two equal spheres approach through a film (no contact is reached): the
// relative speed u obeys m* du = -eta X(h) dh, so
//   u(h) = u0 - (eta / m*) 6 pi [R*^2 ln(h0/h) + g (F(h0) - F(h))],
// g = (9/40) R, F(h) = h ln(R/h) + h (the Jeffrey-Onishi log term).
TEST(ModelsLubricationPhysics, ApproachSlowsDownAsTheSqueezeFilmIntegral) {
    const real r = 1e-3, rho = 2500, eta = 0.01, u0 = 0.02, h0 = 9e-5, h1 = 3e-5;
    Scene s = base_scene(2e-6, 1.0);
    s.materials.push_back(material("glass", 1e8, 0.3, rho));
    s.particle_particle = {{"hertz_mindlin", {}},
                           {"lubrication", {{"viscosity", eta}, {"min_gap", 1e-7}, {"max_gap", 1e-4}}}};
    s.particles.push_back(sphere(r, {-(r + h0 / 2), 0, 0}, {u0 / 2, 0, 0}));
    s.particles.push_back(sphere(r, {r + h0 / 2, 0, 0}, {-u0 / 2, 0, 0}));
    for (auto& p : s.particles) p.contact_radius = r + 0.6e-4;  // >= r + max_gap / 2
    sim::Simulator sim(s, options(1));
    Frame prev = sim.frame(), f = prev;
    while (gap_of(f, 2 * r) > h1) {
        prev = f;
        sim.step();
        f = sim.frame();
        ASSERT_LT(f.step, 100000u) << "the spheres stopped before h1";
    }
    // The half-step velocity belongs to the middle of the last step.
    const real h = 0.5 * (gap_of(f, 2 * r) + gap_of(prev, 2 * r));
    const real u = f.velocity[0].x - f.velocity[1].x;
    const real m_eff = sphere_mass(rho, r) / 2, r_eff = r / 2, g = 9.0 / 40.0 * r;
    auto big_f = [&](real x) { return x * std::log(r / x) + x; };
    const real du = eta / m_eff * 6 * M_PI * (r_eff * r_eff * std::log(h0 / h) + g * (big_f(h0) - big_f(h)));
    std::printf("lubrication: u(h=%.4g) %.6f, u0 - u %.6f expected %.6f\n", h, u, u0 - u, du);
    EXPECT_GT(du, 0.3 * u0) << "the test must slow the spheres noticeably";
    EXPECT_NEAR((u0 - u) / du, 1.0, 5e-3);
}

// ------------------------------------------------------------------ sintering

struct NeckRun {
    real slope = 0, r2 = 0;
};

// Two equal spheres (R = 0.1 mm) start with overlap d0 = 1 um at rest, no
// gravity, and sinter for `steps` steps; fits d^3 against t after the
// inertial start (first 5 % of the run).
NeckRun sinter_pair(Scene s, int steps) {
    const real r = 1e-4;
    s.particles.push_back(sphere(r, {-(r - 0.5e-6), 0, 0}, {}));
    s.particles.push_back(sphere(r, {r - 0.5e-6, 0, 0}, {}));
    sim::Simulator sim(s, options(1));
    std::vector<real> t, d3;
    for (int k = 1; k <= steps; ++k) {
        sim.step();
        if (k % 100 != 0 || k < steps / 20) continue;
        const Frame f = sim.frame();
        const real d = -gap_of(f, 2 * r);
        t.push_back(f.time);
        d3.push_back(d * d * d);
    }
    NeckRun run;
    run.slope = fit_slope(t, d3, run.r2);
    return run;
}

Scene sinter_scene(real dt) {
    Scene s = base_scene(dt, 1.0);
    Material m = material("powder", 1e9, 0.3, 1000);
    m.properties["surface_energy"] = 1.0;
    s.materials.push_back(m);
    return s;
}

// Bouvard-McMeeking: d^3 - d0^3 = (27/8) gamma Delta t / R*, linear in t.
TEST(ModelsSinteringPhysics, NeckCubeGrowsLinearlyInTimeAtTheClosedFormRate) {
    const real delta = 9.3e-18, gamma = 1.0, r_eff = 5e-5;
    Scene s = sinter_scene(1e-8);  // 0.2 m*/c at d = 5 um, the end of the run
    s.particle_particle = {{"sintering", {{"diffusion", delta}, {"viscous_parameter", 0.01}}}};
    const NeckRun run = sinter_pair(s, 20000);
    const real expected = 27.0 / 8.0 * gamma * delta / r_eff;  // 6.2775e-13 m^3/s
    std::printf("sintering: slope %.6g expected %.6g, R^2 = 1 - %.3g\n", run.slope, expected, 1 - run.r2);
    EXPECT_GT(run.r2, 0.99999);
    EXPECT_NEAR(run.slope / expected, 1.0, 0.01);
}

// With Delta(T) = Omega delta_b D_0 exp(-Q/(R T)) / (k T), the neck rates at
// 1200 K and 1300 K differ by Delta(1300)/Delta(1200) =
// (1200/1300) exp(Q/R (1/1200 - 1/1300)) = 1.9956 for Q = 100 kJ/mol.
TEST(ModelsSinteringTemperaturePhysics, RateRatioBetweenTwoTemperaturesIsTheArrheniusFactor) {
    const real q = 1e5, t1 = 1200, t2 = 1300;
    auto run_at = [&](real temperature) {
        Scene s = sinter_scene(1e-8);
        s.particle_particle = {{"sintering_temperature",
                                {{"grain_boundary_diffusion", 2.06e-4},
                                 {"atomic_volume", 8.47e-30},
                                 {"activation_energy", q},
                                 {"min_temperature", 1000}}}};
        s.initial_temperature = temperature;
        return sinter_pair(s, 20000);
    };
    const NeckRun cold = run_at(t1), hot = run_at(t2);
    const real factor = t1 / t2 * std::exp(q / models::SinteringTemperature::kGasConstant * (1 / t1 - 1 / t2));
    std::printf("sintering_temperature: rate ratio %.6f Arrhenius factor %.6f\n", hot.slope / cold.slope, factor);
    EXPECT_NEAR(factor, 1.9956, 1e-4);
    EXPECT_GT(cold.r2, 0.99999);
    EXPECT_GT(hot.r2, 0.99999);
    EXPECT_NEAR(hot.slope / cold.slope / factor, 1.0, 0.01);
    // And each rate is the closed form (27/8) gamma Delta(T) / R*.
    models::SinteringTemperature::Params p;
    p.grain_boundary_diffusion = 2.06e-4;
    p.atomic_volume = 8.47e-30;
    p.activation_energy = q;
    EXPECT_NEAR(hot.slope / (27.0 / 8.0 * models::SinteringTemperature::diffusion(p, t2) / 5e-5), 1.0, 0.01);
}

// ------------------------------------------------------------------ heat

// A sphere resting on a wall under gravity, on top of it a second sphere:
// both sit at their Hertz equilibrium overlaps, so the pair's conductance
// H = 2 k a (a = sqrt(R* d)) stays constant and T_1 - T_0 relaxes as
// exp(-H (1/(m0 c0) + 1/(m1 c1)) t), while sum m c T stays constant.
TEST(ModelsHeatConductionPhysics, TwoSpheresInContactRelaxExponentiallyAndConserveEnergy) {
    const real r = 1e-3, rho = 2500, e = 1e7, nu = 0.3, g = 9.81;
    const real k0 = 10, k1 = 40, c0 = 10, c1 = 30;
    Scene s = base_scene(2e-5, 1.0);
    s.gravity = {0, 0, -g};
    Material a = material("a", e, nu, rho), b = material("b", e, nu, rho);
    a.properties = {{"thermal_conductivity", k0}, {"heat_capacity", c0}};
    b.properties = {{"thermal_conductivity", k1}, {"heat_capacity", c1}};
    s.materials = {a, b};
    s.interactions.fallback = {0.3, 0.5, 0.0};
    s.particle_particle = {{"hertz_mindlin", {}}, {"heat_conduction", {}}};
    const real m = sphere_mass(rho, r), e_star = e / (2 * (1 - nu * nu));
    // Hertz equilibrium: (4/3) E* sqrt(R*) d^1.5 = load.
    auto overlap_for = [&](real load, real r_eff) {
        return std::pow(3 * load / (4 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
    };
    const real d_wall = overlap_for(2 * m * g, r), d_pair = overlap_for(m * g, r / 2);  // 9.2e-7, 7.3e-7 m
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    s.particles.push_back(sphere(r, {2e-3, 1e-3, r - d_wall}, {}, 0));
    s.particles.push_back(sphere(r, {2e-3, 1e-3, 3 * r - d_wall - d_pair}, {}, 1));
    s.particles[0].temperature = 400;
    s.particles[1].temperature = 300;
    const real k_eff = 2 * k0 * k1 / (k0 + k1);  // 16 W/(m K)
    const real h_pair = 2 * k_eff * std::sqrt(r / 2 * d_pair);
    const real rate = h_pair * (1 / (m * c0) + 1 / (m * c1));  // 1/s
    sim::Simulator sim(s, options(1));
    const real energy0 = m * c0 * 400 + m * c1 * 300;
    const real t_end = 1.5 / rate;
    std::vector<real> t, log_dt;
    real worst_energy = 0, worst_overlap = 0;
    Frame f;
    while (sim.time() < t_end) {
        sim.step();
        f = sim.frame();
        ASSERT_EQ(f.temperature.size(), 2u);
        const real energy = m * c0 * f.temperature[0] + m * c1 * f.temperature[1];
        worst_energy = std::max(worst_energy, std::fabs(energy / energy0 - 1));
        worst_overlap = std::max(worst_overlap, std::fabs(-gap_of(f, 2 * r) / d_pair - 1));
        if (f.step % 50 == 0) {
            t.push_back(f.time);
            log_dt.push_back(std::log(f.temperature[0] - f.temperature[1]));
        }
    }
    real r2;
    const real fitted = -fit_slope(t, log_dt, r2);
    const real ratio = (f.temperature[0] - f.temperature[1]) / 100 / std::exp(-rate * f.time);
    std::printf(
        "heat_conduction: rate %.6f expected %.6f (1/s), dT(t)/closed form %.6f, energy drift %.3g, "
        "overlap drift %.3g\n",
        fitted, rate, ratio, worst_energy, worst_overlap);
    EXPECT_LT(worst_overlap, 1e-3) << "the contact must stay as placed";
    EXPECT_NEAR(fitted / rate, 1.0, 0.01);
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_LT(worst_energy, 1e-9);
    // Each temperature: T_eq = (c0 400 + c1 300) / (c0 + c1) = 325 K plus its share of the difference.
    const real t_eq = (c0 * 400 + c1 * 300) / (c0 + c1), diff = 100 * std::exp(-rate * f.time);
    EXPECT_NEAR(f.temperature[0], t_eq + diff * c1 / (c0 + c1), 0.01 * diff);
    EXPECT_NEAR(f.temperature[1], t_eq - diff * c0 / (c0 + c1), 0.01 * diff);
    EXPECT_LT(diff, 25) << "relaxed most of the way";
}

// A sphere resting on a wall at 400 K warms as T_w - T = (T_w - T0)
// exp(-f h pi R d t / (m c)), d its Hertz equilibrium overlap.
TEST(ModelsHeatTransferPhysics, SphereOnAHotWallRelaxesToTheWallTemperature) {
    const real r = 1e-3, rho = 2500, e = 1e7, nu = 0.3, g = 9.81, cp = 1, h = 5e4, t_wall = 400;
    Scene s = base_scene(2e-5, 1.0);
    s.gravity = {0, 0, -g};
    Material a = material("a", e, nu, rho);
    a.properties = {{"heat_capacity", cp}};
    s.materials = {a};
    s.interactions.fallback = {0.3, 0.5, 0.0};
    s.particle_wall = {
        {"hertz_mindlin", {}},
        {"heat_transfer", {{"wall_temperature", t_wall}, {"heat_transfer_coefficient", h}, {"resistivity_factor", 1}}}};
    const real m = sphere_mass(rho, r), e_star = e / (2 * (1 - nu * nu));
    const real d = std::pow(3 * m * g / (4 * e_star * std::sqrt(r)), 2.0 / 3.0);  // 5.8e-7 m
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    s.particles.push_back(sphere(r, {2e-3, 1e-3, r - d}, {}));
    s.particles[0].temperature = 300;
    const real rate = h * M_PI * r * d / (m * cp);
    sim::Simulator sim(s, options(1));
    std::vector<real> t, log_dt;
    Frame f;
    real worst_overlap = 0;
    while (sim.time() < 1.5 / rate) {
        sim.step();
        f = sim.frame();
        worst_overlap = std::max(worst_overlap, std::fabs((r - f.position[0].z) / d - 1));
        if (f.step % 50 == 0) {
            t.push_back(f.time);
            log_dt.push_back(std::log(t_wall - f.temperature[0]));
        }
    }
    real r2;
    const real fitted = -fit_slope(t, log_dt, r2);
    const real ratio = (t_wall - f.temperature[0]) / 100 / std::exp(-rate * f.time);
    std::printf("heat_transfer: rate %.6f expected %.6f (1/s), dT(t)/closed form %.6f, overlap drift %.3g\n", fitted,
                rate, ratio, worst_overlap);
    EXPECT_LT(worst_overlap, 1e-3);
    EXPECT_NEAR(fitted / rate, 1.0, 0.01);
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_LT(f.temperature[0], t_wall);
    EXPECT_GT(f.temperature[0], 300 + 70);
}

}  // namespace
