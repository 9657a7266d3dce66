// Catalogue entry of hertz_mindlin_liquid (models/pp/hertz_mindlin_liquid.hpp),
// particle-particle and particle-wall.
#include <cmath>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"
#include "kiesel/core/constants.hpp"
#include "kiesel/models/parts/liquid_bridge.hpp"

namespace kiesel::catalog {

Entry<models::HertzMindlinLiquid> entry(Tag<models::HertzMindlinLiquid>, Family family) {
    const bool pw = family == Family::ParticleWall;
    return {
        .info = {.law = std::string("Hertz-Mindlin + pendular liquid bridge of volume V formed on contact: capillary "
                                    "F = 4 pi R* gamma cos(theta) (1 - s / sqrt(s^2 + V/(pi R*))), viscous 6 pi eta "
                                    "R*^2 v_n / h and 6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t (h >= min_gap), "
                                    "rupture at s > (1 + theta/2) V^(1/3)") +
                        (pw ? " (R* = R against the wall); needs contact_radius >= radius + rupture distance"
                            : "; needs contact_radius >= radius + rupture distance / 2"),
                 .parameters = builders::with_friction_parameters({
                     {"bridge_volume", "m^3", 1e-12, "liquid volume V of one bridge", Constraint::Positive},
                     {"surface_tension", "N/m", 0.072, "surface tension of the liquid (default: water)",
                      Constraint::NonNegative},
                     {"contact_angle", "deg", 20, "contact angle theta, in [0, 180]", Constraint::NonNegative},
                     {"viscosity", "Pa s", 1e-3, "dynamic viscosity of the liquid (default: water)",
                      Constraint::NonNegative},
                     {"min_gap", "m", 1e-6, "smallest film thickness of the viscous terms (also while touching)",
                      Constraint::Positive},
                 }),
                 .uses_aux = true,
                 .reference = std::string("Rabinovich et al. 2005; Lian, Thornton & Adams 1993; Goldman, Cox & "
                                          "Brenner 1967; MUSEN ModelPPHertzMindlinLiquid") +
                              (pw ? ", ModelPWHertzMindlinLiquid" : "")},
        .params =
            [](const PairInputs& in) {
                models::HertzMindlinLiquid::Params p;
                p.solid = builders::hertz_mindlin_params(in);
                const real theta_deg = builders::value(in, "contact_angle");
                if (theta_deg > 180) throw std::invalid_argument("contact_angle must be in [0, 180] degrees");
                const real theta = theta_deg * kPi / 180;
                p.bridge_volume = builders::value(in, "bridge_volume");
                p.surface_tension = builders::value(in, "surface_tension");
                p.cos_contact_angle = std::cos(theta);
                p.rupture_distance =
                    models::liquid_bridge_rupture_distance(theta, p.bridge_volume);  // Lian et al. 1993
                p.viscosity = builders::value(in, "viscosity");
                p.min_gap = builders::value(in, "min_gap");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
