#pragma once
// The CPU engine's particles in memory: sorted by grid cell in row order (x fastest, then y,
// then z), so that a contact's partner is near its owner in memory (on a bed whose ids are not
// spatially sorted, almost every partner was a cache miss in id order). What the engine gives out (frames,
// contact histories, blow-up reports) stays in id order, and every sum keeps the order of the
// ids, whatever the memory order: the lists compare ids (nsearch::PairListInput::id).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "kiesel/core/vec3.hpp"
#include "kiesel/nsearch/cell_grid.hpp"

namespace kiesel::sim {

// Memory slot <-> particle id. Both empty: memory order is id order (no re-sort yet, or
// re-sorting off).
struct ParticleOrder {
    std::vector<std::uint32_t> id;    // per memory slot, its particle id
    std::vector<std::uint32_t> slot;  // per particle id, its memory slot

    bool identity() const { return id.empty(); }
    std::uint32_t id_of(std::size_t m) const { return identity() ? static_cast<std::uint32_t>(m) : id[m]; }
    std::uint32_t slot_of(std::size_t i) const { return identity() ? static_cast<std::uint32_t>(i) : slot[i]; }
};

// Re-sort every this many list builds (as the device engine, kReorderEvery): particles drift
// slowly against the cells, and a re-sort moves every array. KIESEL_CPU_REORDER=N sets N,
// 0 keeps id order (docs/models.md "Neighbour search").
constexpr int kCpuReorderEvery = 16;
inline int cpu_reorder_every() {
    const char* v = std::getenv("KIESEL_CPU_REORDER");
    if (v == nullptr || *v == '\0') return kCpuReorderEvery;
    return std::max(0, std::atoi(v));
}

// The slots in the row order of their cells on a grid of cells of `cell` (m) over the active
// particles (inactive ones last), ties by slot: from[m] is the slot that moves to slot m.
// Row order, not the device engine's Morton curve: a row's partners then lie in three
// sequential streams (the cell's own row, the rows beside it, the planes above and below) that
// the hardware prefetcher follows. B2's 100k bed, 300 steps, 1 thread, same binary: with shuffled
// ids Morton took 9.21 s and row order 9.04 s (id order 12.45 s); with the bed's own coherent ids
// 8.55 s against 8.25 s.
// The axes run from the shortest extent (fastest) to the longest (slowest), so that a plane of
// cells, the distance in memory to the partners above and below, holds as few particles as
// can be: on B2's 100k bed (120 x 120 x 7.3 mm) a plane in x-fastest order holds 10,000
// particles, three of them (the window a row's partners lie in) about 6 MB of particle arrays;
// with z fastest a plane holds about 1,000.
inline std::vector<std::uint32_t> spatial_order(const Vec3* x, const std::uint8_t* active, std::size_t n, real cell) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (active[i]) {
            lo = vmin(lo, x[i]);
            hi = vmax(hi, x[i]);
            ++count;
        }
    if (count == 0) lo = hi = Vec3{};
    const nsearch::CellGrid grid = nsearch::make_cell_grid(lo, hi, cell, std::max<std::uint64_t>(2 * count, 64));
    int axis[3] = {0, 1, 2};  // fastest first; ties keep x before y before z
    std::stable_sort(axis, axis + 3, [&](int a, int b) { return grid.dims[a] < grid.dims[b]; });
    std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t code = ~std::uint64_t{0};
        if (active[i]) {
            int c[3];
            grid.cell_coords(x[i], c[0], c[1], c[2]);
            code = (static_cast<std::uint64_t>(c[axis[2]]) * static_cast<std::uint64_t>(grid.dims[axis[1]]) +
                    static_cast<std::uint64_t>(c[axis[1]])) *
                       static_cast<std::uint64_t>(grid.dims[axis[0]]) +
                   static_cast<std::uint64_t>(c[axis[0]]);
        }
        key[i] = {code, static_cast<std::uint32_t>(i)};
    }
    std::sort(key.begin(), key.end());
    std::vector<std::uint32_t> from(n);
    for (std::size_t m = 0; m < n; ++m) from[m] = key[m].second;
    return from;
}

// Partners further apart in memory than this many slots are counted as far (cache misses): the
// window of about 2,048 particles' arrays (some 400 KB) stays in a core's L2 cache as the pair
// pass sweeps the rows. A bed of fewer than 32,768 particles fits in the cache whatever its order;
// there the window is a sixteenth of the particles, so that the rule still tells a shuffled
// order from a coherent one (and re-sorts the shuffled small beds of the tests).
inline std::uint32_t near_slots(std::size_t n) {
    return static_cast<std::uint32_t>(std::clamp<std::size_t>(n / 16, 16, 2048));
}

// The entries of a CSR list (rows and partners as memory slots) whose partner lies more than
// `near` slots from its row in memory, as they are (to: null) or after the move to[old] = new.
inline std::uint64_t far_partners(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& partner,
                                  const std::uint32_t* to, std::uint32_t near) {
    std::uint64_t far = 0;
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            const std::uint32_t a = to ? to[i] : static_cast<std::uint32_t>(i);
            const std::uint32_t b = to ? to[partner[k]] : partner[k];
            far += (a > b ? a - b : b - a) > near;
        }
    return far;
}

// The inverse permutation: to[from[m]] = m.
inline std::vector<std::uint32_t> inverse_order(const std::vector<std::uint32_t>& from) {
    std::vector<std::uint32_t> to(from.size());
    for (std::size_t m = 0; m < from.size(); ++m) to[from[m]] = static_cast<std::uint32_t>(m);
    return to;
}

// An array gathered: out[k] = a[source[k]] (a CSR list's entries moved with its rows, or a
// per-particle array between id and memory order).
template <class T>
void move_entries(std::vector<T>& a, const std::vector<std::uint32_t>& source) {
    std::vector<T> out(source.size());
    for (std::size_t k = 0; k < source.size(); ++k) out[k] = a[source[k]];
    a.swap(out);
}

// The rows of a CSR list (offsets, n + 1) in a new particle order: row m takes row from[m].
// Returns, per entry of the moved list, the entry it came from (for move_entries); entries keep
// their order within a row.
inline std::vector<std::uint32_t> move_rows(std::vector<std::uint32_t>& offsets,
                                            const std::vector<std::uint32_t>& from) {
    const std::size_t n = from.size();
    std::vector<std::uint32_t> out(n + 1, 0), source;
    source.reserve(offsets.empty() ? 0 : offsets.back());
    for (std::size_t m = 0; m < n; ++m) {
        for (std::uint32_t k = offsets[from[m]]; k < offsets[from[m] + 1]; ++k) source.push_back(k);
        out[m + 1] = static_cast<std::uint32_t>(source.size());
    }
    offsets.swap(out);
    return source;
}

}  // namespace kiesel::sim
