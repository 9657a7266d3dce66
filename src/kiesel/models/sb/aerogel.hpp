#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The aerogel bond (MUSEN's ModelSBAerogel): the elastic bond (elastic.hpp)
// whose normal force, in terms of the strain eps = (L - L0) / L0 and
// K = E A, yields at the strains -eps_c (compression) and eps_t (tension)
// onto straight branches of slope s K (the softness ratios s_c, s_t < 1:
// negative softens, 0 is perfectly plastic):
//   F = K (eps - p)                               elastic, p = normal_plastic_strain
//   F = K (eps_t + s_t (eps - eps_t))             tension branch
//   F = K (-eps_c + s_c (eps + eps_c))            compression branch
// (F > 0 in tension). Unloading from a branch is elastic from the plastic
// strain reached, p = (eps - eps_t)(1 - s_t) or (eps + eps_c)(1 - s_c): the
// exact return onto a branch from the total strain alone (each branch moves
// with the plastic strain of its own sign; a p of the other sign yields at
// the plain limit K eps_t or -K eps_c until it has returned to zero).
// A softening branch that reaches F = 0 ends the bond's intact life; what it
// is then is BondState::model_state:
//    0  intact (as above);
//   -1  crushed (compression branch at zero force): p follows the smallest
//       strain reached and F = h_c K (eps - p) >= 0: no resistance to further
//       compression, tension with the hardness ratio h_c on pulling back;
//   +1  torn (tension branch at zero force): p follows the largest strain
//       reached and F = h_t K (eps - p) <= 0: no tension, compression with h_t
//       on pushing back.
// On entering either, p = eps (the force-free strain). A bond stretched past
// the break strain eps_b (eps > eps_b) breaks, in any state. Shear, torsion
// and bending are the elastic bond's and do not break it (as MUSEN).
//
// Where this differs from MUSEN, whose formulas look wrong:
//   - MUSEN keeps the flag in TangentialPlasticStrain.x, a vector's
//     component used as a scalar; Kiesel turns tangential_plastic with the
//     bond (bond_kinematics.hpp), which would scramble a flag kept there, so
//     it is the scalar model_state.
//   - MUSEN puts an intact bond on a branch whenever eps is beyond its yield
//     strain, F = branch(eps), p = (eps - eps_y)(1 - s): unloading there runs
//     back up the branch (no plastic unloading) and, back inside the elastic
//     range, F = K (eps - p) jumps away from the branch's force. Here the
//     branch is a yield limit and unloading is elastic.
//   - MUSEN compares F / K (the elastic strain) with BREAK_STRAIN_TENS, and
//     only while intact: with its defaults (s_t = 0, eps_t = 0.05 < 0.5) the
//     bond never breaks. Here the break strain is the total strain.
//   - On tearing or crushing MUSEN keeps the branch's p, past the force-free
//     strain, so the next step pushes (or pulls) by the overshoot.
struct AerogelBond {
    static constexpr const char* kName = "aerogel";

    struct Params {
        real youngs_modulus = 0;              // Pa, E of the bond material
        real shear_modulus = 0;               // Pa, G = E / (2 (1 + nu))
        real compression_yield_strain = 0.1;  // -, eps_c > 0 (MUSEN's PLASTIC_STRAIN_COMPR)
        real tension_yield_strain = 0.05;     // -, eps_t > 0 (PLASTIC_STRAIN_TENS)
        real compression_softness = -2;       // -, s_c < 1 (SOFTNESS_RATIO_COMPR)
        real tension_softness = 0;            // -, s_t < 1 (SOFTNESS_RATIO_TENS)
        real compression_hardness = 0.1;      // -, h_c >= 0, crushed bond in tension (HARDNESS_RATIO_COMPR)
        real tension_hardness = 0.1;          // -, h_t >= 0, torn bond in compression (HARDNESS_RATIO_TENS)
        real break_strain = 0.5;              // -, eps_b > 0 (BREAK_STRAIN_TENS)
    };

    using State = BondState;

    static constexpr real kIntact = 0, kCrushed = -1, kTorn = 1;

    // The normal force over K = E A (a strain) after this step's strain eps;
    // updates the plastic strain and the state flag.
    KIESEL_HDI static real normal_strain_force(const Params& q, real eps, State& s) {
        real& p = s.normal_plastic_strain;
        if (s.model_state == kCrushed) {
            if (eps < p) p = eps;
            return q.compression_hardness * (eps - p);
        }
        if (s.model_state == kTorn) {
            if (eps > p) p = eps;
            return q.tension_hardness * (eps - p);
        }
        const real x = eps - q.tension_yield_strain;
        const real y = eps + q.compression_yield_strain;
        const real p_t = x > 0 ? x * (1 - q.tension_softness) : x;
        const real p_c = y < 0 ? y * (1 - q.compression_softness) : y;
        if (p_t > p) {
            p = p_t;
            if (eps - p < 0) {
                s.model_state = kTorn;
                p = eps;
            }
        } else if (p_c < p) {
            p = p_c;
            if (eps - p > 0) {
                s.model_state = kCrushed;
                p = eps;
            }
        }
        return eps - p;
    }

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const BondGeometry& g = in.geometry;
        const BondKinematics& k = in.kinematics;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, k, s, in.dt);
        const real tension = p.youngs_modulus * g.area * normal_strain_force(p, l.strain, s);
        BondForce out;
        out.normal_force = tension;
        out.strain = l.strain;
        if (l.strain > p.break_strain) {
            s.broken = 1;
            out.broke = 1;
            return out;
        }
        out = bond_force_on_pair(k, s, -tension * k.axis + l.f_t);
        out.normal_force = tension;
        out.strain = l.strain;
        return out;
    }
};

}  // namespace kiesel::models
