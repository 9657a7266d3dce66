#pragma once
// The candidate scans of the neighbour lists, written once for the CPU
// builders (pair_list.cpp, wall_list.cpp) and the device engine's list
// functors. The engines differ only in how they order particles: the CPU
// engine keeps them in id order, the device engine re-sorts them in memory
// and compares ids. A `key` callable gives that order (key(j) > key(i): j is
// a candidate of i); `emit` receives each candidate found.
#include <array>
#include <cstdint>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/nsearch/cell_grid.hpp"

namespace kiesel::nsearch {

// Particles binned by cell: items[cell_start[c], cell_start[c + 1]) are the
// particles (memory indices) of cell c.
struct CellsView {
    CellGrid grid;
    const std::uint32_t* cell_start;  // cells + 1
    const std::uint32_t* items;
};

// What the pair scan reads of the particles.
struct CandidateView {
    const Vec3* position;        // m
    const real* contact_radius;  // m
};

// Memory index = id (particles in id order).
struct IndexKey {
    KIESEL_HDI std::uint32_t operator()(std::uint32_t j) const { return j; }
};
// Particles re-sorted in memory (the CPU engine's Morton order): id[j] is the id of memory slot j.
struct SlotIdKey {
    const std::uint32_t* id;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t j) const { return id[j]; }
};

// Candidates j of particle i (at xi, cutoff ri = cr_i + skin, key ki) in the cells of grid
// view c within w[d] cells of i's cell: key(j) > ki, closer than ri + cr_j. Open grid. Cells
// z, y ascending; the cells of a row are contiguous: one range of items.
template <class Key, class Emit>
KIESEL_HDI void for_each_stencil_candidate(const CellsView& c, const CandidateView& p, const Key& key, const Vec3& xi,
                                           real ri, std::uint32_t ki, const int* w, Emit&& emit) {
    const CellGrid& g = c.grid;
    int cx, cy, cz;
    g.cell_coords(xi, cx, cy, cz);
    const int z0 = cz - w[2] > 0 ? cz - w[2] : 0, z1 = cz + w[2] < g.dims[2] ? cz + w[2] : g.dims[2] - 1;
    const int y0 = cy - w[1] > 0 ? cy - w[1] : 0, y1 = cy + w[1] < g.dims[1] ? cy + w[1] : g.dims[1] - 1;
    const int x0 = cx - w[0] > 0 ? cx - w[0] : 0, x1 = cx + w[0] < g.dims[0] ? cx + w[0] : g.dims[0] - 1;
    for (int z = z0; z <= z1; ++z)
        for (int y = y0; y <= y1; ++y) {
            const std::uint32_t begin = c.cell_start[g.index(x0, y, z)];
            const std::uint32_t end = c.cell_start[g.index(x1, y, z) + 1];
            for (std::uint32_t k = begin; k < end; ++k) {
                const std::uint32_t j = c.items[k];
                if (key(j) <= ki) continue;
                const real cut = ri + p.contact_radius[j];
                if (norm2(p.position[j] - xi) < cut * cut) emit(j);
            }
        }
}

// Partners j of particle i with key(j) > key(i) within cr_i + cr_j + skin,
// from the 27 cells around i, in the order of the cells' items.
template <class Key, class Emit>
KIESEL_HDI void for_each_pair_candidate(const CellsView& c, const CandidateView& p, const Key& key, real skin,
                                        std::uint32_t i, Emit&& emit) {
    const int w[3] = {1, 1, 1};
    const Vec3 xi = p.position[i];  // a copy: emit's stores cannot alias it, so it stays in registers
    for_each_stencil_candidate(c, p, key, xi, p.contact_radius[i] + skin, key(i), w, emit);
}

// Cells of grid g that triangle (a, b, c) may reach within `reach`: those
// whose centre is within half a cell diagonal + reach of it. emit(cell), in
// ascending cell index. The grid spans every active particle, so no point is
// clamped into a cell from outside and the test is exact enough. The
// vertices by value: emit's stores cannot alias them, so they stay in
// registers.
template <class Emit>
KIESEL_HDI void for_each_triangle_cell(const CellGrid& g, Vec3 a, Vec3 b, Vec3 c, real reach, Emit&& emit) {
    const Vec3 lo = vmin(vmin(a, b), c) - Vec3{reach, reach, reach};
    const Vec3 hi = vmax(vmax(a, b), c) + Vec3{reach, reach, reach};
    int l[3], h[3];
    for (int d = 0; d < 3; ++d) {
        const real grid_hi = g.origin[d] + g.dims[d] * g.size[d];
        if (hi[d] < g.origin[d] - g.size[d] || lo[d] > grid_hi + g.size[d]) return;
        l[d] = g.coord(lo[d], d);
        h[d] = g.coord(hi[d], d);
    }
    const real lim = 0.8660254037844386 * g.cell_size + reach;  // half diagonal (sqrt(3) / 2 h) + reach
    // A centre farther than lim from the triangle's plane is farther from the triangle: one dot
    // product instead of a closest point for most cells of a slanted triangle's box (the list
    // builds of the hopper example's funnel spent 12 % of its run here). The margin keeps
    // every cell the closest point would take, whatever the rounding. A degenerate triangle
    // (no normal) takes the closest point everywhere.
    const Vec3 nc = cross(b - a, c - a);
    const real area2 = norm2(nc);
    const bool planar = area2 > 0;
    const Vec3 nu = planar ? nc * (1 / sqrt(area2)) : Vec3{};
    const real offset = dot(nu, a), plane_lim = lim * (1 + 1e-9) + 1e-12 * (fabs(offset) + lim);
    for (int z = l[2]; z <= h[2]; ++z)
        for (int y = l[1]; y <= h[1]; ++y)
            for (int x = l[0]; x <= h[0]; ++x) {
                const Vec3 centre = g.origin + Vec3{(x + 0.5) * g.size.x, (y + 0.5) * g.size.y, (z + 0.5) * g.size.z};
                if (planar && fabs(dot(nu, centre) - offset) > plane_lim) continue;
                if (norm2(centre - geometry::closest_point_on_triangle(centre, a, b, c).point) <= lim * lim)
                    emit(g.index(x, y, z));
            }
}

// Triangles triangle_of(k), k in [begin, end) (the entries of a particle's
// cell), closer than `cut` to x; emit(triangle) in entry order.
template <class TriangleOf, class Emit>
KIESEL_HDI void for_each_near_triangle(const Vec3& x, real cut, std::uint32_t begin, std::uint32_t end,
                                       const TriangleOf& triangle_of, const Vec3* vertices,
                                       const std::array<std::uint32_t, 3>* triangles, Emit&& emit) {
    for (std::uint32_t k = begin; k < end; ++k) {
        const std::uint32_t t = triangle_of(k);
        const auto& tri = triangles[t];
        const Vec3 cp =
            geometry::closest_point_on_triangle(x, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]).point;
        if (norm2(x - cp) < cut * cut) emit(t);
    }
}

}  // namespace kiesel::nsearch
