#pragma once
#include <string>

#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::io {

// Human-readable, multi-line overview of a results file for `kiesel info`:
// file size, scene source, particles, walls (names, triangle counts), bonds
// (count, diameters, model; files with bonds only), materials, frames and time
// range, save interval, time step, models, gravity, seed, and contacts, active
// particles and broken bonds at the last frame.
// Every quantity is printed with its unit. Ends with a newline.
std::string summarize_results(const ResultsReader& results);

// `kiesel info --walls`: the force on every wall at every frame, a CSV table with a header row
// `time_s,step,<wall>_fx_N,<wall>_fy_N,<wall>_fz_N,...` (walls in scene order, by name; in a file
// with bonds `broken_bonds` follows `step`, the count at that frame) and one row per frame; numbers in the shortest
// form that reads back to the same double. Ends with a newline.
std::string wall_force_table(const ResultsReader& results);

}  // namespace kiesel::io
