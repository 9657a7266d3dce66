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

}  // namespace kiesel::io
