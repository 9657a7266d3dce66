#pragma once
// What the catalogue entries of the plastic solid bonds share
// (elastic_perfectly_plastic.cpp, creep.cpp, weakening.cpp): the yield
// strength of the bond material, the fracture strains, and the
// elastic-perfectly-plastic parameters the creep bond builds on.
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::catalog::plastic_bonds {

inline PropertyInfo yield_strength_property() {
    return {"yield_strength", "Pa", "yield stress of the bond material (in tension, and in shear)"};
}

// Y of the bond material, > 0.
inline real yield_strength(const BondMaterialInputs& in) {
    const real y = material_property(in.material, "yield_strength");
    if (!(y > 0)) throw std::invalid_argument("bond material '" + in.material.name + "': yield_strength must be > 0");
    return y;
}

// E and G = E / (2 (1 + nu)) of the bond material.
inline real youngs_modulus(const BondMaterialInputs& in) { return in.material.youngs_modulus; }
inline real shear_modulus(const BondMaterialInputs& in) {
    return in.material.youngs_modulus / (2 * (1 + in.material.poisson_ratio));
}

// A 0/1 switch (declared with builders::switch_parameter).
inline bool flag(const BondMaterialInputs& in, const char* name) {
    const real v = builders::value(in, name);
    if (v != 0 && v != 1) throw std::invalid_argument(std::string("parameter '") + name + "' must be 0 or 1");
    return v == 1;
}

// The fracture strains, with what MUSEN calls them in the model at hand.
inline std::vector<ParameterInfo> fracture_strain_parameters(
    const char* musen_tension = "MUSEN's FRACTURE_STRAIN_TENSION",
    const char* musen_compression = "MUSEN's FRACTURE_STRAIN_COMPRESSION") {
    return {
        {"fracture_strain_tension", "", 0.1,
         std::string("the bond breaks where its strain (L - L0)/L0 exceeds this; 0: never (") + musen_tension + ")",
         Constraint::NonNegative},
        {"fracture_strain_compression", "", 0,
         std::string("the bond breaks where its strain falls below minus this; 0: never (") + musen_compression + ")",
         Constraint::NonNegative}};
}

inline std::vector<ParameterInfo> perfectly_plastic_parameters() {
    std::vector<ParameterInfo> p = {
        {"compression_yield_ratio", "", 1, "compressive over tensile yield stress (MUSEN's RATIO_COMPR_TENSILE_YIELD)",
         Constraint::Positive},
        builders::switch_parameter("tangential_yield", 1, "1: the shear stress yields at yield_strength too")};
    for (ParameterInfo& f : fracture_strain_parameters()) p.push_back(std::move(f));
    return p;
}

inline models::ElasticPerfectlyPlasticBond::Params perfectly_plastic_params(const BondMaterialInputs& in) {
    models::ElasticPerfectlyPlasticBond::Params p;
    p.youngs_modulus = youngs_modulus(in);
    p.shear_modulus = shear_modulus(in);
    p.yield_strength = yield_strength(in);
    p.compression_yield_ratio = builders::value(in, "compression_yield_ratio");
    p.tangential_yield = flag(in, "tangential_yield") ? 1 : 0;
    p.fracture_strain_tension = builders::value(in, "fracture_strain_tension");
    p.fracture_strain_compression = builders::value(in, "fracture_strain_compression");
    return p;
}

}  // namespace kiesel::catalog::plastic_bonds
