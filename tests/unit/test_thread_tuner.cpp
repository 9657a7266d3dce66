// sim::ThreadTuner (sim/cpu/thread_tuner.hpp): with step times given, it settles on the faster
// thread count, keeps probing, ignores rebuild steps, and stays put when disabled or with one.
#include <gtest/gtest.h>

#include <functional>

#include "kiesel/sim/cpu/thread_tuner.hpp"

using kiesel::sim::ThreadTuner;

namespace {

// Steps of `step_seconds(threads)` each until `seconds` of run time have passed; returns the
// thread counts used, one per step.
std::vector<int> run(ThreadTuner& t, double seconds, const std::function<double(int)>& step_seconds) {
    std::vector<int> used;
    for (double clock = 0; clock < seconds;) {
        const int n = t.threads();
        used.push_back(n);
        const double s = step_seconds(n);
        t.record(s, false);
        clock += s;
    }
    return used;
}

}  // namespace

// Beside a busy process: one thread takes 1 ms a step, two take 1.3 ms. The tuner starts with
// the two asked for, probes one within its first windows and keeps it.
TEST(ThreadTuner, TakesTheFasterCountAndKeepsIt) {
    ThreadTuner t(2, true);
    EXPECT_EQ(t.threads(), 2);
    const std::vector<int> used = run(t, 10, [](int n) { return n == 1 ? 1e-3 : 1.3e-3; });
    EXPECT_EQ(t.chosen(), 1);
    EXPECT_EQ(t.switches(), 1u);
    // After the first hold, the two windows (0.1 s each) and the probes of 2 that followed:
    // most of the run went at the faster count.
    std::size_t ones = 0;
    for (const int n : used) ones += n == 1 ? 1 : 0;
    EXPECT_GT(static_cast<double>(ones) / static_cast<double>(used.size()), 0.9);
}

// When the machine frees up, two threads become faster again; a later probe finds it.
TEST(ThreadTuner, ProbesAgainAndComesBackWhenTheLoadChanges) {
    ThreadTuner t(2, true);
    run(t, 5, [](int n) { return n == 1 ? 1e-3 : 1.3e-3; });
    ASSERT_EQ(t.chosen(), 1);
    run(t, 2 * ThreadTuner::kLongestHold, [](int n) { return n == 1 ? 1e-3 : 0.6e-3; });
    EXPECT_EQ(t.chosen(), 2);
    EXPECT_EQ(t.switches(), 2u);
}

// Halving from 8 threads is tried first; 8 stay where 4 are slower by more than the margin
// (6 %), and 4 are taken where they are only 2 % slower (fewer threads are the safe side).
TEST(ThreadTuner, ProbesHalfTheThreadsAndPrefersFewerWithinTheMargin) {
    ThreadTuner slower(8, true), close(8, true);
    int probed = 0;
    run(slower, 10, [&](int n) {
        if (n != 8) probed = n;
        return n == 8 ? 1e-3 : 1.06e-3;
    });
    EXPECT_EQ(slower.chosen(), 8);
    EXPECT_EQ(probed, 4);
    EXPECT_EQ(slower.switches(), 0u);
    run(close, 0.5, [&](int n) { return n == 8 ? 1e-3 : 1.02e-3; });
    EXPECT_EQ(close.chosen(), 4);
}

// Rebuild steps (slow, irregular) never enter a window: a rebuild in every other step that
// would make the count in use look twice as slow changes nothing.
TEST(ThreadTuner, LeavesRebuildStepsOut) {
    ThreadTuner t(2, true);
    bool rebuild = false;
    for (int k = 0; k < 40000; ++k) {
        const int n = t.threads();
        rebuild = !rebuild;
        // The count in use (2) pays the rebuilds; the probe (1) is 8 % slower per plain step.
        t.record(rebuild && n == 2 ? 5e-3 : (n == 1 ? 1.08e-3 : 1e-3), rebuild && n == 2);
    }
    EXPECT_EQ(t.chosen(), 2);
    EXPECT_EQ(t.switches(), 0u);
}

TEST(ThreadTuner, DisabledOrOneThreadNeverChanges) {
    ThreadTuner off(2, false), one(1, true);
    run(off, 10, [](int n) { return n == 1 ? 1e-3 : 5e-3; });
    run(one, 10, [](int) { return 1e-3; });
    EXPECT_EQ(off.threads(), 2);
    EXPECT_EQ(one.threads(), 1);
    EXPECT_EQ(off.switches() + one.switches(), 0u);
}

// Two threads beside a busy process may take many times as long a step (each waits for a time
// slice): 10 ms against 1 ms here. A probe of more threads ends once it has used half the time one
// thread took for its window (0.1 s: 100 steps) less the margin before half its steps, plus the
// step that crossed it: 5 steps, not the 24 steps (0.24 s) of a full window.
TEST(ThreadTuner, AProbeOfASlowCountEndsOnceItHasLost) {
    ThreadTuner t(2, true);
    const std::vector<int> used = run(t, 30, [](int n) { return n == 1 ? 1e-3 : 10e-3; });
    ASSERT_EQ(t.chosen(), 1);
    EXPECT_EQ(t.switches(), 1u);
    std::size_t first_one = 0;
    while (used[first_one] != 1) ++first_one;
    int probes = 0;
    for (std::size_t k = first_one; k < used.size();) {
        if (used[k] == 1) {
            ++k;
            continue;
        }
        std::size_t steps = 0;
        for (; k < used.size() && used[k] == 2; ++k) ++steps;
        ++probes;
        EXPECT_LE(steps * 10e-3, 0.5 * (1 - ThreadTuner::kMargin) * ThreadTuner::kWindowSeconds + 10e-3 + 1e-12)
            << "probe " << probes << " took " << steps << " steps";
    }
    // Holds of 0.25, 0.5, 1, 2 and then 4 s: about ten probes in 30 s, each ~0.05 s.
    EXPECT_GE(probes, 5);
    EXPECT_LE(probes, 12);
}

// Beside a busy process one thread is 20 % faster than two at any moment, but the cost of a step
// grows fivefold a second, as the hopper example's does while its particles start to fall. Judged
// against the window before it alone, the probe of one thread looked slower and lost, and the run
// stayed on two for its next hold; against the mean of the windows before and after it, one thread
// is taken in the first probe.
TEST(ThreadTuner, ADriftingCostDoesNotMisleadTheProbe) {
    ThreadTuner t(2, true);
    double clock = 0;
    while (clock < 0.5) {
        const int n = t.threads();
        const double s = 1e-4 * (1 + 5 * clock) * (n == 1 ? 1.0 : 1.2);
        t.record(s, false);
        clock += s;
    }
    EXPECT_EQ(t.chosen(), 1);
    EXPECT_EQ(t.switches(), 1u);
}
