// Catalogue entry of jkr (models/pp/jkr.hpp), particle-particle and particle-wall.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::Jkr> entry(Tag<models::Jkr>, Family family) {
    return {
        .info = {.law = "JKR: F = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3), d = a^2/R* - sqrt(2 pi w a / E*); neck "
                        "formed on touching holds down to d_c = -3 a_c^2 / R*; pull-off 1.5 pi w R*; Tsuji damping "
                        "and Mindlin spring on a; needs contact_radius - radius >= |d_c| summed over both bodies (a "
                        "wall adds nothing)" +
                        builders::wall_note(family),
                 .parameters = builders::with_friction_parameters(),
                 .material_properties = {builders::adhesion_surface_energy()},
                 .uses_aux = true,
                 .reference = "Johnson, Kendall & Roberts 1971; Thornton & Yin 1991; MUSEN ModelPPJKR / ModelPWJKR"},
        .params = [](const PairInputs& in) -> models::Jkr::Params {
            const models::HertzMindlin::Params hm = builders::hertz_mindlin_params(in);
            models::Jkr::Params p{hm.e_star, hm.g_star, hm.beta,
                                  hm.mu_s,   hm.mu_r,   builders::work_of_adhesion(in, false)};
            builders::set_friction_options(in, p);
            return p;
        },
    };
}

}  // namespace kiesel::catalog
