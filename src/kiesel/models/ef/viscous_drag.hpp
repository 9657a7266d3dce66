#pragma once
// Drag of a resting medium (gas or liquid) on every particle:
//   F = 1/2 rho_f C_d(Re) pi R^2 |v| (-v),  Re = 2 R rho_f |v| / mu   (sphere_drag.hpp)
//   M = -8 pi mu R^3 w                                        (rotational Stokes drag, optional)
//   F_b = -rho_f V g,  V = 4/3 pi R^3                         (buoyancy, optional)
// with g the scene's gravity (the builder stores -rho_f g).
#include "kiesel/core/constants.hpp"
#include "kiesel/models/ef/sphere_drag.hpp"
#include "kiesel/models/field_state.hpp"

namespace kiesel::models {

struct ViscousDrag {
    static constexpr const char* kName = "viscous_drag";

    struct Params {
        real density = 0;          // kg/m^3, medium
        real viscosity = 0;        // Pa s, medium (dynamic)
        bool stokes_only = false;  // C_d = 24/Re at every Re
        bool rotational = true;    // rotational drag torque
        Vec3 buoyancy;             // N/m^3: -rho_f g when buoyancy is on (precomputed), else 0
    };

    KIESEL_HDI static FieldResult evaluate(const Params& p, const FieldState& s, real dt) {
        FieldResult r;
        r.force = drag::force(-s.velocity, s.radius, s.mass, p.density, p.viscosity, p.stokes_only, dt);
        if (p.rotational) r.torque = drag::torque(s.angular_velocity, s.radius, s.mass, p.viscosity, dt);
        const real volume = (4.0 / 3.0) * kPi * s.radius * s.radius * s.radius;
        r.force += p.buoyancy * volume;
        return r;
    }
};

}  // namespace kiesel::models
