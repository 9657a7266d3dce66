#pragma once
// The Analysis panel's result without Qt: an analysis table (analysis::Table) as the lines or the
// histogram the chart draws, with axis titles that carry the SI units, and as CSV text, the format
// of `kiesel analyze --format csv` (analysis/table_output.hpp).
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"

namespace kiesel::gui {

struct PlotSeries {
    std::string name;
    std::vector<double> x, y;  // NaN values (a statistic over nothing) are left out
};

struct Plot {
    std::string x_title, y_title;  // "time [s]", "velocity magnitude [m/s]"
    bool histogram = false;        // series[0] is the outline of the bins, drawn filled
    std::vector<PlotSeries> series;
};

// "velocity_magnitude" [m/s] -> "velocity magnitude [m/s]"; without a unit just the name.
std::string axis_title(const std::string& name, const std::string& unit);

// Whether the table is a distribution (time, <q>_bin_lo, <q>_bin_hi, count, fraction, outside).
bool is_distribution(const analysis::Table& t);

// The distinct times of a table's "time" column, in order (a distribution has a row per bin).
std::vector<double> table_times(const analysis::Table& t);

// Every column after "time" over time, one series each; the y title names the quantity (and
// component) of the request with its unit.
Plot plot_over_time(const analysis::Table& t, const analysis::Request& request);

// The histogram at `time` (one of table_times): the outline of the bins' counts, a step from
// (lo_0, 0) up to (lo_0, count_0), along to (hi_0, count_0), ... down to (hi_last, 0).
Plot plot_distribution(const analysis::Table& t, double time);

// The table as `kiesel analyze --format csv` writes it.
std::string table_csv(const analysis::Table& t);

}  // namespace kiesel::gui
