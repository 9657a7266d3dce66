// Catalogue entry of simple_viscoelastic (models/pp/simple_viscoelastic.hpp),
// particle-particle and particle-wall.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::SimpleViscoElastic> entry(Tag<models::SimpleViscoElastic>, Family family) {
    return {
        .info = {.law = "normal only: F_n = k_n d - c_n v_n (constant coefficients); no tangential force" +
                        builders::wall_note(family),
                 .parameters = {{"normal_force_coefficient", "N/m", 1e5, "normal spring constant k_n",
                                 Constraint::Positive},
                                {"normal_damping_coefficient", "N s/m", 0, "normal dashpot coefficient c_n",
                                 Constraint::NonNegative}},
                 .reference = "MUSEN ModelPPSimpleViscoElastic / ModelPWSimpleViscoElastic"},
        .params = [](const PairInputs& in) -> models::SimpleViscoElastic::Params {
            return {builders::value(in, "normal_force_coefficient"), builders::value(in, "normal_damping_coefficient")};
        },
    };
}

}  // namespace kiesel::catalog
