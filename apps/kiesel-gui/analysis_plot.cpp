#include "analysis_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "kiesel/analysis/table_output.hpp"

namespace kiesel::gui {

namespace {

bool ends_with(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string axis_title(const std::string& name, const std::string& unit) {
    std::string s = name;
    std::replace(s.begin(), s.end(), '_', ' ');
    return unit.empty() ? s : s + " [" + unit + "]";
}

bool is_distribution(const analysis::Table& t) {
    return t.names.size() == 6 && t.names[0] == "time" && ends_with(t.names[1], "_bin_lo") &&
           ends_with(t.names[2], "_bin_hi") && t.names[3] == "count";
}

std::vector<double> table_times(const analysis::Table& t) {
    std::vector<double> out;
    if (t.names.empty() || t.names[0] != "time") return out;
    for (double v : t.columns[0])
        if (out.empty() || out.back() != v) out.push_back(v);
    return out;
}

Plot plot_over_time(const analysis::Table& t, const analysis::Request& r) {
    Plot p;
    p.x_title = axis_title("time", "s");
    std::string unit;
    for (std::size_t c = 1; c < t.names.size(); ++c) {
        PlotSeries s;
        s.name = t.names[c];
        for (std::size_t k = 0; k < t.rows(); ++k)
            if (!std::isnan(t.columns[c][k])) {
                s.x.push_back(t.columns[0][k]);
                s.y.push_back(t.columns[c][k]);
            }
        p.series.push_back(std::move(s));
        // A count column beside a mean has no unit: the axis takes the quantity's.
        if (unit.empty()) unit = t.units[c];
    }
    std::string name = r.quantity;
    if (!r.component.empty()) name += "_" + r.component;
    p.y_title = axis_title(name, unit);
    return p;
}

Plot plot_distribution(const analysis::Table& t, double time) {
    Plot p;
    p.histogram = true;
    if (!is_distribution(t)) return p;
    const std::string base = t.names[1].substr(0, t.names[1].size() - std::string("_bin_lo").size());
    p.x_title = axis_title(base, t.units[1]);
    p.y_title = "count";
    PlotSeries s;
    s.name = axis_title(base, "") + " at t = ";
    std::ostringstream ts;
    ts << time << " s";
    s.name += ts.str();
    for (std::size_t k = 0; k < t.rows(); ++k) {
        if (t.columns[0][k] != time) continue;
        const double lo = t.columns[1][k], hi = t.columns[2][k], n = t.columns[3][k];
        if (s.x.empty()) {
            s.x.push_back(lo);
            s.y.push_back(0);
        }
        s.x.insert(s.x.end(), {lo, hi});
        s.y.insert(s.y.end(), {n, n});
    }
    if (!s.x.empty()) {
        s.x.push_back(s.x.back());
        s.y.push_back(0);
    }
    p.series.push_back(std::move(s));
    return p;
}

std::string table_csv(const analysis::Table& t) {
    std::ostringstream out;
    analysis::write_csv(out, t);
    return out.str();
}

}  // namespace kiesel::gui
