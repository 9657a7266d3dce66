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
// static data is valid (static_data_problems, the bond table included) and the time step finite and
// > 0; times and steps strictly increase; every frame reads back (its chunks
// pass their Fletcher-32 checksums, where the file has them) with valid values
// (frame_problems); time = step x time_step (to 4 ulps: the engines round the
// product once); where a frame holds a contact history, it has at least as
// many contacts of each kind as contacts_pp and contacts_pw count (steps > 0)
// and a finite skin factor >= 0; the history index is consecutive (frame k's
// contacts start where the previous history frame's end) and inside the
// /history tables. Also says
// whether the datasets carry checksums (files written before they were added
// do not). Never throws for a bad file: everything wrong goes into the
// report. At most `max_problems_per_kind` lines per kind of problem are listed
// (then a count).
CheckReport check_results(const std::string& path, const ResultsReadOptions& options = ResultsReadOptions{},
                          std::size_t max_problems_per_kind = 5);

// The checks of check_results on their own, for the commands that read a
// file (`kiesel info`, `kiesel export vtk`) and must not work on bad data.
// Each gives the problems, one line each as `file check` prints them (at most
// `max_problems_per_kind` per kind, then a count); empty when there are none.
// Static data: radii finite and > 0, contact radii finite and >= the radius,
// material indices of particles, walls and bonds in range, material properties
// and wall vertices finite, bond ids i < j in range, bond diameters and
// initial lengths finite and > 0.
std::vector<std::string> static_data_problems(const ResultsReader& results, std::size_t max_problems_per_kind = 5);
// One frame's values: finite particle and wall states, active flags 0 or 1,
// temperatures finite and >= 0, bond forces, strains and states finite and
// broken flags 0 or 1. `where` names the frame in the lines
// ("frame 3 (t = 0.1 s)").
std::vector<std::string> frame_problems(const Frame& frame, const std::string& where,
                                        std::size_t max_problems_per_kind = 5);
// Throws InputError(results.path(), 0, field, why) naming the first problem
// of static_data_problems (the dataset, the particle or wall and the value)
// and how many there are; returns when there are none.
void require_valid_static_data(const ResultsReader& results);

}  // namespace kiesel::io
