// Catalogue entry of popov_jkr (models/pp/popov_jkr.hpp), particle-particle and particle-wall.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::PopovJkr> entry(Tag<models::PopovJkr>, Family family) {
    return {
        .info = {.law = "Popov's JKR approximation F = F_A (-1 + 0.12 (d/d_A + 1)^(5/3)), F_A = 1.5 pi w R*, d_A = "
                        "(3 pi^2 w^2 R* / (64 E*^2))^(1/3); neck formed on touching breaks at d < -d_A; Tsuji "
                        "damping and Mindlin spring on sqrt(R* (d + d_A)); needs contact_radius - radius >= d_A "
                        "summed over both bodies (a wall adds nothing)" +
                        builders::wall_note(family),
                 .parameters = builders::with_friction_parameters(),
                 .material_properties = {builders::adhesion_surface_energy()},
                 .uses_aux = true,
                 .reference = "Popov & Hess 2015 (MDR); MUSEN ModelPPPopovJKR / ModelPWPopovJKR"},
        .params = [](const PairInputs& in) -> models::PopovJkr::Params {
            const models::HertzMindlin::Params hm = builders::hertz_mindlin_params(in);
            models::PopovJkr::Params p{hm.e_star, hm.g_star, hm.beta,
                                       hm.mu_s,   hm.mu_r,   builders::work_of_adhesion(in, true)};
            builders::set_friction_options(in, p);
            return p;
        },
    };
}

}  // namespace kiesel::catalog
