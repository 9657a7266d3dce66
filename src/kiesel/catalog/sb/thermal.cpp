// Catalogue entry of the thermal solid bond (models/sb/thermal.hpp).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::ThermalBond, BondMaterialInputs> entry(Tag<models::ThermalBond>) {
    std::vector<PropertyInfo> properties = builders::bond_strength_properties();
    properties.push_back(builders::bond_viscosity_property());
    properties.push_back({"thermal_expansion", "1/K", "linear thermal expansion coefficient of the bond"});
    return {
        .info = {.law = "kelvin bond with the rest length L0 (1 + alpha (T - T_ref)), T the mean temperature of "
                        "its particles; dashpots on the mechanical strain rate; breaks by the `breakage` criterion",
                 .parameters = {builders::bond_breakage_parameter(),
                                {"damping_cap", "", 0,
                                 "largest ratio of a dashpot force to its elastic force (as kelvin); 0: no cap",
                                 Constraint::NonNegative},
                                {"reference_temperature", "K", 293.15,
                                 "T_ref: the temperature at which the bond's length is its initial length",
                                 Constraint::Positive}},
                 .material_properties = properties,
                 .uses_temperature = true,
                 .reference = "MUSEN ModelSBThermal (whose L0 grows with time, not temperature: docs/models.md)"},
        .params =
            [](const BondMaterialInputs& in) {
                models::ThermalBond::Params p;
                p.kelvin = builders::kelvin_bond_params(in);
                p.thermal_expansion = material_property(in.material, "thermal_expansion");
                p.reference_temperature = builders::value(in, "reference_temperature");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
