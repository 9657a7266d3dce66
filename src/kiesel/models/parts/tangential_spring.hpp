#pragma once
#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// The tangential spring of the contact models that keep a displacement xi
// (hertz_mindlin, jkr, popov_jkr, linear_spring_dashpot), written once:
// the old xi is rotated into the current tangent plane keeping its length,
// this step's tangential motion v_t dt is added, and the spring force
// -k_t xi is capped at f_t_max (Coulomb). While sticking, the viscous term
// damping() * v_t is added; damping() is called only then (it costs a sqrt).
// In gross sliding the spring is shortened to match the capped force.
template <class Damping>
KIESEL_HDI Vec3 tangential_spring_force(Vec3& xi, const Vec3& n, const Vec3& v_t, real k_t, real f_t_max, real dt,
                                        Damping damping) {
    const real len2 = norm2(xi);
    if (len2 > 0) {
        xi = xi - dot(xi, n) * n;
        const real proj2 = norm2(xi);
        if (proj2 > 0) xi = xi * sqrt(len2 / proj2);
    }
    xi += v_t * dt;
    Vec3 f_t = -k_t * xi;
    const real f_len2 = norm2(f_t);
    if (f_len2 > f_t_max * f_t_max) {
        f_t = f_t * (f_t_max / sqrt(f_len2));
        xi = k_t > 0 ? f_t * (-1.0 / k_t) : Vec3{};
    } else {
        f_t += damping() * v_t;
    }
    return f_t;
}

}  // namespace kiesel::models
