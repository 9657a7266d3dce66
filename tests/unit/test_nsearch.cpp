// Neighbour search: the Verlet half list and the wall list hold exactly the
// pairs a brute-force search finds, sorted as the force sums require.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/nsearch/wall_list.hpp"

using namespace kiesel;
using namespace kiesel::nsearch;

namespace {

struct Cloud {
    std::vector<Vec3> x;
    std::vector<real> cr;
    std::vector<std::uint8_t> active;
};

Cloud random_cloud(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto u = [&] { return static_cast<real>(rng() >> 11) * 0x1.0p-53; };
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.push_back({0.02 * u(), 0.01 * u(), 0.015 * u()});
        c.cr.push_back(0.2e-3 + 0.8e-3 * u());  // wide size ratio
        c.active.push_back(u() < 0.95 ? 1 : 0);
    }
    return c;
}

TEST(PairList, MatchesBruteForceAndIsSorted) {
    const Cloud c = random_cloud(3000, 1);
    const real skin = 0.3e-3;
    for (int threads : {1, 2}) {
        PairList list;
        CellList cells;
        build_pair_list(list, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, threads});
        std::set<std::pair<std::uint32_t, std::uint32_t>> expected, found;
        for (std::uint32_t i = 0; i < c.x.size(); ++i)
            for (std::uint32_t j = i + 1; j < c.x.size(); ++j) {
                const real cut = c.cr[i] + c.cr[j] + skin;
                if (c.active[i] && c.active[j] && norm2(c.x[i] - c.x[j]) < cut * cut) expected.insert({i, j});
            }
        for (std::uint32_t i = 0; i < c.x.size(); ++i)
            for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                found.insert({i, list.partner[k]});
                if (k > list.offsets[i]) {
                    EXPECT_LT(list.partner[k - 1], list.partner[k]);
                }
            }
        ASSERT_GT(expected.size(), 1000u);
        EXPECT_EQ(found, expected);
        // Transposed view: every slot once, grouped by partner, owners ascending.
        ASSERT_EQ(list.in_slots.size(), list.slots());
        for (std::uint32_t j = 0; j < c.x.size(); ++j)
            for (std::uint32_t s = list.in_offsets[j]; s < list.in_offsets[j + 1]; ++s) {
                EXPECT_EQ(list.partner[list.in_slots[s]], j);
                if (s > list.in_offsets[j]) {
                    EXPECT_LT(list.in_slots[s - 1], list.in_slots[s]);
                }
            }
    }
}

TEST(PairList, CarryOverKeepsValuesOfPersistentPairs) {
    Cloud c = random_cloud(500, 2);
    PairList a, b;
    CellList cells;
    build_pair_list(a, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), 0.5e-3, 1});
    std::vector<std::uint64_t> values(a.slots());
    for (std::uint32_t i = 0; i < c.x.size(); ++i)
        for (std::uint32_t k = a.offsets[i]; k < a.offsets[i + 1]; ++k)
            values[k] = (std::uint64_t{i} << 32) | a.partner[k];
    for (Vec3& x : c.x) x.z += 0.1e-3;  // shift, and a smaller skin drops some pairs
    build_pair_list(b, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), 0.2e-3, 1});
    std::vector<std::uint64_t> carried;
    carry_over(a, values, b, carried, std::uint64_t{0}, 2);
    std::size_t kept = 0;
    for (std::uint32_t i = 0; i < c.x.size(); ++i)
        for (std::uint32_t k = b.offsets[i]; k < b.offsets[i + 1]; ++k) {
            EXPECT_EQ(carried[k], (std::uint64_t{i} << 32) | b.partner[k]);  // all of b is in a here
            ++kept;
        }
    EXPECT_GT(kept, 0u);
}

// A list built on particles re-sorted in memory (PairListInput::id) is the id-order list slot for
// slot: the same owners (lower id), rows by partner id, incoming slots by owner id, at every
// size level. A list keyed by memory index instead fails (other owners and row orders).
TEST(PairList, ReSortedInMemoryIsTheIdOrderListSlotForSlot) {
    const Cloud c = random_cloud(3000, 5);  // wide sizes: size levels
    const real skin = 0.3e-3;
    PairList ref;
    CellList cells;
    build_pair_list(ref, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, 2});
    // Memory slot m holds particle id[m]: a random permutation.
    std::vector<std::uint32_t> id(c.x.size()), slot(c.x.size());
    for (std::uint32_t m = 0; m < id.size(); ++m) id[m] = m;
    std::shuffle(id.begin(), id.end(), std::mt19937_64(9));
    for (std::uint32_t m = 0; m < id.size(); ++m) slot[id[m]] = m;
    Cloud mem = c;
    for (std::uint32_t m = 0; m < id.size(); ++m) {
        mem.x[m] = c.x[id[m]];
        mem.cr[m] = c.cr[id[m]];
        mem.active[m] = c.active[id[m]];
    }
    for (int threads : {1, 2}) {
        PairList list;
        PairListInput in{mem.x.data(), mem.cr.data(), mem.active.data(), mem.x.size(), skin, threads};
        in.id = id.data();
        in.slot_of = slot.data();
        build_pair_list(list, cells, in);
        ASSERT_EQ(list.slots(), ref.slots());
        ASSERT_GT(ref.slots(), 1000u);
        for (std::uint32_t i = 0; i < c.x.size(); ++i) {
            const std::uint32_t m = slot[i];
            ASSERT_EQ(list.offsets[m + 1] - list.offsets[m], ref.offsets[i + 1] - ref.offsets[i]) << "row " << i;
            for (std::uint32_t k = 0; k < ref.offsets[i + 1] - ref.offsets[i]; ++k)
                EXPECT_EQ(id[list.partner[list.offsets[m] + k]], ref.partner[ref.offsets[i] + k]);
            // Incoming slots: the owners' ids in the reference's order.
            ASSERT_EQ(list.in_offsets[m + 1] - list.in_offsets[m], ref.in_offsets[i + 1] - ref.in_offsets[i]);
            std::uint32_t prev = 0;
            for (std::uint32_t s = list.in_offsets[m]; s < list.in_offsets[m + 1]; ++s) {
                const std::uint32_t k = list.in_slots[s];
                const auto owner = static_cast<std::uint32_t>(
                    std::upper_bound(list.offsets.begin(), list.offsets.end(), k) - list.offsets.begin() - 1);
                EXPECT_EQ(list.partner[k], m);
                if (s > list.in_offsets[m]) {
                    EXPECT_LT(prev, id[owner]);
                }
                prev = id[owner];
            }
        }
    }
}

TEST(WallList, MatchesBruteForce) {
    const Cloud c = random_cloud(2000, 3);
    const geometry::TriangleMesh box = geometry::make_box({0.001, 0.001, 0.001}, {0.019, 0.009, 0.014}, false);
    geometry::TriangleMesh cyl = geometry::make_cylinder({0.01, 0.005, 0}, {0, 0, 1}, 0.004, 0.015, 24, true, false);
    std::vector<Vec3> verts = box.vertices;
    std::vector<std::array<std::uint32_t, 3>> tris = box.triangles;
    for (const auto& t : cyl.triangles) {
        const auto base = static_cast<std::uint32_t>(box.vertices.size());
        tris.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    verts.insert(verts.end(), cyl.vertices.begin(), cyl.vertices.end());
    const real skin = 0.25e-3;
    PairList pairs;
    CellList cells;
    build_pair_list(pairs, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, 1});
    WallList list;
    build_wall_list(
        list, cells,
        {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, verts.data(), tris.data(), tris.size(), 2});
    std::size_t total = 0;
    for (std::uint32_t i = 0; i < c.x.size(); ++i) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t t = 0; t < tris.size(); ++t) {
            const real cut = c.cr[i] + skin;
            const Vec3 cp =
                geometry::closest_point_on_triangle(c.x[i], verts[tris[t][0]], verts[tris[t][1]], verts[tris[t][2]])
                    .point;
            if (c.active[i] && norm2(c.x[i] - cp) < cut * cut) expected.push_back(t);
        }
        const std::vector<std::uint32_t> found(list.triangle.begin() + list.offsets[i],
                                               list.triangle.begin() + list.offsets[i + 1]);
        EXPECT_EQ(found, expected) << "particle " << i;
        total += expected.size();
    }
    EXPECT_GT(total, 200u);
}

TEST(CellGrid, CapsTheNumberOfCells) {
    const CellGrid g = make_cell_grid({0, 0, 0}, {1, 1, 1}, 1e-4, 1000);
    EXPECT_LE(g.cell_count(), 1000u);
    EXPECT_GE(g.cell_size, 1e-4);
    EXPECT_EQ(g.cell_of({-5, -5, -5}), 0u);  // clamped
}

TEST(SkinTuner, FindsTheCheapestFactorOfAModelCost) {
    // Synthetic cost per step: list work grows with the skin, rebuilds get
    // rarer with it; minimum at factor 0.3.
    SkinTuner tuner(1.0, true);
    std::uint64_t since_rebuild = 0;
    for (int step = 0; step < 400000 && tuner.trials() < 60; ++step) {
        const real f = tuner.factor();
        const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);  // steps between rebuilds
        const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
        since_rebuild = rebuild ? 1 : since_rebuild + 1;
        const double cost = 1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0);  // d/df of the mean = 0 at f = 0.3
        if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
    }
    EXPECT_GT(tuner.trials(), 3u);
    EXPECT_NEAR(std::log(tuner.factor()), std::log(0.3), std::log(1.6));
}

// The model cost of FindsTheCheapestFactorOfAModelCost (cheapest at 0.3) times a drift that
// grows the cost of every step fourfold over the run, as bench B1's column does while it lands.
// Trials compared one after another read the drift as the skin's doing; each candidate judged
// against the best factor timed before and after it is not fooled.
TEST(SkinTuner, ADriftingCostDoesNotMisleadTheSearch) {
    for (const real start : {1.0, 0.1}) {
        SkinTuner tuner(start, true);
        std::uint64_t since_rebuild = 0;
        const int steps = 60000;
        for (int step = 0; step < steps; ++step) {
            const real f = tuner.factor();
            const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
            const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
            since_rebuild = rebuild ? 1 : since_rebuild + 1;
            const double drift = 1 + 3.0 * step / steps;
            const double cost = drift * (1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0));
            if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
        }
        EXPECT_NEAR(std::log(tuner.factor()), std::log(0.3), std::log(1.6)) << "from " << start;
    }
}

// The best skin moves with the flow: after 40,000 steps a rebuild costs eight times as much
// (a bed that has grown denser), so the cheapest factor rises from 0.3 to 0.6 ((432e-6 /
// 2e-3)^(1/3)) and a step at 0.3 costs twice what it did. The converged tuner sees its cost move
// and searches again (searching only every 100,000 steps, it stayed where it was).
TEST(SkinTuner, SearchesAgainWhenTheCostMoves) {
    SkinTuner tuner(1.0, true);
    std::uint64_t since_rebuild = 0;
    real at_switch = 0;
    for (int step = 0; step < 90000; ++step) {
        const real f = tuner.factor();
        if (step == 40000) at_switch = f;
        const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
        const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
        since_rebuild = rebuild ? 1 : since_rebuild + 1;
        const double build = step < 40000 ? 54e-6 : 432e-6;
        const double cost = 1e-6 * (1 + f * f) + (rebuild ? build : 0.0);
        if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
    }
    EXPECT_NEAR(std::log(at_switch), std::log(0.3), std::log(1.6));
    EXPECT_NEAR(std::log(tuner.factor()), std::log(0.6), std::log(1.25));
}

// The hopper example's case: a fast flow whose rebuild costs many plain steps, so that the
// cheapest factor (1.0 here) lies far above the start (0.1). Each candidate that pays widens the
// stride, and a worse first candidate (0.067) sends the search the other way at the same stride:
// it is within 1.6 of the best after 2,400 steps. Narrowing the stride at the first worse
// candidate, it climbed in strides of 1.22 and took 6,600 (the hopper's whole run is 8,000).
TEST(SkinTuner, ClimbsFromAStartFarBelowTheBest) {
    SkinTuner tuner(0.1, true);
    std::uint64_t since_rebuild = 0;
    int near_from = -1;  // the first step after which the best factor is within 1.6 of 1.0
    for (int step = 0; step < 8000; ++step) {
        const real f = tuner.factor();
        // The mean cost per step, 1e-6 (1 + f^2) + 200e-6 / (100 f), is least at f^3 = 1.
        const std::uint64_t interval = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(100 * f));
        const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
        since_rebuild = rebuild ? 1 : since_rebuild + 1;
        const double cost = 1e-6 * (1 + f * f) + (rebuild ? 200e-6 : 0.0);
        if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
        if (near_from < 0 && std::fabs(std::log(tuner.best_factor())) < std::log(1.6)) near_from = step;
    }
    EXPECT_GE(near_from, 0);
    EXPECT_LE(near_from, 4000);
    EXPECT_NEAR(std::log(tuner.best_factor()), std::log(1.0), std::log(1.25));
}

// A search whose best factor's cost moves by a third widens its stride to the start's again: the
// flow has changed, and the best skin with it (the hopper's step cost grows tenfold in its first
// 2,000 steps, and narrowed in them the search crept at strides of 1.05-1.1 for the rest of the
// run). Here the cost, least at factor 1, doubles once the search has narrowed below 1.2: the
// next candidate is 1.5 or more away from the best (it stayed within 1.2 before).
TEST(SkinTuner, AMovedCostWidensANarrowedSearch) {
    SkinTuner tuner(1.0, true);
    double scale = 1;
    real on_trial = 0;  // the candidate on trial when the cost moved
    real next_ratio = 0;
    for (int step = 0; step < 200000 && next_ratio == 0; ++step) {
        const real f = tuner.factor(), best = tuner.best_factor();
        const real ratio = std::max(f / best, best / f);
        if (scale == 1 && f != best && ratio < 1.2) {
            scale = 2;
            on_trial = f;
        } else if (scale == 2 && f != best && f != on_trial) {
            next_ratio = ratio;
        }
        const bool rebuild = step % 10 == 0;
        const double cost = scale * 1e-6 * (1 + 10 * std::log(f) * std::log(f)) + (rebuild ? 5e-6 : 0.0);
        tuner.record_step(cost, rebuild);
    }
    ASSERT_EQ(scale, 2);
    EXPECT_GE(next_ratio, 1.49);
}

// Steps that probe another thread count (timed = false) are counted but not timed: 50 steps in
// every 500 cost eight times as much here, as two threads beside a busy process did, and the
// search still ends at the model's cheapest factor. A trial with no timed step decides nothing.
TEST(SkinTuner, UntimedStepsCountButDoNotCost) {
    SkinTuner tuner(1.0, true);
    std::uint64_t since_rebuild = 0;
    for (int step = 0; step < 400000 && tuner.trials() < 60; ++step) {
        const real f = tuner.factor();
        const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
        const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
        since_rebuild = rebuild ? 1 : since_rebuild + 1;
        const bool probe = (step / 50) % 10 == 3;
        const double cost = (probe ? 8 : 1) * (1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0));
        if (tuner.record_step(cost, rebuild, !probe)) since_rebuild = 0;
    }
    EXPECT_GT(tuner.trials(), 3u);
    EXPECT_NEAR(std::log(tuner.factor()), std::log(0.3), std::log(1.6));

    SkinTuner untimed(0.5, true);
    int requests = 0;
    for (int step = 0; step < 20000; ++step) requests += untimed.record_step(1e-3, step % 100 == 0, step < 200);
    EXPECT_EQ(requests, 1);           // the end of the warm-up, for the first trial's rebuild
    EXPECT_EQ(untimed.trials(), 1u);  // the warm-up
    EXPECT_EQ(untimed.factor(), 0.5);
}

// A run's first two steps each cost 25 times a plain one (the first lists, then the rebuild that
// sorts the particles), as in bench B2. Timed, they made the start factor's first trial look 25
// times dearer than it is, and the first candidate won whatever it cost. Started at the cheapest
// factor of the model cost, the tuner must not leave it: the warm-up is not timed, and the
// candidate on either side loses against the start factor.
TEST(SkinTuner, TheStartUpStepsDoNotMisleadTheSearch) {
    for (const bool resumed : {false, true}) {
        SkinTuner tuner(0.3, true);
        if (resumed) tuner.resume_at(0.3);
        std::uint64_t since_rebuild = 0;
        int requests = 0;
        for (int step = 0; step < 30000 && tuner.trials() < 4; ++step) {
            const real f = tuner.factor();
            const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
            const bool rebuild = step < 2 || since_rebuild == 0 || since_rebuild >= interval;
            since_rebuild = rebuild ? 1 : since_rebuild + 1;
            const double cost = step < 2 ? 25e-6 : 1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0);
            if (tuner.record_step(cost, rebuild)) {
                since_rebuild = 0;
                ++requests;
            }
            ASSERT_EQ(tuner.best_factor(), 0.3) << "step " << step << (resumed ? ", resumed" : "");
        }
        EXPECT_EQ(tuner.trials(), 4u);  // the warm-up, the start factor, a candidate, the start factor
        // Rebuilds asked for: the first timed trial, the candidate, the return to 0.3, and the
        // candidate on the other side.
        EXPECT_EQ(requests, 4);
    }
}

TEST(SkinTuner, ACapHoldsTheSearchBelowIt) {
    // The same model cost, cheapest at 0.3, with a memory cap at 0.15: the
    // search must end at the cap, never above it.
    SkinTuner tuner(1.0, true);
    tuner.cap(0.15);
    EXPECT_EQ(tuner.factor(), 0.15);
    std::uint64_t since_rebuild = 0;
    for (int step = 0; step < 400000 && tuner.trials() < 60; ++step) {
        const real f = tuner.factor();
        ASSERT_LE(f, 0.15);
        const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
        const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
        since_rebuild = rebuild ? 1 : since_rebuild + 1;
        const double cost = 1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0);
        if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
    }
    EXPECT_NEAR(tuner.factor(), 0.15, 0.15 * 0.1);
    tuner.cap(1e-9);  // never below the smallest factor
    EXPECT_EQ(tuner.factor(), tuner.min_factor());
}

// A cap that comes during a search (the device engine's memory limit at a build, while a
// candidate is on trial) holds from then on: the candidate, if accepted, is taken at the cap.
TEST(SkinTuner, ACapDuringATrialHoldsAfterIt) {
    for (int cap_at = 1; cap_at < 3000; cap_at += 97) {
        SkinTuner tuner(1.0, true);
        std::uint64_t since_rebuild = 0;
        for (int step = 0; step < 20000; ++step) {
            if (step == cap_at) tuner.cap(0.8 * tuner.factor());
            const real cap = tuner.max_factor();
            const real f = tuner.factor();
            ASSERT_LE(f, cap) << "cap at step " << cap_at << ", step " << step;
            const std::uint64_t interval = static_cast<std::uint64_t>(1000 * f);
            const bool rebuild = since_rebuild == 0 || since_rebuild >= interval;
            since_rebuild = rebuild ? 1 : since_rebuild + 1;
            const double cost = 1e-6 * (1 + f * f) + (rebuild ? 54e-6 : 0.0);
            if (tuner.record_step(cost, rebuild)) since_rebuild = 0;
        }
    }
}

TEST(SkinTuner, ACapLowersAFixedSkin) {
    SkinTuner tuner(0.4, false);
    tuner.cap(0.25);
    EXPECT_EQ(tuner.factor(), 0.25);
    tuner.cap(0.5);  // a cap never raises the factor
    EXPECT_EQ(tuner.factor(), 0.25);
}

TEST(SkinTuner, DisabledKeepsTheFactor) {
    SkinTuner tuner(0.4, false);
    for (int i = 0; i < 10000; ++i) EXPECT_FALSE(tuner.record_step(1e-3, i % 10 == 0));
    EXPECT_EQ(tuner.factor(), 0.4);
}

}  // namespace
