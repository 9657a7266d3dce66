// Catalogue entry of centrifugal_casting (models/ef/centrifugal_casting.hpp), an external field.
#include <cmath>
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"
#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {

using builders::flag;
using builders::switch_parameter;
using builders::value;

Entry<models::CentrifugalCasting, FieldInputs> entry(Tag<models::CentrifugalCasting>) {
    return {
        .info =
            {.law = std::string("particle in a liquid rotating rigidly about an axis: pressure-gradient (buoyant "
                                "centripetal) force plus drag towards the liquid's velocity Omega x r (lab "
                                "frame), or centrifugal, Coriolis and drag (rotating frame)") +
                    builders::kStabilityNote,
             .parameters =
                 {
                     {"axis_point_x", "m", 0, "a point on the rotation axis", Constraint::Any},
                     {"axis_point_y", "m", 0, "a point on the rotation axis", Constraint::Any},
                     {"axis_point_z", "m", 0, "a point on the rotation axis", Constraint::Any},
                     {"axis_x", "", 0, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
                     {"axis_y", "", 1, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
                     {"axis_z", "", 0, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
                     {"angular_velocity", "rad/s", 1, "angular velocity of the liquid about the axis", Constraint::Any},
                     {"liquid_density", "kg/m^3", 1000, "density of the liquid", Constraint::NonNegative},
                     {"liquid_viscosity", "Pa s", 1.8e-3, "dynamic viscosity of the liquid", Constraint::Positive},
                     switch_parameter("stokes_only", 0, "1: C_d = 24/Re at every Re (linear drag, as MUSEN)"),
                     switch_parameter("rotational_drag", 1, "1: Stokes rotational drag towards the liquid's rotation"),
                     switch_parameter("rotating_frame", 0,
                                      "0: the simulation frame is the lab (walls rotate); 1: it rotates with the "
                                      "liquid"),
                 },
             .reference = "Stokes 1851; MUSEN ModelEFCentrifugalCasting (its lab-frame force counts the "
                          "centrifugal term twice; corrected here)",
             .time_step_limit =
                 [](const FieldInputs& in, real r, real mass) {
                     return builders::stokes_relaxation_time(value(in, "liquid_viscosity"), flag(in, "rotational_drag"),
                                                             r, mass);
                 }},
        .params =
            [](const FieldInputs& in) {
                models::CentrifugalCasting::Params c;
                c.axis_point = {value(in, "axis_point_x"), value(in, "axis_point_y"), value(in, "axis_point_z")};
                const Vec3 axis{value(in, "axis_x"), value(in, "axis_y"), value(in, "axis_z")};
                const real len = norm(axis);
                if (!(len > 0) || !std::isfinite(len))
                    throw std::invalid_argument("the axis direction (axis_x, axis_y, axis_z) must be a nonzero vector");
                c.axis = axis / len;
                c.omega = value(in, "angular_velocity");
                c.density = value(in, "liquid_density");
                c.viscosity = value(in, "liquid_viscosity");
                c.stokes_only = flag(in, "stokes_only");
                c.rotational = flag(in, "rotational_drag");
                c.rotating_frame = flag(in, "rotating_frame");
                return c;
            },
    };
}

}  // namespace kiesel::catalog
