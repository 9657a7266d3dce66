// Catalogue entry of the linear plastic solid bond (models/sb/linear_plastic.hpp).
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::LinearPlasticBond, BondMaterialInputs> entry(Tag<models::LinearPlasticBond>) {
    return {
        .info = {.law = "elastic bond whose normal stress loads along K_l = loading_ratio E and unloads along E "
                        "(bilinear hysteresis: isotropic hardening, plastic strain and yield stress kept per bond); "
                        "shear, torsion, bending and breakage as elastic",
                 .parameters = {builders::bond_breakage_parameter(),
                                {"loading_ratio", "", 0.5,
                                 "K_load / K_unload, the slope of first loading over the bond's Young's modulus "
                                 "(MUSEN's KLoad / KUnLoad), in (0, 1]; 1: elastic",
                                 Constraint::Fraction}},
                 .material_properties = builders::bond_strength_properties(),
                 .reference = "MUSEN ModelSBLinearPlastic (whose plastic branch needs E <= 2 Pa, docs/models.md); "
                              "Walton & Braun 1986 loading/unloading slopes"},
        .params =
            [](const BondMaterialInputs& in) {
                models::LinearPlasticBond::Params p;
                builders::set_elastic_bond_params(in, p);
                p.loading_ratio = builders::value(in, "loading_ratio");
                if (!(p.loading_ratio > 0)) throw std::invalid_argument("loading_ratio must be in (0, 1]");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
