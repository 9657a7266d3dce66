#include "kiesel/run/monitor_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "kiesel/analysis/table_output.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_tools.hpp"

namespace kiesel::run {

namespace {

// The time (the first field) of a table row; NaN when it does not read as a number.
double row_time(const std::string& line) {
    const std::string first = line.substr(0, line.find(','));
    char* end = nullptr;
    const double t = std::strtod(first.c_str(), &end);
    return end != first.c_str() && *end == '\0' ? t : std::nan("");
}

}  // namespace

std::string monitors_path_for(const std::string& results) { return io::derived_output_path(results, "_monitors.csv"); }

MonitorLog::MonitorLog(std::string path, std::shared_ptr<const analysis::MonitorSet> monitors,
                       const std::optional<MonitorLogResume>& resume, std::string& warning)
    : path_(std::move(path)), monitors_(std::move(monitors)) {
    const std::string header = analysis::csv_header(monitors_->names(), monitors_->units());
    std::string kept;  // the previous table's rows before the resume time, as they are
    if (resume) {
        std::ifstream in(resume->previous, std::ios::binary);
        std::string line;
        if (!in) {
            warning = "the table of the run resumed, " + resume->previous +
                      ", is missing: the monitors' table starts at the resume time";
        } else if (!std::getline(in, line) || line + "\n" != header) {
            warning = "the table of the run resumed, " + resume->previous +
                      ", has other columns than the monitors now: the monitors' table starts at the resume time";
        } else {
            // Whole lines only: a row cut short by a kill ends the rows kept.
            while (std::getline(in, line) && !in.eof()) {
                const double t = row_time(line);
                if (!(t < resume->time)) break;
                kept += line + "\n";
            }
        }
    }
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_)
        throw InputError(path_, 0, "", std::string("cannot create the monitors' table: ") + std::strerror(errno));
    if (std::fputs(header.c_str(), file_) < 0 || (!kept.empty() && std::fputs(kept.c_str(), file_) < 0) ||
        std::fflush(file_) != 0) {
        const int e = errno;
        std::fclose(file_);
        file_ = nullptr;
        throw InputError(path_, 0, "", std::string("cannot write the monitors' table: ") + std::strerror(e));
    }
}

MonitorLog::~MonitorLog() {
    if (file_) std::fclose(file_);
}

void MonitorLog::append(const Frame& frame) {
    if (!file_) return;
    std::vector<double> values = monitors_->row(frame);
    const std::string row = analysis::csv_row(values);
    if (std::fputs(row.c_str(), file_) < 0 || std::fflush(file_) != 0)
        throw std::runtime_error(path_ + ": cannot write the monitors' table: " + std::strerror(errno));
    const std::lock_guard lock(latest_mutex_);
    latest_ = std::move(values);
}

std::vector<double> MonitorLog::latest() const {
    const std::lock_guard lock(latest_mutex_);
    return latest_;
}

void MonitorLog::discard() {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    std::error_code ec;
    std::filesystem::remove(path_, ec);
}

}  // namespace kiesel::run
