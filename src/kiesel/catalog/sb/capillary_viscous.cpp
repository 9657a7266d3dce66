// Catalogue entry of the capillary-viscous liquid bond (models/lb/capillary_viscous_bond.hpp), a
// law of the scene's bonds.
#include <cmath>
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"
#include "kiesel/core/constants.hpp"

namespace kiesel::catalog {

Entry<models::CapillaryViscousBond, BondMaterialInputs> entry(Tag<models::CapillaryViscousBond>) {
    return {
        .info = {.law = "liquid bridge of volume V on every bond: capillary F = 4 pi R* gamma cos(theta) (1 - s / "
                        "sqrt(s^2 + V/(pi R*))), viscous 6 pi eta R*^2 v_n / h and 6 pi eta R* (8/15 ln(R*/h) + "
                        "0.9588) v_t (h >= min_gap), rupture (broken) at s > (1 + theta/2) V^(1/3); bonded pairs "
                        "keep their contact force",
                 .parameters =
                     {{"bridge_volume", "m^3", 1e-12, "liquid volume V of every bridge", Constraint::Positive},
                      {"surface_tension", "N/m", 0.072, "surface tension of the liquid (default: water)",
                       Constraint::NonNegative},
                      {"contact_angle", "deg", 20, "contact angle theta, in [0, 180]", Constraint::NonNegative},
                      {"viscosity", "Pa s", 1e-3, "dynamic viscosity of the liquid (default: water)",
                       Constraint::NonNegative},
                      {"min_gap", "m", 1e-6, "smallest film thickness of the viscous terms", Constraint::Positive}},
                 .bonded_pairs_touch = true,
                 .reference = "Rabinovich et al. 2005; Lian, Thornton & Adams 1993; Goldman, Cox & Brenner 1967; "
                              "MUSEN ModelLBCapilarViscous (whose body is empty)"},
        .params =
            [](const BondMaterialInputs& in) {
                const real theta_deg = builders::value(in, "contact_angle");
                if (theta_deg > 180) throw std::invalid_argument("contact_angle must be in [0, 180] degrees");
                models::CapillaryViscousBond::Params p;
                p.bridge =
                    models::make_liquid_bond_params(builders::value(in, "surface_tension"), theta_deg * kPi / 180,
                                                    builders::value(in, "viscosity"), builders::value(in, "min_gap"));
                p.volume = builders::value(in, "bridge_volume");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
