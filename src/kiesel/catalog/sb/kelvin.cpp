// Catalogue entry of the Kelvin solid bond (models/sb/kelvin.hpp).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::KelvinBond, BondMaterialInputs> entry(Tag<models::KelvinBond>) {
    std::vector<PropertyInfo> properties = builders::bond_strength_properties();
    properties.push_back(builders::bond_viscosity_property());
    return {
        .info = {.law = "elastic bond with Kelvin-Voigt dashpots -(eta A/L0) v_n and -(eta A/L0) v_t in parallel, "
                        "each capped at damping_cap times its elastic force (0: no cap)",
                 .parameters = {builders::bond_breakage_parameter(),
                                {"damping_cap", "", 0,
                                 "largest ratio of a dashpot force to its elastic force (MUSEN's MAX_DAMP_RATIO, "
                                 "1 there); 0: no cap",
                                 Constraint::NonNegative}},
                 .material_properties = properties,
                 .reference = "Kelvin-Voigt solid; MUSEN ModelSBKelvin (whose dashpots are not in N, docs/models.md)"},
        .params = [](const BondMaterialInputs& in) { return builders::kelvin_bond_params(in); },
    };
}

}  // namespace kiesel::catalog
