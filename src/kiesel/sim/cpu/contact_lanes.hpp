#pragma once
// Several contacts at once, one per SIMD lane, for the lane-generic parts of the contact laws
// (core/lanes.hpp). CPU engine only: nvcc never sees this header.
//
// Why: a contact of the default law is a chain of dependent square roots and divisions
// (distance, normal, sqrt(R* d), the dashpots' sqrt(S m*), the spring's turn), about 150 cycles
// of latency for about 200 instructions, and the contacts of a particle's row follow each other
// too closely for the out-of-order core to overlap more than one or two. In lanes, four contacts
// run the same chain side by side. Every lane does the IEEE operations the scalar code does, in
// the same order (+, -, *, /, sqrt are correctly rounded in either form, and -ffp-contract=off
// keeps multiplies and adds apart), so a lane's result has the scalar law's bits: the engine's
// results do not depend on which contacts share a pack (tested against the device engine, which
// evaluates one contact at a time).
#include <experimental/simd>

#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Eight with AVX-512 (32 vector registers; on B2 10k the pair pass took 6 % less than with four),
// four with AVX2 alone, whose 16 registers would spill eight.
#if defined(__AVX512F__)
inline constexpr int kContactLanes = 8;
#else
inline constexpr int kContactLanes = 4;
#endif

// A wrapper rather than the bare std::experimental::simd, so that the lane-generic templates
// find select, any_lane and the operators with real arguments in namespace kiesel.
struct LaneMask {
    std::experimental::fixed_size_simd_mask<real, kContactLanes> m;
    KIESEL_FORCEINLINE friend LaneMask operator&&(const LaneMask& a, const LaneMask& b) { return {a.m && b.m}; }
    KIESEL_FORCEINLINE friend LaneMask operator||(const LaneMask& a, const LaneMask& b) { return {a.m || b.m}; }
    KIESEL_FORCEINLINE friend LaneMask operator!(const LaneMask& a) { return {!a.m}; }
    KIESEL_FORCEINLINE bool operator[](int l) const { return m[l]; }
};

struct Lanes {
    using Simd = std::experimental::fixed_size_simd<real, kContactLanes>;
    Simd v = 0.0;

    Lanes() = default;
    KIESEL_FORCEINLINE Lanes(real s) : v(s) {}  // NOLINT: broadcast, as a scalar operand of the scalar code
    KIESEL_FORCEINLINE Lanes(Simd s) : v(s) {}  // NOLINT
    template <class F>
    KIESEL_FORCEINLINE static Lanes generate(F&& f) {
        return Lanes{Simd([&](auto l) { return f(static_cast<int>(l)); })};
    }
    KIESEL_FORCEINLINE real operator[](int l) const { return v[l]; }

    KIESEL_FORCEINLINE friend Lanes operator+(const Lanes& a, const Lanes& b) { return {a.v + b.v}; }
    KIESEL_FORCEINLINE friend Lanes operator-(const Lanes& a, const Lanes& b) { return {a.v - b.v}; }
    KIESEL_FORCEINLINE friend Lanes operator*(const Lanes& a, const Lanes& b) { return {a.v * b.v}; }
    KIESEL_FORCEINLINE friend Lanes operator/(const Lanes& a, const Lanes& b) { return {a.v / b.v}; }
    KIESEL_FORCEINLINE friend Lanes operator-(const Lanes& a) { return {-a.v}; }
    KIESEL_FORCEINLINE friend LaneMask operator>(const Lanes& a, const Lanes& b) { return {a.v > b.v}; }
    KIESEL_FORCEINLINE friend LaneMask operator<(const Lanes& a, const Lanes& b) { return {a.v < b.v}; }
    KIESEL_FORCEINLINE friend LaneMask operator>=(const Lanes& a, const Lanes& b) { return {a.v >= b.v}; }
    KIESEL_FORCEINLINE friend LaneMask operator<=(const Lanes& a, const Lanes& b) { return {a.v <= b.v}; }
    KIESEL_FORCEINLINE friend Lanes sqrt(const Lanes& a) { return {std::experimental::sqrt(a.v)}; }
};

struct LaneVec3 {
    Lanes x, y, z;
    KIESEL_FORCEINLINE Vec3 lane(int l) const { return {x[l], y[l], z[l]}; }
    KIESEL_FORCEINLINE LaneVec3& operator+=(const LaneVec3& o) {
        x = x + o.x;
        y = y + o.y;
        z = z + o.z;
        return *this;
    }
};

// The operators of Vec3 (core/vec3.hpp), component by component in the same order.
KIESEL_FORCEINLINE LaneVec3 operator+(const LaneVec3& a, const LaneVec3& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
KIESEL_FORCEINLINE LaneVec3 operator-(const LaneVec3& a, const LaneVec3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
KIESEL_FORCEINLINE LaneVec3 operator-(const LaneVec3& a) { return {-a.x, -a.y, -a.z}; }
KIESEL_FORCEINLINE LaneVec3 operator*(const LaneVec3& a, const Lanes& s) { return {a.x * s, a.y * s, a.z * s}; }
KIESEL_FORCEINLINE LaneVec3 operator*(const Lanes& s, const LaneVec3& a) { return {a.x * s, a.y * s, a.z * s}; }
KIESEL_FORCEINLINE LaneVec3 operator*(const LaneVec3& a, real s) { return a * Lanes(s); }
KIESEL_FORCEINLINE LaneVec3 operator*(real s, const LaneVec3& a) { return a * Lanes(s); }
KIESEL_FORCEINLINE Lanes dot(const LaneVec3& a, const LaneVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
KIESEL_FORCEINLINE LaneVec3 cross(const LaneVec3& a, const LaneVec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
KIESEL_FORCEINLINE Lanes norm2(const LaneVec3& a) { return dot(a, a); }

KIESEL_FORCEINLINE bool any_lane(const LaneMask& m) { return std::experimental::any_of(m.m); }
KIESEL_FORCEINLINE Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {
    Lanes::Simd r = b.v;
    std::experimental::where(m.m, r) = a.v;
    return {r};
}
KIESEL_FORCEINLINE LaneVec3 select(const LaneMask& m, const LaneVec3& a, const LaneVec3& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace kiesel
