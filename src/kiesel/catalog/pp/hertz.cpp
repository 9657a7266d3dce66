// Catalogue entry of hertz (models/pp/hertz.hpp), particle-particle.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::Hertz> entry(Tag<models::Hertz>, Family) {
    return {
        .info = {.law = "Hertz normal force without damping, incremental Mindlin tangential force (8 G* a) with "
                        "Coulomb cap, rolling resistance (constant torque or EPSD)",
                 .parameters = builders::with_friction_parameters({}, false),
                 .reference = "Hertz 1882; Mindlin 1949; MUSEN ModelPPHertz"},
        .params = [](const PairInputs& in) -> models::Hertz::Params {
            const models::HertzMindlin::Params hm = builders::hertz_mindlin_params(in);
            models::Hertz::Params p{hm.e_star, hm.g_star, hm.mu_s, hm.mu_r};
            builders::set_friction_options(in, p);
            return p;
        },
    };
}

}  // namespace kiesel::catalog
