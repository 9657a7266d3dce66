// Catalogue entry of hertz_mindlin_vdw (models/pp/hertz_mindlin_vdw.hpp), particle-particle.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::HertzMindlinVdW> entry(Tag<models::HertzMindlinVdW>, Family) {
    return {
        .info = {.law = "hertz_mindlin + van der Waals attraction A R* / (6 h^2), h = max(gap, minimal_distance), "
                        "within the contact range (set contact_radius for its reach)",
                 .parameters = builders::with_friction_parameters(
                     {{"hamaker_constant", "J", 1e-19, "Hamaker constant A", Constraint::NonNegative},
                      {"minimal_distance", "m", 4e-10,
                       "h_min: the force is A R* / (6 h_min^2) at smaller gaps and in contact", Constraint::Positive}}),
                 .reference = "Hamaker 1937; Derjaguin 1934; Israelachvili 2011; MUSEN ModelPPHertzMindlinVdW"},
        .params = [](const PairInputs& in) -> models::HertzMindlinVdW::Params {
            return {builders::hertz_mindlin_params(in), builders::value(in, "hamaker_constant"),
                    builders::value(in, "minimal_distance")};
        },
    };
}

}  // namespace kiesel::catalog
