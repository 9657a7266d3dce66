// Collision records (docs/scene.md "collisions", sim/collision_tracker.hpp) against the Hertz
// closed form of a normal impact, and their independence of the engine, the thread count and a
// resume.
//
// A single head-on impact of two equal spheres (m* = m/2, R* = R/2) or of a sphere on a plane
// wall of the same material (m* = m, R* = R), E* = E / (2 (1 - nu^2)) in both, at dt = t_c/200:
//  - duration: the record counts whole steps of contact, so it differs from Hertz's
//    t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) by less than 2 dt (the first and last steps);
//  - maximum normal force: the largest force of the steps, below the peak
//    F_max = (4/3) E* sqrt(R*) delta_max^(3/2) by O((dt/t_c)^2) of it, and the approach speed
//    changes by O(dt/t_c) before the peak: within 0.5 %;
//  - elastic (e = 1): the rebound speed equals the impact speed to 1e-3 and the dissipated
//    energy, the sum of -F . v_rel dt, is 0 to 1e-3 of the impact energy 1/2 m* v^2 (the
//    leap-frog work of a conservative force over a whole contact is zero to O(dt^2));
//  - damped (e = 0.5, the Tsuji form of hertz_mindlin, whose restitution is exactly e,
//    docs/models.md): rebound = e impact to 1 % and dissipated = 1/2 m* (v_in^2 - v_out^2) to
//    1 % of 1/2 m* v_in^2 (the speeds are sampled one step inside the contact).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>
#include <vector>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kR = 1e-3, kRho = 2500, kYoung = 7e10, kNu = 0.3, kV = 0.3;

struct Impact {
    std::vector<CollisionRecord> records;
    HertzImpact hertz;
    real dt = 0, m_star = 0;
};

Impact run_impact(bool wall_case, real e) {
    const real m = sphere_mass(kRho, kR);
    const real e_star = kYoung / (2 * (1 - kNu * kNu));
    Impact out;
    out.m_star = wall_case ? m : m / 2;
    const real r_star = wall_case ? kR : kR / 2;
    out.hertz = hertz_impact(e_star, r_star, out.m_star, kV);
    Scene sc = base_scene(out.hertz.contact_time / 200, 1.0);
    out.dt = sc.time_step;
    sc.materials.push_back(material("glass", kYoung, kNu, kRho));
    sc.interactions.fallback = {e, 0.0, 0.0};
    sc.collisions.pairs = sc.collisions.walls = true;
    const real gap = 2e-8;
    if (wall_case) {
        sc.particles.push_back(sphere(kR, {5e-3, 1e-3, kR + gap}, {0, 0, -kV}));
        sc.walls.push_back(wall(fan_plane(0.02, 0.0), 0));
    } else {
        sc.particles = {sphere(kR, {-kR - gap / 2, 0, 0}, {kV / 2, 0, 0}),
                        sphere(kR, {kR + gap / 2, 0, 0}, {-kV / 2, 0, 0})};
    }
    sim::Simulator sim(sc, options(1));
    const auto steps = static_cast<int>(3 * out.hertz.contact_time / out.dt);
    for (int k = 0; k < steps; ++k) sim.step();
    out.records = sim.take_frame().collisions;
    return out;
}

void check_impact(bool wall_case, real e) {
    const Impact r = run_impact(wall_case, e);
    ASSERT_EQ(r.records.size(), 1u);
    const CollisionRecord& c = r.records[0];
    EXPECT_EQ(c.kind, wall_case ? 1 : 0);
    EXPECT_EQ(c.i, 0u);
    EXPECT_EQ(c.j, wall_case ? 0u : 1u);
    const real energy_in = 0.5 * r.m_star * c.impact_normal_velocity * c.impact_normal_velocity;
    const real energy_out = 0.5 * r.m_star * c.rebound_normal_velocity * c.rebound_normal_velocity;
    std::printf(
        "%s e=%.1f: duration %.6e s (Hertz %.6e s, dt %.2e), F_max %.6e N (Hertz %.6e N), "
        "v_in %.6f v_out %.6f m/s, dissipated %.6e J (1/2 m* (v_in^2 - v_out^2) %.6e J)\n",
        wall_case ? "wall" : "pair", e, c.duration(), r.hertz.contact_time, r.dt, c.max_normal_force, r.hertz.force_max,
        c.impact_normal_velocity, c.rebound_normal_velocity, c.dissipated_energy, energy_in - energy_out);
    EXPECT_NEAR(c.impact_normal_velocity, kV, 0.005 * kV);
    EXPECT_NEAR(c.impact_tangential_velocity, 0, 1e-9 * kV);
    EXPECT_LE(c.max_force, c.max_normal_force * (1 + 1e-12));
    if (e == 1) {
        EXPECT_NEAR(c.duration(), r.hertz.contact_time, 2 * r.dt);
        EXPECT_NEAR(c.max_normal_force, r.hertz.force_max, 0.005 * r.hertz.force_max);
        EXPECT_NEAR(c.rebound_normal_velocity, c.impact_normal_velocity, 1e-3 * kV);
        EXPECT_NEAR(c.dissipated_energy, 0, 1e-3 * energy_in);
    } else {
        EXPECT_NEAR(c.rebound_normal_velocity / c.impact_normal_velocity, e, 0.01);
        EXPECT_NEAR(c.dissipated_energy, energy_in - energy_out, 0.01 * energy_in);
        EXPECT_GT(c.dissipated_energy, 0);
    }
    EXPECT_NEAR(c.end_time - c.start_time, c.duration(), 0);
    EXPECT_GT(c.start_time, 0);
}

TEST(Collisions, ElasticPairImpactMatchesHertz) { check_impact(false, 1.0); }
TEST(Collisions, ElasticWallImpactMatchesHertz) { check_impact(true, 1.0); }
TEST(Collisions, DampedPairImpactReboundsWithTheRestitution) { check_impact(false, 0.5); }
TEST(Collisions, DampedWallImpactReboundsWithTheRestitution) { check_impact(true, 0.5); }

// A jittered block of 1200 spheres flying apart and together inside a box (enough for two CPU
// threads: sim::effective_threads), with collisions between particles and with the walls.
Scene bulk_scene() {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.materials.push_back(material("b", 1e8, 0.25, 4000));
    s.interactions.fallback = {0.5, 0.5, 0.05};
    std::mt19937_64 rng(7);
    auto uniform = [&] { return uniform01(rng); };
    const real d = 1.1e-3;
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i) {
                const real r = 0.4e-3 + 0.1e-3 * uniform();
                const Vec3 x{(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d};
                const Vec3 v{2 * (uniform() - 0.5), 2 * (uniform() - 0.5), 2 * (uniform() - 0.5)};
                s.particles.push_back(sphere(r, x, v, (i + j + k) % 2));
                s.particles.back().angular_velocity = {100 * uniform(), 0, -50 * uniform()};
            }
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {10 * d, 10 * d, 13 * d}, true), 0));
    s.collisions.pairs = s.collisions.walls = true;
    return s;
}

constexpr int kBulkSteps = 300;

struct BulkRun {
    std::vector<CollisionRecord> records;
    std::vector<OpenCollision> open;
    int threads = 0;
};

BulkRun run_bulk(sim::Backend backend, int threads) {
    sim::Simulator sim(bulk_scene(), sim::SimulatorOptions{threads, backend});
    BulkRun out;
    for (int k = 0; k < kBulkSteps; ++k) {
        sim.step();
        if (k % 100 == 99) {
            const Frame f = sim.take_frame();
            out.records.insert(out.records.end(), f.collisions.begin(), f.collisions.end());
            out.open = f.history.open_collisions;
        }
    }
    out.threads = sim.threads();
    return out;
}

// The records' fields as bits (memcmp of the structs would compare their padding too).
std::vector<std::uint64_t> bits(const std::vector<CollisionRecord>& v) {
    std::vector<std::uint64_t> out;
    for (const CollisionRecord& r : v) {
        out.insert(out.end(), {r.i, r.j, r.kind});
        for (double x : {r.start_time, r.end_time, r.max_normal_force, r.max_force, r.impact_normal_velocity,
                         r.impact_tangential_velocity, r.rebound_normal_velocity, r.rebound_tangential_velocity,
                         r.dissipated_energy})
            out.push_back(std::bit_cast<std::uint64_t>(x));
    }
    return out;
}
std::vector<std::uint64_t> bits(const std::vector<OpenCollision>& v) {
    std::vector<std::uint64_t> out;
    for (const OpenCollision& r : v) {
        for (double x : {r.max_normal_force, r.max_force, r.impact_normal_velocity, r.impact_tangential_velocity,
                         r.rebound_normal_velocity, r.rebound_tangential_velocity, r.dissipated_energy,
                         r.last_rel_velocity.x, r.last_rel_velocity.y, r.last_rel_velocity.z})
            out.push_back(std::bit_cast<std::uint64_t>(x));
        out.insert(out.end(), {r.i, r.j, r.kind, r.first_step, r.last_step});
    }
    return out;
}
template <class T>
bool same_records(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && bits(a) == bits(b);
}

TEST(Collisions, SameRecordsOnEveryEngineAndThreadCount) {
    // Once, on the cpu backend's pass: it compares the engines itself.
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "compares the engines itself (cpu pass)";
    const BulkRun one = run_bulk(sim::Backend::Cpu, 1);
    const BulkRun two = run_bulk(sim::Backend::Cpu, 2);
    const BulkRun host = run_bulk(sim::Backend::DeviceHost, 2);
    std::printf("bulk: %zu records, %zu open after %d steps (cpu threads %d and %d)\n", one.records.size(),
                one.open.size(), kBulkSteps, one.threads, two.threads);
    ASSERT_GT(one.records.size(), 50u);
    ASSERT_GT(one.open.size(), 10u);
    EXPECT_EQ(two.threads, 2);
    std::size_t walls = 0;
    for (const CollisionRecord& r : one.records) walls += r.kind == 1;
    EXPECT_GT(walls, 0u);
    EXPECT_LT(walls, one.records.size());
    EXPECT_TRUE(same_records(one.records, two.records));
    EXPECT_TRUE(same_records(one.records, host.records));
    EXPECT_TRUE(same_records(one.open, two.open));
    EXPECT_TRUE(same_records(one.open, host.open));
    // In (end time, kind, i, j) order.
    for (std::size_t k = 1; k < one.records.size(); ++k) {
        const CollisionRecord &a = one.records[k - 1], &b = one.records[k];
        EXPECT_TRUE(std::tie(a.end_time, a.kind, a.i, a.j) < std::tie(b.end_time, b.kind, b.i, b.j));
    }
}

TEST(Collisions, ResumedRunGivesTheSameRecords) {
    const Scene scene = bulk_scene();
    sim::Simulator whole(scene, options(2));
    std::vector<CollisionRecord> all;
    Frame at;
    for (int k = 0; k < kBulkSteps; ++k) {
        whole.step();
        if (k == 149) {
            at = whole.take_frame();
            all.insert(all.end(), at.collisions.begin(), at.collisions.end());
        }
    }
    const std::vector<CollisionRecord> after = whole.take_frame().collisions;
    ASSERT_GT(at.history.open_collisions.size(), 0u);
    sim::Simulator resumed(scene, options(2), at);
    while (resumed.step_count() < static_cast<std::uint64_t>(kBulkSteps)) resumed.step();
    const Frame f = resumed.take_frame();
    ASSERT_GT(after.size(), 0u);
    EXPECT_TRUE(same_records(f.collisions, after));
    EXPECT_TRUE(same_records(f.history.open_collisions, whole.frame().history.open_collisions));
}

TEST(Collisions, ThresholdsKeepOnlyTheStrongOnes) {
    Scene scene = bulk_scene();
    sim::Simulator all(scene, options(1));
    scene.collisions.min_impact_speed = 0.5;
    scene.collisions.walls = false;
    sim::Simulator fast(scene, options(1));
    for (int k = 0; k < 200; ++k) all.step(), fast.step();
    std::vector<CollisionRecord> expected;
    for (const CollisionRecord& r : all.take_frame().collisions)
        if (r.kind == 0 && r.impact_normal_velocity >= 0.5) expected.push_back(r);
    const std::vector<CollisionRecord> got = fast.take_frame().collisions;
    ASSERT_GT(expected.size(), 0u);
    EXPECT_TRUE(same_records(got, expected));
}

}  // namespace
