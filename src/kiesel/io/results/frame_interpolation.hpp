#pragma once
#include "kiesel/core/frame.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::io {

// The state at time `t` (s) between two saved frames, by linear interpolation
// (for display and analysis, as MUSEN does; not a simulated state):
// - exactly at a saved time: that frame, bit for bit;
// - between frames a (t_a < t) and b (t < t_b), with s = (t - t_a) / (t_b - t_a):
//   positions, velocities, angular velocities, forces, torques and
//   temperatures (when both frames have them) a + s (b - a);
//   orientations by normalised lerp (nlerp) of a and b, with b negated first
//   when the two lie in opposite hemispheres (q and -q are the same rotation);
//   active = active in both; walls the same way (offset, velocity, angular
//   velocity, force, torque by lerp, rotation by nlerp); step rounded from the
//   lerp of the two steps; contact counts of the nearer frame; bond forces and
//   strains a + s (b - a), bond states of the nearer frame (where both frames
//   have the same bonds); no contact history (history.valid = false).
// Throws std::out_of_range for a t outside [first saved time, last saved time]
// (also for a file without frames or a non-finite t).
Frame interpolate_frame(const ResultsReader& results, double t);

// The same between two given frames a and b (t_a < t < t_b, same sizes; not
// checked beyond std::invalid_argument for mismatched sizes). An array that is empty in both
// (frames read in part, ResultsReader::read_frame(k, datasets)) stays empty.
Frame interpolate_between(const Frame& a, const Frame& b, double t);

}  // namespace kiesel::io
