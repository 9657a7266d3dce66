#pragma once
// The cell grid and the pair candidate scan of a periodic box (core/periodic_box.hpp), for the
// CPU builder (pair_list.cpp) and the device engine's list functors. A periodic axis spans the
// box with a whole number of cells (each at least the cutoff long) and its neighbour cells wrap;
// across Lees-Edwards faces the neighbour row along the shear axis is scanned whole, since the
// offset moves it by a fraction of a cell. Candidates are tested at their minimum image.
#include <cmath>
#include <cstdint>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/periodic_box.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_grid.hpp"

namespace kiesel::nsearch {

// The grid of make_cell_grid over [lo, hi] (the particles' bounds) on the open axes, over the
// box on the periodic ones, with cells no smaller than min_cell.
inline CellGrid make_periodic_cell_grid(const Vec3& lo, const Vec3& hi, const PeriodicBox& box, real min_cell,
                                        std::uint64_t max_cells) {
    Vec3 l = lo, h = hi;
    for (int a = 0; a < 3; ++a)
        if (box.periodic[a]) {
            l[a] = box.lo[a];
            h[a] = box.lo[a] + box.length[a];
        }
    CellGrid g = make_cell_grid(l, h, min_cell, max_cells);
    real largest = g.cell_size;
    for (int a = 0; a < 3; ++a) {
        if (!box.periodic[a]) continue;
        const real cells = std::floor(box.length[a] / g.cell_size);
        g.dims[a] = cells < 1 ? 1 : (cells > 1e6 ? 1000000 : static_cast<int>(cells));
        g.size[a] = box.length[a] / g.dims[a];
        g.inv_size[a] = 1 / g.size[a];
        largest = g.size[a] > largest ? g.size[a] : largest;
    }
    g.cell_size = largest;
    return g;
}

// The neighbour cells of cell c along one axis: c - w .. c + w (w = 1 for the single grid),
// wrapped on a periodic axis (all cells once when it has fewer than 2 w + 1), clamped on an open
// one. crossed(k): cell k of the range lies across the box's face from c.
struct AxisCells {
    int first, count, dims;
    bool periodic;
    int centre;
    bool all;  // periodic with fewer than 2 w + 1 cells: every cell once
    KIESEL_HDI static AxisCells of(int c, int dims, bool periodic, int w = 1) {
        if (periodic) {
            if (dims < 2 * w + 1) return {0, dims, dims, true, c, true};
            return {c - w, 2 * w + 1, dims, true, c, false};
        }
        const int lo = c > w ? c - w : 0, hi = c + w < dims ? c + w : dims - 1;
        return {lo, hi - lo + 1, dims, false, c, false};
    }
    KIESEL_HDI int cell(int k) const {
        int v = first + k;
        if (v < 0) v += dims;
        if (v >= dims) v -= dims;
        return v;
    }
    // Whether the k-th cell may hold images across the face (conservative when all cells are scanned).
    KIESEL_HDI bool crossed(int k) const {
        if (!periodic) return false;
        if (all) return true;
        const int v = first + k;
        return v < 0 || v >= dims;
    }
};

// The candidates j of particle i (at xi, cutoff ri = cr_i + skin, key ki) in the cells ax[0..2]
// around it: key(j) > ki and the minimum image closer than ri + cr_j, each once.
template <class Key, class Emit>
KIESEL_HDI void scan_axis_cells(const CellsView& c, const CandidateView& p, const PeriodicBox& box, const Key& key,
                                const Vec3& xi, real ri, std::uint32_t ki, const AxisCells* ax, Emit&& emit) {
    const CellGrid& g = c.grid;
    const int ga = box.gradient, sa = box.shear;
    int k[3];
    for (k[2] = 0; k[2] < ax[2].count; ++k[2])
        for (k[1] = 0; k[1] < ax[1].count; ++k[1])
            for (k[0] = 0; k[0] < ax[0].count; ++k[0]) {
                int cell[3];
                bool skip = false;
                for (int a = 0; a < 3; ++a) cell[a] = ax[a].cell(k[a]);
                if (ga >= 0 && ax[ga].crossed(k[ga])) {
                    // Across a sliding face: the whole row along the shear axis, once (k[sa] == 0).
                    if (k[sa] != 0) skip = true;
                }
                if (skip) continue;
                const bool whole_row = ga >= 0 && ax[ga].crossed(k[ga]);
                const int row_n = whole_row ? g.dims[sa] : 1;
                for (int r = 0; r < row_n; ++r) {
                    if (whole_row) cell[sa] = r;
                    const std::uint32_t ci = g.index(cell[0], cell[1], cell[2]);
                    for (std::uint32_t m = c.cell_start[ci]; m < c.cell_start[ci + 1]; ++m) {
                        const std::uint32_t j = c.items[m];
                        if (key(j) <= ki) continue;
                        const real cut = ri + p.contact_radius[j];
                        if (norm2(box.minimum_image(xi, p.position[j])) < cut * cut) emit(j);
                    }
                }
            }
}

// for_each_pair_candidate over a periodic box: partners j with key(j) > key(i) whose minimum
// image lies within cr_i + cr_j + skin, each once.
template <class Key, class Emit>
KIESEL_HDI void for_each_periodic_pair_candidate(const CellsView& c, const CandidateView& p, const PeriodicBox& box,
                                                 const Key& key, real skin, std::uint32_t i, Emit&& emit) {
    const CellGrid& g = c.grid;
    const Vec3 xi = p.position[i];
    const real ri = p.contact_radius[i] + skin;
    const std::uint32_t ki = key(i);
    int cc[3];
    g.cell_coords(xi, cc[0], cc[1], cc[2]);
    AxisCells ax[3];
    for (int a = 0; a < 3; ++a) ax[a] = AxisCells::of(cc[a], g.dims[a], box.periodic[a] != 0);
    scan_axis_cells(c, p, box, key, xi, ri, ki, ax, emit);
}

}  // namespace kiesel::nsearch
