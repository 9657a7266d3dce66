// Catalogue entry of langevin (models/ef/langevin.hpp), an external field.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

using builders::value;

Entry<models::Langevin, FieldInputs> entry(Tag<models::Langevin>) {
    return {
        .info = {.law = "Brownian motion in a liquid: F = [-gamma v + sqrt(2 gamma k_B T/dt) xi]/(1 + gamma "
                        "dt/(2m)), gamma = 6 pi mu R, xi counter-based normal numbers of (seed, particle id, step)",
                 .parameters =
                     {
                         {"liquid_viscosity", "Pa s", 1.0e-3,
                          "dynamic viscosity of the liquid (default: water at 20 C)", Constraint::Positive},
                         {"temperature", "K", 293.15,
                          "temperature of the liquid, used when the run carries no particle temperatures",
                          Constraint::Positive},
                         builders::switch_parameter("rotational", 0,
                                                    "1: rotational Brownian motion too (gamma_r = 8 pi mu R^3)"),
                     },
                 .reference = "Langevin 1908; trapezoidal discretisation exact for the free particle; Philox4x32-10 "
                              "(Salmon et al., SC'11); compare MUSEN ModelEFLiquidDiffusion (Depta et al., J. Chem. "
                              "Inf. Model. 59 (2019) 386)"},
        .params =
            [](const FieldInputs& in) {
                models::Langevin::Params l;
                l.viscosity = value(in, "liquid_viscosity");
                l.temperature = value(in, "temperature");
                l.rotational = builders::flag(in, "rotational");
                l.seed = in.seed;
                return l;
            },
    };
}

}  // namespace kiesel::catalog
