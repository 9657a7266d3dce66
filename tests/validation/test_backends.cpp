// The engines give the same answers: few-body cases agree with the CPU
// engine to 1e-9 relative, bulk cases agree statistically, and two runs on
// one backend are bitwise identical. On the CPU backend, the comparison
// partner is the device engine compiled for the host.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

sim::Backend other_backend() { return test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : test_backend(); }

Frame run(const Scene& s, sim::Backend b, std::uint64_t steps, int threads = 1) {
    sim::Simulator sim(s, {threads, b});
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

void expect_close(const std::vector<Vec3>& a, const std::vector<Vec3>& b, real scale, const char* what) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_LE(norm(a[i] - b[i]), 1e-9 * scale) << what << " of particle " << i;
}

// An oblique sphere-wall impact (Chung & Ooi test 4 at 40 degrees) and a
// sphere-sphere collision with spin: the few-body cases.
Scene few_body() {
    Scene s = base_scene(2e-8, 1.0);
    s.materials.push_back(material("alumina", 3.8e11, 0.23, 4000));
    s.interactions.fallback = {0.98, 0.092, 0.01};
    const real th = 40 * M_PI / 180;
    s.particles.push_back(sphere(2.5e-3, {0.1, 0.2, 2.5e-3 + 1e-9}, {3.9 * std::sin(th), 0, -3.9 * std::cos(th)}));
    s.particles.push_back(sphere(2.5e-3, {0.3, 0.3, 0.01}, {0.5, 0.1, 0}));
    s.particles.push_back(sphere(2.0e-3, {0.3 + 5.0e-3, 0.3 + 1e-3, 0.01}, {-0.5, 0, 0}));
    s.particles.back().angular_velocity = {0, 100, 50};
    s.walls.push_back(wall(fan_plane(1.0, 0.0), 0));
    return s;
}

TEST(Backends, FewBodyCasesAgreeWithTheCpuEngine) {
    const Scene s = few_body();
    const std::uint64_t steps = 60000;  // both contacts start and end
    const Frame a = run(s, sim::Backend::Cpu, steps);
    const Frame b = run(s, other_backend(), steps);
    ASSERT_GT(std::abs(a.angular_velocity[0].y), 100.0) << "the impact must have happened";
    expect_close(a.position, b.position, 1e-2, "position");
    expect_close(a.velocity, b.velocity, 4.0, "velocity");
    expect_close(a.angular_velocity, b.angular_velocity, 600.0, "angular velocity");
}

Scene bulk() {
    Scene s = settling_scene();
    std::mt19937_64 rng(7);
    auto u = [&] { return uniform01(rng); };
    const real d = 1.2e-3;
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i)
                s.particles.push_back(sphere(0.45e-3 + 0.1e-3 * u(),
                                             {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d + 0.2e-3},
                                             {0.1 * (u() - 0.5), 0.1 * (u() - 0.5), -0.3 * u()}));
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {10 * d, 10 * d, 20 * d}, true), 0));
    return s;
}

// The bulk case with the EPSD rolling model in both families (rolling_model: epsd, mu_r 0.05):
// every contact keeps a rolling spring, the device engine's optional per-slot array.
Scene bulk_epsd() {
    Scene s = bulk();
    s.interactions.fallback.rolling_friction = 0.05;
    s.particle_particle = {{"hertz_mindlin", {{"rolling_model", 1}}}};
    s.particle_wall = {{"hertz_mindlin", {{"rolling_model", 1}}}};
    return s;
}

// Largest |M_k| among rolling springs, N m.
real largest(const std::vector<Vec3>& springs) {
    real m = 0;
    for (const Vec3& v : springs) m = std::max(m, norm(v));
    return m;
}

struct BulkState {
    real z_cm, ke;
    std::uint64_t contacts;
};
BulkState bulk_state(const Scene& s, const Frame& f) {
    BulkState b{0, 0, f.contacts_pp};
    for (std::size_t i = 0; i < f.position.size(); ++i) {
        const real r = s.particles[i].radius;
        b.z_cm += f.position[i].z / f.position.size();
        b.ke += 0.5 * 2500 * 4.0 / 3.0 * M_PI * r * r * r * norm2(f.velocity[i]);
    }
    return b;
}

TEST(Backends, BulkCaseAgreesStatistically) {
    const Scene s = bulk();
    const std::uint64_t steps = 8000;
    const BulkState a = bulk_state(s, run(s, sim::Backend::Cpu, steps));
    const BulkState b = bulk_state(s, run(s, other_backend(), steps, 2));
    ASSERT_GT(a.contacts, 300u);
    EXPECT_NEAR(b.z_cm, a.z_cm, 5e-3 * a.z_cm);  // packing height within 0.5 %
    EXPECT_NEAR(b.ke, a.ke, 0.05 * a.ke);        // kinetic energy within 5 %
    EXPECT_NEAR(static_cast<real>(b.contacts), static_cast<real>(a.contacts),
                0.05 * a.contacts);  // contacts within 5 %
}

TEST(Backends, TwoRunsOnOneBackendAreBitwiseIdentical) {
    const Scene s = bulk();
    const Frame a = run(s, test_backend(), 4000, 2);
    const Frame b = run(s, test_backend(), 4000, 2);
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.force, b.force));
}

}  // namespace

namespace {

// The device engine compiled for the host performs the very same floating-
// point operations in the same order as the CPU engine: same bits.
TEST(Backends, DeviceOnHostMatchesTheCpuEngineBitwise) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA: compared to 1e-9 above";
    const Scene s = bulk();
    const Frame a = run(s, sim::Backend::Cpu, 6000, 2);
    const Frame b = run(s, sim::Backend::DeviceHost, 6000, 1);
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.orientation, b.orientation));
    EXPECT_TRUE(same_bits(a.force, b.force));
    EXPECT_TRUE(same_bits(a.torque, b.torque));
    ASSERT_EQ(a.walls.size(), b.walls.size());
    EXPECT_EQ(std::memcmp(&a.walls[0].force, &b.walls[0].force, sizeof(Vec3)), 0);
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
}

// The same with rolling springs: the device engine keeps them in a per-slot array of its own,
// carried over at every list rebuild; with the springs lost or reset the spins would differ.
TEST(Backends, DeviceOnHostMatchesTheCpuEngineBitwiseWithRollingSprings) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA: compared to 1e-9 above";
    const Scene s = bulk_epsd();
    const Frame a = run(s, sim::Backend::Cpu, 6000, 2);
    const Frame b = run(s, sim::Backend::DeviceHost, 6000, 1);
    ASSERT_GT(a.history.pair_count(), 200u);  // a bed in contact (290 pairs in range at the end)
    ASSERT_EQ(a.history.pair_rolling.size(), a.history.pair_count());
    ASSERT_EQ(a.history.wall_rolling.size(), a.history.wall_count());
    // The cap M_max = mu_r F_n R* is 0.05 x 1.3e-5 N x 2.5e-4 m = 1.6e-10 N m for one particle's
    // weight at a pair (R* = R/2 = 0.25 mm; twice that at a wall); the impacts of the falling bed
    // load the springs more (1e-8 N m seen).
    EXPECT_GT(largest(a.history.pair_rolling), 1e-10);
    EXPECT_GT(largest(a.history.wall_rolling), 1e-10);
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.torque, b.torque));
    EXPECT_EQ(a.history.pair_ids, b.history.pair_ids);
    EXPECT_EQ(a.history.wall_ids, b.history.wall_ids);
    EXPECT_TRUE(same_bits(a.history.pair_rolling, b.history.pair_rolling));
    EXPECT_TRUE(same_bits(a.history.wall_rolling, b.history.wall_rolling));
}

}  // namespace

namespace {

// The device engine counts its own memory (arrays and Thrust's temporaries),
// the same count on CUDA and on the host. Issue 3 budgets 600 B per
// particle; a settled bed with its contact lists must stay within it.
TEST(Backends, DeviceEngineMemoryPerParticleIsWithinBudget) {
    const sim::Backend b = test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : test_backend();
    const Scene s = bulk();
    sim::Simulator sim(s, {1, b});
    for (int k = 0; k < 8000; ++k) sim.step();
    const sim::DeviceMemory m = sim.device_memory();
    const double n = static_cast<double>(s.particles.size());
    ASSERT_GT(sim.stats().contacts_pp, 300u);
    // Per particle alone: id, x, v, w, f, t, x at build, q, radii, masses, inertia, ... >= 250 B.
    EXPECT_GE(m.current_bytes / n, 250.0);
    EXPECT_GE(m.peak_bytes, m.current_bytes);
    EXPECT_LE(m.peak_bytes / n, 600.0) << "current " << m.current_bytes / n << " B per particle";
    RecordProperty("device_bytes_per_particle", std::to_string(m.current_bytes / n));
    RecordProperty("device_peak_bytes_per_particle", std::to_string(m.peak_bytes / n));
}

// A device memory limit lowers the skin instead of failing: the lists of a
// large skin would not fit, so the engine caps the skin, stays within the
// limit, and gives the same bits (results never depend on the skin).
void expect_memory_limit_lowers_the_skin(Scene (*scene)()) {
    const sim::Backend b = other_backend();
    Scene wide_scene = scene(), narrow_scene = scene();
    wide_scene.detection.auto_skin = narrow_scene.detection.auto_skin = false;
    wide_scene.detection.skin_factor = 1.0;  // every face neighbour of the lattice is in the list
    narrow_scene.detection.skin_factor = 0.1;
    // One engine at a time: the memory meter is process-wide.
    struct Run {
        Frame frame;
        sim::StepStats stats;
        std::size_t peak;
    };
    auto run_with = [](const Scene& s, sim::SimulatorOptions o) {
        sim::Simulator sim(s, o);
        for (int k = 0; k < 1500; ++k) sim.step();
        return Run{sim.frame(), sim.stats(), sim.device_memory().peak_bytes};
    };
    const Run wide = run_with(wide_scene, {1, b}), narrow = run_with(narrow_scene, {1, b});
    ASSERT_LT(narrow.peak, 0.8 * wide.peak) << "the skin must matter for the test to mean anything";
    EXPECT_EQ(wide.stats.skin_memory_cap, 0.0);

    sim::SimulatorOptions o{1, b};
    o.device_memory_limit = (narrow.peak + wide.peak) / 2;
    const Run capped = run_with(wide_scene, o);
    EXPECT_GT(capped.stats.skin_memory_cap, 0.0);
    EXPECT_LT(capped.stats.skin, wide.stats.skin);
    EXPECT_LE(capped.peak, o.device_memory_limit)
        << "the build's peak estimate (DeviceEngine::pair_build_peak) is below the real peak";
    const Frame &a = wide.frame, &c = capped.frame;
    EXPECT_TRUE(same_bits(a.position, c.position));
    EXPECT_TRUE(same_bits(a.velocity, c.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, c.angular_velocity));
    EXPECT_EQ(a.contacts_pp, c.contacts_pp);
}
TEST(Backends, DeviceMemoryLimitLowersTheSkinAndKeepsTheResults) { expect_memory_limit_lowers_the_skin(bulk); }
// With rolling springs the pair slots are 24 B larger (DeviceEngine::pair_build_peak counts them).
TEST(Backends, DeviceMemoryLimitLowersTheSkinAndKeepsTheResultsWithRollingSprings) {
    expect_memory_limit_lowers_the_skin(bulk_epsd);
}

// No skin fits a limit below what the particles alone need: a clear error at
// the first list build, with the numbers, not an allocation failure.
TEST(Backends, DeviceMemoryLimitTooSmallForAnySkinIsAClearError) {
    sim::SimulatorOptions o{1, other_backend()};
    o.device_memory_limit = 1000;
    sim::Simulator sim(bulk(), o);
    try {
        sim.step();
        FAIL() << "expected a DeviceMemoryError";
    } catch (const DeviceMemoryError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("device memory limit of 0.001 MB is too small"), std::string::npos) << what;
        EXPECT_NE(what.find("smallest skin"), std::string::npos) << what;
        EXPECT_NE(what.find("1200 particles"), std::string::npos) << what;
    }
}

// The CPU engine has no device memory.
TEST(Backends, CpuEngineReportsNoDeviceMemory) {
    sim::Simulator sim(bulk(), {1, sim::Backend::Cpu});
    sim.step();
    EXPECT_EQ(sim.device_memory().peak_bytes, 0u);
}

}  // namespace
