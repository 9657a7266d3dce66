// Catalogue entry of the aerogel solid bond (models/sb/aerogel.hpp).
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::AerogelBond, BondMaterialInputs> entry(Tag<models::AerogelBond>) {
    const models::AerogelBond::Params d;  // MUSEN's defaults
    return {
        .info = {.law = "elastic bond whose normal force E A eps yields at the strains -eps_c and eps_t onto "
                        "branches of slope s E A (s < 0 softens), elastic unloading; crushed or torn where a "
                        "branch reaches zero force (then one-sided with stiffness h E A); breaks past the break "
                        "strain",
                 .parameters = {{"compression_yield_strain", "", d.compression_yield_strain,
                                 "eps_c: compressive strain at which the bond yields (MUSEN's PLASTIC_STRAIN_COMPR)",
                                 Constraint::Positive},
                                {"tension_yield_strain", "", d.tension_yield_strain,
                                 "eps_t: tensile strain at which the bond yields (PLASTIC_STRAIN_TENS)",
                                 Constraint::Positive},
                                {"compression_softness", "", d.compression_softness,
                                 "s_c < 1: slope of the compression branch over E A (SOFTNESS_RATIO_COMPR)"},
                                {"tension_softness", "", d.tension_softness,
                                 "s_t < 1: slope of the tension branch over E A (SOFTNESS_RATIO_TENS)"},
                                {"compression_hardness", "", d.compression_hardness,
                                 "h_c: stiffness over E A of a crushed bond pulled back (HARDNESS_RATIO_COMPR)",
                                 Constraint::NonNegative},
                                {"tension_hardness", "", d.tension_hardness,
                                 "h_t: stiffness over E A of a torn bond pushed back (HARDNESS_RATIO_TENS)",
                                 Constraint::NonNegative},
                                {"break_strain", "", d.break_strain,
                                 "eps_b: the bond breaks when its strain exceeds it (BREAK_STRAIN_TENS)",
                                 Constraint::Positive}},
                 .reference = "MUSEN ModelSBAerogel (state flag in model_state, elastic unloading, break on the "
                              "strain: docs/models.md)"},
        .params =
            [](const BondMaterialInputs& in) {
                models::AerogelBond::Params p;
                p.youngs_modulus = in.material.youngs_modulus;
                p.shear_modulus = in.material.youngs_modulus / (2 * (1 + in.material.poisson_ratio));
                p.compression_yield_strain = builders::value(in, "compression_yield_strain");
                p.tension_yield_strain = builders::value(in, "tension_yield_strain");
                p.compression_softness = builders::value(in, "compression_softness");
                p.tension_softness = builders::value(in, "tension_softness");
                p.compression_hardness = builders::value(in, "compression_hardness");
                p.tension_hardness = builders::value(in, "tension_hardness");
                p.break_strain = builders::value(in, "break_strain");
                // A branch as steep as the elastic line or steeper is no yield.
                if (!(p.compression_softness < 1) || !(p.tension_softness < 1))
                    throw std::invalid_argument("compression_softness and tension_softness must be < 1");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
