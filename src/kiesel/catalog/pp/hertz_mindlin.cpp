// Catalogue entry of hertz_mindlin (models/pp/hertz_mindlin.hpp), the default
// contact model, particle-particle and particle-wall. Material a is the
// particle's, b the partner's (the wall's for particle-wall contacts).
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::HertzMindlin> entry(Tag<models::HertzMindlin>, Family family) {
    return {
        .info = {.law = "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb "
                        "cap on the whole tangential force, rolling resistance (constant torque or EPSD)" +
                        builders::wall_note(family),
                 .parameters = builders::with_friction_parameters(),
                 .reference = "Hertz 1882; Mindlin 1949; Tsuji et al. 1992; Chung & Ooi 2011"},
        .params = builders::hertz_mindlin_params,
    };
}

}  // namespace kiesel::catalog
