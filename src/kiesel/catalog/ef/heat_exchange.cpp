// Catalogue entry of heat_exchange (models/ef/heat_exchange.hpp), an external field.
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

using builders::value;

Entry<models::HeatExchange, FieldInputs> entry(Tag<models::HeatExchange>) {
    return {
        .info = {.law = "convection and radiation to an environment: Q = h A (T_env - T) + eps sigma A (T_env^4 - "
                        "T^4), A = 4 pi R^2, T_env ramping linearly from T_start at t_start to T_end at t_end",
                 .parameters =
                     {
                         {"heat_transfer_coefficient", "W/(m^2 K)", 5, "convective heat transfer coefficient h",
                          Constraint::NonNegative},
                         {"emissivity", "", 0.8, "surface emissivity eps (0: convection only)", Constraint::Fraction},
                         {"temperature_start", "K", 293.15, "environment temperature until time_start",
                          Constraint::Positive},
                         {"temperature_end", "K", 293.15, "environment temperature from time_end on",
                          Constraint::Positive},
                         {"time_start", "s", 0, "start of the linear ramp", Constraint::NonNegative},
                         {"time_end", "s", 0, "end of the linear ramp (>= time_start; equal: a step)",
                          Constraint::NonNegative},
                     },
                 .uses_temperature = true,
                 .exchanges_heat = true,
                 .reference = "Incropera & DeWitt, Fundamentals of Heat and Mass Transfer; MUSEN ModelEFHeatTransfer "
                              "(which uses the cross-section pi R^2 and sigma in CGS units; corrected here)"},
        .params =
            [](const FieldInputs& in) {
                models::HeatExchange::Params h;
                h.h = value(in, "heat_transfer_coefficient");
                h.emissivity = value(in, "emissivity");
                h.t_start_env = value(in, "temperature_start");
                h.t_end_env = value(in, "temperature_end");
                h.time_start = value(in, "time_start");
                h.time_end = value(in, "time_end");
                if (h.time_end < h.time_start) throw std::invalid_argument("time_end must not be before time_start");
                return h;
            },
    };
}

}  // namespace kiesel::catalog
