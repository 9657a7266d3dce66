#pragma once
#include <cmath>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"

namespace kiesel {

// Plain 3-vector: trivially copyable, usable on host and device.
struct Vec3 {
    real x = 0, y = 0, z = 0;

    KIESEL_HDI constexpr real& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    KIESEL_HDI constexpr real operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    KIESEL_HDI constexpr Vec3& operator+=(const Vec3& o) {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    KIESEL_HDI constexpr Vec3& operator-=(const Vec3& o) {
        x -= o.x;
        y -= o.y;
        z -= o.z;
        return *this;
    }
    KIESEL_HDI constexpr Vec3& operator*=(real s) {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
};

KIESEL_HDI constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
KIESEL_HDI constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
KIESEL_HDI constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
KIESEL_HDI constexpr Vec3 operator*(const Vec3& a, real s) { return {a.x * s, a.y * s, a.z * s}; }
KIESEL_HDI constexpr Vec3 operator*(real s, const Vec3& a) { return {a.x * s, a.y * s, a.z * s}; }
KIESEL_HDI constexpr Vec3 operator/(const Vec3& a, real s) { return {a.x / s, a.y / s, a.z / s}; }
KIESEL_HDI constexpr bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
KIESEL_HDI constexpr bool operator!=(const Vec3& a, const Vec3& b) { return !(a == b); }

KIESEL_HDI constexpr real dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
KIESEL_HDI constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
KIESEL_HDI constexpr real norm2(const Vec3& a) { return dot(a, a); }
KIESEL_HDI real norm(const Vec3& a) { return sqrt(norm2(a)); }
KIESEL_HDI constexpr Vec3 hadamard(const Vec3& a, const Vec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
KIESEL_HDI constexpr Vec3 vmin(const Vec3& a, const Vec3& b) {
    return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z};
}
KIESEL_HDI constexpr Vec3 vmax(const Vec3& a, const Vec3& b) {
    return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
}

}  // namespace kiesel
