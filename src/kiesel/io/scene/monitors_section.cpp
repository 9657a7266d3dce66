// The scene's `monitors` section kept as text (Scene::MonitorsSection): the run library parses it
// with the analysis spec parser, which io may not include; cutting the section's own lines out of
// the file keeps every line number of an error the file's.
#include <algorithm>
#include <climits>
#include <sstream>

#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {

Scene::MonitorsSection monitors_section(const YAML::Node& root, const std::string& text, const std::string& name) {
    Scene::MonitorsSection out;
    if (!root.IsMap() || !root["monitors"]) return out;
    int key_line = -1, next_line = INT_MAX;  // 0-based
    for (const auto& kv : root)
        if (kv.first.Scalar() == "monitors") key_line = kv.first.Mark().line;
    for (const auto& kv : root)
        if (kv.first.Mark().line > key_line) next_line = std::min(next_line, kv.first.Mark().line);
    out.file = name;
    bool shares_a_line = false;  // a flow-style map: keys on the monitors key's line
    for (const auto& kv : root)
        shares_a_line = shares_a_line || (kv.first.Scalar() != "monitors" && kv.first.Mark().line == key_line);
    if (key_line < 0 || shares_a_line) {
        // Not block style: the section as yaml-cpp writes it, its errors at the key's line.
        YAML::Emitter e;
        e << YAML::BeginMap << YAML::Key << "monitors" << YAML::Value << root["monitors"] << YAML::EndMap;
        out.yaml = std::string(e.c_str()) + "\n";
        out.first_line = key_line + 1;
        return out;
    }
    std::istringstream in(text);
    std::string line, section;
    for (int k = 0; std::getline(in, line) && k < next_line; ++k)
        if (k >= key_line) section += line + "\n";
    out.yaml = section;
    out.first_line = key_line + 1;
    return out;
}

}  // namespace kiesel::io::scene_detail
