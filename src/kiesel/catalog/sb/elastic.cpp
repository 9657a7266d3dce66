// Catalogue entry of the elastic solid bond (models/sb/elastic.hpp).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::ElasticBond, BondMaterialInputs> entry(Tag<models::ElasticBond>) {
    return {
        .info = {.law = "elastic beam of diameter d: F_n = -E A (L - L0)/L0 n, incremental shear xi, F_t = -(G A/L0) "
                        "xi, torsion and bending moments from (G J/L0, E I/L0) times the relative rotation; "
                        "breaks by the `breakage` criterion",
                 .parameters = {builders::bond_breakage_parameter()},
                 .material_properties = builders::bond_strength_properties(),
                 .reference = "Potyondy & Cundall 2004; MUSEN ModelSBElastic"},
        .params = [](const BondMaterialInputs& in) { return builders::elastic_bond_params(in); },
    };
}

}  // namespace kiesel::catalog
