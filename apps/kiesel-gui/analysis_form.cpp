#include "analysis_form.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "kiesel/core/error.hpp"

namespace kiesel::gui {

namespace {

using analysis::Region;
using analysis::Request;

const std::string kPanel = "analysis panel";

[[noreturn]] void bad(const std::string& field, const std::string& why) { throw InputError(kPanel, 0, field, why); }

std::string trimmed(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t") + 1 - a);
}

std::vector<std::string> items(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) out.push_back(trimmed(item));
    return out;
}

// Comma-separated numbers; `count` of them (0: any number, at least one). `infinite`: "inf" and
// "-inf" are numbers too (an open end of a range).
std::vector<double> numbers(const std::string& field, const std::string& text, std::size_t count,
                            bool infinite = false) {
    std::vector<double> out;
    for (const std::string& item : items(text)) {
        double v = 0;
        const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
        if (item.empty() || ec != std::errc() || end != item.data() + item.size() || std::isnan(v) ||
            (!infinite && !std::isfinite(v)))
            bad(field, "'" + item + "' is not a number");
        out.push_back(v);
    }
    if (out.empty()) bad(field, "expected numbers separated by commas");
    if (count && out.size() != count)
        bad(field, fmt::format("expected {} numbers separated by commas, got {}", count, out.size()));
    return out;
}

std::string joined(const std::vector<double>& v) {
    std::string out;
    for (double x : v) {
        if (!out.empty()) out += ',';
        out += fmt::format("{}", x);
    }
    return out;
}

}  // namespace

Request to_request(const AnalysisForm& f) {
    Request r;
    r.target = f.target;
    r.quantity = f.quantity;
    r.component = f.component;
    r.wall = f.wall;
    if (f.distribution) {
        r.statistics = {analysis::Statistic::distribution};
    } else {
        if (f.statistics.empty()) bad("statistics", "tick at least one of mean, min, max, sum, count");
        r.statistics = f.statistics;
    }
    if (f.bins < 1) bad("bins", "give at least one bin");
    r.bins.bins = f.bins;
    if (!trimmed(f.range).empty()) {
        const std::vector<double> v = numbers("range", f.range, 2);
        if (!(v[1] > v[0])) bad("range", "expected LO,HI with HI > LO");
        r.bins.lo = v[0];
        r.bins.hi = v[1];
    }
    if (!trimmed(f.times).empty()) r.times = numbers("times", f.times, 0);
    for (const std::string& m : items(f.materials))
        if (!m.empty()) r.filter.materials.push_back(m);
    if (!trimmed(f.diameter).empty()) {
        const std::vector<double> v = numbers("diameter", f.diameter, 2, true);
        if (v[0] > v[1]) bad("diameter", "expected DMIN,DMAX with DMIN <= DMAX");
        r.filter.min_diameter = v[0];
        r.filter.max_diameter = v[1];
    }
    const std::string shape = f.volume_shape;
    if (shape == "box") {
        const std::vector<double> v = numbers("volume", f.volume, 6);
        for (int d = 0; d < 3; ++d)
            if (!(v[3 + d] > v[d])) bad("volume", "expected X0,Y0,Z0,X1,Y1,Z1 with X1 > X0, Y1 > Y0, Z1 > Z0");
        r.filter.volume = Region::box({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    } else if (shape == "sphere") {
        const std::vector<double> v = numbers("volume", f.volume, 4);
        if (!(v[3] > 0)) bad("volume", "the sphere's radius must be > 0");
        r.filter.volume = Region::sphere({v[0], v[1], v[2]}, v[3]);
    } else if (shape == "cylinder") {
        const std::vector<double> v = numbers("volume", f.volume, 8);
        if (!(v[6] > 0) || !(v[7] > 0)) bad("volume", "the cylinder's radius and height must be > 0");
        r.filter.volume = Region::cylinder({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], v[7]);
    } else if (shape == "named") {
        if (trimmed(f.volume).empty()) bad("volume", "give the name of a volume of the scene");
        r.filter.volume = Region::named(trimmed(f.volume));
    } else if (!shape.empty()) {
        bad("volume", "unknown shape '" + shape + "'; give box, sphere, cylinder or named");
    }
    if (!trimmed(f.time).empty()) {
        const std::vector<double> v = numbers("time", f.time, 2, true);
        if (v[0] > v[1]) bad("time", "expected T0,T1 with T0 <= T1");
        r.filter.t_begin = v[0];
        r.filter.t_end = v[1];
    }
    r.species.by = f.species;
    if (!trimmed(f.size_edges).empty()) r.species.size_edges = numbers("size edges", f.size_edges, 0);
    if (!trimmed(f.cell_size).empty()) {
        r.cell_size = numbers("cell size", f.cell_size, 1)[0];
        if (!(r.cell_size >= 0)) bad("cell size", "must be > 0 (or empty: automatic)");
    }
    r.min_per_cell = f.min_per_cell;
    return r;
}

AnalysisForm to_form(const Request& r) {
    AnalysisForm f;
    f.target = r.target;
    f.quantity = r.quantity;
    f.component = r.component;
    f.wall = r.wall;
    f.distribution = false;
    f.statistics.clear();
    for (analysis::Statistic s : r.statistics)
        if (s == analysis::Statistic::distribution)
            f.distribution = true;
        else
            f.statistics.push_back(s);
    if (f.statistics.empty()) f.statistics = {analysis::Statistic::mean};
    f.bins = r.bins.bins;
    if (r.bins.hi > r.bins.lo) f.range = joined({r.bins.lo, r.bins.hi});
    f.times = r.times.empty() ? "" : joined(r.times);
    for (const std::string& m : r.filter.materials) {
        if (!f.materials.empty()) f.materials += ", ";
        f.materials += m;
    }
    if (r.filter.min_diameter > 0 || std::isfinite(r.filter.max_diameter))
        f.diameter = joined({r.filter.min_diameter, r.filter.max_diameter});
    const Region& g = r.filter.volume;
    f.volume_shape = g.shape;
    if (g.shape == "box")
        f.volume = joined({g.min[0], g.min[1], g.min[2], g.max[0], g.max[1], g.max[2]});
    else if (g.shape == "sphere")
        f.volume = joined({g.center[0], g.center[1], g.center[2], g.radius});
    else if (g.shape == "cylinder")
        f.volume = joined({g.base[0], g.base[1], g.base[2], g.axis[0], g.axis[1], g.axis[2], g.radius, g.height});
    else if (g.shape == "named")
        f.volume = g.name;
    if (std::isfinite(r.filter.t_begin) || std::isfinite(r.filter.t_end))
        f.time = joined({r.filter.t_begin, r.filter.t_end});
    f.species = r.species.by;
    f.size_edges = r.species.size_edges.empty() ? "" : joined(r.species.size_edges);
    f.cell_size = r.cell_size > 0 ? fmt::format("{}", r.cell_size) : "";
    f.min_per_cell = r.min_per_cell;
    return f;
}

std::vector<std::string> analysis_targets() {
    std::vector<std::string> out;
    for (const analysis::AnalyserInfo& a : analysis::analysers())
        if (out.empty() || out.back() != a.target) out.push_back(a.target);
    return out;
}

namespace {
const std::vector<analysis::AnalyserInfo>& table() {
    static const std::vector<analysis::AnalyserInfo> t = analysis::analysers();
    return t;
}
}  // namespace

std::vector<const analysis::AnalyserInfo*> analysers_of(const std::string& target) {
    std::vector<const analysis::AnalyserInfo*> out;
    for (const analysis::AnalyserInfo& a : table())
        if (a.target == target) out.push_back(&a);
    return out;
}

const analysis::AnalyserInfo* find_analyser(const std::string& target, const std::string& quantity) {
    for (const analysis::AnalyserInfo& a : table())
        if (a.target == target && a.quantity == quantity) return &a;
    return nullptr;
}

std::string volume_hint(const std::string& shape) {
    if (shape == "box") return "X0,Y0,Z0,X1,Y1,Z1 (m)";
    if (shape == "sphere") return "X,Y,Z,R (m)";
    if (shape == "cylinder") return "BX,BY,BZ,AX,AY,AZ,R,H: base, axis, radius, height (m)";
    if (shape == "named") return "the name of a volume of the scene";
    return "";
}

}  // namespace kiesel::gui
