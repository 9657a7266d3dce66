#pragma once
// The scene the editor works on (docs/gui.md, "Scene editor"): the YAML text of a scene file and
// its tree, without Qt. The text is the document: what load() read, changed by each edit, what
// save() writes. A value that replaces a value written in the text (a number, a name, a vector
// in brackets) is replaced in the text itself, so every comment and the layout survive; an edit
// that changes the structure (a key added, an item added or removed) writes the tree anew with
// yaml-cpp, which keeps the file's leading comment block (io::leading_comments) and drops every
// other comment. Keys the editor does not know are kept either way. Checks are the scene reader's
// own (io::parse_scene on the text), so its errors name the file, the line and the field.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::gui {

// A path into the tree: keys and list indices, "materials[0].density", "models.particle_wall[1]".
// "" is the root.
struct PathStep {
    std::string key;  // a map key, or "" for a list index
    std::size_t index = 0;
};
std::vector<PathStep> parse_path(const std::string& path);  // std::invalid_argument for a malformed path
std::string child_path(const std::string& parent, const std::string& key);
std::string item_path(const std::string& list, std::size_t index);

// One parameter of a model as the editor shows it: the catalogue's entry and the scene's value.
struct ParameterField {
    catalog::ParameterInfo info;
    std::string value;  // as written in the scene; "" = not given (the default applies)
};

class SceneDocument {
public:
    // Reads the file. "" or why not: a file that cannot be read leaves the document empty, one
    // that is not YAML keeps only its text (set_text mends it); a scene the reader refuses is loaded all the same (so
    // that it can be fixed) and the reader's message is returned.
    std::string load(const std::string& path);
    // The same from text; `path` names it (messages, relative files, the default for save()).
    std::string load_text(const std::string& text, const std::string& path);
    // A new scene from a small template (one material, a lattice, a floor), named `path`.
    void new_scene(const std::string& path);

    const std::string& path() const { return path_; }
    const std::string& text() const { return text_; }
    bool empty() const { return !root_.IsDefined() || root_.IsNull(); }
    bool modified() const { return modified_; }
    // Whether the last edit wrote the tree anew (comments after the leading block are gone).
    bool reformatted() const { return reformatted_; }
    const YAML::Node& root() const { return root_; }

    // The node at `path` (an undefined node where there is none).
    YAML::Node node(const std::string& path) const;
    // The value at `path` as YAML text (a scalar's text, a flow list "[0, 0, -9.81]"); "" if none.
    std::string value(const std::string& path) const;
    // Sets the value at `path` (its map or list must exist; a missing last key is added) to the
    // YAML `value` ("2500", "[0, 0, 1]", "{law: linear, a: 1, b: 2}"). "" or why not (not YAML, no
    // such place). Does not check the scene: validate() does.
    std::string set(const std::string& path, const std::string& value);
    // Removes the map key or list item at `path`. "" or why not.
    std::string remove(const std::string& path);
    // Appends a copy of the list item at `path` to its list (a new material, block, wall, ...);
    // a `name` key of the copy gets "_copy" so that names stay unique. The new item's path, or "".
    std::string duplicate(const std::string& path);
    // Replaces the whole text (the editor's YAML view). "" or the YAML parser's message.
    std::string set_text(const std::string& text);

    // The scene reader on the text: "" or its message (file, line, field and why).
    std::string validate() const;
    // The scene as the reader reads it (InputError as read_scene).
    Scene scene() const;
    // Writes the text to `path` ("" = the document's path), which becomes the document's path.
    // "" or why not. Relative files of the scene (CSV, STL, libraries) are relative to the scene
    // file: saved into another directory they are looked for there.
    std::string save(const std::string& path = "");
    // The tree written anew by yaml-cpp (what a structural edit does), with the leading comments.
    std::string emitted_text() const;

    // Models: the scene's entries of a family (paths of the model items, "models.particle_particle"
    // for a single one; empty when the family is not given: the reader's default applies) and
    // the model name of an entry.
    std::vector<std::string> model_entries(catalog::Family family) const;
    std::string model_name(const std::string& entry) const;
    // The catalogue's parameters of the entry's model with the scene's values.
    std::vector<ParameterField> model_parameters(const std::string& entry) const;
    // Sets a parameter of the entry's model ("" value: removes it, so that the default applies);
    // an entry written as a plain name becomes {name, parameters}. "" or why not.
    std::string set_model_parameter(const std::string& entry, const std::string& parameter, const std::string& value);
    // Renames the entry's model (its parameters are dropped: another model has others).
    std::string set_model_name(const std::string& entry, const std::string& name);
    // Appends a model to a family (a name the catalogue knows). The new entry's path, or "".
    std::string add_model(catalog::Family family, const std::string& name);

    // The Rayleigh time of the scene's particles and the largest step the scene checks accept
    // (run::time_step_advice); nullopt when the scene does not read or has no particles.
    struct TimeStepAdvice {
        double rayleigh_time;
        double largest_step;
        double time_step;  // the scene's simulation.time_step
    };
    std::optional<TimeStepAdvice> time_step_advice() const;

private:
    void clear();
    std::string replace(const std::string& path, const YAML::Node& value);
    std::string validate_text(const std::string& text) const;
    void reemit();
    std::string base_dir() const;

    std::string path_;
    std::string text_;
    YAML::Node root_;
    bool modified_ = false;
    bool reformatted_ = false;
};

// The model names the catalogue lists for a family, in its order.
std::vector<std::string> catalog_model_names(catalog::Family family);
// The scene key of a family under `models` ("particle_particle", ...).
std::string family_key(catalog::Family family);

}  // namespace kiesel::gui
