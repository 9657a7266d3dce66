#pragma once
#include "kiesel/models/lb/liquid_bond.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_state.hpp"

namespace kiesel::models {

// The capillary-viscous liquid bond (liquid_bond.hpp) as the law of a
// scene's bonds: every bond is a pendular bridge of the same liquid volume V
// between its two particles, attracting them and damping their relative
// motion, until the gap passes the Lian rupture distance; then it is
// "broken" (BondState::broken) and stays so. The BondState keeps only that
// flag and the last axis: a bridge stores no load. The bond's diameter and
// initial length play no part (the bridge's geometry comes from V and the
// radii); its material is only a tag. Bonded pairs keep their contact force
// (a liquid bridge does not replace the contact): the engines ask the
// catalogue (bonded_pairs_touch).
struct CapillaryViscousBond {
    static constexpr const char* kName = "capillary_viscous";

    struct Params {
        LiquidBond::Params bridge;
        real volume = 0;  // m^3, V of every bridge
    };

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, BondState& s) {
        LiquidBondState bridge = new_liquid_bond_state(p.volume);
        bridge.ruptured = s.broken;
        const BondForce f = LiquidBond::evaluate(p.bridge, in.radius_i, in.radius_j, in.kinematics, bridge);
        s.broken = bridge.ruptured;
        s.axis = in.kinematics.axis;
        return f;
    }
};

}  // namespace kiesel::models
