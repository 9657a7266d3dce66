#include "kiesel/analysis/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kiesel/geometry/triangle_distance.hpp"

namespace kiesel::analysis {

namespace {

// Particles binned in cubic cells (counting sort): cell c holds order[start[c] .. start[c + 1]).
struct Bins {
    Vec3 origin;
    double inv_cell = 1;
    int dims[3] = {1, 1, 1};
    std::vector<std::uint32_t> start, order;

    int coord(double v, double o, int n) const {
        const double c = std::floor((v - o) * inv_cell);
        return c < 0 ? 0 : (c >= n ? n - 1 : static_cast<int>(c));
    }
    std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x; }
};

Bins bin_particles(std::span<const Vec3> position, std::span<const std::uint8_t> active, double cell) {
    Bins b;
    Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3 hi = -lo;
    std::size_t n_active = 0;
    for (std::size_t i = 0; i < position.size(); ++i)
        if (active[i]) {
            lo = vmin(lo, position[i]);
            hi = vmax(hi, position[i]);
            ++n_active;
        }
    if (n_active == 0) return b;
    // At most about 2 cells a particle (and 2^27 in all): sparse beds get larger cells.
    const double max_cells = std::min<double>(2.0 * static_cast<double>(n_active) + 8, 134217728.0);
    for (;;) {
        double total = 1;
        for (int d = 0; d < 3; ++d) total *= std::floor((hi[d] - lo[d]) / cell) + 1;
        if (total <= max_cells) break;
        cell *= 1.26;
    }
    b.origin = lo;
    b.inv_cell = 1 / cell;
    for (int d = 0; d < 3; ++d) b.dims[d] = static_cast<int>(std::floor((hi[d] - lo[d]) / cell)) + 1;
    const std::size_t cells = static_cast<std::size_t>(b.dims[0]) * b.dims[1] * b.dims[2];
    b.start.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell_of(position.size());
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (!active[i]) continue;
        const Vec3& p = position[i];
        cell_of[i] = static_cast<std::uint32_t>(
            b.index(b.coord(p.x, lo.x, b.dims[0]), b.coord(p.y, lo.y, b.dims[1]), b.coord(p.z, lo.z, b.dims[2])));
        ++b.start[cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) b.start[c + 1] += b.start[c];
    b.order.resize(n_active);
    std::vector<std::uint32_t> fill(b.start.begin(), b.start.end() - 1);
    for (std::size_t i = 0; i < position.size(); ++i)
        if (active[i]) b.order[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
    return b;
}

double largest(std::span<const double> radius, std::span<const std::uint8_t> active) {
    double r = 0;
    for (std::size_t i = 0; i < radius.size(); ++i)
        if (active[i]) r = std::max(r, radius[i]);
    return r;
}

}  // namespace

std::vector<PairContact> find_pair_contacts(std::span<const Vec3> position, std::span<const double> radius,
                                            std::span<const std::uint8_t> active) {
    std::vector<PairContact> out;
    const double r_max = largest(radius, active);
    if (r_max <= 0) return out;
    const Bins b = bin_particles(position, active, 2 * r_max);
    if (b.order.empty()) return out;
    const auto test = [&](std::uint32_t i, std::uint32_t j) {
        const Vec3 d = position[j] - position[i];
        const double reach = radius[i] + radius[j], dist2 = norm2(d);
        if (dist2 >= reach * reach) return;
        const double dist = std::sqrt(dist2);
        const Vec3 n = dist > 0 ? d / dist : Vec3{0, 0, 1};
        if (i < j)
            out.push_back({i, j, reach - dist, n});
        else
            out.push_back({j, i, reach - dist, -n});
    };
    // The half stencil: the cell itself (pairs within it once) and 13 of its 26 neighbours.
    static constexpr int kHalf[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                         {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                         {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
    for (int z = 0; z < b.dims[2]; ++z)
        for (int y = 0; y < b.dims[1]; ++y)
            for (int x = 0; x < b.dims[0]; ++x) {
                const std::size_t c = b.index(x, y, z);
                const std::uint32_t s0 = b.start[c], s1 = b.start[c + 1];
                if (s0 == s1) continue;
                for (std::uint32_t a = s0; a < s1; ++a)
                    for (std::uint32_t e = a + 1; e < s1; ++e) test(b.order[a], b.order[e]);
                for (const auto& o : kHalf) {
                    const int nx = x + o[0], ny = y + o[1], nz = z + o[2];
                    if (nx < 0 || ny < 0 || nz < 0 || nx >= b.dims[0] || ny >= b.dims[1] || nz >= b.dims[2]) continue;
                    const std::size_t n = b.index(nx, ny, nz);
                    for (std::uint32_t a = s0; a < s1; ++a)
                        for (std::uint32_t e = b.start[n]; e < b.start[n + 1]; ++e) test(b.order[a], b.order[e]);
                }
            }
    std::sort(out.begin(), out.end(),
              [](const PairContact& p, const PairContact& q) { return p.i != q.i ? p.i < q.i : p.j < q.j; });
    return out;
}

std::vector<WallContact> find_wall_contacts(std::span<const Vec3> position, std::span<const double> radius,
                                            std::span<const std::uint8_t> active, std::span<const TriangleMesh> walls) {
    std::vector<WallContact> out;
    const double r_max = largest(radius, active);
    if (r_max <= 0 || walls.empty()) return out;
    const Bins b = bin_particles(position, active, 2 * r_max);
    if (b.order.empty()) return out;
    // Per (particle, wall): the nearest point over the wall's triangles near the particle.
    std::uint32_t first_triangle = 0;
    for (std::uint32_t w = 0; w < walls.size(); ++w) {
        const TriangleMesh& m = walls[w];
        std::vector<std::pair<std::uint32_t, WallContact>> hits;  // candidates of this wall
        for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
            const Vec3 &a = m.vertices[m.triangles[t][0]], &bb = m.vertices[m.triangles[t][1]],
                       &cc = m.vertices[m.triangles[t][2]];
            const Vec3 lo = vmin(vmin(a, bb), cc) - Vec3{r_max, r_max, r_max};
            const Vec3 hi = vmax(vmax(a, bb), cc) + Vec3{r_max, r_max, r_max};
            int c0[3], c1[3];
            for (int d = 0; d < 3; ++d) {
                c0[d] = b.coord(lo[d], b.origin[d], b.dims[d]);
                c1[d] = b.coord(hi[d], b.origin[d], b.dims[d]);
            }
            for (int z = c0[2]; z <= c1[2]; ++z)
                for (int y = c0[1]; y <= c1[1]; ++y)
                    for (int x = c0[0]; x <= c1[0]; ++x) {
                        const std::size_t c = b.index(x, y, z);
                        for (std::uint32_t e = b.start[c]; e < b.start[c + 1]; ++e) {
                            const std::uint32_t i = b.order[e];
                            const Vec3 q = geometry::closest_point_on_triangle(position[i], a, bb, cc).point;
                            const Vec3 d = q - position[i];
                            const double dist2 = norm2(d);
                            if (dist2 >= radius[i] * radius[i]) continue;
                            const double dist = std::sqrt(dist2);
                            hits.push_back(
                                {i,
                                 {i, w, first_triangle + t, radius[i] - dist, dist > 0 ? d / dist : Vec3{0, 0, -1}}});
                        }
                    }
        }
        std::sort(hits.begin(), hits.end(), [](const auto& p, const auto& q) {
            return p.first != q.first ? p.first < q.first : p.second.overlap > q.second.overlap;
        });
        for (std::size_t k = 0; k < hits.size(); ++k)
            if (k == 0 || hits[k].first != hits[k - 1].first) out.push_back(hits[k].second);
        first_triangle += static_cast<std::uint32_t>(m.triangles.size());
    }
    std::sort(out.begin(), out.end(), [](const WallContact& p, const WallContact& q) {
        return p.particle != q.particle ? p.particle < q.particle : p.wall < q.wall;
    });
    return out;
}

}  // namespace kiesel::analysis
