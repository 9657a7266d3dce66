#include "kiesel/sim/bond_set.hpp"

#include "kiesel/models/sb/bond_state.hpp"

namespace kiesel::sim {

BondSet make_bond_set(const Scene& scene) {
    BondSet b;
    const std::size_t nb = scene.bonds.size(), n = scene.particles.size();
    b.end_i.reserve(nb);
    b.end_j.reserve(nb);
    b.diameter.reserve(nb);
    b.initial_length.reserve(nb);
    b.material.reserve(nb);
    b.state.reserve(nb);
    b.load.assign(nb, models::BondForce{});
    b.offsets.assign(nb ? n + 1 : 0, 0);
    for (const BondSpec& s : scene.bonds) {
        const auto i = static_cast<std::size_t>(s.i), j = static_cast<std::size_t>(s.j);
        b.end_i.push_back(static_cast<std::uint32_t>(i));
        b.end_j.push_back(static_cast<std::uint32_t>(j));
        b.diameter.push_back(s.diameter);
        b.initial_length.push_back(s.initial_length);
        b.material.push_back(s.material);
        b.state.push_back(models::new_bond_state(scene.particles[i].position - scene.particles[j].position));
        ++b.offsets[i + 1];
        ++b.offsets[j + 1];
    }
    if (nb == 0) return b;
    for (std::size_t k = 0; k < n; ++k) b.offsets[k + 1] += b.offsets[k];
    // Bonds in id order: each particle's row ascends.
    b.bonds.resize(2 * nb);
    std::vector<std::uint32_t> fill(b.offsets.begin(), b.offsets.end() - 1);
    for (std::uint32_t k = 0; k < nb; ++k) {
        b.bonds[fill[b.end_i[k]]++] = k;
        b.bonds[fill[b.end_j[k]]++] = k;
    }
    return b;
}

void copy_bonds_to_frame(const std::vector<BondState>& state, const std::vector<models::BondForce>& load, Frame& f) {
    f.bond_state = state;
    f.bond_force.resize(load.size());
    f.bond_strain.resize(load.size());
    for (std::size_t k = 0; k < load.size(); ++k) {
        f.bond_force[k] = load[k].force_i;
        f.bond_strain[k] = load[k].strain;
    }
}

std::vector<models::BondForce> bond_loads_of(const Frame& f) {
    const std::size_t n = f.bond_state.size();
    std::vector<models::BondForce> load(n);
    for (std::size_t k = 0; k < n; ++k) {
        if (f.bond_force.size() == n) load[k].force_i = f.bond_force[k];
        if (f.bond_strain.size() == n) load[k].strain = f.bond_strain[k];
    }
    return load;
}

}  // namespace kiesel::sim
