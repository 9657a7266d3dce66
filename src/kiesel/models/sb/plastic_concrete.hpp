#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The plastic concrete bond (MUSEN's ModelSBPlasticConcrete): the elastic
// bond (elastic.hpp) whose normal stress yields in tension at sigma_t and in
// compression at sigma_c, softening in tension and hardening in compression
// linearly in the plastic strain p (BondState::normal_plastic_strain):
//   sigma = E (eps - p),  eps = (L - L0) / L0,
//   tension limit      sigma_t - alpha E max(p, 0)   (softening, alpha in [0, 1]),
//   compression limit -sigma_c + beta  E min(p, 0)   (hardening, beta >= 0).
// Unloading is elastic (slope E) from the plastic strain reached. The exact
// return onto a limit gives p as a function of the total strain alone:
//   tension:     x = eps - sigma_t / E > 0:  p = x / (1 - alpha)
//                x <= 0 (p < 0, limit sigma_t):  p = x
//   compression: y = eps + sigma_c / E < 0:  p = y / (1 + beta)
//                y >= 0 (p > 0, limit -sigma_c): p = y
// so that on the tension branch sigma = (sigma_t - alpha E eps) / (1 - alpha),
// which reaches zero at the fracture strain eps_f = sigma_t / (alpha E): there
// the bond breaks (`fracture`, MUSEN's CONSIDER_BREAKAGE), or without
// fracture it carries no tension beyond (p = eps). alpha = 1 is brittle:
// it breaks at sigma_t. The tangential force yields, if `shear_yield` > 0,
// perfectly plastically at |tau| = tau_y with its plastic part
// (BondState::tangential_plastic): F_t = -(G A / L0) (xi - xi_p). Moments are
// elastic; no stress criterion (as MUSEN).
//
// Where this differs from MUSEN, whose formulas look wrong:
//   - MUSEN's return adds (sigma - limit)(1 + alpha) / E in tension and
//     (sigma - limit)(1 - beta) / E in compression, first-order guesses at
//     the exact 1 / (1 - alpha) and 1 / (1 + beta): the stress ends off its
//     limit and creeps onto it over later steps. Here the return is exact.
//   - MUSEN moves both limits with the one signed plastic strain: a
//     compressive p raises the tensile limit without bound, and a tensile p
//     lowers the compressive limit until, near fracture, it turns positive
//     (compressive yield at a tensile stress). Here each limit moves only with
//     the plastic strain of its own sign.
//   - MUSEN's shear stress is (xi - xi_p) G, without the 1 / L0 (not a
//     stress: N/m), and its tangential plastic part never grows (only turns).
//     Here tau = G (xi - xi_p) / L0 and xi_p takes the tangential yield.
//   - MUSEN hard-codes sigma_t = 0.7 sigma_c, alpha = 0.3, beta = 0.5: here they
//     are parameters with those defaults (catalog/sb/plastic_concrete.cpp).
struct PlasticConcreteBond {
    static constexpr const char* kName = "plastic_concrete";

    struct Params {
        real youngs_modulus = 0;     // Pa, E of the bond material
        real shear_modulus = 0;      // Pa, G = E / (2 (1 + nu))
        real compressive_yield = 0;  // Pa, sigma_c > 0 (MUSEN: the bond's YieldStrength)
        real tensile_yield = 0;      // Pa, sigma_t > 0 (MUSEN: 0.7 YieldStrength)
        real softening = 0.3;        // -, alpha in [0, 1]: tension limit falls by alpha E per unit plastic strain
        real hardening = 0.5;        // -, beta >= 0: compression limit grows by beta E per unit plastic strain
        real shear_yield = 0;        // Pa, tau_y; 0: no tangential yield (MUSEN)
        bool fracture = true;        // break when the tensile softening reaches zero stress
    };

    using State = BondState;

    // The plastic strain after this step's total strain eps, from p (the
    // return above); `fractured` when the tension branch has softened to zero.
    KIESEL_HDI static real plastic_strain(const Params& q, real eps, real p, bool& fractured) {
        fractured = false;
        const real x = eps - q.tensile_yield / q.youngs_modulus;
        const real y = eps + q.compressive_yield / q.youngs_modulus;
        real p_t = x;
        if (x > 0) {
            // x / (1 - alpha) >= eps is the softened branch at or past zero
            // stress (also alpha = 1, without dividing by zero).
            if (x >= (1 - q.softening) * eps) {
                p_t = eps;
                fractured = x > (1 - q.softening) * eps;
            } else {
                p_t = x / (1 - q.softening);
            }
        }
        if (p_t > p) return p_t;
        fractured = false;
        const real p_c = y < 0 ? y / (1 + q.hardening) : y;
        return p_c < p ? p_c : p;
    }

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const BondKinematics& k = in.kinematics;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, k, s, in.dt);
        bool fractured = false;
        s.normal_plastic_strain = plastic_strain(p, l.strain, s.normal_plastic_strain, fractured);
        const real tension = p.youngs_modulus * g.area * (l.strain - s.normal_plastic_strain);
        BondForce out;
        out.normal_force = tension;
        out.strain = l.strain;
        if (fractured && p.fracture) {
            s.broken = 1;
            out.broke = 1;
            return out;
        }
        // Tangential yield on the elastic part xi - xi_p, |tau| = G |xi - xi_p| / L0.
        Vec3 xi_e = s.tangential_displacement - s.tangential_plastic;
        if (p.shear_yield > 0) {
            const real limit = p.shear_yield * g.initial_length / p.shear_modulus;  // m, largest |xi - xi_p|
            const real size = norm(xi_e);
            if (size > limit) {
                xi_e = xi_e * (limit / size);
                s.tangential_plastic = s.tangential_displacement - xi_e;
            }
        }
        const Vec3 f_t = (-p.shear_modulus * g.area / g.initial_length) * xi_e;
        out = bond_force_on_pair(k, s, -tension * k.axis + f_t);
        out.normal_force = tension;
        out.strain = l.strain;
        return out;
    }
};

}  // namespace kiesel::models
