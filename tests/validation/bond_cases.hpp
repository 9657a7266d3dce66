#pragma once
// Scene pieces the solid-bond validation cases share (test_bonds.cpp, test_bond_models.cpp).
//
// Kiesel has no way to hold a particle or to push one with a given force, so a particle whose
// motion is prescribed has a huge density (kHuge): the bond's loads change its velocity and spin
// by less than 1e-10 relative over a case.
#include <string>

#include "kiesel/core/bond.hpp"
#include "kiesel/core/scene.hpp"
#include "validation_util.hpp"

namespace kiesel::testing {

constexpr real kHuge = 1e18;  // kg/m^3, density of particles whose motion is prescribed

// A bond material: E, nu and the strengths (Pa); viscosity (Pa s) for damped bonds.
inline Material bond_material(real e, real nu, real sigma_max, real tau_max, real viscosity = 0) {
    Material m = material("bond", e, nu, 1000);
    m.properties["tensile_strength"] = sigma_max;
    m.properties["shear_strength"] = tau_max;
    m.properties["viscosity"] = viscosity;
    return m;
}

inline BondSpec bond(int i, int j, real diameter, real initial_length, int mat) {
    BondSpec b;
    b.i = i;
    b.j = j;
    b.diameter = diameter;
    b.initial_length = initial_length;
    b.material = mat;
    return b;
}

// breakage: 0 none, 1 combined, 2 separate (the option's index, catalog/builders.cpp).
inline ModelSpec bond_model(const char* name, int breakage) { return {name, {{"breakage", real(breakage)}}}; }

}  // namespace kiesel::testing
