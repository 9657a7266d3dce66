#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::io {

// Tools that make a new results file from existing ones (`kiesel file cut`,
// `thin`, `merge`). Each copies frames through ResultsReader and
// ResultsWriter, so the output is an ordinary results file (same format,
// static data, scene text and optional data (temperature, contact aux values,
// rolling springs, the bond table and per-bond state) as the input,
// crash-safe while it is written).
// Inputs may be files of runs that were killed or are still going: only
// complete frames are copied. An output that exists is replaced; an output
// that is one of the inputs is refused (InputError).

struct ToolSummary {
    std::string output;
    std::size_t frames_in = 0;          // complete frames read (both inputs for merge)
    std::size_t frames_out = 0;         // frames written
    double first_time = 0;              // s, of the first written frame
    double last_time = 0;               // s, of the last written frame
    std::vector<std::string> warnings;  // for the user: e.g. frames merge dropped
};

// FILE's name with its stem + `suffix` (e.g. "_cut.h5"), in FILE's directory:
// "out/run.h5" -> "out/run_cut.h5".
std::string derived_output_path(const std::string& input, const std::string& suffix);

// Frames with from <= t <= to (s; a frame within 1e-6 time steps of a bound
// counts as on it, so typed times like 0.0015 match saved ones). Throws
// InputError for from > to, a non-finite bound (infinite ones are fine) or
// a range holding no frame.
ToolSummary cut_results(const std::string& input, const std::string& output, double from, double to);

// Every `every`-th frame (0, K, 2K, ...) and the last frame (so the end state
// is kept, as `kiesel run` saves the end time). Throws InputError for
// every == 0 or an input without frames.
ToolSummary thin_results(const std::string& input, const std::string& output, std::size_t every);

// One file from a run and its continuation (a run resumed from `first`):
// the frames of `first` up to the one `second` starts at, then the rest of
// `second`. A resumed run's file starts with the state it resumed from, one of
// first's frames (its last one holding a contact history; an earlier one when
// the last frames were saved without history): `second`'s first frame must be
// a frame of `first` with the same step, time and bit-identical positions,
// velocities, angular velocities, orientations, wall positions and bond states. Frames of
// `first` after it are dropped, with a warning in ToolSummary::warnings.
// Throws InputError, saying why, when `second` is not such a continuation:
// another scene (particle count, radii, contact radii, materials, walls, bonds),
// other optional data, another time step, seed, models or gravity, no frames,
// a first frame after first's last (a gap), before its first (the files
// swapped) or at no frame of it, or in another state. The output takes
// `second`'s run parameters and scene text (the continued run's).
ToolSummary merge_results(const std::string& first, const std::string& second, const std::string& output);

// The Scene a ResultsWriter needs to write a file with `results`' static data
// and run parameters (materials without extra properties, models without
// parameters: the results file stores neither).
Scene scene_of(const ResultsReader& results);

}  // namespace kiesel::io
