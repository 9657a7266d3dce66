#pragma once
// What the scene editor says about a scene key (docs/scene.md's tables, in short): its unit,
// default and constraint, for the form's tooltips and the keys it offers to add. Only the keys
// of the scene format itself: model parameters come from the model catalogue (SceneDocument::
// model_parameters), and the scene reader alone decides what is valid.
#include <string>
#include <vector>

namespace kiesel::gui {

struct FieldInfo {
    const char* pattern;     // "materials[].density": list indices as []
    const char* unit;        // SI, "" for none
    const char* default_;    // "required", a value, or "" for none
    const char* constraint;  // and what it means
};

// The entry for a path ("materials[2].density"), or nullptr for a key the table does not know.
const FieldInfo* field_info(const std::string& path);
// The keys the table lists directly under `path` (a map of the scene: "simulation",
// "materials[0]", "walls[1].motion"), in the table's order.
std::vector<std::string> known_keys(const std::string& path);
// "materials[2].density" -> "materials[].density".
std::string path_pattern(const std::string& path);
// "unit kg/m^3; default required; > 0": the tooltip line of an entry.
std::string field_tooltip(const FieldInfo& f);

}  // namespace kiesel::gui
