// Catalogue entry of the elastic-perfectly-plastic solid bond
// (models/sb/elastic_perfectly_plastic.hpp).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"
#include "kiesel/catalog/sb/plastic_bond_parameters.hpp"

namespace kiesel::catalog {

Entry<models::ElasticPerfectlyPlasticBond, BondMaterialInputs> entry(Tag<models::ElasticPerfectlyPlasticBond>) {
    return {
        .info = {.law =
                     "elastic bond whose normal stress E (eps - eps_p) stays within [-c Y, Y] and (tangential_yield) "
                     "whose shear stress stays <= Y, by plastic strain and slip; breaks where the strain passes "
                     "a fracture strain",
                 .parameters = plastic_bonds::perfectly_plastic_parameters(),
                 .material_properties = {plastic_bonds::yield_strength_property()},
                 .reference = "MUSEN ModelSBElasticPerfectlyPlastic"},
        .params = [](const BondMaterialInputs& in) { return plastic_bonds::perfectly_plastic_params(in); },
    };
}

}  // namespace kiesel::catalog
