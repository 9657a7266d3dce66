// Simulator basics: exact leap-frog free fall, domain deactivation, energy
// conservation of elastic contacts, and wall reactions.
#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/sim/simulator.hpp"

using namespace kiesel;

namespace {

Scene one_particle(const Vec3& x, const Vec3& v) {
    Scene s;
    s.time_step = 1e-5;
    s.end_time = 0.1;
    s.save_interval = 0.1;
    s.gravity = {0, 0, -9.81};
    s.materials.push_back({"m", 2500, 1e7, 0.3, {}});
    ParticleInit p;
    p.radius = p.contact_radius = 1e-3;
    p.position = x;
    p.velocity = v;
    s.particles.push_back(p);
    return s;
}

TEST(Simulator, FreeFallIsExactForLeapFrog) {
    const Vec3 x0{0.1, 0.2, 0.3}, v0{0.5, -0.2, 1.0};
    sim::Simulator sim(one_particle(x0, v0), {1});
    sim.advance_to(0.05);
    EXPECT_EQ(sim.step_count(), 5000u);
    const Frame f = sim.frame();
    const real t = f.time;
    EXPECT_NEAR(f.position[0].x, x0.x + v0.x * t, 1e-12);
    EXPECT_NEAR(f.position[0].z, x0.z + v0.z * t - 0.5 * 9.81 * t * t, 1e-12);
    // Half-step velocity: v(t - dt/2).
    EXPECT_NEAR(f.velocity[0].z, v0.z - 9.81 * (t - 0.5e-5), 1e-12);
}

TEST(Simulator, ParticlesLeavingTheDomainAreDeactivatedAndCounted) {
    Scene s = one_particle({0, 0, 0}, {0, 0, 1});
    ParticleInit p = s.particles[0];
    p.position = {0.5, 0, 0};
    p.velocity = {};
    s.particles.push_back(p);  // this one stays
    s.gravity = {};
    s.domain.enabled = true;
    s.domain.min = {-1, -1, -0.01};
    s.domain.max = {1, 1, 0.01};
    sim::Simulator sim(s, {1});
    sim.advance_to(0.02);
    const Frame f = sim.frame();
    EXPECT_EQ(f.active[0], 0);
    EXPECT_EQ(f.active[1], 1);
    EXPECT_EQ(sim.stats().lost_particles, 1u);
    EXPECT_EQ(sim.stats().active_particles, 1u);
    EXPECT_NEAR(f.position[0].z, 0.01, 2e-5);  // frozen where it left
}

TEST(Simulator, ElasticCollisionsConserveEnergyAndMomentum) {
    Scene s = one_particle({0, 0, 0}, {1, 0, 0});
    s.gravity = {};
    s.time_step = 2e-7;
    s.interactions.fallback = {1.0, 0.0, 0.0};
    ParticleInit p = s.particles[0];
    p.position = {3e-3, 0.4e-3, 0};
    p.velocity = {-1, 0, 0};
    s.particles.push_back(p);
    sim::Simulator sim(s, {2});
    sim.advance_to(2e-3);
    const Frame f = sim.frame();
    const real ke = norm2(f.velocity[0]) + norm2(f.velocity[1]);
    EXPECT_NEAR(ke, 2.0, 1e-6);
    EXPECT_NEAR(norm(f.velocity[0] + f.velocity[1]), 0.0, 1e-12);
    EXPECT_GT(std::abs(f.velocity[0].y), 0.1) << "the oblique collision deflects";
}

TEST(Simulator, WallReactionBalancesParticleWeightAtRest) {
    Scene s = one_particle({0, 0, 0.99e-3}, {});
    s.interactions.fallback = {0.3, 0.5, 0.0};
    WallSpec w;
    w.name = "floor";
    w.mesh = geometry::make_plane({0, 0, 0}, {0, 0, 1}, 0.01, 2);
    s.walls.push_back(w);
    sim::Simulator sim(s, {1});
    sim.advance_to(0.05);
    const Frame f = sim.frame();
    const real weight = 2500 * 4.0 / 3.0 * M_PI * 1e-9 * 9.81;
    EXPECT_NEAR(f.walls[0].force.z, -weight, 1e-3 * weight);
    EXPECT_NEAR(f.force[0].z, weight, 1e-3 * weight);
    EXPECT_EQ(f.contacts_pw, 1u);
}

TEST(Simulator, BlowUpIsReportedWithParticleAndTime) {
    Scene s = one_particle({0, 0, 0}, {});
    s.gravity = {0, 0, std::numeric_limits<real>::infinity()};
    sim::Simulator sim(s, {1});
    try {
        sim.step();
        FAIL() << "expected SimulationError";
    } catch (const SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find("particle 0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
    }
}

}  // namespace

// SimulatorOptions::profile on the CPU engine: the five phases of its step, each timed, none
// negative, together no longer than the run; without the option no phases.
TEST(Simulator, CpuPhaseTimesCoverTheStepWhenProfiling) {
    const Scene s = one_particle({0, 0, 0}, {0, 0, 1});
    sim::Simulator plain(s, {1, sim::Backend::Cpu});
    plain.advance_to(0.001);
    EXPECT_TRUE(plain.phase_seconds().empty());

    sim::SimulatorOptions o{1, sim::Backend::Cpu};
    o.profile = true;
    sim::Simulator profiled(s, o);
    const auto start = std::chrono::steady_clock::now();
    profiled.advance_to(0.01);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto phases = profiled.phase_seconds();
    ASSERT_EQ(phases.size(), 5u);
    double sum = 0;
    for (const auto& [name, seconds] : phases) {
        EXPECT_FALSE(name.empty());
        EXPECT_GE(seconds, 0) << name;
        sum += seconds;
    }
    EXPECT_GT(sum, 0);
    EXPECT_LE(sum, wall);
}

// The CPU engine skips the per-particle displacement test while a bound on every particle's
// travel since the list build (the sum of the steps' largest |v| dt) stays within half of the
// allowance; the device engine always takes the exact test. Both must rebuild at the same steps.
// Closed form: from rest, leap-frog gives x_n = x_0 - g dt^2 n^2 / 2 exactly, which passes
// half the skin (0.5 * 0.2 * 1 mm) first at n = 452 (n^2 > 2e-4 / (9.81e-10) = 203874); the lists
// are rebuilt at the start of the next step.
TEST(Simulator, RebuildsComeAtTheSameStepsOnBothEnginesAsTheDisplacementsSay) {
    Scene s = one_particle({0, 0, 0}, {});
    s.detection.auto_skin = false;
    s.detection.skin_factor = 0.2;
    ParticleInit p = s.particles[0];
    p.position = {0.01, 0, 0};
    p.velocity = {0, 0, 0.01};  // rises, turns, falls (past half the skin at ~560 steps)
    s.particles.push_back(p);
    p.position = {-0.01, 0, -0.5 + 5e-5};
    p.velocity = {};  // leaves the domain through its floor after ~320 steps
    s.particles.push_back(p);
    s.domain.enabled = true;
    s.domain.min = {-1, -1, -0.5};
    s.domain.max = {1, 1, 1};
    const auto rebuild_steps = [&](sim::Backend b) {
        sim::Simulator sim(s, {1, b});
        std::vector<std::uint64_t> at;
        std::uint64_t last = 0;
        for (int k = 0; k < 3000; ++k) {
            sim.step();
            if (sim.stats().verlet_rebuilds != last) at.push_back(sim.step_count());
            last = sim.stats().verlet_rebuilds;
        }
        EXPECT_EQ(sim.stats().lost_particles, 1u);
        return at;
    };
    const std::vector<std::uint64_t> cpu = rebuild_steps(sim::Backend::Cpu);
    ASSERT_GE(cpu.size(), 3u);
    EXPECT_EQ(cpu[0], 1u);    // the first step's lists
    EXPECT_EQ(cpu[1], 453u);  // the step after the displacement passed half the skin
    EXPECT_EQ(cpu, rebuild_steps(sim::Backend::DeviceHost));
}
