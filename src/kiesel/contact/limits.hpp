#pragma once
#include "kiesel/core/hd.hpp"
#include "kiesel/core/lanes.hpp"
#include "kiesel/core/real.hpp"

namespace kiesel::contact {

// Limits past which a run is stopped as blown up, checked in the step of
// both engines (sim/stability.hpp reports them). Hertz contacts are meant
// for overlaps of a few per cent of the radius; a quarter of the radius
// means the contact has been run through. A particle moving more than a
// quarter of its radius per step skips through contacts.
constexpr double kMaxOverlapFraction = 0.25;     // of the smaller radius
constexpr double kMaxStepTravelFraction = 0.25;  // |v| dt / R

// A pair contact of overlap `overlap` between spheres of radii ri, rj is past the limit.
// Lane-generic (core/lanes.hpp): with R = real a bool, with the CPU engine's lanes a mask.
template <class R>
KIESEL_HDI auto past_overlap_limit(const R& overlap, const R& ri, const R& rj) {
    return overlap > kMaxOverlapFraction * select(ri < rj, ri, rj);
}

}  // namespace kiesel::contact
