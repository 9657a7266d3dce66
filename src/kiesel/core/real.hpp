#pragma once
namespace kiesel {
// Floating-point type of all state and physics. Double precision by design:
// DEM overlaps are ~1e-6 of the radius, which float cannot resolve well.
using real = double;
}  // namespace kiesel
