#pragma once
// Live monitors (docs/analysis.md "Monitors"): the analyses a scene names in its `monitors`
// section, evaluated on each frame a run saves, in memory, by the analysers of `kiesel analyze`
// (analyze.cpp): the same numbers as `kiesel analyze` on the results file afterwards.
#include <memory>
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/static_data.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::analysis {

// One analysis over frames in memory: one row of values per frame, as one row of analyze()'s
// time series without its time column.
class Monitor {
public:
    // Checks `request` against the static data; throws InputError(file, 0, field, why) for one
    // that does not make sense (as analyze() does) or that has no value per frame (distribution,
    // times, filter.time, residence_time).
    Monitor(const Request& request, std::shared_ptr<const StaticData> data, const std::string& file);
    ~Monitor();
    Monitor(Monitor&&) noexcept;
    Monitor& operator=(Monitor&&) noexcept;

    // The columns (analyze()'s names and units, without "time").
    const std::vector<std::string>& names() const;
    const std::vector<std::string>& units() const;
    // The values at `frame` (a complete frame, as the engines make it), one per column.
    std::vector<double> row(const Frame& frame) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The monitors of a scene (Scene::monitors), parsed with the spec parser and checked against the
// scene: one table of columns "time" and, per monitor, its columns named "<name>.<column>" (just
// "<column>" for a monitor without a name).
class MonitorSet {
public:
    MonitorSet() = default;
    // Throws InputError(scene file, line, "monitors[k].field", why), found before a run starts.
    // `temperature`: whether the run's frames carry temperatures.
    MonitorSet(const Scene& scene, bool temperature);

    bool empty() const { return monitors_.empty(); }
    std::size_t size() const { return monitors_.size(); }
    const std::vector<std::string>& names() const { return names_; }  // "time" first
    const std::vector<std::string>& units() const { return units_; }
    // Time first, then each monitor's values.
    std::vector<double> row(const Frame& frame) const;

private:
    std::vector<Monitor> monitors_;
    std::vector<std::string> names_, units_;
};

}  // namespace kiesel::analysis
