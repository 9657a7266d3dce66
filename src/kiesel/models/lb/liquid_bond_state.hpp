#pragma once
#include <cstdint>
#include <type_traits>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"

namespace kiesel::models {

// What a liquid bond remembers from one step to the next: its liquid volume
// and whether it has ruptured. Plain data, like BondState (sb/bond_state.hpp):
// it lives in the engines' bond arrays and in the results file. A bond is
// made with its volume (given per bond by the scene); once the gap exceeds
// the rupture distance it ruptures and stays ruptured: the liquid does not
// gather into a bridge again (unlike hertz_mindlin_liquid, whose bridge forms
// anew at each contact).
struct LiquidBondState {
    real volume = 0;            // m^3, V: liquid volume of the bridge (> 0)
    std::uint8_t ruptured = 0;  // 1 once the bridge has ruptured; a ruptured bond acts no more
};

static_assert(std::is_trivially_copyable_v<LiquidBondState>);
static_assert(std::is_standard_layout_v<LiquidBondState>);

KIESEL_HDI constexpr LiquidBondState new_liquid_bond_state(real volume) {
    LiquidBondState s;
    s.volume = volume;
    return s;
}

}  // namespace kiesel::models
