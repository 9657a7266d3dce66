// The size levels of the contact search (nsearch/cell_levels.hpp) change no bit: a B3-like
// bed (spheres of 1 mm and 10 mm, a size ratio of 10) run with the levels and with the single
// grid (KIESEL_SINGLE_GRID=1) ends on the same bits, on the engine under test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>

#include "kiesel/geometry/shapes.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// Four spheres of d = 10 mm on the floor of a 20.4 x 20.4 mm box, small ones (d = 1 mm) on a
// 1.02 mm lattice around them, all moving down and sideways at up to 0.3 m/s, under gravity.
Scene bimodal_bed() {
    Scene s = settling_scene();
    std::mt19937_64 rng(21);
    auto u = [&] { return uniform01(rng); };
    auto v = [&] { return Vec3{0.2 * (u() - 0.5), 0.2 * (u() - 0.5), -0.3 * u()}; };
    const Vec3 large[4] = {{5.15e-3, 5.15e-3, 5.1e-3},
                           {15.25e-3, 5.15e-3, 5.1e-3},
                           {5.15e-3, 15.25e-3, 5.1e-3},
                           {15.25e-3, 15.25e-3, 5.1e-3}};
    for (const Vec3& c : large) s.particles.push_back(sphere(5e-3, c, v()));
    const real d = 1.02e-3;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 20; ++i) {
                const Vec3 x{(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d + 0.01e-3};
                bool free = true;
                for (const Vec3& c : large) free = free && norm(x - c) > 5.55e-3;
                if (free) s.particles.push_back(sphere(0.5e-3, x, v()));
            }
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {20 * d, 20 * d, 30e-3}, true), 0));
    return s;
}

Frame run_with(const Scene& s, bool single_grid, std::uint64_t steps) {
    if (single_grid)
        setenv("KIESEL_SINGLE_GRID", "1", 1);
    else
        unsetenv("KIESEL_SINGLE_GRID");
    sim::Simulator sim(s, options(2));
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    unsetenv("KIESEL_SINGLE_GRID");
    return sim.frame();
}

TEST(Multigrid, BimodalBedGivesTheSameBitsWithAndWithoutSizeLevels) {
    const Scene s = bimodal_bed();
    // The search does use levels on this bed.
    {
        std::vector<Vec3> x;
        std::vector<real> cr;
        for (const auto& p : s.particles) {
            x.push_back(p.position);
            cr.push_back(p.radius);
        }
        const std::vector<std::uint8_t> active(x.size(), 1);
        nsearch::PairList pairs;
        nsearch::CellList cells;
        unsetenv("KIESEL_SINGLE_GRID");
        nsearch::build_pair_list(pairs, cells, {x.data(), cr.data(), active.data(), x.size(), 5e-5, 1});
        ASSERT_EQ(cells.levels.plan.count, 2);
    }
    const std::uint64_t steps = 3000;
    const Frame a = run_with(s, false, steps);
    const Frame b = run_with(s, true, steps);
    // Collisions last some 10 us at these speeds: over a hundred at any moment (128 at the end).
    ASSERT_GT(a.contacts_pp, 100u) << "the bed must be in contact";
    ASSERT_GT(a.contacts_pw, 20u);
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.force, b.force));
    EXPECT_TRUE(same_bits(a.torque, b.torque));
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
}

}  // namespace

namespace {

// With size levels the device engine compiled for the host still gives the CPU engine's bits.
TEST(Multigrid, BimodalBedDeviceOnHostMatchesTheCpuEngineBitwise) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA";
    const Scene s = bimodal_bed();
    unsetenv("KIESEL_SINGLE_GRID");
    auto run = [&](sim::Backend b) {
        sim::Simulator sim(s, {1, b});
        for (int k = 0; k < 3000; ++k) sim.step();
        return sim.frame();
    };
    const Frame a = run(sim::Backend::Cpu);
    const Frame b = run(sim::Backend::DeviceHost);
    ASSERT_GT(a.contacts_pp, 100u);
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.force, b.force));
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
}

}  // namespace
