// MUSEN's pair search (CBondsGenerator::StartGeneration in Modules/BondsGenerator) on a cell grid.
#include "kiesel/io/scene/gap_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kiesel::io::scene_detail {

void for_each_gap_pair(const std::vector<ParticleInit>& ps, double min_gap, double max_gap,
                       const std::function<bool(std::size_t)>& takes,
                       const std::function<void(std::size_t, std::size_t)>& visit) {
    const std::size_t n = ps.size();
    if (n < 2) return;
    real r_max = 0;
    Vec3 lo = ps[0].position, hi = ps[0].position;
    for (const ParticleInit& p : ps) {
        r_max = std::max(r_max, p.radius);
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p.position[c]), hi[c] = std::max(hi[c], p.position[c]);
    }
    const double cutoff = 2 * r_max + max_gap;  // the largest centre distance a bond can span
    if (!(cutoff > 0)) return;                  // max_distance below -2 r_max: no pair qualifies

    // Cells at least `cutoff` wide, so that a pair lies in the same or adjacent cells; widened
    // where a sparse scene would need more cells than about 2 per particle.
    double cell = cutoff;
    std::int64_t dims[3];
    for (;;) {
        double cells = 1;
        for (int c = 0; c < 3; ++c) {
            dims[c] = static_cast<std::int64_t>(std::floor((hi[c] - lo[c]) / cell)) + 1;
            cells *= static_cast<double>(dims[c]);
        }
        if (cells <= 2.0 * static_cast<double>(n) + 64) break;
        cell *= 1.25;
    }
    const auto cell_of = [&](const Vec3& x, int c) {
        return std::min(dims[c] - 1, static_cast<std::int64_t>(std::floor((x[c] - lo[c]) / cell)));
    };
    const std::size_t cell_count = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
    std::vector<std::size_t> start(cell_count + 1, 0), members(n), home(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3& x = ps[k].position;
        home[k] = static_cast<std::size_t>((cell_of(x, 2) * dims[1] + cell_of(x, 1)) * dims[0] + cell_of(x, 0));
        ++start[home[k] + 1];
    }
    for (std::size_t c = 0; c < cell_count; ++c) start[c + 1] += start[c];
    {
        std::vector<std::size_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < n; ++k) members[fill[home[k]]++] = k;  // ascending within each cell
    }

    std::vector<std::size_t> partners;
    for (std::size_t a = 0; a < n; ++a) {
        if (!takes(a)) continue;
        const ParticleInit& p = ps[a];
        partners.clear();
        const std::int64_t ca[3] = {cell_of(p.position, 0), cell_of(p.position, 1), cell_of(p.position, 2)};
        for (std::int64_t z = std::max<std::int64_t>(ca[2] - 1, 0); z <= std::min(ca[2] + 1, dims[2] - 1); ++z)
            for (std::int64_t y = std::max<std::int64_t>(ca[1] - 1, 0); y <= std::min(ca[1] + 1, dims[1] - 1); ++y)
                for (std::int64_t x = std::max<std::int64_t>(ca[0] - 1, 0); x <= std::min(ca[0] + 1, dims[0] - 1);
                     ++x) {
                    const auto c = static_cast<std::size_t>((z * dims[1] + y) * dims[0] + x);
                    for (std::size_t s = start[c]; s < start[c + 1]; ++s)
                        if (members[s] > a) partners.push_back(members[s]);
                }
        std::sort(partners.begin(), partners.end());
        for (const std::size_t b : partners) {
            const ParticleInit& q = ps[b];
            const real gap = norm(q.position - p.position) - p.radius - q.radius;
            // Touching particles of a lattice come out a few 1e-19 m apart either way from the
            // rounding of their positions: a gap within a relative 1e-12 of the radii sum counts as
            // on the limit, so min_distance 0 bonds every touching pair (MUSEN's exact comparison
            // drops about a third of them).
            const real slack = 1e-12 * (p.radius + q.radius);
            if (gap < min_gap - slack || gap > max_gap + slack) continue;
            visit(a, b);
        }
    }
}

}  // namespace kiesel::io::scene_detail
