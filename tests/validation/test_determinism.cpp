// Results are bitwise identical for any number of threads and any Verlet
// skin (including the auto-tuned one): forces are summed per particle in
// partner order, never in the order threads or neighbour lists happen to
// produce.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// A polydisperse, jittered block of spheres falling into a box: contacts
// between particles and with facets, edges and corners of the walls.
Scene bulk_scene() {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.materials.push_back(material("b", 1e8, 0.25, 4000));
    s.interactions.fallback = {0.5, 0.5, 0.05};
    std::mt19937_64 rng(42);
    auto uniform = [&] { return uniform01(rng); };
    const real d = 1.2e-3;
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i) {
                const real r = 0.4e-3 + 0.15e-3 * uniform();
                const Vec3 x{(i + 0.5) * d + 1e-4 * uniform(), (j + 0.5) * d + 1e-4 * uniform(),
                             (k + 0.5) * d + 1e-4 * uniform()};
                const Vec3 v{0.2 * (uniform() - 0.5), 0.2 * (uniform() - 0.5), -0.2 - 0.3 * uniform()};
                s.particles.push_back(sphere(r, x, v, (i + j + k) % 2));
                s.particles.back().angular_velocity = {10 * uniform(), 0, -5 * uniform()};
            }
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {10 * d, 10 * d, 20 * d}, true), 0));
    return s;
}

Frame run(int threads, bool auto_skin, real skin_factor, std::uint64_t steps) {
    Scene s = bulk_scene();
    s.detection.auto_skin = auto_skin;
    s.detection.skin_factor = skin_factor;
    sim::Simulator sim(s, options(threads));
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

void expect_identical(const Frame& a, const Frame& b) {
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.orientation, b.orientation));
    EXPECT_TRUE(same_bits(a.force, b.force));
    EXPECT_TRUE(same_bits(a.torque, b.torque));
    ASSERT_EQ(a.walls.size(), b.walls.size());
    for (std::size_t w = 0; w < a.walls.size(); ++w) {
        EXPECT_EQ(std::memcmp(&a.walls[w].force, &b.walls[w].force, sizeof(Vec3)), 0);
        EXPECT_EQ(std::memcmp(&a.walls[w].torque, &b.walls[w].torque, sizeof(Vec3)), 0);
    }
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
}

constexpr std::uint64_t kSteps = 6000;  // the block lands and compacts: many contacts open and close

TEST(Determinism, SameBitsForOneAndTwoThreadsAndAnySkin) {
    const Frame ref = run(1, false, 0.2, kSteps);
    ASSERT_GT(ref.contacts_pp, 100u) << "scene too quiet to test anything";
    ASSERT_GT(ref.contacts_pw, 50u);
    {
        SCOPED_TRACE("2 threads");
        expect_identical(ref, run(2, false, 0.2, kSteps));
    }
    {
        SCOPED_TRACE("small skin");
        expect_identical(ref, run(1, false, 0.03, kSteps));
    }
    {
        SCOPED_TRACE("large skin, 2 threads");
        expect_identical(ref, run(2, false, 1.0, kSteps));
    }
    {
        SCOPED_TRACE("auto skin, 2 threads");
        expect_identical(ref, run(2, true, 0.2, kSteps));
    }
}

}  // namespace

namespace {

// A plane wall moving into a resting sphere: the contact must be found
// whatever the skin (the rebuild rule counts wall motion too), with the
// same bits.
Frame moving_wall_run(real skin_factor) {
    Scene s = base_scene(1e-6, 1.0);
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.3, 0.0};
    s.particles.push_back(sphere(1e-3, {0.2e-3, 0.1e-3, 1e-3}, {}));
    WallSpec w = wall(fan_plane(0.01, -4e-3), 0);
    w.velocity = {0, 0, 1.0};  // reaches the sphere after 4 ms
    w.angular_velocity = {0, 0, 2.0};
    s.walls.push_back(w);
    s.detection.auto_skin = false;
    s.detection.skin_factor = skin_factor;
    sim::Simulator sim(s, options(1));
    sim.advance_to(6e-3);
    return sim.frame();
}

TEST(Determinism, MovingWallContactIndependentOfSkin) {
    const Frame a = moving_wall_run(0.02);
    const Frame b = moving_wall_run(1.5);
    EXPECT_GT(a.velocity[0].z, 0.5) << "the moving wall must have pushed the sphere";
    EXPECT_GT(norm(a.angular_velocity[0]), 0.0) << "the rotating wall must have spun the sphere";
    expect_identical(a, b);
}

}  // namespace

// The CPU engine's pair pass in SIMD lanes (sim/cpu/contact_lanes.hpp) against one contact at a
// time (KIESEL_CONTACT_LANES=0) and against the device engine compiled for the host, which never
// uses lanes: the same bits. The lanes apply to Hertz-Mindlin without rolling friction, so the
// block's rolling friction is taken out; its two materials give each lane of a pack its own
// parameters, and the landing makes contacts open, close and slide (the Coulomb cap).
namespace {
Frame run_without_rolling(const sim::SimulatorOptions& o, bool lanes, std::uint64_t steps) {
    Scene s = bulk_scene();
    s.interactions.fallback.rolling_friction = 0;
    if (lanes)
        unsetenv("KIESEL_CONTACT_LANES");
    else
        setenv("KIESEL_CONTACT_LANES", "0", 1);
    sim::Simulator sim(s, o);
    unsetenv("KIESEL_CONTACT_LANES");
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}
}  // namespace

TEST(ContactLanes, SameBitsAsOneContactAtATimeAndTheDeviceEngine) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "compares the CPU engine's two pair passes";
    constexpr std::uint64_t steps = 3000;
    const Frame lanes = run_without_rolling({1, sim::Backend::Cpu}, true, steps);
    ASSERT_GT(lanes.contacts_pp, 100u) << "scene too quiet to test anything";
    expect_same_frame(lanes, run_without_rolling({1, sim::Backend::Cpu}, false, steps), "one contact at a time");
    expect_same_frame(lanes, run_without_rolling({2, sim::Backend::Cpu}, true, steps), "lanes, 2 threads");
    expect_same_frame(lanes, run_without_rolling({1, sim::Backend::DeviceHost}, true, steps), "device-host");
}
