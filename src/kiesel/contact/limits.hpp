#pragma once

namespace kiesel::contact {

// Limits past which a run is stopped as blown up, checked in the step of
// both engines (sim/stability.hpp reports them). Hertz contacts are meant
// for overlaps of a few per cent of the radius; a quarter of the radius
// means the contact has been run through. A particle moving more than a
// quarter of its radius per step skips through contacts.
constexpr double kMaxOverlapFraction = 0.25;     // of the smaller radius
constexpr double kMaxStepTravelFraction = 0.25;  // |v| dt / R

}  // namespace kiesel::contact
