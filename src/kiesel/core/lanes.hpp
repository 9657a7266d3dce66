#pragma once
// The scalar side of lane-generic code. Parts of the contact laws are written once as templates
// over a number type R and a vector type V (models/parts/tangential_spring.hpp,
// models/pp/hertz_mindlin.hpp, contact/pair_contact.hpp): with R = real and V = Vec3 they are the
// laws as both engines evaluate them one contact at a time; the CPU engine also evaluates them
// with R and V holding several contacts at once, one per SIMD lane (sim/cpu/contact_lanes.hpp).
// Branches on values are written as `select` (the value of each lane) under `any_lane` (skip the
// work where no lane needs it), which for scalars is the plain branch: the scalar code and its
// bits are those of the ordinary if/else.
#include "kiesel/core/hd.hpp"
#include "kiesel/core/real.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel {

KIESEL_HDI constexpr bool any_lane(bool m) { return m; }
KIESEL_HDI constexpr real select(bool m, real a, real b) { return m ? a : b; }
KIESEL_HDI constexpr Vec3 select(bool m, const Vec3& a, const Vec3& b) { return m ? a : b; }

}  // namespace kiesel
