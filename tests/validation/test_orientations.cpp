// simulation.orientations (Scene::orientations, docs/scene.md#simulation-required). Nothing of a
// sphere's dynamics reads its orientation, so turning it off must leave every orientation as the
// scene gave it and change no other bit: positions, velocities, spins, forces, contact springs.
// On, the spinning particles' orientations turn. Runs on every backend (backend.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kSpacing = 1.1e-3;  // m, of the lattice
constexpr int kNx = 8, kNy = 6, kNz = 4;

// 192 spheres (r 0.45-0.55 mm) on a jittered lattice falling into an open box with random
// velocities and spins; every third starts turned by a random unit quaternion.
Scene spinning_bed() {
    Scene s = settling_scene();
    std::mt19937_64 rng(5);
    auto u = [&] { return uniform01(rng) - 0.5; };
    for (int k = 0; k < kNz; ++k)
        for (int j = 0; j < kNy; ++j)
            for (int i = 0; i < kNx; ++i) {
                const Vec3 x{(i + 0.5) * kSpacing + 0.1e-3 * u(), (j + 0.5) * kSpacing + 0.1e-3 * u(),
                             (k + 0.5) * kSpacing + 0.01e-3};
                ParticleInit p = sphere(0.5e-3 + 0.1e-3 * u(), x, {0.4 * u(), 0.4 * u(), -0.2});
                p.angular_velocity = {200 * u(), 200 * u(), 200 * u()};
                if (s.particles.size() % 3 == 0) {
                    Quat q{u(), u(), u(), u()};
                    const real n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
                    p.orientation = {q.w / n, q.x / n, q.y / n, q.z / n};
                }
                s.particles.push_back(p);
            }
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {kNx * kSpacing, kNy * kSpacing, 30e-3}, true), 0));
    return s;
}

Frame run(Scene s, bool orientations, std::uint64_t steps) {
    s.orientations = orientations;
    sim::Simulator sim(s, options(2));
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

// 1,500 steps (3 ms): the bed lands, its particles collide, slide and roll on each other and the floor.
constexpr std::uint64_t kSteps = 1500;

TEST(Orientations, OffKeepsTheStartOrientationsAndEveryOtherBit) {
    const Scene s = spinning_bed();
    const Frame on = run(s, true, kSteps);
    const Frame off = run(s, false, kSteps);
    ASSERT_EQ(on.orientation.size(), s.particles.size());
    ASSERT_GT(on.contacts_pp + on.contacts_pw, 50u) << "the bed should have landed";
    std::size_t turned = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        EXPECT_TRUE(same_bits(off.orientation[i], s.particles[i].orientation)) << "particle " << i;
        if (!same_bits(on.orientation[i], s.particles[i].orientation)) ++turned;
        const Quat& q = on.orientation[i];
        EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-12) << "particle " << i;
    }
    EXPECT_EQ(turned, s.particles.size()) << "every particle spins from the start";
    // Everything but the orientations: the same bits.
    Frame same = off;
    same.orientation = on.orientation;
    expect_same_frame(on, same, "orientations off against on");
}

}  // namespace
