#include "kiesel/nsearch/pair_list.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace kiesel::nsearch {
namespace {

// Visits the candidates j > i of particle i in the 27 cells around it.
template <class Visit>
inline void for_each_candidate(const CellList& cells, const PairListInput& in, std::uint32_t i, Visit&& visit) {
    const CellGrid& g = cells.grid;
    const Vec3 xi = in.position[i];
    const real ri = in.contact_radius[i] + in.skin;
    int cx, cy, cz;
    g.cell_coords(xi, cx, cy, cz);
    for (int z = cz - 1; z <= cz + 1; ++z) {
        if (z < 0 || z >= g.dims[2]) continue;
        for (int y = cy - 1; y <= cy + 1; ++y) {
            if (y < 0 || y >= g.dims[1]) continue;
            const int x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < g.dims[0] ? cx + 1 : g.dims[0] - 1;
            // Cells x0..x1 in a row are contiguous: one range of items.
            const std::uint32_t begin = cells.cell_start[g.index(x0, y, z)];
            const std::uint32_t end = cells.cell_start[g.index(x1, y, z) + 1];
            for (std::uint32_t k = begin; k < end; ++k) {
                const std::uint32_t j = cells.items[k];
                if (j <= i) continue;
                const real cut = ri + in.contact_radius[j];
                if (norm2(in.position[j] - xi) < cut * cut) visit(j);
            }
        }
    }
}

}  // namespace

void build_pair_list(PairList& list, CellList& cells, const PairListInput& in) {
    const std::size_t n = in.count;
    if (n >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("too many particles for a pair list");

    // Bounding box and largest cutoff of the active particles.
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    real max_cr = 0;
    std::size_t active = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!in.active[i]) continue;
        lo = vmin(lo, in.position[i]);
        hi = vmax(hi, in.position[i]);
        max_cr = std::max(max_cr, in.contact_radius[i]);
        ++active;
    }
    if (active == 0) lo = hi = Vec3{};
    cells.grid = make_cell_grid(lo, hi, 2 * max_cr + in.skin, std::max<std::uint64_t>(2 * active, 64));

    std::vector<std::uint32_t> cell(n);
#pragma omp parallel for schedule(static) num_threads(in.threads)
    for (std::size_t i = 0; i < n; ++i) cell[i] = in.active[i] ? cells.grid.cell_of(in.position[i]) : UINT32_MAX;
    bin_items(cells, cell);

    // Count, prefix sum, fill: two scans avoid per-thread buffers.
    list.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(in.threads)
    for (std::size_t i = 0; i < n; ++i) {
        if (!in.active[i]) continue;
        std::uint32_t c = 0;
        for_each_candidate(cells, in, static_cast<std::uint32_t>(i), [&](std::uint32_t) { ++c; });
        list.offsets[i + 1] = c;
    }
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        total += list.offsets[i + 1];
        if (total >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("pair list too large");
        list.offsets[i + 1] = static_cast<std::uint32_t>(total);
    }
    list.partner.resize(total);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(in.threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t* out = list.partner.data() + list.offsets[i];
        std::uint32_t c = 0;
        if (in.active[i])
            for_each_candidate(cells, in, static_cast<std::uint32_t>(i), [&](std::uint32_t j) { out[c++] = j; });
        std::sort(out, out + c);
    }

    // Transposed view by a counting sort over partners; scanning owners in
    // ascending order keeps each partner's incoming slots sorted by owner.
    list.in_offsets.assign(n + 1, 0);
    for (const std::uint32_t j : list.partner) ++list.in_offsets[j + 1];
    for (std::size_t j = 0; j < n; ++j) list.in_offsets[j + 1] += list.in_offsets[j];
    list.in_slots.resize(total);
    std::vector<std::uint32_t> fill(list.in_offsets.begin(), list.in_offsets.end() - 1);
    for (std::uint32_t k = 0; k < total; ++k) list.in_slots[fill[list.partner[k]]++] = k;
}

}  // namespace kiesel::nsearch
