#include <set>

#include "kiesel/analysis/monitor.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/core/error.hpp"

namespace kiesel::analysis {

MonitorSet::MonitorSet(const Scene& scene, bool temperature) {
    if (scene.monitors.empty()) return;
    const Scene::MonitorsSection& section = scene.monitors;
    const std::vector<SpecEntry> entries = parse_monitors(section.yaml, section.file, section.first_line);
    const auto data = std::make_shared<const StaticData>(StaticData::of_scene(scene, temperature));
    names_ = {"time"};
    units_ = {"s"};
    std::set<std::string> seen{"time"};
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const SpecEntry& e = entries[k];
        const std::string path = "monitors[" + std::to_string(k) + "]";
        try {
            monitors_.emplace_back(e.request, data, section.file);
        } catch (const InputError& err) {
            const std::string field = err.field().empty() ? "" : "." + err.field();
            throw InputError(section.file, e.line_of(err.field()), path + field, err.why());
        }
        const Monitor& m = monitors_.back();
        for (std::size_t c = 0; c < m.names().size(); ++c) {
            const std::string name = e.name.empty() ? m.names()[c] : e.name + "." + m.names()[c];
            if (!seen.insert(name).second)
                throw InputError(section.file, e.line_of("name"), path + ".name",
                                 "a second column '" + name +
                                     "' in the monitors' table; give the monitors distinct "
                                     "names");
            names_.push_back(name);
            units_.push_back(m.units()[c]);
        }
    }
}

std::vector<double> MonitorSet::row(const Frame& frame) const {
    std::vector<double> out{frame.time};
    for (const Monitor& m : monitors_) {
        const std::vector<double> v = m.row(frame);
        out.insert(out.end(), v.begin(), v.end());
    }
    return out;
}

}  // namespace kiesel::analysis
