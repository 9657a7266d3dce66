#include "kiesel/nsearch/pair_list.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kiesel/nsearch/bonded_pairs.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_levels.hpp"
#include "kiesel/nsearch/periodic_cells.hpp"

namespace kiesel::nsearch {
namespace {

// Key: the ids of the memory slots (IndexKey in id order, SlotIdKey re-sorted): which particle
// of a pair owns it and the order of the rows.
template <class Key>
void build_pair_list_by(PairList& list, CellList& cells, const PairListInput& in, const Key& key) {
    const std::size_t n = in.count;
    if (n >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("too many particles for a pair list");

    // Bounding box and largest cutoff of the active particles.
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    real max_cr = 0, min_cr = 1e300;
    std::size_t active = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!in.active[i]) continue;
        lo = vmin(lo, in.position[i]);
        hi = vmax(hi, in.position[i]);
        max_cr = std::max(max_cr, in.contact_radius[i]);
        min_cr = std::min(min_cr, in.contact_radius[i]);
        ++active;
    }
    if (active == 0) lo = hi = Vec3{};
    const std::uint64_t max_cells = std::max<std::uint64_t>(2 * active, 64);
    // Size levels (nsearch/cell_levels.hpp): one for narrow distributions, the single grid.
    // Radii within a factor 2 of each other are one size class: no need to count them.
    const bool allow = !in.single_grid && 2 * min_cr < max_cr && multigrid_allowed();
    SizeClasses classes;
    classes.max_cr = max_cr;
    if (allow)
        for (std::size_t i = 0; i < n; ++i)
            if (in.active[i]) classes.add(in.contact_radius[i]);
    const LevelPlan plan = choose_levels(classes, in.skin, hi - lo, allow);
    std::vector<std::uint32_t> cell(n);
    if (plan.count == 1) {
        cells.grid = in.box ? make_periodic_cell_grid(lo, hi, *in.box, 2 * max_cr + in.skin, max_cells)
                            : make_cell_grid(lo, hi, 2 * max_cr + in.skin, max_cells);
        cells.levels.plan = plan;
        cells.levels.grid[0] = cells.grid;
        cells.levels.first_cell[0] = 0;
        cells.levels.first_cell[1] = static_cast<std::uint32_t>(cells.grid.cell_count());
#pragma omp parallel for schedule(static) num_threads(in.threads)
        for (std::size_t i = 0; i < n; ++i) cell[i] = in.active[i] ? cells.grid.cell_of(in.position[i]) : UINT32_MAX;
    } else {
        cells.levels = make_level_grids(plan, lo, hi, in.box, in.skin, max_cells);
        cells.grid = cells.levels.grid[0];
        const LevelGrids& lg = cells.levels;
#pragma omp parallel for schedule(static) num_threads(in.threads)
        for (std::size_t i = 0; i < n; ++i)
            cell[i] = in.active[i] ? lg.cell_of(in.position[i], in.contact_radius[i]) : UINT32_MAX;
    }
    bin_items(cells, cell, cells.levels.cell_count());
    const LevelsView lv = cells.levels_view();
    const CellsView cv = lv.level(0);
    const bool single = plan.count == 1;
    const CandidateView pv{in.position, in.contact_radius};
    // The candidates of particle i, bonded partners left out, at their minimum image in a periodic box.
    auto scan = [&](std::uint32_t id, auto& emit) {
        auto plain = [&](auto&& out) {
            if (!single)
                for_each_level_pair_candidate(lv, pv, in.box, key, in.skin, id, out);
            else if (in.box)
                for_each_periodic_pair_candidate(cv, pv, *in.box, key, in.skin, id, out);
            else
                for_each_pair_candidate(cv, pv, key, in.skin, id, out);
        };
        if (in.bonded.offsets)
            plain(SkipBonded<Key, std::remove_reference_t<decltype(emit)>>{in.bonded, key, key(id), emit});
        else
            plain(emit);
    };

    // One scan: each thread keeps the sorted rows of its own range of particles in a buffer of
    // its own, and copies them into the list once the offsets are known. (A count and a fill,
    // two scans of the cells, made the list builds 21 % of the hopper example's time at a skin of
    // 0.2 radii.) Contiguous ranges, so that each buffer holds rows in order.
    list.offsets.assign(n + 1, 0);
    std::vector<std::vector<std::uint32_t>> rows(static_cast<std::size_t>(std::max(1, in.threads)));
    const auto range_of = [n](int t, int nt) {
        return std::pair{n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt),
                         n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt)};
    };
    int used_threads = 1;
#pragma omp parallel num_threads(in.threads)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#pragma omp single
        used_threads = nt;
        const auto [begin, end] = range_of(t, nt);
        std::vector<std::uint32_t>& out = rows[static_cast<std::size_t>(t)];
        auto write = [&](std::uint32_t j) { out.push_back(j); };
        for (std::size_t i = begin; i < end; ++i) {
            if (!in.active[i]) continue;
            const std::size_t row = out.size();
            scan(static_cast<std::uint32_t>(i), write);
            std::sort(out.begin() + static_cast<std::ptrdiff_t>(row), out.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
            list.offsets[i + 1] = static_cast<std::uint32_t>(out.size() - row);
        }
    }
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        total += list.offsets[i + 1];
        if (total >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("pair list too large");
        list.offsets[i + 1] = static_cast<std::uint32_t>(total);
    }
    list.partner.resize(total);
#pragma omp parallel for schedule(static, 1) num_threads(used_threads)
    for (int t = 0; t < used_threads; ++t) {
        const std::vector<std::uint32_t>& r = rows[static_cast<std::size_t>(t)];
        std::copy(r.begin(), r.end(), list.partner.begin() + list.offsets[range_of(t, used_threads).first]);
    }

    // Transposed view by a counting sort over partners; scanning owners in
    // ascending id order keeps each partner's incoming slots sorted by owner id.
    list.in_offsets.assign(n + 1, 0);
    for (const std::uint32_t j : list.partner) ++list.in_offsets[j + 1];
    for (std::size_t j = 0; j < n; ++j) list.in_offsets[j + 1] += list.in_offsets[j];
    list.in_slots.resize(total);
    std::vector<std::uint32_t> fill(list.in_offsets.begin(), list.in_offsets.end() - 1);
    for (std::size_t id = 0; id < n; ++id) {
        const std::size_t i = in.slot_of ? in.slot_of[id] : id;
        for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
            list.in_slots[fill[list.partner[k]]++] = k;
    }
}

}  // namespace

void build_pair_list(PairList& list, CellList& cells, const PairListInput& in) {
    if (in.id)
        build_pair_list_by(list, cells, in, SlotIdKey{in.id});
    else
        build_pair_list_by(list, cells, in, IndexKey{});
}

}  // namespace kiesel::nsearch
