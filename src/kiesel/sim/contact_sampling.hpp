#pragma once
// The loops of Engine::sample_contacts, written once for both engines over host copies of their
// arrays (memory order, CSR lists): each engine says per slot whether it acted in the last step
// and with which force.
#include <cstdint>
#include <vector>

#include "kiesel/contact/collision_kinematics.hpp"
#include "kiesel/core/periodic_box.hpp"
#include "kiesel/sim/contact_samples.hpp"

namespace kiesel::sim {

// An engine's particle arrays after a step, in its memory order.
struct SampledParticles {
    std::size_t n;
    const std::uint32_t* id;  // memory slot -> particle id; null: the identity
    const Vec3 *x, *v, *w;
    const real* radius;
    const std::uint8_t* active;
    const PeriodicBox* box;  // null: no periodic faces

    std::uint32_t id_of(std::size_t m) const { return id ? id[m] : static_cast<std::uint32_t>(m); }
};

// Pair rows [offsets[m], offsets[m + 1]) of partner slots; acted(k) and force_on_i(k) per slot.
template <class Acted, class ForceOnI>
void sample_pairs(const SampledParticles& p, const std::uint32_t* offsets, const std::uint32_t* partner,
                  const Acted& acted, const ForceOnI& force_on_i, std::vector<PairSample>& out) {
    for (std::size_t i = 0; i < p.n; ++i) {
        if (!p.active[i]) continue;
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            if (!acted(k)) continue;
            const std::uint32_t j = partner[k];
            Vec3 xj = p.x[j], vj = p.v[j];
            if (p.box) p.box->nearest_image(p.x[i], xj, vj);
            const contact::ContactKinematics c =
                contact::pair_kinematics(p.x[i], xj, p.v[i], vj, p.w[i], p.w[j], p.radius[i], p.radius[j]);
            out.push_back({p.id_of(i), p.id_of(j), force_on_i(k), c.normal, c.rel_velocity});
        }
    }
}

// Wall rows [offsets[m], offsets[m + 1]) of triangles; acted(s) and force_on_particle(s) per slot.
template <class Acted, class Force>
void sample_walls(const SampledParticles& p, const std::uint32_t* offsets, const std::uint32_t* triangle,
                  const contact::WallGeometryView& g, const Acted& acted, const Force& force,
                  std::vector<WallSample>& out) {
    for (std::size_t i = 0; i < p.n; ++i) {
        if (!p.active[i]) continue;
        for (std::uint32_t s = offsets[i]; s < offsets[i + 1]; ++s) {
            if (!acted(s)) continue;
            const std::uint32_t tri = triangle[s];
            const contact::ContactKinematics c = contact::wall_kinematics(p.x[i], p.v[i], p.w[i], p.radius[i], g, tri);
            out.push_back({p.id_of(i), tri, g.triangle_wall[tri], force(s), c.normal, c.rel_velocity});
        }
    }
}

}  // namespace kiesel::sim
