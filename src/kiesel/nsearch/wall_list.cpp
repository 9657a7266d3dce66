#include "kiesel/nsearch/wall_list.hpp"

#include <algorithm>
#include <cmath>

#include "kiesel/geometry/triangle_distance.hpp"

namespace kiesel::nsearch {
namespace {

real distance2_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    return norm2(p - geometry::closest_point_on_triangle(p, a, b, c).point);
}

}  // namespace

void build_wall_list(WallList& list, const CellList& particle_cells, const WallListInput& in) {
    const std::size_t n = in.count;
    list.offsets.assign(n + 1, 0);
    list.triangle.clear();
    if (in.triangle_count == 0 || n == 0) return;

    const CellGrid& g = particle_cells.grid;
    real max_cr = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (in.active[i]) max_cr = std::max(max_cr, in.contact_radius[i]);
    const real reach = max_cr + in.skin;
    const real half_diag = 0.5 * std::sqrt(3.0) * g.cell_size;

    // (cell, triangle) entries: a cell gets a triangle if some point of the
    // cell may be within `reach` of it (centre distance <= half diagonal + reach).
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> per_tri(in.triangle_count);
#pragma omp parallel for schedule(dynamic, 4) num_threads(in.threads)
    for (std::size_t t = 0; t < in.triangle_count; ++t) {
        const auto& tri = in.triangles[t];
        const Vec3 a = in.vertices[tri[0]], b = in.vertices[tri[1]], c = in.vertices[tri[2]];
        const Vec3 lo = vmin(vmin(a, b), c) - Vec3{reach, reach, reach};
        const Vec3 hi = vmax(vmax(a, b), c) + Vec3{reach, reach, reach};
        int l[3], h[3];
        bool outside = false;
        for (int d = 0; d < 3; ++d) {
            const real grid_hi = g.origin[d] + g.dims[d] * g.cell_size;
            if (hi[d] < g.origin[d] - g.cell_size || lo[d] > grid_hi + g.cell_size) outside = true;
            l[d] = g.coord(lo[d], g.origin[d], g.dims[d]);
            h[d] = g.coord(hi[d], g.origin[d], g.dims[d]);
        }
        if (outside) continue;
        const real lim = half_diag + reach;
        for (int z = l[2]; z <= h[2]; ++z)
            for (int y = l[1]; y <= h[1]; ++y)
                for (int x = l[0]; x <= h[0]; ++x) {
                    const Vec3 centre =
                        g.origin + Vec3{(x + 0.5) * g.cell_size, (y + 0.5) * g.cell_size, (z + 0.5) * g.cell_size};
                    // The grid spans every active particle, so no point is clamped
                    // into a cell from outside and the test is exact enough.
                    if (distance2_to_triangle(centre, a, b, c) <= lim * lim)
                        per_tri[t].push_back({g.index(x, y, z), static_cast<std::uint32_t>(t)});
                }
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
    bin_items(tri_cells, entry_cell);  // items = entry ids, ascending triangle within a cell

    auto scan = [&](std::size_t i, auto&& visit) {
        if (!in.active[i]) return;
        const Vec3 p = in.position[i];
        const std::uint32_t cell = g.cell_of(p);
        const real cut = in.contact_radius[i] + in.skin;
        for (std::uint32_t k = tri_cells.cell_start[cell]; k < tri_cells.cell_start[cell + 1]; ++k) {
            const std::uint32_t t = entry_tri[tri_cells.items[k]];
            const auto& tri = in.triangles[t];
            if (distance2_to_triangle(p, in.vertices[tri[0]], in.vertices[tri[1]], in.vertices[tri[2]]) < cut * cut)
                visit(t);
        }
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
