#pragma once
#include <cstdint>
#include <type_traits>

#include "kiesel/core/real.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel {

// What a solid bond remembers from one step to the next: the incremental
// parts of its load, the axis they were last rotated to, the plastic parts
// of the models that have them, and whether it has broken. Plain data: it
// lives in the engines' bond arrays and in the results file, and --resume
// restores it bit for bit. In core because the results file (io) stores it;
// the laws that change it are in models/sb.
//
// MUSEN's elastic bond keeps the same four vectors (TangentialOverlap,
// NormalMoment, TangentialMoment, PrevBond) and an activity flag. Two
// conventions differ from it, both to match Kiesel's contact springs
// (models/parts/tangential_spring.hpp):
//   - the tangential displacement is i's end relative to j's,
//     xi = sum v_t dt, and the force on i is -k_t xi (MUSEN stores -xi and
//     writes +k xi);
//   - `axis` is the unit vector (MUSEN keeps the unnormalised centre vector,
//     see models/sb/bond_kinematics.hpp for why that matters).
// Every vector is expressed in the global frame and kept in the frame of the
// current axis: tangential_displacement, tangential_plastic and
// bending_moment normal to it, torsion_moment along it.
struct BondState {
    Vec3 tangential_displacement;    // m, xi: accumulated tangential motion of i's bond end relative to j's
    Vec3 torsion_moment;             // N m, on particle i, along the axis (MUSEN: NormalMoment)
    Vec3 bending_moment;             // N m, on particle i, normal to the axis (MUSEN: TangentialMoment)
    Vec3 axis;                       // -, unit vector from j to i at the last evaluation; set at creation
    Vec3 tangential_plastic;         // m, plastic part of xi (models with tangential plasticity; else 0)
    real normal_plastic_strain = 0;  // -, plastic part of the strain (plastic models; else 0)
    real model_state = 0;            // the model's own scalar (docs/models.md says what; else 0)
    std::uint8_t broken = 0;         // 1 once the bond has broken; a broken bond acts no more
};

static_assert(std::is_trivially_copyable_v<BondState>);
static_assert(std::is_standard_layout_v<BondState>);

}  // namespace kiesel
