// Chung & Ooi (2011) benchmark tests 1-4, see ../shared/validation/REFERENCE_CASES.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kiesel/models/pp/hertz_mindlin.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

struct ImpactRecord {
    real max_overlap = 0;
    real max_force = 0;
    real contact_time = 0;
    Frame last;
};

// Runs until the contact has ended (after having started) and records the
// largest overlap (from positions), largest contact force and duration.
template <class Overlap>
ImpactRecord run_impact(const Scene& scene, Overlap overlap_of, std::size_t force_particle = 0) {
    sim::Simulator sim(scene, options(1));
    ImpactRecord rec;
    bool started = false;
    double t_start = 0;
    for (std::uint64_t k = 0; k < 10'000'000; ++k) {
        sim.step();
        const Frame f = sim.frame();
        const real force = norm(f.force[force_particle]);
        const real delta = overlap_of(f);
        if (force > 0 && !started) {
            started = true;
            t_start = f.time - scene.time_step;  // forces act from the step that began at t - dt
        }
        rec.max_overlap = std::max(rec.max_overlap, delta);
        rec.max_force = std::max(rec.max_force, force);
        if (started && force == 0) {
            rec.contact_time = f.time - scene.time_step - t_start;
            // One more step so that the half-step velocity is the free rebound velocity.
            sim.step();
            rec.last = sim.frame();
            return rec;
        }
    }
    ADD_FAILURE() << "contact did not end";
    return rec;
}

struct Test1Case {
    const char* name;
    real e, nu, rho, delta_um, force_kn, tc_us;
};

class ChungOoiTest1 : public ::testing::TestWithParam<Test1Case> {};

TEST_P(ChungOoiTest1, TwoSpheresNormalImpact) {
    const Test1Case c = GetParam();
    const real r = 0.01, v = 10.0;
    const real m = sphere_mass(c.rho, r);
    const real e_star = c.e / (2 * (1 - c.nu * c.nu));
    const HertzImpact h = hertz_impact(e_star, r / 2, m / 2, 2 * v);
    Scene s = base_scene(h.contact_time / 400, 1.0);
    s.materials.push_back(material(c.name, c.e, c.nu, c.rho));
    s.interactions.fallback = {1.0, 0.0, 0.0};
    s.particles.push_back(sphere(r, {-r - 1e-6, 0, 0}, {v, 0, 0}));
    s.particles.push_back(sphere(r, {r + 1e-6, 0, 0}, {-v, 0, 0}));
    const ImpactRecord rec = run_impact(s, [&](const Frame& f) { return 2 * r - norm(f.position[1] - f.position[0]); });

    // Table values of the reference, 0.5 % tolerance; the closed form too.
    EXPECT_NEAR(rec.max_overlap * 1e6, c.delta_um, 5e-3 * c.delta_um);
    EXPECT_NEAR(rec.max_force * 1e-3, c.force_kn, 5e-3 * c.force_kn);
    EXPECT_NEAR(rec.contact_time * 1e6, c.tc_us, 5e-3 * c.tc_us);
    EXPECT_NEAR(rec.max_overlap, h.delta_max, 5e-3 * h.delta_max);
    EXPECT_NEAR(std::abs(rec.last.velocity[0].x / v), 1.0, 1e-4);
    EXPECT_LT(rec.last.velocity[0].x, 0);
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest1,
                         ::testing::Values(Test1Case{"glass", 4.8e10, 0.20, 2800, 274.11, 10.697, 40.34},
                                           Test1Case{"limestone", 2.0e10, 0.25, 2500, 368.30, 7.108, 54.20}),
                         [](const auto& info) { return std::string(info.param.name); });

// Test 2: sphere on a rigid plane, on a facet, an edge and a vertex of a
// triangulated plane; compared with the table and with an analytic plane.
struct Test2Case {
    const char* name;
    real e, nu, rho, delta_um, force_kn, tc_us;
};

// Reference: the same model and integrator on an exact plane z = 0.
ImpactRecord analytic_plane_impact(const models::HertzMindlin::Params& prm, real r, real m, real z0, real v, real dt) {
    ImpactRecord rec;
    real z = z0, vz = -v;
    models::HertzMindlin::History hist;
    bool started = false;
    double t = 0, t_start = 0;
    for (std::uint64_t k = 0;; ++k) {
        real fz = 0;
        const real delta = r - z;
        if (delta > 0) {
            models::ContactState c;
            c.normal = {0, 0, 1};
            c.overlap = delta;
            c.rel_velocity = {0, 0, vz};
            c.r_eff = r;
            c.m_eff = m;
            fz = models::HertzMindlin::evaluate(prm, c, hist, dt).force.z;
        } else {
            hist = {};
        }
        vz += fz / m * (k == 0 ? 0.5 * dt : dt);
        z += vz * dt;
        t += dt;
        rec.max_overlap = std::max(rec.max_overlap, delta);
        rec.max_force = std::max(rec.max_force, std::abs(fz));
        if (fz != 0 && !started) {
            started = true;
            t_start = t - dt;
        }
        if (started && fz == 0) {
            rec.contact_time = t - dt - t_start;
            rec.last.velocity = {{0, 0, vz}};
            return rec;
        }
    }
}

class ChungOoiTest2 : public ::testing::TestWithParam<Test2Case> {};

TEST_P(ChungOoiTest2, SphereOnPlaneFacetEdgeVertex) {
    const Test2Case c = GetParam();
    const real r = 0.1, v = 0.2;
    const real m = sphere_mass(c.rho, r);
    // Sphere and wall get 2E with the same nu: E* = E / (1 - nu^2).
    const real e_star = c.e / (1 - c.nu * c.nu);
    const HertzImpact h = hertz_impact(e_star, r, m, v);
    const real dt = h.contact_time / 400;
    const auto prm = models::make_hertz_mindlin_params(2 * c.e, c.nu, 2 * c.e, c.nu, 1.0, 0.0, 0.0);
    const ImpactRecord ref = analytic_plane_impact(prm, r, m, r + 1e-6, v, dt);
    EXPECT_NEAR(ref.max_overlap * 1e6, c.delta_um, 5e-3 * c.delta_um);
    EXPECT_NEAR(ref.max_force * 1e-3, c.force_kn, 5e-3 * c.force_kn);
    EXPECT_NEAR(ref.contact_time * 1e6, c.tc_us, 5e-3 * c.tc_us);

    const real half = 1.0;
    const struct {
        const char* where;
        real x, y;
    } hits[] = {{"facet", 0.5, 0.1}, {"edge", 0.3, 0.3}, {"vertex", 0.0, 0.0}};
    for (const auto& hit : hits) {
        SCOPED_TRACE(hit.where);
        Scene s = base_scene(dt, 1.0);
        s.materials.push_back(material(c.name, 2 * c.e, c.nu, c.rho));
        s.interactions.fallback = {1.0, 0.0, 0.0};
        s.particles.push_back(sphere(r, {hit.x, hit.y, r + 1e-6}, {0, 0, -v}));
        s.walls.push_back(wall(fan_plane(half, 0.0), 0));
        const ImpactRecord rec = run_impact(s, [&](const Frame& f) { return r - f.position[0].z; });
        EXPECT_NEAR(rec.max_overlap, ref.max_overlap, 1e-8 * ref.max_overlap);
        EXPECT_NEAR(rec.max_force, ref.max_force, 1e-8 * ref.max_force);
        EXPECT_NEAR(rec.contact_time, ref.contact_time, 1e-8 * ref.contact_time + 0.5 * dt);
        EXPECT_NEAR(rec.last.velocity[0].z, ref.last.velocity[0].z, 1e-8 * v);
        EXPECT_EQ(rec.last.velocity[0].x, 0.0);
        EXPECT_EQ(rec.last.velocity[0].y, 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest2,
                         ::testing::Values(Test2Case{"aluminium", 7.0e10, 0.30, 2699, 49.717, 11.370, 731.7},
                                           Test2Case{"magnesium", 4.0e10, 0.35, 1800, 52.123, 7.233, 767.1}),
                         [](const auto& info) { return std::string(info.param.name); });

// Test 3: restitution equals e at every speed (Tsuji form damping).
Scene wall_impact_scene(real e_young, real nu, real rho, real r, const Vec3& v, real restitution, real mu) {
    const real m = sphere_mass(rho, r);
    const HertzImpact h = hertz_impact(e_young / (1 - nu * nu), r, m, std::abs(v.z));
    Scene s = base_scene(h.contact_time / 400, 1.0);
    s.materials.push_back(material("m", 2 * e_young, nu, rho));
    s.interactions.fallback = {restitution, mu, 0.0};
    s.particles.push_back(sphere(r, {0.1, 0.2, r + 1e-9}, v));
    s.walls.push_back(wall(fan_plane(1.0, 0.0), 0));
    return s;
}

TEST(ChungOoiTest3, RestitutionEqualsCoefficientAtAnySpeed) {
    const struct { real e, nu, rho; } mats[] = {{3.8e11, 0.23, 4000}, {1.0e11, 0.25, 7000}};
    for (const auto& mat : mats)
        for (const real e : {0.2, 0.4, 0.6, 0.8, 1.0})
            for (const real speed : {0.1, 3.9, 10.0}) {
                SCOPED_TRACE(::testing::Message() << "E=" << mat.e << " e=" << e << " v=" << speed);
                const Scene s = wall_impact_scene(mat.e, mat.nu, mat.rho, 2.5e-3, {0, 0, -speed}, e, 0.0);
                const ImpactRecord rec = run_impact(s, [](const Frame&) { return 0.0; });
                EXPECT_NEAR(rec.last.velocity[0].z / speed, e, 1e-3);
            }
}

// Test 4: oblique impact, gross sliding (rigid-body theory) and stick regime.
struct ObliqueResult {
    real e_t, spin, rebound_angle_deg;
};

ObliqueResult oblique_impact(real theta_deg) {
    const real r = 2.5e-3, v = 3.9, mu = 0.092, e = 0.98;
    const real th = theta_deg * M_PI / 180;
    const Vec3 v0{v * std::sin(th), 0, -v * std::cos(th)};
    const Scene s = wall_impact_scene(3.8e11, 0.23, 4000, r, v0, e, mu);
    const ImpactRecord rec = run_impact(s, [](const Frame&) { return 0.0; });
    const Frame& f = rec.last;
    ObliqueResult out;
    out.e_t = f.velocity[0].x / v0.x;
    out.spin = f.angular_velocity[0].y;
    // Contact-point tangential velocity after impact: v_x - R w_y (contact below the centre).
    const real v_cp = f.velocity[0].x - r * f.angular_velocity[0].y;
    out.rebound_angle_deg = std::atan2(v_cp, f.velocity[0].z) * 180 / M_PI;
    return out;
}

TEST(ChungOoiTest4, ObliqueImpactGrossSliding) {
    // The reference's sign convention for the spin is opposite to ours (w_y > 0 here).
    const struct {
        real theta, e_t, spin, angle;
    } rows[] = {{40, 0.7829, 544.22, 11.62},
                {50, 0.8471, 456.65, 29.49},
                {60, 0.8948, 355.21, 48.16},
                {70, 0.9337, 242.98, 65.09},
                {80, 0.9679, 123.36, 78.98}};
    for (const auto& row : rows) {
        SCOPED_TRACE(::testing::Message() << "theta=" << row.theta);
        const ObliqueResult res = oblique_impact(row.theta);
        std::printf("theta %g e_t %.4f spin %.2f angle %.2f\n", row.theta, res.e_t, res.spin, res.rebound_angle_deg);
        EXPECT_NEAR(res.e_t, row.e_t, 0.01 * row.e_t);
        EXPECT_NEAR(res.spin, row.spin, 0.01 * row.spin);
        EXPECT_NEAR(res.rebound_angle_deg, row.angle, 0.01 * row.angle);
    }
}

TEST(ChungOoiTest4, ObliqueImpactStickRegime) {
    const struct { real theta, e_t, spin; } rows[] = {{10, 0.687, 213.0}, {20, 0.616, 510.6}, {30, 0.684, 616.5}};
    for (const auto& row : rows) {
        SCOPED_TRACE(::testing::Message() << "theta=" << row.theta);
        const ObliqueResult res = oblique_impact(row.theta);
        std::printf("theta %g e_t %.4f spin %.2f\n", row.theta, res.e_t, res.spin);
        EXPECT_NEAR(res.e_t, row.e_t, 0.05 * row.e_t);
        EXPECT_NEAR(res.spin, row.spin, 0.05 * row.spin);
    }
}

}  // namespace
