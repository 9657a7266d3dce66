#pragma once
// Size levels of the contact search for wide size distributions (MUSEN's multigrid; LAMMPS'
// `neighbor multi`, in 't Veld et al., Comput. Phys. Commun. 179 (2008) 320). One grid sized
// by the largest cutoff puts hundreds of small particles in each cell of a bed with a size
// ratio of 10. Here the particles fall into levels by contact radius, coarse first; each level
// has its own grid, with cells of 2 R_L + skin (R_L: the level's largest contact radius). A
// particle looks up its partners in every level's grid with the stencil that covers the pair's
// reach (its own cutoff + R_L): +-1 cell in its own and in coarser levels, as many cells as
// needed in finer ones. The key test (key(j) > key(i)) and the distance test are the single
// grid's, so the set of pairs is the same whatever the levels; rows are sorted afterwards.
//
// The levels come from size classes of ratio 2 below the largest contact radius, grouped by a
// cost model (choose_levels): a mono-disperse or narrow bed keeps one level, which is exactly
// the single grid of before. Shared by the CPU builders (pair_list.cpp, wall_list.cpp) and the
// device engine's list functors.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/periodic_box.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_grid.hpp"
#include "kiesel/nsearch/periodic_cells.hpp"

namespace kiesel::nsearch {

constexpr int kMaxLevels = 8;  // size classes: contact radii down to 1/128 of the largest in their own class

// Contact radii counted in classes of ratio 2: class k holds cr in (R 2^-(k+1), R 2^-k], R the
// largest; the last class everything smaller. The thresholds are R times powers of two, exact
// in binary, so the host and the device put every particle in the same class.
struct SizeClasses {
    real max_cr = 0;
    std::uint32_t count[kMaxLevels] = {};
    real top[kMaxLevels] = {};  // the largest contact radius of each class

    KIESEL_HDI static int class_of(real cr, real max_cr) {
        real t = 0.5 * max_cr;
        for (int k = 0; k < kMaxLevels - 1; ++k, t *= 0.5)
            if (cr > t) return k;
        return kMaxLevels - 1;
    }
    KIESEL_HDI void add(real cr) {
        const int k = class_of(cr, max_cr);
        ++count[k];
        top[k] = cr > top[k] ? cr : top[k];
    }
};

// The levels of a build, coarse first: level L holds the particles with cr > lower[L] that no
// coarser level holds; the last level holds the rest.
struct LevelPlan {
    int count = 1;
    real lower[kMaxLevels] = {};
    real max_cr[kMaxLevels] = {};  // R_L

    KIESEL_HDI int level_of(real cr) const {
        for (int l = 0; l + 1 < count; ++l)
            if (cr > lower[l]) return l;
        return count - 1;
    }
};

// Whether the search may use more than one level: KIESEL_SINGLE_GRID=1 forces the single grid
// (for benchmarks and for the tests that compare both). Read at each build (a build costs far
// more than the look-up), so a test may switch it between runs.
inline bool multigrid_allowed() {
    const char* v = std::getenv("KIESEL_SINGLE_GRID");
    return v == nullptr || v[0] == '\0' || v[0] == '0';
}

// The grouping of the non-empty size classes into levels that a cost model finds cheapest:
// per particle of level a and level b, the rows of cells scanned ((2w + 1)^2, w the stencil's
// half width, 1 in its own and coarser levels) at kRowCost each, plus the particles of b in
// the (2w + 1)^3 cells, at b's mean density over the particles' bounding box. A split is taken
// only when the model gives it below kGain of the single grid's cost, so narrow beds keep the
// single grid. All 2^(m - 1) groupings of the m non-empty classes are tried (m <= 8).
inline LevelPlan choose_levels(const SizeClasses& c, real skin, const Vec3& extent, bool allow) {
    constexpr double kRowCost = 3;  // a row of cells against one distance test (instructions, roughly)
    constexpr double kGain = 0.7;
    LevelPlan single;
    single.count = 1;
    single.max_cr[0] = c.max_cr;
    single.lower[0] = -1;
    int cls[kMaxLevels], m = 0;
    for (int k = 0; k < kMaxLevels; ++k)
        if (c.count[k] > 0) cls[m++] = k;
    if (!allow || m < 2) return single;
    double volume = 1;
    const double h0 = 2 * c.max_cr + skin;
    for (int d = 0; d < 3; ++d) volume *= extent[d] > h0 ? extent[d] : h0;
    auto cost_of = [&](unsigned cuts, LevelPlan* out) {
        // Bit g of `cuts`: a level ends after non-empty class g.
        double n[kMaxLevels], r[kMaxLevels];
        int levels = 0;
        n[0] = 0;
        r[0] = 0;
        for (int g = 0; g < m; ++g) {
            n[levels] += c.count[cls[g]];
            r[levels] = c.top[cls[g]] > r[levels] ? c.top[cls[g]] : r[levels];
            if (out) out->lower[levels] = c.max_cr * std::ldexp(1.0, -(cls[g] + 1));
            if (g + 1 == m || (cuts >> g & 1u)) {
                ++levels;
                if (g + 1 < m) n[levels] = r[levels] = 0;
            }
        }
        double cost = 0;
        for (int a = 0; a < levels; ++a)
            for (int b = 0; b < levels; ++b) {
                const double h = 2 * r[b] + skin, reach = r[a] + r[b] + skin;
                const double w = b <= a ? 1 : std::floor(reach / h) + 1, side = 2 * w + 1;
                cost += n[a] * (kRowCost * side * side + n[b] / volume * side * side * side * h * h * h);
            }
        if (out) {
            out->count = levels;
            for (int l = 0; l < levels; ++l) out->max_cr[l] = r[l];
            out->lower[levels - 1] = -1;
        }
        return cost;
    };
    const double single_cost = cost_of(0, nullptr);
    double best = kGain * single_cost;
    unsigned best_cuts = 0;
    for (unsigned cuts = 1; cuts < (1u << (m - 1)); ++cuts) {
        const double cost = cost_of(cuts, nullptr);
        if (cost < best) {
            best = cost;
            best_cuts = cuts;
        }
    }
    if (best_cuts == 0) return single;
    LevelPlan plan;
    cost_of(best_cuts, &plan);
    return plan;
}

// The grids of the levels over one bounding box (every grid spans every active particle, so no
// position is clamped). The cells of all levels are numbered in one range: level L's are
// first_cell[L] + its grid's index, so one binning serves all levels.
struct LevelGrids {
    LevelPlan plan;
    CellGrid grid[kMaxLevels];
    std::uint32_t first_cell[kMaxLevels + 1] = {};

    KIESEL_HDI std::uint32_t cell_of(const Vec3& x, real cr) const {
        const int l = plan.level_of(cr);
        return first_cell[l] + grid[l].cell_of(x);
    }
    KIESEL_HDI std::uint32_t cell_count() const { return first_cell[plan.count]; }
};

// The level grids for particles in [lo, hi] (the periodic box's axes span the box) at `skin`,
// each level's cells no smaller than 2 R_L + skin and at most max_cells of them.
inline LevelGrids make_level_grids(const LevelPlan& plan, const Vec3& lo, const Vec3& hi, const PeriodicBox* box,
                                   real skin, std::uint64_t max_cells) {
    LevelGrids g;
    g.plan = plan;
    std::uint64_t first = 0;
    for (int l = 0; l < plan.count; ++l) {
        const real h = 2 * plan.max_cr[l] + skin;
        g.grid[l] = box ? make_periodic_cell_grid(lo, hi, *box, h, max_cells) : make_cell_grid(lo, hi, h, max_cells);
        g.first_cell[l] = static_cast<std::uint32_t>(first);
        first += g.grid[l].cell_count();
    }
    g.first_cell[plan.count] = static_cast<std::uint32_t>(first);
    return g;
}

// The half width of the stencil, in cells of grid g along axis d, that holds every point
// within `reach` of a point: 1 while reach fits in a cell (as the single grid), else one more
// than the whole cells reach spans (a margin of 1e-9 against rounding at whole numbers).
KIESEL_HDI int stencil_width(const CellGrid& g, int d, real reach) {
    if (reach <= g.size[d]) return 1;
    return static_cast<int>(reach * g.inv_size[d] * (1 + 1e-9)) + 1;
}

// The same over a periodic box (the scan of for_each_periodic_pair_candidate with half widths w).
template <class Key, class Emit>
KIESEL_HDI void for_each_periodic_stencil_candidate(const CellsView& c, const CandidateView& p, const PeriodicBox& box,
                                                    const Key& key, const Vec3& xi, real ri, std::uint32_t ki,
                                                    const int* w, Emit&& emit) {
    const CellGrid& g = c.grid;
    int cc[3];
    g.cell_coords(xi, cc[0], cc[1], cc[2]);
    AxisCells ax[3];
    for (int a = 0; a < 3; ++a) ax[a] = AxisCells::of(cc[a], g.dims[a], box.periodic[a] != 0, w[a]);
    scan_axis_cells(c, p, box, key, xi, ri, ki, ax, emit);
}

// The levels' cells as the scans read them: level L's view is its grid with the cell starts
// from first_cell[L] on.
struct LevelsView {
    LevelGrids levels;
    const std::uint32_t* cell_start;  // levels.cell_count() + 1
    const std::uint32_t* items;
    KIESEL_HDI CellsView level(int l) const { return {levels.grid[l], cell_start + levels.first_cell[l], items}; }
};

// Partners j of particle i with key(j) > key(i) within cr_i + cr_j + skin (at the minimum image
// when box is not null), from every level's grid. With one level: the single grid's scan itself.
template <class Key, class Emit>
KIESEL_HDI void for_each_level_pair_candidate(const LevelsView& v, const CandidateView& p, const PeriodicBox* box,
                                              const Key& key, real skin, std::uint32_t i, Emit&& emit) {
    if (v.levels.plan.count == 1) {
        if (box)
            for_each_periodic_pair_candidate(v.level(0), p, *box, key, skin, i, emit);
        else
            for_each_pair_candidate(v.level(0), p, key, skin, i, emit);
        return;
    }
    const Vec3 xi = p.position[i];
    const real ri = p.contact_radius[i] + skin;
    const std::uint32_t ki = key(i);
    for (int l = 0; l < v.levels.plan.count; ++l) {
        const CellsView c = v.level(l);
        const real reach = ri + v.levels.plan.max_cr[l];
        const int w[3] = {stencil_width(c.grid, 0, reach), stencil_width(c.grid, 1, reach),
                          stencil_width(c.grid, 2, reach)};
        if (box)
            for_each_periodic_stencil_candidate(c, p, *box, key, xi, ri, ki, w, emit);
        else
            for_each_stencil_candidate(c, p, key, xi, ri, ki, w, emit);
    }
}

}  // namespace kiesel::nsearch
