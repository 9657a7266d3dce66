// The CPU engine's fused step (CpuEngine::fused_step, docs/models.md): the lane pass and the
// gather in one sweep, each particle integrated as soon as no row still to come reads it. It
// changes no bit: the same frames as two passes (KIESEL_FUSED_STEP=0) for 1 and 2 threads, with
// particles leaving the domain on the way, and the same report when a pair overlaps too deeply
// (as one contact at a time gives it too).
// A particle integrated one row too early would move under a partner's row still to come, and
// these comparisons fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kSpacing = 1.1e-3;  // m, of the lattice

// 3,600 spheres (r 0.45-0.55 mm) on a jittered 40 x 30 x 3 lattice in a flat open box, falling
// onto its floor and onto each other under gravity, their ids shuffled (the engine re-sorts
// them). A flat bed keeps the list's lag small beside a thread's rows, so that most particles
// are integrated inside the sweep. Every 20th particle of the top layer flies up at 1.5 m/s out
// of the domain, whose top is 0.7 mm above that layer.
Scene flat_bed() {
    Scene s = settling_scene();
    std::mt19937_64 rng(11);
    auto u = [&] { return uniform01(rng); };
    const int nx = 40, ny = 30, nz = 3;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 x{(i + 0.5) * kSpacing + 0.1e-3 * (u() - 0.5), (j + 0.5) * kSpacing + 0.1e-3 * (u() - 0.5),
                             (k + 0.5) * kSpacing + 0.01e-3};
                Vec3 v{0.4 * (u() - 0.5), 0.4 * (u() - 0.5), -0.4 * u()};
                if (k == nz - 1 && (i + j) % 20 == 0) v = {0, 0, 1.5};
                s.particles.push_back(sphere(0.45e-3 + 0.1e-3 * u(), x, v));
            }
    std::shuffle(s.particles.begin(), s.particles.end(), rng);
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {nx * kSpacing, ny * kSpacing, 30e-3}, true), 0));
    s.domain.enabled = true;
    s.domain.min = {-1e-3, -1e-3, -1e-3};
    s.domain.max = {nx * kSpacing + 1e-3, ny * kSpacing + 1e-3, (nz - 0.5) * kSpacing + 0.7e-3};
    return s;
}

// KIESEL_FUSED_STEP as given for the engine's construction (it reads it there).
struct FusedStepEnv {
    explicit FusedStepEnv(bool on) {
        if (on)
            unsetenv("KIESEL_FUSED_STEP");
        else
            setenv("KIESEL_FUSED_STEP", "0", 1);
    }
    ~FusedStepEnv() { unsetenv("KIESEL_FUSED_STEP"); }
};

struct Outcome {
    Frame frame;
    sim::StepStats stats;
};

Outcome run(const Scene& s, bool fused, int threads, std::uint64_t steps) {
    const FusedStepEnv env(fused);
    sim::Simulator sim(s, {threads, sim::Backend::Cpu});
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return {sim.frame(), sim.stats()};
}

// 2,500 steps (5 ms): the bed lands on the floor, the fliers leave, the lists are rebuilt.
constexpr std::uint64_t kSteps = 2500;

TEST(FusedStep, SameBitsAsTwoPassesForOneAndTwoThreads) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "the CPU engine's step";
    const Scene s = flat_bed();
    const Outcome two_passes = run(s, false, 1, kSteps);
    // 359 pair and 252 wall contacts at the end, 63 fliers gone, 73 list builds.
    ASSERT_GT(two_passes.frame.contacts_pp, 250u) << "the bed must be in contact";
    ASSERT_GT(two_passes.frame.contacts_pw, 150u) << "and on its floor";
    ASSERT_GT(two_passes.stats.lost_particles, 40u) << "the fliers must have left";
    ASSERT_GT(two_passes.stats.verlet_rebuilds, 20u);
    EXPECT_EQ(two_passes.stats.swept_particles, 0u);
    const Outcome fused = run(s, true, 1, kSteps);
    EXPECT_GT(fused.stats.swept_particles, s.particles.size() / 2) << "most particles inside the sweep";
    expect_same_frame(fused.frame, two_passes.frame, "fused, 1 thread");
    const Outcome fused2 = run(s, true, 2, kSteps);
    EXPECT_GT(fused2.stats.swept_particles, s.particles.size() / 4) << "inside both threads' sweeps";
    expect_same_frame(fused2.frame, two_passes.frame, "fused, 2 threads");
    expect_same_frame(run(s, false, 2, kSteps).frame, two_passes.frame, "two passes, 2 threads");
}

// Two spheres of the bed's size meet head-on at 20 m/s above it (0.08 of a radius a step, under
// the speed limit): their overlap passes a quarter of the radius within a few steps. The sweep has
// integrated particles by then, so its report is taken from the pass's own positions; it must be
// the report of two passes, word for word.
TEST(FusedStep, ReportsTheDeepestPairAsTwoPassesDo) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "the CPU engine's step";
    Scene s = flat_bed();
    s.domain.enabled = false;
    const real z = 10e-3;
    s.particles.push_back(sphere(0.5e-3, {20e-3, 15e-3, z}, {20, 0, 0}));
    s.particles.push_back(sphere(0.5e-3, {21.1e-3, 15e-3, z}, {-20, 0, 0}));
    const auto report = [&](bool fused, int threads) {
        const FusedStepEnv env(fused);
        sim::Simulator sim(s, {threads, sim::Backend::Cpu});
        try {
            for (int k = 0; k < 200; ++k) sim.step();
        } catch (const SimulationError& e) {
            return std::string(e.what());
        }
        return std::string("no blow-up");
    };
    const std::string expected = report(false, 1);
    ASSERT_NE(expected.find("particle 3600"), std::string::npos) << expected;
    ASSERT_NE(expected.find("3601"), std::string::npos) << expected;
    EXPECT_EQ(report(true, 1), expected);
    EXPECT_EQ(report(true, 2), expected);
    // One contact at a time, whose pass finds the pair by a search of the list afterwards
    // (CpuEngine::report_deepest_pair): the lanes' record of it must agree.
    setenv("KIESEL_CONTACT_LANES", "0", 1);
    const std::string searched = report(false, 1);
    unsetenv("KIESEL_CONTACT_LANES");
    EXPECT_EQ(searched, expected);
}

}  // namespace
