// Catalogue entry of the creep solid bond (models/sb/creep.hpp).
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"
#include "kiesel/catalog/sb/plastic_bond_parameters.hpp"

namespace kiesel::catalog {

namespace {

// A strength the stress criterion needs: not declared as a material property
// (the default, breakage none, reads none), so checked here.
real strength(const BondMaterialInputs& in, const char* name) {
    const auto it = in.material.properties.find(name);
    if (it == in.material.properties.end() || !(it->second > 0))
        throw std::invalid_argument("bond material '" + in.material.name + "' needs " + name +
                                    " > 0 [Pa] for breakage by stress");
    return it->second;
}

}  // namespace

Entry<models::CreepBond, BondMaterialInputs> entry(Tag<models::CreepBond>) {
    std::vector<ParameterInfo> parameters = plastic_bonds::perfectly_plastic_parameters();
    parameters.push_back({"creep_coefficient", "1/(s Pa^m)", 0.01,
                          "A of Norton's law d(eps_p)/dt = A |sigma|^m, sigma in Pa (MUSEN's CREEP_PARAMATER_A, "
                          "labelled [-] there)",
                          Constraint::NonNegative});
    parameters.push_back(
        {"creep_exponent", "", 0.01, "m of Norton's law (MUSEN's CREEP_PARAMATER_m)", Constraint::NonNegative});
    ParameterInfo breakage = builders::bond_breakage_parameter();
    breakage.default_value = 0;  // none, as MUSEN's FRACTURE_BY_STRESS = 0
    breakage.description += "; other than none, the bond material needs tensile_strength and shear_strength";
    parameters.push_back(breakage);
    return {
        .info = {.law = "elastic-perfectly-plastic bond whose plastic strain and slip also grow at Norton's rate "
                        "A |sigma|^m (A in 1/(s Pa^m)); breaks by strain, and by stress where breakage is not none",
                 .parameters = parameters,
                 .material_properties = {plastic_bonds::yield_strength_property()},
                 .reference = "Norton 1929 power-law creep; MUSEN ModelSBCreep"},
        .params =
            [](const BondMaterialInputs& in) {
                models::CreepBond::Params p;
                p.plastic = plastic_bonds::perfectly_plastic_params(in);
                p.creep_coefficient = builders::value(in, "creep_coefficient");
                p.creep_exponent = builders::value(in, "creep_exponent");
                p.breakage = static_cast<models::BondBreakage>(builders::value(in, "breakage"));
                if (p.breakage != models::BondBreakage::None) {
                    p.normal_strength = strength(in, "tensile_strength");
                    p.tangential_strength = strength(in, "shear_strength");
                }
                return p;
            },
    };
}

}  // namespace kiesel::catalog
