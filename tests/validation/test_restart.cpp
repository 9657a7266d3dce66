// A run continued from a saved frame (state + contact history) is bitwise
// identical to the run that never stopped, on every backend.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

Scene restart_scene() {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.materials.push_back(material("b", 1e8, 0.25, 4000));
    s.interactions.fallback = {0.5, 0.5, 0.05};
    s.detection.auto_skin = true;
    std::mt19937_64 rng(11);
    auto u = [&] { return uniform01(rng); };
    const real d = 1.2e-3;
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i)
                s.particles.push_back(sphere(0.45e-3 + 0.1e-3 * u(),
                                             {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d + 0.1e-3},
                                             {0.2 * (u() - 0.5), 0.2 * (u() - 0.5), -0.3 * u()}, (i + k) % 2));
    WallSpec box = wall(geometry::make_box({0, 0, 0}, {8 * d, 8 * d, 20 * d}, true), 0);
    s.walls.push_back(box);
    WallSpec paddle = wall(geometry::make_plane({4 * d, 4 * d, 3 * d}, {1, 0, 0}, 2 * d, 2), 1);
    paddle.angular_velocity = {0, 0, 20};  // a stirrer: moving-wall contacts
    paddle.rotation_center = {4 * d, 4 * d, 0};
    s.walls.push_back(paddle);
    return s;
}

TEST(Restart, ContinuedRunIsBitwiseIdenticalToTheUninterruptedOne) {
    const Scene s = restart_scene();
    sim::Simulator whole(s, options(2));
    for (int k = 0; k < 7000; ++k) whole.step();
    const Frame reference = whole.frame();

    sim::Simulator first(s, options(2));
    for (int k = 0; k < 4321; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_TRUE(saved.history.valid);
    ASSERT_GT(saved.history.pair_count(), 50u) << "the restart must carry real contact springs";
    ASSERT_GT(saved.history.wall_count(), 10u);

    sim::Simulator resumed(s, options(1), saved);
    EXPECT_EQ(resumed.step_count(), 4321u);
    // `kiesel run --resume` saves the state it resumed from before the first step.
    const Frame at_resume = resumed.frame();
    EXPECT_TRUE(same_bits(at_resume.position, saved.position));
    EXPECT_TRUE(same_bits(at_resume.velocity, saved.velocity));
    EXPECT_TRUE(same_bits(at_resume.force, saved.force));
    EXPECT_TRUE(same_bits(at_resume.torque, saved.torque));
    EXPECT_EQ(at_resume.contacts_pp, saved.contacts_pp);
    EXPECT_EQ(at_resume.contacts_pw, saved.contacts_pw);
    ASSERT_EQ(at_resume.walls.size(), saved.walls.size());
    for (std::size_t w = 0; w < saved.walls.size(); ++w) {
        EXPECT_EQ(std::memcmp(&at_resume.walls[w].force, &saved.walls[w].force, sizeof(Vec3)), 0) << "wall " << w;
        EXPECT_EQ(std::memcmp(&at_resume.walls[w].torque, &saved.walls[w].torque, sizeof(Vec3)), 0) << "wall " << w;
    }
    EXPECT_EQ(at_resume.history.pair_count(), saved.history.pair_count());
    while (resumed.step_count() < 7000) resumed.step();
    const Frame f = resumed.frame();
    EXPECT_EQ(f.time, reference.time);
    EXPECT_TRUE(same_bits(f.position, reference.position));
    EXPECT_TRUE(same_bits(f.velocity, reference.velocity));
    EXPECT_TRUE(same_bits(f.angular_velocity, reference.angular_velocity));
    EXPECT_TRUE(same_bits(f.orientation, reference.orientation));
    EXPECT_TRUE(same_bits(f.force, reference.force));
    EXPECT_TRUE(same_bits(f.torque, reference.torque));
    EXPECT_TRUE(same_bits(f.history.pair_tangential, reference.history.pair_tangential));
    EXPECT_EQ(f.history.pair_ids, reference.history.pair_ids);
    EXPECT_EQ(f.history.wall_ids, reference.history.wall_ids);
}

TEST(Restart, RejectsAFrameWithoutHistoryOrOfAnotherScene) {
    const Scene s = restart_scene();
    sim::Simulator first(s, options(1));
    first.step();
    Frame saved = first.frame();
    Frame no_history = saved;
    no_history.history.valid = false;
    EXPECT_THROW(sim::Simulator(s, options(1), no_history), kiesel::InputError);
    Frame fewer = saved;
    fewer.position.pop_back();
    EXPECT_THROW(sim::Simulator(s, options(1), fewer), kiesel::InputError);
}

}  // namespace
