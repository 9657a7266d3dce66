#pragma once
// The solid bonds of a scene as both engines hold them on the host: the
// bond arrays in bond-id order (Scene::bonds), each particle's bonds in
// ascending bond id, and the state every bond starts with. The CPU engine
// steps these arrays; the device engine copies them to the device.
#include <cstdint>
#include <vector>

#include "kiesel/contact/bond_step.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/nsearch/bonded_pairs.hpp"

namespace kiesel::sim {

struct BondSet {
    std::vector<std::uint32_t> end_i, end_j;  // particle ids, i < j
    std::vector<real> diameter, initial_length;
    std::vector<std::int32_t> material;
    std::vector<BondState> state;
    std::vector<models::BondForce> load;  // the last step's, per bond
    // Per particle id: its bonds, ascending (incidence offsets n + 1, bond ids).
    std::vector<std::uint32_t> offsets, bonds;

    std::size_t size() const { return end_i.size(); }
    bool empty() const { return end_i.empty(); }

    contact::BondArrays arrays() {
        return {end_i.data(),    end_j.data(), diameter.data(), initial_length.data(),
                material.data(), state.data(), load.data()};
    }
    contact::BondIncidence incidence() const { return {offsets.data(), bonds.data()}; }
    // The pairs the neighbour lists leave out: none with bonded_contact (or without bonds).
    nsearch::BondedPairs bonded_pairs(bool bonded_contact) const {
        if (bonded_contact || empty()) return {};
        return {offsets.data(), bonds.data(), end_i.data(), end_j.data(), state.data()};
    }
};

// The scene's bonds, each made at the scene's positions (new_bond_state: its
// axis from j to i, nothing stored), for n_particles particles.
BondSet make_bond_set(const Scene& scene);

// Writes the bonds' state and last loads into a frame (bond_state,
// bond_force, bond_strain); nothing for a run without bonds.
void copy_bonds_to_frame(const std::vector<BondState>& state, const std::vector<models::BondForce>& load, Frame& f);

// The other way, for restore(): the loads a frame saved (force and strain; the rest 0), one per
// bond of its bond_state. The next step recomputes them before they act; restored so that the
// state at the resume reads as saved.
std::vector<models::BondForce> bond_loads_of(const Frame& f);

}  // namespace kiesel::sim
