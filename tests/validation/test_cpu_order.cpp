// The CPU engine keeps its particles in a spatial order in memory (sim/cpu/particle_order.hpp)
// and changes no bit by it: a bed whose ids are shuffled (every contact's partner far away in id
// order) gives the same bits with re-sorting at every list build (KIESEL_CPU_REORDER=1), with
// none (0), for 1 and 2 threads, resumed across a re-sort, and as the device engine on the host.
// Every force is summed in the order of the ids (own contacts by partner id, then the
// reactions by owner id, then the walls), the wall loads by blocks of ids: a sum taken in memory
// order differs in the last bits and fails these tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <tuple>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// 1,200 spheres (r 0.4-0.6 mm) on a jittered 1.25 mm lattice in a 12.5 x 12.5 mm box, falling
// onto its floor and onto each other at up to 0.3 m/s, under gravity; the ids shuffled.
// 1,200 particles: 3 blocks of 512 ids for the wall loads and 2 threads (effective_threads).
Scene shuffled_bed() {
    Scene s = settling_scene();
    std::mt19937_64 rng(7);
    auto u = [&] { return uniform01(rng); };
    const real d = 1.1e-3;
    for (int k = 0; k < 12; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 10; ++i) {
                const Vec3 x{(i + 0.5) * d + 0.1e-3 * (u() - 0.5), (j + 0.5) * d + 0.1e-3 * (u() - 0.5),
                             (k + 0.5) * d + 0.01e-3};
                const Vec3 v{0.4 * (u() - 0.5), 0.4 * (u() - 0.5), -0.4 * u()};
                s.particles.push_back(sphere(0.45e-3 + 0.1e-3 * u(), x, v));
            }
    std::shuffle(s.particles.begin(), s.particles.end(), rng);
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {10 * d, 10 * d, 30e-3}, true), 0));
    return s;
}

// KIESEL_CPU_REORDER as given for the engine's construction (it reads it there).
struct ReorderEvery {
    explicit ReorderEvery(const char* every) { setenv("KIESEL_CPU_REORDER", every, 1); }
    ~ReorderEvery() { unsetenv("KIESEL_CPU_REORDER"); }
};

Frame run(const Scene& s, const char* every, int threads, std::uint64_t steps, sim::Backend b = sim::Backend::Cpu) {
    const ReorderEvery env(every);
    sim::Simulator sim(s, {threads, b});
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

// 1,500 steps (3 ms): collisions all the time (191 contacts at the end, and on the floor), and the lists
// are rebuilt (and re-sorted) many times on the way.
constexpr std::uint64_t kSteps = 1500;

TEST(CpuOrder, ShuffledBedGivesTheSameBitsWithAndWithoutReSorting) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "the CPU engine's memory order";
    const Scene s = shuffled_bed();
    const Frame off = run(s, "0", 1, kSteps);
    ASSERT_GT(off.contacts_pp, 150u) << "the bed must be in contact";
    ASSERT_GT(off.contacts_pw, 20u);
    {
        const ReorderEvery env("1");
        sim::Simulator sim(s, {2, sim::Backend::Cpu});
        for (std::uint64_t k = 0; k < kSteps; ++k) sim.step();
        ASSERT_GT(sim.stats().verlet_rebuilds, 5u) << "re-sorts across rebuilds, springs carried";
        // The shuffled order is re-sorted at the first build; later builds find it coherent.
        EXPECT_GE(sim.stats().memory_reorders, 1u);
        expect_same_frame(sim.frame(), off);
    }
    expect_same_frame(run(s, "1", 1, kSteps), off);
    expect_same_frame(run(s, "", 2, kSteps), off);  // the default: every 16 builds
}

// The rule of CpuEngine::reorder: a bed whose ids already follow space (the same bed with its ids
// sorted along z, then y, then x) is not re-sorted, since consecutive slots are already close; the
// shuffled one is, and neither re-sorts with KIESEL_CPU_REORDER=0.
TEST(CpuOrder, OnlyAnIncoherentOrderIsReSorted) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "the CPU engine's memory order";
    Scene shuffled = shuffled_bed(), sorted = shuffled;
    std::sort(sorted.particles.begin(), sorted.particles.end(), [](const ParticleInit& a, const ParticleInit& b) {
        const auto key = [](const ParticleInit& p) {
            return std::tuple{std::lround(p.position.z / 1.1e-3), std::lround(p.position.y / 1.1e-3),
                              std::lround(p.position.x / 1.1e-3)};
        };
        return key(a) < key(b);
    });
    auto reorders = [](const Scene& s, const char* every) {
        const ReorderEvery env(every);
        sim::Simulator sim(s, {1, sim::Backend::Cpu});
        for (int k = 0; k < 200; ++k) sim.step();
        return sim.stats().memory_reorders;
    };
    EXPECT_EQ(reorders(shuffled, "1"), 1u);
    EXPECT_EQ(reorders(sorted, "1"), 0u);
    EXPECT_EQ(reorders(shuffled, "0"), 0u);
}

TEST(CpuOrder, ResumeAcrossAReSortIsBitwise) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "the CPU engine's memory order";
    const Scene s = shuffled_bed();
    const Frame whole = run(s, "1", 2, kSteps);
    const ReorderEvery env("1");
    sim::Simulator first(s, {2, sim::Backend::Cpu});
    for (int k = 0; k < 700; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_GT(saved.history.pair_ids.size(), 0u);
    sim::Simulator resumed(s, {2, sim::Backend::Cpu}, saved);
    while (resumed.step_count() < kSteps) resumed.step();
    expect_same_frame(resumed.frame(), whole);
}

TEST(CpuOrder, ShuffledBedMatchesTheDeviceEngineOnTheHost) {
    if (test_backend() != sim::Backend::Cpu) GTEST_SKIP() << "compares the CPU engine with device-host";
    const Scene s = shuffled_bed();
    expect_same_frame(run(s, "1", 2, kSteps), run(s, "", 1, kSteps, sim::Backend::DeviceHost));
}

}  // namespace
