// Elastic and adhesive contact models through the Simulator, on the backend
// of KIESEL_TEST_BACKEND (cpu, device-host, cuda), against closed forms:
// the rebound of the linear oscillators (linear_spring_dashpot,
// simple_viscoelastic), Hertz's impact (hertz), the work that the JKR and
// Popov-JKR necks take from an elastic impact (jkr, popov_jkr, with a wall
// and head-on), and the van der Waals approach from rest (hertz_mindlin_vdw).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "kiesel/models/pp/jkr.hpp"
#include "kiesel/models/pp/popov_jkr.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kPi = 3.14159265358979323846;

struct Impact {
    Frame last;            // one step after the contact ended: free rebound velocities
    real min_overlap = 0;  // m, smallest overlap while a force acted (< 0: attraction across a gap)
    real max_overlap = 0;
    real max_force = 0;
    real contact_time = 0;
    bool force_before_touching = false;  // any force while the spheres had not touched yet
};

// Steps until the force on particle 0 has come and gone. `overlap_of` gives
// the physical overlap of the pair from a frame.
template <class Overlap>
Impact run_impact(const Scene& scene, Overlap overlap_of, std::uint64_t max_steps = 2'000'000) {
    sim::Simulator sim(scene, options(1));
    Impact rec;
    bool started = false, touched = false;
    double t_start = 0;
    for (std::uint64_t k = 0; k < max_steps; ++k) {
        sim.step();
        const Frame f = sim.frame();
        const real force = norm(f.force[0]);
        const real d = overlap_of(f);
        touched = touched || d > 0;
        if (force > 0 && !touched) rec.force_before_touching = true;
        if (force > 0 && !started) {
            started = true;
            t_start = f.time - scene.time_step;
        }
        if (force > 0) {
            rec.min_overlap = std::min(rec.min_overlap, d);
            rec.max_overlap = std::max(rec.max_overlap, d);
            rec.max_force = std::max(rec.max_force, force);
        }
        if (started && force == 0) {
            rec.contact_time = f.time - scene.time_step - t_start;
            sim.step();
            rec.last = sim.frame();
            return rec;
        }
    }
    ADD_FAILURE() << "contact did not end";
    return rec;
}

Scene one_material_scene(real dt, real e_young, real nu, real rho, real restitution) {
    Scene s = base_scene(dt, 1.0);
    s.materials.push_back(material("m", e_young, nu, rho));
    s.interactions.fallback = {restitution, 0.0, 0.0};
    return s;
}

real wall_overlap(const Frame& f, real r) { return r - f.position[0].z; }
real pair_overlap(const Frame& f, real r) { return 2 * r - norm(f.position[1] - f.position[0]); }

// Sphere falling onto a wall at speed v from a gap `gap`, and two spheres
// meeting head-on at +-v from a gap 2 * gap.
void add_wall_impact(Scene& s, real r, real cr, real gap, real v) {
    ParticleInit p = sphere(r, {0.1, 0.2, r + gap}, {0, 0, -v});
    p.contact_radius = cr;
    s.particles.push_back(p);
    s.walls.push_back(wall(fan_plane(1.0, 0.0), 0));
}
void add_head_on(Scene& s, real r, real cr, real gap, real v) {
    for (const real side : {-1.0, 1.0}) {
        ParticleInit p = sphere(r, {side * (r + gap), 0, 0}, {-side * v, 0, 0});
        p.contact_radius = cr;
        s.particles.push_back(p);
    }
}

// ------------------------------------------------- linear_spring_dashpot

TEST(ModelsLinearSpringDashpot, ReboundIsTheRestitutionCoefficientOnAWallAndHeadOn) {
    const real r = 1e-3, rho = 2500, kn = 1e5, v = 0.5;
    const real m = sphere_mass(rho, r);  // 1.0472e-5 kg
    for (const real e : {0.3, 0.6, 0.9}) {
        const real zeta = -std::log(e) / std::sqrt(kPi * kPi + std::log(e) * std::log(e));
        for (const bool on_wall : {true, false}) {
            SCOPED_TRACE(::testing::Message() << "e=" << e << (on_wall ? " wall" : " head-on"));
            const real m_eff = on_wall ? m : m / 2;
            // Contact time pi / (omega sqrt(1 - zeta^2)) = 3.2e-5 s (wall), 1000 steps.
            const real t_c = kPi / (std::sqrt(kn / m_eff) * std::sqrt(1 - zeta * zeta));
            Scene s = one_material_scene(t_c / 1000, 1e8, 0.3, rho, e);
            const ModelSpec lsd{"linear_spring_dashpot", {{"normal_stiffness", kn}}};
            s.particle_particle = {lsd};
            s.particle_wall = {lsd};
            if (on_wall)
                add_wall_impact(s, r, r, 1e-9, v);
            else
                add_head_on(s, r, r, 1e-9, v);
            const Impact rec =
                run_impact(s, [&](const Frame& f) { return on_wall ? wall_overlap(f, r) : pair_overlap(f, r); });
            const real rebound =
                on_wall ? rec.last.velocity[0].z / v : (rec.last.velocity[1].x - rec.last.velocity[0].x) / (2 * v);
            EXPECT_NEAR(rebound, e, 1e-3);
            EXPECT_NEAR(rec.contact_time, t_c, 0.002 * t_c);  // the damped half-period, to 2 steps
            std::printf("  linear_spring_dashpot e=%.1f %s: rebound %.6f, contact time %.4g s (expected %.4g)\n", e,
                        on_wall ? "wall   " : "head-on", rebound, rec.contact_time, t_c);
        }
    }
}

// --------------------------------------------------- simple_viscoelastic

TEST(ModelsSimpleViscoElastic, ReboundOfTheDampedOscillator) {
    const real r = 1e-3, rho = 2500, kn = 1e5, v = 0.5;
    const real m = sphere_mass(rho, r);
    const real c = 2 * 0.2 * std::sqrt(kn * m);  // zeta = 0.2 on the wall, 0.2 sqrt(2) head-on (m* = m/2)
    for (const bool on_wall : {true, false}) {
        SCOPED_TRACE(on_wall ? "wall" : "head-on");
        const real m_eff = on_wall ? m : m / 2;
        const real zeta = c / (2 * std::sqrt(kn * m_eff));
        const real e = std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));  // 0.5266 wall, 0.3952 head-on
        const real t_c = kPi / (std::sqrt(kn / m_eff) * std::sqrt(1 - zeta * zeta));
        Scene s = one_material_scene(t_c / 2000, 1e8, 0.3, rho, 1.0);
        const ModelSpec sve{"simple_viscoelastic",
                            {{"normal_force_coefficient", kn}, {"normal_damping_coefficient", c}}};
        s.particle_particle = {sve};
        s.particle_wall = {sve};
        if (on_wall)
            add_wall_impact(s, r, r, 1e-9, v);
        else
            add_head_on(s, r, r, 1e-9, v);
        const Impact rec =
            run_impact(s, [&](const Frame& f) { return on_wall ? wall_overlap(f, r) : pair_overlap(f, r); });
        const real rebound =
            on_wall ? rec.last.velocity[0].z / v : (rec.last.velocity[1].x - rec.last.velocity[0].x) / (2 * v);
        EXPECT_NEAR(rebound, e, 1e-3);
        std::printf("  simple_viscoelastic %s: rebound %.6f (expected %.6f)\n", on_wall ? "wall" : "head-on", rebound,
                    e);
    }
}

// ---------------------------------------------------------------- hertz

TEST(ModelsHertz, HeadOnImpactIsHertzsAndElastic) {
    // Glass spheres of Chung & Ooi's test 1 at 1 m/s each.
    const real r = 0.01, v = 1.0, e_young = 4.8e10, nu = 0.2, rho = 2800;
    const real m = sphere_mass(rho, r);
    const HertzImpact h = hertz_impact(e_young / (2 * (1 - nu * nu)), r / 2, m / 2, 2 * v);
    Scene s = one_material_scene(h.contact_time / 1000, e_young, nu, rho, 0.5);  // e is not used: no damping
    s.interactions.fallback.sliding_friction = 0.5;
    s.particle_particle = {{"hertz", {}}};
    add_head_on(s, r, r, 1e-7, v);
    const Impact rec = run_impact(s, [&](const Frame& f) { return pair_overlap(f, r); });
    EXPECT_NEAR(rec.max_overlap, h.delta_max, 2e-3 * h.delta_max);
    EXPECT_NEAR(rec.max_force, h.force_max, 2e-3 * h.force_max);
    EXPECT_NEAR(rec.contact_time, h.contact_time, 2e-3 * h.contact_time);
    EXPECT_NEAR((rec.last.velocity[1].x - rec.last.velocity[0].x) / (2 * v), 1.0, 1e-4);
    std::printf("  hertz: max overlap %.6g m (%.6g), max force %.6g N (%.6g), contact %.6g s (%.6g)\n", rec.max_overlap,
                h.delta_max, rec.max_force, h.force_max, rec.contact_time, h.contact_time);
}

// ------------------------------------------------------------------- jkr

// Work the JKR neck takes from an elastic impact: it snaps in at d = 0 on
// the way in and lets go only at d_c on the way out, so the energy lost is
// the attraction's work on the stretch from d_c to 0,
//   W = -int_{d_c}^{0} F dd = (E* a_c^5 / R^2) [G(16^(1/3)) - G(1)] with
//   G(s) = -(8 s^5 / 15 - 16 s^(7/2) / 3 + 8 s^2), i.e. 33.678 E* a_c^5 / R^2 = 0.9355 F_c |d_c|
// (F(s) = (E* a_c^3 / R)(4 s^3 / 3 - 8 s^(3/2)), d(s) = (a_c^2 / R)(s^2 - 4 sqrt(s)), s = a / a_c).
real jkr_separation_work(real e_star, real w, real r_eff) {
    const real a_c = std::cbrt(kPi * w * r_eff * r_eff / (8 * e_star));
    const auto g = [](real s) { return 8 * std::pow(s, 5) / 15 - 16 * std::pow(s, 3.5) / 3 + 8 * s * s; };
    return -(g(std::cbrt(16.0)) - g(1.0)) * e_star * std::pow(a_c, 5) / (r_eff * r_eff);
}

// Popov's force, F_A (-1 + 0.12 (d/d_A + 1)^(5/3)), from -d_A to 0:
//   W = F_A d_A (1 - 0.12 * 3/8) = 0.955 F_A d_A.
real popov_separation_work(real e_star, real w, real r_eff) {
    return 0.955 * 1.5 * kPi * w * r_eff * models::PopovJkr::pull_off_overlap(w, e_star, r_eff);
}

struct AdhesiveCase {
    const char* model;
    bool on_wall;
};

void check_adhesive_impact(const AdhesiveCase& c) {
    SCOPED_TRACE(::testing::Message() << c.model << (c.on_wall ? " wall" : " head-on"));
    const real r = 1e-3, rho = 1000, e_young = 1e7, nu = 0.3, gamma = 0.5;
    const real v = c.on_wall ? 0.1 : 0.05;  // approach speed 0.1 m/s either way
    const real v_in = c.on_wall ? v : 2 * v;
    const real m = sphere_mass(rho, r);
    const real e_star = e_young / (2 * (1 - nu * nu));  // the wall of the same material
    const real r_eff = c.on_wall ? r : r / 2, m_eff = c.on_wall ? m : m / 2;
    const bool jkr = std::string(c.model) == "jkr";
    // Where the neck breaks: d_c = -3.25 um (wall), -2.58 um (pair) for JKR; -d_A = -1.56 um, -1.24 um for Popov.
    const real d_break = jkr ? models::Jkr::break_overlap(gamma, e_star, r_eff)
                             : -models::PopovJkr::pull_off_overlap(gamma, e_star, r_eff);
    const real work = jkr ? jkr_separation_work(e_star, gamma, r_eff) : popov_separation_work(e_star, gamma, r_eff);
    const real v_out = std::sqrt(v_in * v_in - 2 * work / m_eff);  // JKR: 0.0811 (wall), 0.0853 (pair) m/s

    // The contact range reaches twice past the break, and the spheres start
    // inside it, half-way to the break: no force may act until they touch.
    const real excess = c.on_wall ? 2 * std::abs(d_break) : std::abs(d_break);
    const HertzImpact h = hertz_impact(e_star, r_eff, m_eff, v_in);
    Scene s = one_material_scene(h.contact_time / 10000, e_young, nu, rho, 1.0);
    s.materials[0].properties["surface_energy"] = gamma;
    s.particle_particle = {{c.model, {}}};
    s.particle_wall = {{c.model, {}}};
    if (c.on_wall)
        add_wall_impact(s, r, r + excess, 0.5 * std::abs(d_break), v);
    else
        add_head_on(s, r, r + excess, 0.25 * std::abs(d_break), v);
    const auto overlap = [&](const Frame& f) { return c.on_wall ? wall_overlap(f, r) : pair_overlap(f, r); };
    const Impact rec = run_impact(s, overlap);
    const real measured = c.on_wall ? rec.last.velocity[0].z : rec.last.velocity[1].x - rec.last.velocity[0].x;
    const real lost = 0.5 * m_eff * (v_in * v_in - measured * measured);
    EXPECT_FALSE(rec.force_before_touching);
    EXPECT_NEAR(rec.min_overlap, d_break, 0.01 * std::abs(d_break));  // attracted across a gap down to the break
    EXPECT_NEAR(lost, work, 0.01 * work);
    EXPECT_NEAR(measured, v_out, 2e-3 * v_out);
    std::printf("  %s %s: work %.5g J (expected %.5g), rebound %.6g m/s (%.6g), neck broke at %.5g m (%.5g)\n", c.model,
                c.on_wall ? "wall   " : "head-on", lost, work, measured, v_out, rec.min_overlap, d_break);
}

TEST(ModelsJkr, ImpactLosesTheWorkOfTheNeck) {
    check_adhesive_impact({"jkr", true});
    check_adhesive_impact({"jkr", false});
}

TEST(ModelsPopovJkr, ImpactLosesTheWorkOfTheNeck) {
    check_adhesive_impact({"popov_jkr", true});
    check_adhesive_impact({"popov_jkr", false});
}

// The neck lives in PairHistory::aux: a run resumed from a frame saved while
// the neck holds in tension (apart, so only aux keeps it) ends bitwise like
// the run that never stopped, and differs when the saved aux is cleared.
TEST(ModelsJkr, NeckSurvivesARestartBitwise) {
    for (const bool on_wall : {true, false}) {
        SCOPED_TRACE(on_wall ? "wall" : "head-on");
        const real r = 1e-3, rho = 1000, e_young = 1e7, nu = 0.3, gamma = 0.5, v = on_wall ? 0.2 : 0.1;
        const real e_star = e_young / (2 * (1 - nu * nu));
        const real r_eff = on_wall ? r : r / 2, m_eff = on_wall ? sphere_mass(rho, r) : sphere_mass(rho, r) / 2;
        const real d_c = models::Jkr::break_overlap(gamma, e_star, r_eff);
        const HertzImpact h = hertz_impact(e_star, r_eff, m_eff, on_wall ? v : 2 * v);
        Scene s = one_material_scene(h.contact_time / 2000, e_young, nu, rho, 0.9);
        s.materials[0].properties["surface_energy"] = gamma;
        s.interactions.fallback.sliding_friction = 0.3;
        s.particle_particle = {{"jkr", {}}};
        s.particle_wall = {{"jkr", {}}};
        if (on_wall)
            add_wall_impact(s, r, r + 2 * std::abs(d_c), 1e-9, v);
        else
            add_head_on(s, r, r + std::abs(d_c), 1e-9, v);
        s.particles[0].velocity.y = 0.01;  // some sliding for the tangential spring
        const auto overlap = [&](const Frame& f) { return on_wall ? wall_overlap(f, r) : pair_overlap(f, r); };
        // Cut half-way through the tension phase: apart, attracted.
        sim::Simulator first(s, options(1));
        bool touched = false;
        std::uint64_t cut = 0;
        for (std::uint64_t k = 1; k < 100000 && cut == 0; ++k) {
            first.step();
            const Frame f = first.frame();
            touched = touched || overlap(f) > 0;
            if (touched && overlap(f) < 0.5 * d_c && norm(f.force[0]) > 0) cut = k;
        }
        ASSERT_GT(cut, 0u);
        const Frame saved = first.frame();
        const std::uint64_t steps = cut + 3000;  // past the break
        sim::Simulator whole(s, options(1));
        for (std::uint64_t k = 0; k < steps; ++k) whole.step();
        const Frame reference = whole.frame();
        ASSERT_LT(overlap(reference), 2 * d_c) << "the neck must have broken by the end";
        sim::Simulator resumed(s, options(1), saved);
        for (std::uint64_t k = cut; k < steps; ++k) resumed.step();
        const Frame end = resumed.frame();
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            EXPECT_EQ(end.position[i], reference.position[i]) << i;
            EXPECT_EQ(end.velocity[i], reference.velocity[i]) << i;
            EXPECT_EQ(end.angular_velocity[i], reference.angular_velocity[i]) << i;
        }
        // The check can fail: without the saved aux the neck is gone and the rebound faster.
        Frame cleared = saved;
        ASSERT_EQ(cleared.history.pair_aux.size(), cleared.history.pair_count());
        ASSERT_EQ(cleared.history.wall_aux.size(), cleared.history.wall_count());
        ASSERT_EQ(on_wall ? cleared.history.wall_count() : cleared.history.pair_count(), 1u);
        for (double& a : cleared.history.pair_aux) a = 0;
        for (double& a : cleared.history.wall_aux) a = 0;
        sim::Simulator lost(s, options(1), cleared);
        for (std::uint64_t k = cut; k < steps; ++k) lost.step();
        const Frame lf = lost.frame();
        const real v_ref = on_wall ? reference.velocity[0].z : reference.velocity[1].x - reference.velocity[0].x;
        const real v_lost = on_wall ? lf.velocity[0].z : lf.velocity[1].x - lf.velocity[0].x;
        EXPECT_GT(v_lost, v_ref * (1 + 1e-3));
    }
}

// ----------------------------------------------------- hertz_mindlin_vdw

TEST(ModelsHertzMindlinVdW, ApproachFromRestFollowsTheVanDerWaalsPotential) {
    // Two 10 um spheres at rest 150 nm apart, within their contact range (100 nm
    // each beyond the radius), fall together under F = A R* / (6 h^2), whose
    // potential -A R* / (6 h) gives (m*/2) v^2 = (A R*/6)(1/h - 1/h0). A second
    // pair 300 nm apart, beyond the range, must not move.
    const real r = 1e-5, rho = 2500, a_h = 1e-19, h0 = 1.5e-7;
    const real m = sphere_mass(rho, r), m_eff = m / 2, r_eff = r / 2;
    Scene s = one_material_scene(5e-8, 1e9, 0.3, rho, 0.5);
    s.particle_particle = {{"hertz_mindlin_vdw", {{"hamaker_constant", a_h}, {"minimal_distance", 4e-10}}}};
    for (const auto& [y, gap] : {std::pair{0.0, h0}, std::pair{1e-3, 3e-7}})
        for (const real side : {-1.0, 1.0}) {
            ParticleInit p = sphere(r, {side * (r + 0.5 * gap), y, 0}, {});
            p.contact_radius = r + 1e-7;
            s.particles.push_back(p);
        }
    sim::Simulator sim(s, options(1));
    Frame prev = sim.frame();
    const auto gap_of = [&](const Frame& f) { return norm(f.position[1] - f.position[0]) - 2 * r; };
    int checked = 0;
    for (int k = 0; k < 100000 && gap_of(prev) > 2e-8; ++k) {
        sim.step();
        const Frame f = sim.frame();
        // The half-step velocity v(t - dt/2) belongs to the gap at t - dt/2.
        const real h = 0.5 * (gap_of(f) + gap_of(prev));
        const real v_rel = f.velocity[0].x - f.velocity[1].x;
        const real expected = std::sqrt(2 * a_h * r_eff / 6 * (1 / h - 1 / h0) / m_eff);
        for (const real h_check : {1e-7, 5e-8, 3e-8})
            if (gap_of(prev) > h_check && gap_of(f) <= h_check) {
                EXPECT_NEAR(v_rel, expected, 1e-3 * expected) << "gap " << h;
                std::printf("  hertz_mindlin_vdw: gap %.4g m, approach speed %.6g m/s (expected %.6g)\n", h, v_rel,
                            expected);
                ++checked;
            }
        EXPECT_EQ(f.velocity[2], Vec3{});  // beyond range: untouched
        EXPECT_EQ(f.velocity[3], Vec3{});
        EXPECT_EQ(f.force[2], Vec3{});
        prev = f;
    }
    EXPECT_EQ(checked, 3);
    EXPECT_LE(gap_of(prev), 2e-8);
}

}  // namespace
