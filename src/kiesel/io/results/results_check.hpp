#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::io {

// Integrity of a results file (`kiesel file check`). The order of the values
// is the process exit code of that command.
enum class CheckStatus {
    Ok = 0,          // opens, every dataset present and consistent, every value valid
    Damaged = 1,     // a Kiesel results file with problems (listed)
    NotResults = 2,  // missing, not HDF5, not a Kiesel results file, or an unsupported format version
};

struct CheckReport {
    std::string path;
    CheckStatus status = CheckStatus::Ok;
    std::vector<std::string> facts;     // what was found: format, writer, frames, ... (one line each)
    std::vector<std::string> problems;  // what is wrong (one line each; empty when Ok)
    std::size_t frames = 0;             // complete frames (0 when the file does not open)
    bool closed_cleanly = false;        // false: the writer never closed it (killed, or still running)

    // The report as printed by `kiesel file check`: facts, problems, and a last line
    // "Result: OK" / "Result: DAMAGED (n problems)" / "Result: NOT A RESULTS FILE".
    std::string text() const;
};

// Checks, in order: the file exists and is HDF5; it opens (SWMR-read, like
// ResultsReader); its root says format "kiesel-results" of a supported
// format_version; ResultsReader accepts it (every group, dataset and attribute
// present with the right shapes); every dataset in /frames has as many rows as
// /frames/time, or one more (a frame cut short by a kill, ignored by readers);
// times and steps strictly increase; every frame reads back with finite
// positions, velocities, angular velocities, forces, torques, orientations and
// wall states, and active flags 0 or 1; static data is finite (radii > 0).
// Never throws for a bad file: everything wrong goes into the report. At most
// `max_problems_per_kind` lines per kind of problem are listed (then a count).
CheckReport check_results(const std::string& path, const ResultsReadOptions& options = ResultsReadOptions{},
                          std::size_t max_problems_per_kind = 5);

}  // namespace kiesel::io
