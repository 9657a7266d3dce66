// Catalogue entry of sintering (models/pp/sintering.hpp), particle-particle.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::Sintering> entry(Tag<models::Sintering>, Family) {
    return {
        .info = {.law = "Bouvard-McMeeking viscous sintering: F = -(9/4) pi R* gamma_s n - pi a^4/(8 Delta) v_n n - "
                        "eta pi a^2 (2R*)^2/(8 Delta) v_t, a^2 = 4 R* d; stiff: dt < 2 m* 8 Delta / (pi a^4)",
                 .parameters = {{"diffusion", "m^5/(N s)", 1.28e-34,
                                 "grain-boundary diffusion parameter Delta = Omega delta_b D_b / (k T)",
                                 Constraint::Positive},
                                {"viscous_parameter", "", 0.01, "tangential viscosity factor eta",
                                 Constraint::NonNegative}},
                 .material_properties = {builders::sintering_surface_energy_property()},
                 .reference = "Bouvard & McMeeking 1996; MUSEN ModelPPSintering"},
        .params =
            [](const PairInputs& in) {
                models::Sintering::Params p;
                p.surface_energy = builders::sintering_surface_energy(in);
                p.diffusion = builders::value(in, "diffusion");
                p.viscous_parameter = builders::value(in, "viscous_parameter");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
