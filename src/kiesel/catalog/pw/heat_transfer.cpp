// Catalogue entry of heat_transfer (models/pw/heat_transfer.hpp), particle-wall, additive.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

Entry<models::HeatTransfer> entry(Tag<models::HeatTransfer>, Family) {
    return {
        .info = {.law = "heat from a wall at a fixed temperature through the contact area: Q = f h pi R d (T_wall - "
                        "T)",
                 .parameters =
                     {
                         {"wall_temperature", "K", 293.15, "temperature of the wall (a heat bath)",
                          Constraint::Positive},
                         {"heat_transfer_coefficient", "W/(m^2 K)", 50,
                          "heat transfer coefficient h over the contact area", Constraint::NonNegative},
                         {"resistivity_factor", "", 0.2, "factor f on h", Constraint::NonNegative},
                     },
                 .uses_temperature = true,
                 .exchanges_heat = true,
                 .reference = "MUSEN ModelPWHeatTransfer"},
        .params =
            [](const PairInputs& in) {
                models::HeatTransfer::Params p;
                p.wall_temperature = builders::value(in, "wall_temperature");
                p.coefficient =
                    builders::value(in, "heat_transfer_coefficient") * builders::value(in, "resistivity_factor");
                return p;
            },
    };
}

}  // namespace kiesel::catalog
