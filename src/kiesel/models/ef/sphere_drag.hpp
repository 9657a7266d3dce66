#pragma once
// Fluid drag on a sphere, shared by the fields that move particles through a
// liquid or gas (viscous_drag, centrifugal_casting): one drag law, one place.
//
//   F = 1/2 rho_f C_d(Re) pi R^2 |u| u,  u = u_fluid - v,  Re = 2 R rho_f |u| / mu
//   C_d = 24/Re max(1 + 0.15 Re^0.687, 0.44 Re/24)
//
// i.e. Schiller-Naumann (1933), which tends to Stokes' 24/Re as Re -> 0,
// joined continuously to Newton's constant 0.44 (where the two meet, at
// Re ~ 990, instead of the usual jump at Re = 1000). Written as
// F = 6 pi mu R f(Re) u with f = C_d Re / 24, which has no 1/Re at rest.
//
// Explicit stability: the velocity update v += dt F/m with F = -k v is
// stable only for k dt/m < 2 and free of overshoot for k dt/m < 1. The
// coefficient k is therefore capped at m/dt, the value that removes the
// relative velocity in one step: the law is exact while dt <= m/k and stays
// bounded beyond (where the relaxation time is not resolved and the run is
// not accurate; docs/models.md says to keep dt << m/k).
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::models::drag {

// Dimensionless correction f = C_d Re / 24 (1 in the Stokes limit).
KIESEL_HDI real correction(real reynolds) {
    const real schiller_naumann = 1 + 0.15 * pow(reynolds, 0.687);
    const real newton = 0.44 * reynolds / 24;
    return schiller_naumann > newton ? schiller_naumann : newton;
}

// Translational drag on a sphere of radius `radius` and mass `mass` moving
// with relative velocity u = u_fluid - v through a fluid of density `rho`
// and dynamic viscosity `mu`; `stokes_only` keeps f = 1 at every Re.
KIESEL_HDI Vec3 force(const Vec3& u, real radius, real mass, real rho, real mu, bool stokes_only, real dt) {
    real k = 6 * kPi * mu * radius;  // N s/m, Stokes
    if (!stokes_only) k *= correction(2 * radius * rho * norm(u) / mu);
    const real k_max = mass / dt;
    return u * (k < k_max ? k : k_max);
}

// Rotational (Stokes) drag torque -8 pi mu R^3 (w - w_fluid) for a relative
// angular velocity w_rel = w - w_fluid, capped like the force with the
// moment of inertia of a solid sphere (as the engines use), 2/5 m R^2.
KIESEL_HDI Vec3 torque(const Vec3& w_rel, real radius, real mass, real mu, real dt) {
    const real k = 8 * kPi * mu * radius * radius * radius;
    const real k_max = 0.4 * mass * radius * radius / dt;
    return w_rel * -(k < k_max ? k : k_max);
}

}  // namespace kiesel::models::drag
