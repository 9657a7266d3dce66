// Catalogue entry of sintering_temperature (models/pp/sintering_temperature.hpp), particle-particle.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::SinteringTemperature> entry(Tag<models::SinteringTemperature>, Family) {
    return {
        .info = {.law = "sintering with Delta(T) = Omega delta_b D_0 exp(-Q/(R T)) / (k_B T) at the pair's mean "
                        "temperature while T >= min_temperature and d < max_overlap_ratio 2 R*; otherwise "
                        "Hertz-Mindlin from the sintered overlap",
                 .parameters =
                     {
                         {"grain_boundary_diffusion", "m^3/s", 1.3e-8,
                          "grain-boundary thickness times diffusion prefactor delta_b D_0", Constraint::Positive},
                         {"atomic_volume", "m^3", 8.47e-30, "atomic volume Omega", Constraint::Positive},
                         {"activation_energy", "J/mol", 475000, "activation energy Q of grain-boundary diffusion",
                          Constraint::NonNegative},
                         {"min_temperature", "K", 1000, "no sintering below this temperature", Constraint::NonNegative},
                         {"max_overlap_ratio", "", 0.2,
                          "sintering stops at overlap max_overlap_ratio 2 R* (below the blow-up check's 25 % of the "
                          "radius)",
                          Constraint::Positive},
                         {"viscous_parameter", "", 0.01, "tangential viscosity factor eta", Constraint::NonNegative},
                     },
                 .material_properties = {builders::sintering_surface_energy_property()},
                 .uses_temperature = true,
                 .uses_aux = true,
                 .reference = "Bouvard & McMeeking 1996; MUSEN ModelPPSinteringTemperature"},
        .params =
            [](const PairInputs& in) {
                models::SinteringTemperature::Params s;
                s.solid = builders::hertz_mindlin_params(in);
                s.surface_energy = builders::sintering_surface_energy(in);
                s.grain_boundary_diffusion = builders::value(in, "grain_boundary_diffusion");
                s.atomic_volume = builders::value(in, "atomic_volume");
                s.activation_energy = builders::value(in, "activation_energy");
                s.min_temperature = builders::value(in, "min_temperature");
                s.max_overlap_ratio = builders::value(in, "max_overlap_ratio");
                s.viscous_parameter = builders::value(in, "viscous_parameter");
                return s;
            },
    };
}

}  // namespace kiesel::catalog
