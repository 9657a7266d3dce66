#pragma once
#include "kiesel/core/bond_state.hpp"
#include "kiesel/core/hd.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// The state a bond carries between steps (BondState) is plain data in
// core/bond_state.hpp, because the results file stores it.
using kiesel::BondState;

// The state of a bond made between particles whose centres are `separation`
// = x_i - x_j apart: nothing stored yet, the axis along the separation.
KIESEL_HDI BondState new_bond_state(const Vec3& separation) {
    BondState s;
    const real len = norm(separation);
    if (len > 0) s.axis = separation / len;
    return s;
}

}  // namespace kiesel::models
