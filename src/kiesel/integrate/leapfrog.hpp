#pragma once
#include <cstdint>
#include <cstring>

#include "kiesel/core/quat.hpp"

namespace kiesel::integrate {

// Leap-frog as MUSEN does it: velocities live at half steps. The first step
// kicks by dt/2 (v(0) -> v(dt/2)), every later step by dt; positions then
// drift with the new velocity: v += a dt, x += v dt. kick_dt(step, dt) is
// the kick of step `step` (counted from 0).
KIESEL_HDI real kick_dt(std::uint64_t step, real dt) { return step == 0 ? 0.5 * dt : dt; }

KIESEL_HDI void kick_drift(Vec3& x, Vec3& v, const Vec3& accel, real kick_dt, real dt) {
    v += accel * kick_dt;
    x += v * dt;
}

KIESEL_HDI void kick(Vec3& w, const Vec3& angular_accel, real kick_dt) { w += angular_accel * kick_dt; }

// w.x == 0 && w.y == 0 && w.z == 0 (-0 and +0 alike, NaN not zero): on the host as one test of
// the bits without their signs, 8 instructions a particle-step fewer than three compares.
KIESEL_HDI bool is_zero(const Vec3& w) {
#if defined(__CUDA_ARCH__)
    return w.x == 0 && w.y == 0 && w.z == 0;
#else
    static_assert(sizeof(real) == sizeof(std::uint64_t));
    std::uint64_t a, b, c;
    std::memcpy(&a, &w.x, sizeof a);
    std::memcpy(&b, &w.y, sizeof b);
    std::memcpy(&c, &w.z, sizeof c);
    return ((a | b | c) << 1) == 0;
#endif
}

// Orientation update q <- normalise(q + dt/2 (0, w) q): first order in w dt,
// exact in direction; cheap enough for every particle and every step.
KIESEL_HDI void rotate_orientation(Quat& q, const Vec3& w, real dt) {
    if (is_zero(w)) return;
    const real h = 0.5 * dt;
    const Quat dq = Quat{0, w.x * h, w.y * h, w.z * h} * q;
    const Quat u{q.w + dq.w, q.x + dq.x, q.y + dq.y, q.z + dq.z};
    // One division, not core/quat.hpp's four: this runs for every particle and step (6 % of a
    // step of bench B2 with the four), and a sphere's orientation feeds nothing back.
    const real inv = 1 / sqrt(u.w * u.w + u.x * u.x + u.y * u.y + u.z * u.z);
    q = {u.w * inv, u.x * inv, u.y * inv, u.z * inv};
}

}  // namespace kiesel::integrate
