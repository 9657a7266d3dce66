#include "kiesel/nsearch/wall_list.hpp"

#include <algorithm>
#include <cmath>

#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/wall_images.hpp"

namespace kiesel::nsearch {

void build_wall_list(WallList& list, const CellList& particle_cells, const WallListInput& in) {
    const std::size_t n = in.count;
    list.offsets.assign(n + 1, 0);
    list.triangle.clear();
    if (in.triangle_count == 0 || n == 0) return;

    const CellGrid& g = particle_cells.grid;
    // Size levels (nsearch/cell_levels.hpp): a triangle enters each level's cells within that
    // level's reach, R_L + skin, and a particle reads the cell of its own level, so small
    // particles see the triangles near them, not those within the largest particle's reach.
    const LevelGrids& lg = particle_cells.levels;
    const bool multi = lg.plan.count > 1;
    real max_cr = 0;
    if (!multi)
        for (std::size_t i = 0; i < n; ++i)
            if (in.active[i]) max_cr = std::max(max_cr, in.contact_radius[i]);
    const real reach = max_cr + in.skin;

    // (cell, triangle) entries: a cell gets a triangle if some point of the
    // cell may be within `reach` of it.
    // Periodic runs: the second of a pair is triangle * kWallImageCodes + image code, entered at
    // each image that reaches the box, in ascending code.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> per_tri(in.triangle_count);
    // Triangle (a, b, c) (an image) as `item` into the cells it may reach, of every level.
    auto enter = [&](std::size_t t, const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t item) {
        if (!multi) {
            for_each_triangle_cell(g, a, b, c, reach, [&](std::uint32_t cell) { per_tri[t].push_back({cell, item}); });
            return;
        }
        for (int l = 0; l < lg.plan.count; ++l)
            for_each_triangle_cell(lg.grid[l], a, b, c, lg.plan.max_cr[l] + in.skin, [&](std::uint32_t cell) {
                per_tri[t].push_back({lg.first_cell[l] + cell, item});
            });
    };
#pragma omp parallel for schedule(dynamic, 4) num_threads(in.threads)
    for (std::size_t t = 0; t < in.triangle_count; ++t) {
        const auto& tri = in.triangles[t];
        const Vec3 a = in.vertices[tri[0]], b = in.vertices[tri[1]], c = in.vertices[tri[2]];
        if (in.box) {
            const real box_reach = multi ? lg.plan.max_cr[0] + in.skin : reach;
            for_each_wall_image(*in.box, a, b, c, box_reach, [&](std::uint32_t code, const Vec3& s) {
                enter(t, a + s, b + s, c + s, static_cast<std::uint32_t>(t * kWallImageCodes + code));
            });
            continue;
        }
        enter(t, a, b, c, static_cast<std::uint32_t>(t));
    }
    CellList tri_cells;
    tri_cells.grid = g;
    std::vector<std::uint32_t> entry_cell;
    std::vector<std::uint32_t> entry_tri;
    for (const auto& v : per_tri)
        for (const auto& [cell, tri] : v) {
            entry_cell.push_back(cell);
            entry_tri.push_back(tri);
        }
    // items = entry ids, ascending triangle within a cell
    bin_items(tri_cells, entry_cell, multi ? lg.cell_count() : g.cell_count());

    auto scan = [&](std::size_t i, auto&& visit) {
        if (!in.active[i]) return;
        const Vec3 p = in.position[i];
        const std::uint32_t cell = multi ? lg.cell_of(p, in.contact_radius[i]) : g.cell_of(p);
        if (in.box) {
            for_each_near_triangle_image(
                p, in.contact_radius[i] + in.skin, tri_cells.cell_start[cell], tri_cells.cell_start[cell + 1],
                [&](std::uint32_t k, std::uint32_t& t, std::uint32_t& code) {
                    const std::uint32_t item = entry_tri[tri_cells.items[k]];
                    t = item / kWallImageCodes;
                    code = item % kWallImageCodes;
                },
                *in.box, in.vertices, in.triangles, visit);
            return;
        }
        for_each_near_triangle(
            p, in.contact_radius[i] + in.skin, tri_cells.cell_start[cell], tri_cells.cell_start[cell + 1],
            [&](std::uint32_t k) { return entry_tri[tri_cells.items[k]]; }, in.vertices, in.triangles, visit);
    };
#pragma omp parallel for schedule(dynamic, 1024) num_threads(in.threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t c = 0;
        scan(i, [&](std::uint32_t) { ++c; });
        list.offsets[i + 1] = c;
    }
    for (std::size_t i = 0; i < n; ++i) list.offsets[i + 1] += list.offsets[i];
    list.triangle.resize(list.offsets[n]);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(in.threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t* out = list.triangle.data() + list.offsets[i];
        std::uint32_t c = 0;
        scan(i, [&](std::uint32_t t) { out[c++] = t; });
    }
}

}  // namespace kiesel::nsearch
