// Catalogue entry of lubrication (models/pp/lubrication.hpp), particle-particle, additive.
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::Lubrication> entry(Tag<models::Lubrication>, Family) {
    return {
        .info = {.law = "lubrication F = -eta (X v_n n + Y v_t), Jeffrey-Onishi X11A ~ 6 pi R*^2/h + log term, "
                        "Y11A ~ ln(1/xi), gap held at min_gap below it, zero beyond max_gap; needs contact_radius "
                        ">= radius + max_gap / 2",
                 .parameters =
                     {
                         {"viscosity", "Pa s", 1e-3, "dynamic viscosity of the fluid (default: water)",
                          Constraint::NonNegative},
                         {"min_gap", "m", 1e-6, "inner cutoff: smaller gaps (and contacts) use this gap",
                          Constraint::Positive},
                         {"max_gap", "m", 1e-4, "outer cutoff: no force at larger gaps", Constraint::Positive},
                     },
                 .reference = "Jeffrey & Onishi 1984; Cheal & Ness 2018; MUSEN ModelPPChealNess"},
        .params =
            [](const PairInputs& in) {
                models::Lubrication::Params p;
                p.viscosity = builders::value(in, "viscosity");
                p.min_gap = builders::value(in, "min_gap");
                p.max_gap = builders::value(in, "max_gap");
                if (p.max_gap < p.min_gap) throw std::invalid_argument("max_gap must not be smaller than min_gap");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
