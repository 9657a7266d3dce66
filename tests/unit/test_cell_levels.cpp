// Size levels of the contact search (nsearch/cell_levels.hpp): on wide size distributions the
// pair and wall lists built with a grid per level hold exactly the pairs of a brute-force
// O(N^2) search and the rows of the single grid, slot for slot; narrow beds keep one grid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "kiesel/core/periodic_box.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/nsearch/cell_levels.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "kiesel/nsearch/wall_list.hpp"
#include "kiesel/sim/box_motion.hpp"

using namespace kiesel;
using namespace kiesel::nsearch;

namespace {

struct Cloud {
    std::vector<Vec3> x;
    std::vector<real> cr;
    std::vector<std::uint8_t> active;
};

real uniform(std::mt19937_64& rng) { return static_cast<real>(rng() >> 11) * 0x1.0p-53; }

// n particles in [lo, lo + size]: a fraction `large` of contact radius 10 r (bimodal, ratio 10),
// the rest r; 3 % inactive.
Cloud bimodal(std::size_t n, real r, double large, const Vec3& lo, const Vec3& size, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.push_back(lo + Vec3{size.x * uniform(rng), size.y * uniform(rng), size.z * uniform(rng)});
        c.cr.push_back(uniform(rng) < large ? 10 * r : r);
        c.active.push_back(uniform(rng) < 0.97 ? 1 : 0);
    }
    return c;
}

// Lognormal contact radii, median r, sigma 0.8 (a ratio of about 25 between the 1st and 99th
// percentiles), all active.
Cloud lognormal(std::size_t n, real r, const Vec3& lo, const Vec3& size, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0, 0.8);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        c.x.push_back(lo + Vec3{size.x * uniform(rng), size.y * uniform(rng), size.z * uniform(rng)});
        c.cr.push_back(r * std::exp(std::min(2.5, std::max(-2.5, g(rng)))));
        c.active.push_back(1);
    }
    return c;
}

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet brute_force(const Cloud& c, real skin, const PeriodicBox* box) {
    PairSet out;
    for (std::uint32_t i = 0; i < c.x.size(); ++i)
        for (std::uint32_t j = i + 1; j < c.x.size(); ++j) {
            if (!c.active[i] || !c.active[j]) continue;
            const real cut = c.cr[i] + c.cr[j] + skin;
            const Vec3 d = box ? box->minimum_image(c.x[i], c.x[j]) : c.x[j] - c.x[i];
            if (norm2(d) < cut * cut) out.insert({i, j});
        }
    return out;
}

// Builds the list with levels (multigrid) and with the single grid; checks that the levels are
// in use, that both lists are the brute-force set and that their rows are the same arrays.
void check_against_single_grid_and_brute_force(const Cloud& c, real skin, const PeriodicBox* box, int min_levels) {
    const PairSet want = brute_force(c, skin, box);
    ASSERT_GT(want.size(), c.x.size() / 4) << "too few pairs to test anything";
    for (int threads : {1, 2}) {
        PairList multi, single;
        CellList multi_cells, single_cells;
        PairListInput in{c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, threads, {}, box};
        build_pair_list(multi, multi_cells, in);
        in.single_grid = true;
        build_pair_list(single, single_cells, in);
        EXPECT_GE(multi_cells.levels.plan.count, min_levels);
        EXPECT_EQ(single_cells.levels.plan.count, 1);
        PairSet got;
        for (std::uint32_t i = 0; i < c.x.size(); ++i)
            for (std::uint32_t k = multi.offsets[i]; k < multi.offsets[i + 1]; ++k) {
                EXPECT_TRUE(got.insert({i, multi.partner[k]}).second) << "a pair listed twice";
                if (k > multi.offsets[i]) {
                    EXPECT_LT(multi.partner[k - 1], multi.partner[k]);
                }
            }
        EXPECT_EQ(got, want) << "threads " << threads;
        // Slot for slot what the single grid gives: the same rows, the same transposed view.
        EXPECT_EQ(multi.offsets, single.offsets);
        EXPECT_EQ(multi.partner, single.partner);
        EXPECT_EQ(multi.in_offsets, single.in_offsets);
        EXPECT_EQ(multi.in_slots, single.in_slots);
    }
}

TEST(CellLevels, NarrowAndMonodisperseBedsKeepOneGrid) {
    const Vec3 extent{0.05, 0.05, 0.05};
    SizeClasses mono;
    mono.max_cr = 0.5e-3;
    for (int i = 0; i < 10000; ++i) mono.add(0.5e-3);
    EXPECT_EQ(choose_levels(mono, 1e-4, extent, true).count, 1);
    // Radii 0.3-0.5 mm (ratio 1.7): one class below the largest, one grid.
    SizeClasses narrow;
    narrow.max_cr = 0.5e-3;
    for (int i = 0; i < 10000; ++i) narrow.add(0.3e-3 + 0.2e-3 * i / 9999.0);
    EXPECT_EQ(choose_levels(narrow, 1e-4, extent, true).count, 1);
    // B3: 0.2 % of radius 5 mm among 0.5 mm ones: two levels, the small ones in the fine one.
    SizeClasses b3;
    b3.max_cr = 5e-3;
    for (int i = 0; i < 10000; ++i) b3.add(i % 500 == 0 ? 5e-3 : 0.5e-3);
    const LevelPlan plan = choose_levels(b3, 1e-4, extent, true);
    ASSERT_EQ(plan.count, 2);
    EXPECT_EQ(plan.level_of(5e-3), 0);
    EXPECT_EQ(plan.level_of(0.5e-3), 1);
    EXPECT_DOUBLE_EQ(plan.max_cr[1], 0.5e-3);
    EXPECT_EQ(choose_levels(b3, 1e-4, extent, false).count, 1) << "switched off";
}

TEST(CellLevels, StencilCoversTheReach) {
    // Cells of 1 mm: a reach of 1 mm needs +-1 cell (as the single grid), 5.5 mm +-6, 3 mm +-4
    // (a point near a face of its cell reaches 3 whole cells and a bit into a fourth).
    const CellGrid g = make_cell_grid({0, 0, 0}, {0.02, 0.02, 0.02}, 1e-3, 1u << 20);
    EXPECT_EQ(stencil_width(g, 0, 1e-3), 1);
    EXPECT_EQ(stencil_width(g, 0, 5.5e-3), 6);
    EXPECT_EQ(stencil_width(g, 1, 3e-3), 4);
}

TEST(CellLevels, BimodalRatio10PairListIsTheSingleGridsAndBruteForce) {
    // 2 % large (radius 5 mm) among 0.5 mm ones in a 40 mm cube; skin 0.1 mm.
    check_against_single_grid_and_brute_force(bimodal(3000, 0.5e-3, 0.02, {0, 0, 0}, {0.02, 0.02, 0.02}, 11), 1e-4,
                                              nullptr, 2);
}

TEST(CellLevels, LognormalPairListIsTheSingleGridsAndBruteForce) {
    check_against_single_grid_and_brute_force(lognormal(2500, 0.3e-3, {-0.01, 0, 0}, {0.02, 0.015, 0.02}, 12), 5e-5,
                                              nullptr, 2);
}

Domain periodic_domain(Vec3 lo, Vec3 hi, bool px, bool py, bool pz) {
    Domain d;
    d.enabled = true;
    d.min = lo;
    d.max = hi;
    d.periodic = {px, py, pz};
    return d;
}

TEST(CellLevels, PeriodicBoxesPairListIsTheSingleGridsAndBruteForce) {
    // Fully periodic and periodic in x, z only; boxes long enough for the largest cutoff
    // (2 x 10.2 mm) to meet one image of each partner.
    for (const auto& d : {periodic_domain({0, 0, 0}, {0.024, 0.022, 0.021}, true, true, true),
                          periodic_domain({0, 0, 0}, {0.024, 0.02, 0.023}, true, false, true)}) {
        const PeriodicBox box = sim::box_at(d, 0);
        check_against_single_grid_and_brute_force(bimodal(2500, 0.5e-3, 0.01, box.lo, box.length, 13), 1e-4, &box, 2);
        check_against_single_grid_and_brute_force(lognormal(2000, 0.3e-3, box.lo, box.length, 14), 5e-5, &box, 2);
    }
}

TEST(CellLevels, LeesEdwardsPairListIsTheSingleGridsAndBruteForce) {
    Domain d = periodic_domain({0, 0, 0}, {0.024, 0.022, 0.021}, true, true, true);
    d.shear_axis = 0;
    d.gradient_axis = 2;
    d.shear_rate = 3.0;
    for (const double t : {0.0, 0.13}) {
        const PeriodicBox box = sim::box_at(d, t);
        check_against_single_grid_and_brute_force(bimodal(2500, 0.5e-3, 0.01, box.lo, box.length, 15), 1e-4, &box, 2);
    }
}

TEST(CellLevels, WallListWithLevelsMatchesBruteForce) {
    // A bimodal cloud in a 20 mm box whose floor and two sides are walls (two triangles each).
    const Cloud c = bimodal(3000, 0.5e-3, 0.02, {0, 0, 0}, {0.02, 0.02, 0.02}, 16);
    const real skin = 1e-4;
    const std::vector<Vec3> v{{-1e-3, -1e-3, 0},    {0.021, -1e-3, 0},    {0.021, 0.021, 0},    {-1e-3, 0.021, 0},
                              {0, -1e-3, -1e-3},    {0, 0.021, -1e-3},    {0, 0.021, 0.021},    {0, -1e-3, 0.021},
                              {-1e-3, 0.02, -1e-3}, {0.021, 0.02, -1e-3}, {0.021, 0.02, 0.021}, {-1e-3, 0.02, 0.021}};
    const std::vector<std::array<std::uint32_t, 3>> t{{0, 1, 2}, {0, 2, 3},  {4, 5, 6},
                                                      {4, 6, 7}, {8, 9, 10}, {8, 10, 11}};
    for (int threads : {1, 2}) {
        PairList pairs;
        CellList cells;
        build_pair_list(pairs, cells, {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, threads});
        ASSERT_GE(cells.levels.plan.count, 2);
        WallList list;
        build_wall_list(
            list, cells,
            {c.x.data(), c.cr.data(), c.active.data(), c.x.size(), skin, v.data(), t.data(), t.size(), threads});
        std::size_t slots = 0;
        for (std::uint32_t i = 0; i < c.x.size(); ++i) {
            std::vector<std::uint32_t> want;
            for (std::uint32_t k = 0; k < t.size(); ++k) {
                const Vec3 cp = geometry::closest_point_on_triangle(c.x[i], v[t[k][0]], v[t[k][1]], v[t[k][2]]).point;
                const real cut = c.cr[i] + skin;
                if (c.active[i] && norm2(c.x[i] - cp) < cut * cut) want.push_back(k);
            }
            const std::vector<std::uint32_t> got(list.triangle.begin() + list.offsets[i],
                                                 list.triangle.begin() + list.offsets[i + 1]);
            EXPECT_EQ(got, want) << "particle " << i;
            slots += want.size();
        }
        EXPECT_GT(slots, 200u);
    }
}

}  // namespace
