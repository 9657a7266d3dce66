#pragma once
#include <cmath>

#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Unit quaternion (w, x, y, z) giving a particle's orientation (body -> world).
struct Quat {
    real w = 1, x = 0, y = 0, z = 0;
};

KIESEL_HDI constexpr Quat operator*(const Quat& a, const Quat& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

KIESEL_HDI Quat normalized(const Quat& q) {
    const real n = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

// Rotates v by q (q assumed unit).
KIESEL_HDI constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
    const Vec3 u{q.x, q.y, q.z};
    const Vec3 t = 2.0 * cross(u, v);
    return v + q.w * t + cross(u, t);
}

// Quaternion for a rotation by |axis_angle| about axis_angle (rotation vector).
KIESEL_HDI Quat from_rotation_vector(const Vec3& r) {
    const real angle = norm(r);
    if (angle < 1e-300) return {1, 0, 0, 0};
    const real s = sin(0.5 * angle) / angle;
    return {cos(0.5 * angle), r.x * s, r.y * s, r.z * s};
}

}  // namespace kiesel
