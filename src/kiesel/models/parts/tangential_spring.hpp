#pragma once
#include <cstdint>

#include "kiesel/core/lanes.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::models {

// Which tangential law a contact model with a tangential spring follows
// (model parameter `tangential_law`).
//   Coulomb: Coulomb's law on the whole tangential force. The spring
//     -k_t xi and the dashpot c_t v_t are added first; where the sum exceeds
//     the cap mu_s L, the force is the cap along the sum and the spring is
//     shortened so that spring plus dashpot give the cap,
//     xi = (c_t v_t - F_t) / k_t, as LAMMPS' granular styles do, except
//     that the spring never turns against the slip: where the dashpot alone
//     exceeds the cap (the onset of a sliding impact, where the Tsuji
//     dashpot ~ d^(1/4) dwarfs the cap ~ d^(3/2)) it relaxes to zero. With
//     LAMMPS' rule the reversed spring, stiffening as d grows, pulls the
//     force below the cap while the contact still slides: the tangential
//     impulse of a sliding impact is 0.951 mu_s times the normal impulse at
//     e = 0.2 (0.987 at e = 0.5); this gives 0.993 (0.996), tending to 1 as
//     dt -> 0. Elsewhere both rules agree, and so do dense beds with LAMMPS
//     (bench B2). The load L is the model's non-tensile friction load
//     (friction_load below).
//   Musen: MUSEN's law, kept to reproduce its results. The cap applies to the
//     spring alone and the dashpot is added afterwards while sticking, so at
//     contact onset (short spring, fast v_t) the force exceeds mu_s |F_n|; and
//     the load is |F_n| with the damped normal force, which is tensile near
//     separation, so friction acts while the contact pulls. In an oblique
//     impact in gross sliding with e = 0.5, mu_s = 0.4 the tangential impulse
//     comes out 15 % above mu_s times the normal impulse (71 % at e = 0.2).
enum class TangentialLaw : std::uint8_t { Coulomb = 0, Musen = 1 };

// The load in the Coulomb cap mu_s L of a non-adhesive model: the elastic
// normal force (never tensile) under the Coulomb law, |F_n| with the damped
// force under MUSEN's. Why the elastic force: the normal dashpot force
// c(d) v_n = c(d) dd/dt integrates to zero over a contact that starts and
// ends at d = 0 (for any stiffness law c(d)), so the impulse of the elastic
// force is the whole normal impulse, and a contact in gross sliding gets the
// tangential impulse mu_s times the normal impulse exactly, at every e. The
// damped force clipped at zero would not: its impulse exceeds the normal
// impulse by the tensile part (10 % at e = 0.2 for Hertz with Tsuji damping).
// The Coulomb law's load, lane generic (core/lanes.hpp).
template <class R>
KIESEL_HDI R coulomb_friction_load(R elastic_normal_force) {
    return select(elastic_normal_force > 0, elastic_normal_force, R(0));
}
KIESEL_HDI real friction_load(TangentialLaw law, real elastic_normal_force, real normal_force) {
    if (law == TangentialLaw::Musen) return fabs(normal_force);
    return coulomb_friction_load(elastic_normal_force);
}

namespace detail {

struct SpringForce {
    Vec3 force;   // N
    Vec3 spring;  // m, the spring afterwards
};

// MUSEN's cap on the spring alone, the dashpot c_t v_t added while sticking
// (xi already advanced). Out of line, to keep the default law's contact
// models small enough to inline into the contact loops; its arguments and
// result go by value, so that the caller's locals need no address (and no
// stack copy) on the common path.
KIESEL_HD KIESEL_NOINLINE inline SpringForce musen_tangential_force(Vec3 xi, Vec3 v_t, real k_t, real f_t_max,
                                                                    real c_t) {
    Vec3 f_t = -k_t * xi;
    const real f_len2 = norm2(f_t);
    if (f_len2 > f_t_max * f_t_max) {
        f_t = f_t * (f_t_max / sqrt(f_len2));
        xi = k_t > 0 ? f_t * (-1.0 / k_t) : Vec3{};
    } else {
        f_t += c_t * v_t;
    }
    return {f_t, xi};
}

}  // namespace detail

// The spring's old xi turned into the current tangent plane (normal n), keeping its length. Lane
// generic (core/lanes.hpp): R, V are real, Vec3 or one contact per SIMD lane.
template <class R, class V>
KIESEL_HDI void turn_spring_into_plane(V& xi, const V& n) {
    const R len2 = norm2(xi);
    const auto turned = len2 > 0;
    if (any_lane(turned)) {
        const V in_plane = xi - dot(xi, n) * n;
        const R proj2 = norm2(in_plane);
        const auto scaled = turned && proj2 > 0;
        xi = select(scaled, in_plane * sqrt(len2 / proj2), select(turned, in_plane, xi));
    }
}

// Coulomb's law on the whole tangential force (TangentialLaw::Coulomb): spring -k_t xi (xi already
// advanced) plus dashpot c_t v_t (c_t <= 0, N s/m), capped at f_t_max. Lane generic.
template <class R, class V>
KIESEL_HDI V coulomb_tangential_force(V& xi, const V& v_t, R k_t, R f_t_max, R c_t) {
    const V f_d = c_t * v_t;
    V f_t = f_d - k_t * xi;
    const R f_len2 = norm2(f_t);
    const auto slips = f_len2 > f_t_max * f_t_max;
    if (any_lane(slips)) {
        const V capped = f_t * (f_t_max / sqrt(f_len2));
        // Spring + dashpot give the cap; where the dashpot alone exceeds it,
        // that would turn the spring against the slip: it relaxes instead.
        V relaxed = select(k_t > 0, (f_d - capped) * (1.0 / k_t), V{});
        relaxed = select(dot(relaxed, capped) > 0, V{}, relaxed);
        f_t = select(slips, capped, f_t);
        xi = select(slips, relaxed, xi);
    }
    return f_t;
}

// The tangential spring of the contact models that keep a displacement xi
// (hertz_mindlin, jkr, popov_jkr, linear_spring_dashpot), written once:
// the old xi is rotated into the current tangent plane keeping its length,
// this step's tangential motion v_t dt is added, and the force is spring
// -k_t xi plus dashpot damping() v_t (damping() <= 0, in N s/m), capped at
// f_t_max by `law` (above).
template <class Damping>
KIESEL_HDI Vec3 tangential_spring_force(Vec3& xi, const Vec3& n, const Vec3& v_t, real k_t, real f_t_max, real dt,
                                        Damping damping, TangentialLaw law) {
    turn_spring_into_plane<real>(xi, n);
    xi += v_t * dt;
    if (law == TangentialLaw::Musen) {
        const detail::SpringForce r = detail::musen_tangential_force(xi, v_t, k_t, f_t_max, damping());
        xi = r.spring;
        return r.force;
    }
    return coulomb_tangential_force<real>(xi, v_t, k_t, f_t_max, damping());
}

}  // namespace kiesel::models
