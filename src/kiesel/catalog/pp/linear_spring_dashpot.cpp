// Catalogue entry of linear_spring_dashpot (models/pp/linear_spring_dashpot.hpp),
// particle-particle and particle-wall.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::LinearSpringDashpot> entry(Tag<models::LinearSpringDashpot>, Family family) {
    return {
        .info = {.law = "linear spring k_n + dashpot with the damping ratio of e (rebound exactly e, force not "
                        "clipped), tangential spring k_t with Coulomb cap on the whole tangential force, rolling "
                        "resistance (constant torque or EPSD)" +
                        builders::wall_note(family),
                 .parameters = builders::with_friction_parameters(
                     {{"normal_stiffness", "N/m", 1e5, "normal spring constant k_n", Constraint::Positive},
                      {"tangential_stiffness_ratio", "", 2.0 / 7.0,
                       "k_t / k_n (2/7: tangential and normal periods equal for solid spheres)",
                       Constraint::NonNegative}}),
                 .reference = "Cundall & Strack 1979; Schaefer, Dippel & Wolf 1996 (k_t = 2/7 k_n)"},
        .params =
            [](const PairInputs& in) {
                models::LinearSpringDashpot::Params p;
                p.k_n = builders::value(in, "normal_stiffness");
                p.k_t = builders::value(in, "tangential_stiffness_ratio") * p.k_n;
                p.zeta = in.interaction.restitution > 0 ? models::linear_damping_ratio(in.interaction.restitution) : 1;
                p.mu_s = in.interaction.sliding_friction;
                p.mu_r = in.interaction.rolling_friction;
                builders::set_friction_options(in, p);
                return p;
            },
    };
}

}  // namespace kiesel::catalog
