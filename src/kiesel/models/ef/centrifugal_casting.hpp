#pragma once
// A particle in a liquid that rotates as a rigid body with angular velocity
// Omega = omega e about the axis through point a (centrifugal casting).
// With r_perp the particle's distance vector from the axis, V = 4/3 pi R^3:
//
// Lab frame (the mould and the walls rotate in the simulation; default):
//   F = -rho_f V omega^2 r_perp              the liquid's pressure gradient (the
//                                            centripetal force of the displaced liquid)
//     + drag(Omega x r_perp - v)             towards the liquid's velocity (sphere_drag.hpp),
//                                            both at t - dt/2 (r_perp - v dt/2)
//   M = -8 pi mu R^3 (w - Omega)             rotational drag (optional)
// The particle's own inertia supplies the rest: a co-rotating particle
// needs -m omega^2 r_perp, gets only -rho_f V omega^2 r_perp from the
// liquid, and drifts outwards at the Stokes velocity
// v_r = (rho_p - rho_f) V omega^2 r / (6 pi mu R).
//
// Rotating frame (the mould is at rest; the liquid is at rest too):
//   F = (m - rho_f V) omega^2 r_perp         centrifugal force less its buoyancy
//     - 2 m Omega x v                        Coriolis force
//     + drag(-v)
//   M = -8 pi mu R^3 w - I Omega x w         (I = 2/5 m R^2, Euler's fictitious torque)
// Both frames give the same motion; the rotating one needs gravity parallel
// to the axis or negligible, since the scene's gravity does not rotate.
//
// MUSEN's ModelEFCentrifugalCasting adds the full (m - rho_f V) omega^2 r
// outwards and drags towards Omega x r in the same (lab) frame, which
// counts the particle's centrifugal force twice: its drift comes out
// (2 rho_p - rho_f)/(rho_p - rho_f) times too fast. See docs/models.md.
#include "kiesel/core/constants.hpp"
#include "kiesel/models/ef/sphere_drag.hpp"
#include "kiesel/models/field_state.hpp"

namespace kiesel::models {

struct CentrifugalCasting {
    static constexpr const char* kName = "centrifugal_casting";

    struct Params {
        Vec3 axis_point;           // m
        Vec3 axis{0, 1, 0};        // unit vector
        real omega = 0;            // rad/s, about `axis` (right-handed)
        real density = 0;          // kg/m^3, liquid
        real viscosity = 0;        // Pa s, liquid (dynamic)
        bool stokes_only = false;  // C_d = 24/Re at every Re
        bool rotational = true;    // rotational drag torque
        bool rotating_frame = false;
    };

    KIESEL_HDI static FieldResult evaluate(const Params& p, const FieldState& s, real dt) {
        const Vec3 r = s.position - p.axis_point;
        const Vec3 r_perp = r - dot(r, p.axis) * p.axis;
        const Vec3 omega = p.axis * p.omega;
        const real w2 = p.omega * p.omega;
        const real displaced = p.density * (4.0 / 3.0) * kPi * s.radius * s.radius * s.radius;  // kg
        FieldResult out;
        if (!p.rotating_frame) {
            // The liquid's velocity where the particle was at t - dt/2, the time
            // of the leap-frog velocity: comparing v(t - dt/2) with the liquid at
            // x(t) would see a spurious outward relative velocity omega^2 r dt/2
            // (the particle's centripetal acceleration over half a step), which
            // slows the drift by omega^2 dt / (2 k_drift) (0.6 % in the test).
            const Vec3 u = cross(omega, r_perp - s.velocity * (0.5 * dt)) - s.velocity;
            out.force = r_perp * (-displaced * w2) +
                        drag::force(u, s.radius, s.mass, p.density, p.viscosity, p.stokes_only, dt);
            if (p.rotational) out.torque = drag::torque(s.angular_velocity - omega, s.radius, s.mass, p.viscosity, dt);
        } else {
            out.force = r_perp * ((s.mass - displaced) * w2) - cross(omega, s.velocity) * (2 * s.mass) +
                        drag::force(-s.velocity, s.radius, s.mass, p.density, p.viscosity, p.stokes_only, dt);
            const real inertia = 0.4 * s.mass * s.radius * s.radius;
            out.torque = cross(omega, s.angular_velocity) * -inertia;
            if (p.rotational) out.torque += drag::torque(s.angular_velocity, s.radius, s.mass, p.viscosity, dt);
        }
        return out;
    }
};

}  // namespace kiesel::models
