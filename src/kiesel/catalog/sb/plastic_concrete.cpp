// Catalogue entry of the plastic concrete solid bond (models/sb/plastic_concrete.hpp).
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::PlasticConcreteBond, BondMaterialInputs> entry(Tag<models::PlasticConcreteBond>) {
    return {
        .info = {.law = "elastic bond whose normal stress yields at sigma_t = r sigma_y in tension (softening by "
                        "alpha E per unit plastic strain, breaks at zero stress) and at sigma_y in compression "
                        "(hardening by beta E), elastic unloading; optional perfectly plastic shear at tau_y",
                 .parameters = {{"tensile_yield_ratio", "", 0.7,
                                 "r: tensile yield strength over the compressive yield_strength (MUSEN: 0.7)",
                                 Constraint::Positive},
                                {"softening", "", 0.3,
                                 "alpha: the tensile limit falls by alpha E per unit plastic strain (MUSEN: 0.3); "
                                 "1 breaks at the yield",
                                 Constraint::Fraction},
                                {"hardening", "", 0.5,
                                 "beta: the compressive limit grows by beta E per unit plastic strain (MUSEN: 0.5)",
                                 Constraint::NonNegative},
                                {"shear_yield_ratio", "", 0,
                                 "tau_y over the yield_strength for a perfectly plastic shear; 0: elastic shear "
                                 "(MUSEN)",
                                 Constraint::NonNegative},
                                {"breakage",
                                 "",
                                 1,
                                 "none: never breaks; softened: breaks when the tensile softening reaches zero "
                                 "stress (MUSEN's CONSIDER_BREAKAGE)",
                                 Constraint::Any,
                                 {"none", "softened"}}},
                 .material_properties = {{"yield_strength", "Pa",
                                          "compressive yield strength sigma_y of the bond (MUSEN's YieldStrength)"}},
                 .reference = "MUSEN ModelSBPlasticConcrete (exact return, own-sign limits, shear in Pa: "
                              "docs/models.md)"},
        .params =
            [](const BondMaterialInputs& in) {
                const real yield = material_property(in.material, "yield_strength");
                if (!(yield > 0)) throw std::invalid_argument("the bond material's yield_strength must be > 0");
                models::PlasticConcreteBond::Params p;
                p.youngs_modulus = in.material.youngs_modulus;
                p.shear_modulus = in.material.youngs_modulus / (2 * (1 + in.material.poisson_ratio));
                p.compressive_yield = yield;
                p.tensile_yield = builders::value(in, "tensile_yield_ratio") * yield;
                p.softening = builders::value(in, "softening");
                p.hardening = builders::value(in, "hardening");
                p.shear_yield = builders::value(in, "shear_yield_ratio") * yield;
                p.fracture = builders::value(in, "breakage") != 0;
                return p;
            },
    };
}

}  // namespace kiesel::catalog
