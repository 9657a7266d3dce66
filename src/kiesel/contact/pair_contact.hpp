#pragma once
#include "kiesel/core/lanes.hpp"
#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/pp/heat_conduction.hpp"

namespace kiesel::contact {

// Force and torques of one particle-particle contact (i, j), shared by the
// CPU loop and the CUDA kernel. n points from j to i; each contact arm runs
// from a centre to the middle of the overlap (or of the gap). Returns false
// (and leaves the history alone: the driver resets it when a pair leaves
// range) when the contact spheres (radius sum `range`) do not overlap.
struct PairContactResult {
    Vec3 force_i;   // N, on i (j gets -force_i)
    Vec3 torque_i;  // N m
    Vec3 torque_j;  // N m
    real overlap;   // m, of the physical spheres (< 0: apart)
    real heat;      // W, into i (out of j)
};

// The two particles of a pair, as the driver loaded them.
struct PairBodies {
    Vec3 xi, xj, vi, vj, wi, wj;  // m, m/s, rad/s
    real ri, rj;                  // m, physical radii
    real mi, mj;                  // kg
    real ti, tj;                  // K (0 without temperatures)
};

// Whether a pair at squared centre distance dist2 is outside contact range
// (the contact spheres' radius sum `range`) or coincident: no contact then.
KIESEL_HDI bool out_of_contact_range(real dist2, real range) { return dist2 >= range * range || dist2 == 0; }

// Whether a pair counts as a contact, as the pair passes count it: in contact
// range and overlapping as physical spheres (radii ri, rj), the test of
// evaluate_pair and its overlap, without evaluating a model; for the counts of
// a state that no step has evaluated yet.
KIESEL_HDI bool counts_as_contact(const Vec3& xi, const Vec3& xj, real ri, real rj, real range) {
    const real dist2 = norm2(xi - xj);
    return !out_of_contact_range(dist2, range) && ri + rj - sqrt(dist2) > 0;
}

// The pair law's parameters for a contact whose particles' thermal conductivities, at their
// temperatures, are ki and kj (W/(m K)): a copy with heat_conduction's conductance taken from them
// (models/pp/heat_conduction.hpp). For runs whose conductivities follow temperature laws only
// (sim::LawTables::thermal); their engines call evaluate_pair with it, as another instantiation
// (kCopy + 2), so that the other runs' loops keep their code.
template <class Params>
KIESEL_HDI Params with_conductivities(const Params& p, real ki, real kj) {
    Params out = p;
    out.heat_conduction = models::HeatConduction::at_conductivities(p.heat_conduction, ki, kj);
    return out;
}

// The kinematics of a pair in range (d = x_i - x_j, dist2 = |d|^2 > 0): normal, overlap of the
// physical spheres, contact arms, contact-point relative velocity, effective radius and mass.
// Lane generic (core/lanes.hpp), shared by evaluate_pair and the CPU engine's SIMD pair pass.
template <class R, class V>
struct PairGeometry {
    V normal;
    R overlap, arm_i, arm_j;
    V rel_velocity;
    R r_eff, m_eff;
};
template <class R, class V>
KIESEL_HDI PairGeometry<R, V> pair_geometry(const V& d, R dist2, R ri, R rj, const V& vi, const V& vj, const V& wi,
                                            const V& wj, R mi, R mj) {
    const R sum_r = ri + rj;
    const R dist = sqrt(dist2);
    PairGeometry<R, V> g;
    g.normal = d * (1 / dist);
    g.overlap = sum_r - dist;
    g.arm_i = ri - 0.5 * g.overlap;
    g.arm_j = rj - 0.5 * g.overlap;
    g.rel_velocity = vi - vj - cross(g.arm_i * wi + g.arm_j * wj, g.normal);
    g.r_eff = ri * rj / sum_r;
    g.m_eff = mi * mj / (mi + mj);
    return g;
}

// The torques of a pair's force (on i) and rolling torque about both centres. Lane generic.
template <class V>
struct PairTorques {
    V i, j;  // N m
};
template <class V, class R>
KIESEL_HDI PairTorques<V> pair_torques(const V& normal, const V& force, const V& rolling_torque, R arm_i, R arm_j) {
    const V nxf = cross(normal, force);
    return {rolling_torque - arm_i * nxf, -rolling_torque - arm_j * nxf};
}

// kCopy: another instantiation of the same code, for a second caller with the same law (the CPU
// engine's periodic pair pass): GCC inlines a function called once whatever its size, and a
// second caller of one instantiation made it call the law of the plain pass out of line (+15 %
// on examples/default).
template <class Law, int kCopy = 0>
KIESEL_HDI bool evaluate_pair(const typename Law::Params& params, typename Law::History& history, const PairBodies& b,
                              real range, real dt, PairContactResult& out) {
    const Vec3 d = b.xi - b.xj;
    const real dist2 = norm2(d);
    if (out_of_contact_range(dist2, range)) return false;
    const PairGeometry<real, Vec3> g = pair_geometry(d, dist2, b.ri, b.rj, b.vi, b.vj, b.wi, b.wj, b.mi, b.mj);
    models::ContactState c;
    c.normal = g.normal;
    c.overlap = g.overlap;
    c.arm_i = g.arm_i;
    c.arm_j = g.arm_j;
    c.rel_velocity = g.rel_velocity;
    c.rel_angular_velocity = b.wi - b.wj;
    c.r_eff = g.r_eff;
    c.m_eff = g.m_eff;
    c.radius_i = b.ri;
    c.radius_j = b.rj;
    c.mass_i = b.mi;
    c.mass_j = b.mj;
    c.temperature_i = b.ti;
    c.temperature_j = b.tj;
    const models::ContactForce f = Law::evaluate(params, c, history, dt);
    const PairTorques<Vec3> torques = pair_torques(c.normal, f.force, f.rolling_torque, c.arm_i, c.arm_j);
    out.overlap = c.overlap;
    out.force_i = f.force;
    out.torque_i = torques.i;
    out.torque_j = torques.j;
    out.heat = f.heat;
    return true;
}

}  // namespace kiesel::contact
