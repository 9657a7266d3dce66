#pragma once
// The table of a run's monitors (docs/analysis.md "Monitors"): a CSV file next to the results
// file, one row per saved frame, each row flushed when it is written, so that the table of a killed
// run reads up to its last save.
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "kiesel/analysis/monitor.hpp"
#include "kiesel/core/frame.hpp"

namespace kiesel::run {

// The monitors' table of the results file `results`: its stem + "_monitors.csv" in its folder
// ("out/run.h5" -> "out/run_monitors.csv").
std::string monitors_path_for(const std::string& results);

// Where a resumed run's table starts from: the table of the run resumed (its rows before `time`
// are kept, in their bytes, and the resumed run appends its own from there).
struct MonitorLogResume {
    std::string previous;  // the table of the results file resumed; a missing one starts a new table
    double time = 0;       // s, the state resumed from
};

class MonitorLog {
public:
    // Creates (replaces) `path` with the header line of `monitors`, and on a resume the rows of
    // the previous table before the resume time (when its header is the same; else `warning` says
    // why the new table starts at the resume time). Throws InputError when the file cannot be written.
    MonitorLog(std::string path, std::shared_ptr<const analysis::MonitorSet> monitors,
               const std::optional<MonitorLogResume>& resume, std::string& warning);
    ~MonitorLog();
    MonitorLog(const MonitorLog&) = delete;
    MonitorLog& operator=(const MonitorLog&) = delete;

    // Evaluates the monitors on `frame` and appends the row, flushed. Throws std::runtime_error
    // when the write fails.
    void append(const Frame& frame);
    // The last row appended (time first); empty before the first. Any thread may ask.
    std::vector<double> latest() const;
    // Removes the table (a run that could not start).
    void discard();
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::shared_ptr<const analysis::MonitorSet> monitors_;
    std::FILE* file_ = nullptr;
    mutable std::mutex latest_mutex_;
    std::vector<double> latest_;
};

}  // namespace kiesel::run
