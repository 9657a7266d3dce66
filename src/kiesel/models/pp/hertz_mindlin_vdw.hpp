#pragma once
#include <cmath>

#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/pp/hertz_mindlin.hpp"

namespace kiesel::models {

// Hertz-Mindlin contact plus van der Waals attraction between two spheres,
// in Derjaguin's approximation of Hamaker's sphere-sphere force
// (Hamaker 1937; Israelachvili, Intermolecular and Surface Forces, 13.3):
//   F_vdw = A R* / (6 h^2),  h = max(gap, h_min),  along -n (towards the partner)
// with the Hamaker constant A and a minimal distance h_min (of the order of
// an interatomic spacing) at which the force saturates: for gaps below it
// and inside contact. It acts wherever the driver calls the model, i.e. while
// the contact spheres overlap, so contact_radius sets its range. The
// mechanical part is hertz_mindlin's evaluate, unchanged: its Coulomb limit
// uses the mechanical normal force (which carries the load that pulls the
// surfaces together), not the net force.
// MUSEN's ModelPPHertzMindlinVdW uses A/(6(h + h_min)^2) R* outside h_min and
// A/(6 h_min^2) R* inside, which jumps by a factor 4 at h = h_min; this form
// is continuous. History: HertzMindlin's (xi); not `aux`.
struct HertzMindlinVdW {
    static constexpr const char* kName = "hertz_mindlin_vdw";

    struct Params {
        HertzMindlin::Params mechanical;
        real hamaker = 0;  // J, Hamaker constant A
        real h_min = 0;    // m, minimal distance (> 0)
    };

    using History = PairHistory;

    KIESEL_HDI static real vdw_force(const Params& p, real overlap, real r_eff) {  // N, attractive magnitude
        const real gap = -overlap;
        const real h = gap > p.h_min ? gap : p.h_min;
        return p.hamaker * r_eff / (6 * h * h);
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        ContactForce out = HertzMindlin::evaluate(p.mechanical, c, h, dt);
        const real f = vdw_force(p, c.overlap, c.r_eff);
        out.force -= f * c.normal;
        out.normal_force -= f;
        return out;
    }
};

}  // namespace kiesel::models
