// Catalogue entry of the weakening solid bond (models/sb/weakening.hpp).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"
#include "kiesel/catalog/sb/plastic_bond_parameters.hpp"

namespace kiesel::catalog {

Entry<models::WeakeningBond, BondMaterialInputs> entry(Tag<models::WeakeningBond>) {
    std::vector<ParameterInfo> parameters = {
        {"weakening_factor", "", 0.5,
         "w: where a stress passes yield_strength, the bond keeps w u of it, u uniform in (0, 1) drawn per bond and "
         "step from the scene's seed (MUSEN's WEAKENING_FACTOR)",
         Constraint::Fraction}};
    for (ParameterInfo& f : plastic_bonds::fracture_strain_parameters(
             "MUSEN's BREAKAGE_STRAIN; its CONSIDER_BREAKAGE = 0 is both strains 0",
             "MUSEN's COMPRESSIVE_BREAK = 1 is 2 x BREAKAGE_STRAIN"))
        parameters.push_back(std::move(f));
    return {
        .info = {.law = "elastic bond that drops to a random share w u of its normal or shear stress each step that "
                        "stress passes the yield strength (u: counter-based, of seed, bond and step); breaks where "
                        "the strain passes a fracture strain",
                 .parameters = parameters,
                 .material_properties = {plastic_bonds::yield_strength_property()},
                 .reference = "MUSEN ModelSBWeakening (with rand(), docs/models.md); Philox4x32-10 (Salmon et al., "
                              "SC'11)"},
        .params =
            [](const BondMaterialInputs& in) {
                models::WeakeningBond::Params p;
                p.youngs_modulus = plastic_bonds::youngs_modulus(in);
                p.shear_modulus = plastic_bonds::shear_modulus(in);
                p.yield_strength = plastic_bonds::yield_strength(in);
                p.weakening_factor = builders::value(in, "weakening_factor");
                p.fracture_strain_tension = builders::value(in, "fracture_strain_tension");
                p.fracture_strain_compression = builders::value(in, "fracture_strain_compression");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
