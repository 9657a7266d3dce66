#pragma once
#include <cmath>

#include "kiesel/core/vec3.hpp"
#include "kiesel/models/sb/bond_state.hpp"

namespace kiesel::models {

// The motion of a solid bond during one step, shared by every bond law.
// i and j are the bond's two particles (MUSEN's left and right); the bond
// acts at its middle, half-way between the centres.
struct BondKinematics {
    Vec3 axis;                 // -, unit vector from j's centre to i's (the current bond axis n)
    real length = 0;           // m, current centre distance L
    Vec3 half;                 // m, (x_i - x_j) / 2: from the bond's middle to i's centre, from j's to the middle
    Vec3 normal_velocity;      // m/s, (v_rel . n) n, v_rel: velocity of i's bond end minus j's at the middle
    Vec3 tangential_velocity;  // m/s, v_rel - (v_rel . n) n
    Vec3 torsion_rate;         // rad/s, ((w_i - w_j) . n) n
    Vec3 bending_rate;         // rad/s, (w_i - w_j) - ((w_i - w_j) . n) n
    real spin_angle = 0;       // rad, ((w_i + w_j) / 2 . n) dt: the turn of the bond about its own axis in the step
};

// From the centre separation x_i - x_j (the minimum image under periodic
// boundaries: the engine's business), the particles' velocities v and
// angular velocities w, and the step dt. The velocity of i's material point
// at the bond's middle is v_i + w_i x (-half), j's is v_j + w_j x half, so
//   v_rel = v_i - v_j - (w_i + w_j) x half,
// which vanishes for any rigid motion of the pair (w_i = w_j = w,
// v_i - v_j = w x (x_i - x_j)).
KIESEL_HDI BondKinematics bond_kinematics(const Vec3& separation, const Vec3& v_i, const Vec3& v_j, const Vec3& w_i,
                                          const Vec3& w_j, real dt) {
    BondKinematics k;
    k.length = norm(separation);
    k.axis = separation / k.length;
    k.half = separation * real(0.5);
    const Vec3 w_sum = w_i + w_j;
    const Vec3 v_rel = v_i - v_j - cross(w_sum, k.half);
    k.normal_velocity = dot(v_rel, k.axis) * k.axis;
    k.tangential_velocity = v_rel - k.normal_velocity;
    const Vec3 w_rel = w_i - w_j;
    k.torsion_rate = dot(w_rel, k.axis) * k.axis;
    k.bending_rate = w_rel - k.torsion_rate;
    k.spin_angle = real(0.5) * dot(w_sum, k.axis) * dt;
    return k;
}

// The rotation a bond makes in one step, applied to a vector that turns
// with it: first the smallest rotation that takes the old axis a onto the
// new axis b (about a x b, by the angle between them), then the spin about
// b by `spin`; the same two stages as Potyondy & Cundall (2004) and MUSEN.
// Both are exact rotations (Rodrigues), so a stored vector keeps its length
// and the frame of the bond: a vector normal to a ends normal to b.
//   tilt: R v = (a.b) v + c x v + c (c.v) / (1 + a.b),  c = a x b
//   spin: R v = cos(phi) v + sin(phi) b x v + (1 - cos(phi)) (b.v) b
// How this differs from MUSEN (ModelSBElastic and every mechanical bond model
// after it), which multiplies the stored vectors by the linearised matrix
// (I + [t]x)(I - [Phi]x), t = PrevBond x currentBond, Phi = spin b:
//   - t is the cross product of the unnormalised centre vectors, so its size
//     is L_old L sin(theta), not sin(theta): a bond 1 mm long turns its
//     stored vectors by a millionth of its own turn (they stay fixed in space
//     and the shear force loses its direction as the bond turns), one 1 m
//     long by the right angle; the tilt must use unit vectors;
//   - the spin enters with the wrong sign: a pair spinning rigidly about its
//     axis by +phi turns MUSEN's stored vectors by -phi, so a rigid spin of
//     a loaded bond changes its force;
//   - a first-order matrix is no rotation: each step lengthens the stored
//     vectors by a factor 1 + O(theta^2).
// Here the tilt uses the unit axes, the spin turns with the bond, and the
// rotation is exact.
// The rotation of one step, worked out once per bond and applied to each
// stored vector (the axis product, the cosine and sine of the spin: libm's
// sin and cos were a quarter of a bond pass when computed per vector).
struct BondTurn {
    Vec3 new_axis;
    Vec3 c;               // a x b
    real c_ab = 1;        // a . b
    bool tilt = false;    // the axis turned (and not reversed)
    bool spin = false;    // the bond spun about its axis
    real cs = 1, sn = 0;  // cos and sin of the spin
};

KIESEL_HDI BondTurn bond_turn(const Vec3& old_axis, const Vec3& new_axis, real spin) {
    BondTurn t;
    t.new_axis = new_axis;
    t.c_ab = dot(old_axis, new_axis);
    // 1 + a.b = 0 would be a bond reversed within one step, which no stable
    // step produces; the tilt is then skipped rather than divided by zero.
    t.tilt = t.c_ab > real(-1) + real(1e-12);
    if (t.tilt) t.c = cross(old_axis, new_axis);
    t.spin = spin != 0;
    if (t.spin) {
        t.cs = cos(spin);
        t.sn = sin(spin);
    }
    return t;
}

KIESEL_HDI Vec3 turn(const BondTurn& t, const Vec3& v) {
    Vec3 r = v;
    if (t.tilt) r = t.c_ab * r + cross(t.c, r) + (dot(t.c, r) / (1 + t.c_ab)) * t.c;
    if (t.spin) r = t.cs * r + t.sn * cross(t.new_axis, r) + ((1 - t.cs) * dot(t.new_axis, r)) * t.new_axis;
    return r;
}

KIESEL_HDI Vec3 rotate_with_bond(const Vec3& v, const Vec3& old_axis, const Vec3& new_axis, real spin) {
    return turn(bond_turn(old_axis, new_axis, spin), v);
}

// Brings a bond's stored vectors from the axis of its last evaluation onto
// the current one (rotate_with_bond) and records the new axis. The vectors
// are then projected onto their planes again (tangential displacement, its
// plastic part and bending moment normal to the axis, torsion along it); after an exact
// rotation that removes only round-off, so that it cannot build up over
// millions of steps. A state whose axis was never set (zero) takes the
// current axis without turning.
KIESEL_HDI void rotate_bond_state(BondState& s, const BondKinematics& k) {
    const Vec3& n = k.axis;
    if (norm2(s.axis) > 0) {
        const BondTurn t = bond_turn(s.axis, n, k.spin_angle);
        s.tangential_displacement = turn(t, s.tangential_displacement);
        s.torsion_moment = turn(t, s.torsion_moment);
        s.bending_moment = turn(t, s.bending_moment);
        // Only the plastic models set it: the others skip the rotation of a zero.
        if (norm2(s.tangential_plastic) > 0) s.tangential_plastic = turn(t, s.tangential_plastic);
    }
    s.tangential_displacement -= dot(s.tangential_displacement, n) * n;
    s.tangential_plastic -= dot(s.tangential_plastic, n) * n;
    s.bending_moment -= dot(s.bending_moment, n) * n;
    s.torsion_moment = dot(s.torsion_moment, n) * n;
    s.axis = n;
}

}  // namespace kiesel::models
