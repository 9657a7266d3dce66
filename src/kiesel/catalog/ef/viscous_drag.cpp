// Catalogue entry of viscous_drag (models/ef/viscous_drag.hpp), an external field.
#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

using builders::flag;
using builders::switch_parameter;
using builders::value;

Entry<models::ViscousDrag, FieldInputs> entry(Tag<models::ViscousDrag>) {
    return {
        .info = {.law = std::string("drag of a resting medium F = -1/2 rho_f C_d(Re) pi R^2 |v| v, C_d "
                                    "Schiller-Naumann/Newton; optional Stokes rotational drag -8 pi mu R^3 w and "
                                    "buoyancy -rho_f V g") +
                        builders::kStabilityNote,
                 .parameters =
                     {
                         {"medium_density", "kg/m^3", 1.204, "density of the medium (default: air at 20 C)",
                          Constraint::NonNegative},
                         {"medium_viscosity", "Pa s", 1.81e-5, "dynamic viscosity of the medium (default: air at 20 C)",
                          Constraint::Positive},
                         switch_parameter("stokes_only", 0, "1: C_d = 24/Re at every Re (linear drag)"),
                         switch_parameter("rotational_drag", 1, "1: Stokes rotational drag torque"),
                         switch_parameter("include_buoyancy", 1, "1: buoyancy -rho_f V g with the scene's gravity g"),
                     },
                 .reference = "Schiller & Naumann 1933; Clift, Grace & Weber 1978; MUSEN ModelEFViscousField",
                 .time_step_limit =
                     [](const FieldInputs& in, real r, real mass) {
                         return builders::stokes_relaxation_time(value(in, "medium_viscosity"),
                                                                 flag(in, "rotational_drag"), r, mass);
                     }},
        .params =
            [](const FieldInputs& in) {
                models::ViscousDrag::Params d;
                d.density = value(in, "medium_density");
                d.viscosity = value(in, "medium_viscosity");
                d.stokes_only = flag(in, "stokes_only");
                d.rotational = flag(in, "rotational_drag");
                d.buoyancy = flag(in, "include_buoyancy") ? in.gravity * -d.density : Vec3{};
                return d;
            },
    };
}

}  // namespace kiesel::catalog
