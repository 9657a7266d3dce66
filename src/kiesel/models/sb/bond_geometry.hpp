#pragma once
#include "kiesel/core/constants.hpp"
#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"

namespace kiesel::models {

// The cylinder of a solid bond (Potyondy & Cundall 2004; MUSEN's solid bonds):
// diameter d, initial length L0 (the centre distance when the bond was made,
// or the one the scene gives), and the section properties the bond laws use.
// MUSEN calls A the "cross cut" and I the "axial moment"; it keeps only I and
// writes J = 2I where the torsion needs it.
struct BondGeometry {
    real diameter = 0;        // m, d
    real initial_length = 0;  // m, L0 (> 0)
    real area = 0;            // m^2, A = pi d^2 / 4
    real inertia = 0;         // m^4, I = pi d^4 / 64, second moment of area about a diameter (bending)
    real polar_inertia = 0;   // m^4, J = 2 I = pi d^4 / 32, polar moment of area (torsion)
};

KIESEL_HDI constexpr BondGeometry bond_geometry(real diameter, real initial_length) {
    const real d2 = diameter * diameter;
    BondGeometry g;
    g.diameter = diameter;
    g.initial_length = initial_length;
    g.area = kPi * d2 / 4;
    g.inertia = kPi * d2 * d2 / 64;
    g.polar_inertia = 2 * g.inertia;
    return g;
}

}  // namespace kiesel::models
