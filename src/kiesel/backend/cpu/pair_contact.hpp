#pragma once
#include "kiesel/models/contact_state.hpp"

namespace kiesel::backend {

// Force and torques of one particle-particle contact (i, j), shared by the
// CPU loop and the CUDA kernel. n points from j to i; each contact arm runs
// from a centre to the middle of the overlap. Returns false (and leaves the
// history alone: the driver resets it when a contact opens) when the
// spheres do not overlap.
struct PairContactResult {
    Vec3 force_i;   // N, on i (j gets -force_i)
    Vec3 torque_i;  // N m
    Vec3 torque_j;  // N m
    real overlap;   // m
};

template <class Model>
KIESEL_HDI bool evaluate_pair(const typename Model::Params& params, typename Model::History& history,
                              const Vec3& xi, const Vec3& xj, const Vec3& vi, const Vec3& vj, const Vec3& wi,
                              const Vec3& wj, real ri, real rj, real mi, real mj, real dt, PairContactResult& out) {
    const Vec3 d = xi - xj;
    const real dist2 = norm2(d);
    const real sum_r = ri + rj;
    if (dist2 >= sum_r * sum_r || dist2 == 0) return false;
    const real dist = sqrt(dist2);
    models::ContactState c;
    c.normal = d * (1 / dist);
    c.overlap = sum_r - dist;
    const real arm_i = ri - 0.5 * c.overlap, arm_j = rj - 0.5 * c.overlap;
    c.rel_velocity = vi - vj - cross(arm_i * wi + arm_j * wj, c.normal);
    c.rel_angular_velocity = wi - wj;
    c.r_eff = ri * rj / sum_r;
    c.m_eff = mi * mj / (mi + mj);
    const models::ContactForce f = Model::evaluate(params, c, history, dt);
    const Vec3 nxf = cross(c.normal, f.force);
    out.overlap = c.overlap;
    out.force_i = f.force;
    out.torque_i = f.rolling_torque - arm_i * nxf;
    out.torque_j = -f.rolling_torque - arm_j * nxf;
    return true;
}

}  // namespace kiesel::backend
