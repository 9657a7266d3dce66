#pragma once
// The pairs the neighbour lists leave out because a solid bond joins them
// (a bond replaces the contact unless the scene sets
// interactions.bonded_contact: MUSEN's CONNECTED_PP_CONTACT). Shared by the
// CPU builder (pair_list.cpp) and the device engine's list functors, which
// both ask it while scanning candidates. A bond that breaks lets its pair
// back in: the engines rebuild their lists in the step after a bond breaks,
// so the pair's contact acts from then on, whatever the skin.
#include <cstdint>

#include "kiesel/core/bond_state.hpp"
#include "kiesel/core/hd.hpp"

namespace kiesel::nsearch {

struct BondedPairs {
    const std::uint32_t* offsets = nullptr;  // per particle id (n + 1): its bonds in `bonds`; null: no bonds
    const std::uint32_t* bonds = nullptr;    // bond ids, ascending within a particle's row
    const std::uint32_t* end_i = nullptr;    // per bond: the particle ids of its ends
    const std::uint32_t* end_j = nullptr;
    const BondState* state = nullptr;  // per bond: broken or not

    // Whether particles with ids a and b are joined by an unbroken bond. Rows
    // are short (a particle has a dozen bonds at most in a packing).
    KIESEL_HDI bool joins(std::uint32_t a, std::uint32_t b) const {
        if (offsets == nullptr) return false;
        for (std::uint32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
            const std::uint32_t bond = bonds[k];
            const std::uint32_t other = end_i[bond] == a ? end_j[bond] : end_i[bond];
            if (other == b && !state[bond].broken) return true;
        }
        return false;
    }
};

// A candidate callback that drops the bonded partners of particle id_i:
// id_of(j) is the particle id of memory slot j (the identity on the CPU).
template <class IdOf, class Emit>
struct SkipBonded {
    const BondedPairs& bonded;
    IdOf id_of;
    std::uint32_t id_i;
    Emit& emit;
    KIESEL_HDI void operator()(std::uint32_t j) const {
        if (!bonded.joins(id_i, id_of(j))) emit(j);
    }
};

}  // namespace kiesel::nsearch
