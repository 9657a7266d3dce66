#include "scene_document.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/scene_writer.hpp"
#include "kiesel/run/time_step_advice.hpp"

namespace kiesel::gui {

namespace {

namespace fs = std::filesystem;

constexpr catalog::Family kFamilies[] = {catalog::Family::ParticleParticle, catalog::Family::ParticleWall,
                                         catalog::Family::ExternalField, catalog::Family::SolidBond};

// A new scene: small enough to run in a second, with every required section.
constexpr const char* kTemplate =
    R"(# A new scene (kiesel-gui): eight glass beads dropped onto a floor. Format: docs/scene.md.
simulation:
  time_step: 5.0e-6
  end_time: 0.05
  save_interval: 1.0e-3
gravity: [0, 0, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: 5.0e7
    poisson_ratio: 0.3
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.0}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 2.0e-3]
      spacing: 2.5e-3
      count: [2, 2, 2]
walls:
  - name: floor
    material: glass
    plane: {center: [1.25e-3, 1.25e-3, 0], normal: [0, 0, 1], size: 0.02}
)";

// The value as one line of flow-style YAML ("2500", "[0, 0, 1]", "{name: jkr}").
std::string flow_text(const YAML::Node& value) {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << value;
    return e.c_str();
}

std::string dump(const YAML::Node& n) {
    YAML::Emitter e;
    e << n;
    return e.c_str();
}

// The end of the span of text that node `n` was read from, starting at `pos`, or npos when it is
// not one this editor can replace in place: a plain or quoted scalar on one line, or a list or map
// in brackets.
std::size_t span_end(const std::string& text, std::size_t pos, const YAML::Node& n) {
    if (pos >= text.size()) return std::string::npos;
    const char c = text[pos];
    if (n.IsScalar()) {
        if (c == '\'' || c == '"') {
            for (std::size_t i = pos + 1; i < text.size() && text[i] != '\n'; ++i) {
                if (c == '"' && text[i] == '\\') {
                    ++i;
                    continue;
                }
                if (text[i] == c) {
                    if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
                        ++i;  // '' inside single quotes
                        continue;
                    }
                    return i + 1;
                }
            }
            return std::string::npos;
        }
        const std::string& s = n.Scalar();
        if (s.empty() || text.compare(pos, s.size(), s) != 0) return std::string::npos;  // multi-line, block, ...
        const std::size_t end = pos + s.size();
        if (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
            std::string_view(",]}#").find(text[end]) == std::string_view::npos)
            return std::string::npos;
        return end;
    }
    if ((n.IsSequence() && c == '[') || (n.IsMap() && c == '{')) {
        int depth = 0;
        char quote = 0;
        for (std::size_t i = pos; i < text.size(); ++i) {
            const char t = text[i];
            if (quote) {
                if (t == quote) quote = 0;
                continue;
            }
            if (t == '\'' || t == '"') quote = t;
            if (t == '#' && i > 0 && std::isspace(static_cast<unsigned char>(text[i - 1]))) return std::string::npos;
            if (t == '[' || t == '{') ++depth;
            if (t == ']' || t == '}') {
                if (--depth == 0) return i + 1;
            }
        }
    }
    return std::string::npos;
}

std::optional<catalog::Family> family_of_key(const std::string& key) {
    for (catalog::Family f : kFamilies)
        if (catalog::family_name(f) == key) return f;
    return std::nullopt;
}

}  // namespace

std::vector<PathStep> parse_path(const std::string& path) {
    std::vector<PathStep> steps;
    std::size_t i = 0;
    while (i < path.size()) {
        if (path[i] == '[') {
            const std::size_t close = path.find(']', i);
            if (close == std::string::npos || close == i + 1)
                throw std::invalid_argument("malformed path '" + path + "'");
            steps.push_back({"", std::stoul(path.substr(i + 1, close - i - 1))});
            i = close + 1;
            if (i < path.size() && path[i] == '.') ++i;
            continue;
        }
        const std::size_t end = path.find_first_of(".[", i);
        const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
        if (key.empty()) throw std::invalid_argument("malformed path '" + path + "'");
        steps.push_back({key, 0});
        if (end == std::string::npos) break;
        i = path[end] == '.' ? end + 1 : end;
    }
    return steps;
}

std::string child_path(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string item_path(const std::string& list, std::size_t index) { return list + "[" + std::to_string(index) + "]"; }

std::vector<std::string> catalog_model_names(catalog::Family family) {
    std::vector<std::string> names;
    for (const catalog::ModelInfo& m : catalog::model_catalog())
        if (m.family == family) names.push_back(m.name);
    return names;
}

std::string family_key(catalog::Family family) { return catalog::family_name(family); }

// --- loading and saving -------------------------------------------------------------------------

void SceneDocument::clear() {
    path_.clear();
    text_.clear();
    root_.reset();
    modified_ = reformatted_ = false;
}

std::string SceneDocument::load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        clear();
        return path + ": cannot be read";
    }
    std::ostringstream s;
    s << in.rdbuf();
    return load_text(s.str(), path);
}

std::string SceneDocument::load_text(const std::string& text, const std::string& path) {
    clear();
    path_ = path;
    try {
        root_.reset(YAML::Load(text));
    } catch (const YAML::Exception&) {
        root_.reset();
        text_ = text;  // the YAML tab shows it, to be mended there
        const std::string e = validate_text(text);
        return e.empty() ? path + ": not YAML" : e;
    }
    text_ = text;
    return validate();
}

void SceneDocument::new_scene(const std::string& path) {
    load_text(kTemplate, path);
    modified_ = true;
}

std::string SceneDocument::validate_text(const std::string& text) const {
    try {
        (void)io::parse_scene(text, path_.empty() ? "scene.yaml" : path_, base_dir());
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

std::string SceneDocument::validate() const { return validate_text(text_); }

Scene SceneDocument::scene() const { return io::parse_scene(text_, path_.empty() ? "scene.yaml" : path_, base_dir()); }

std::string SceneDocument::base_dir() const {
    if (path_.empty()) return "";
    return fs::path(path_).parent_path().string();
}

std::string SceneDocument::save(const std::string& path) {
    const std::string target = path.empty() ? path_ : path;
    if (target.empty()) return "no file name to save to";
    {
        std::ofstream out(target, std::ios::binary | std::ios::trunc);
        out << text_;
        out.close();
        if (!out) return target + ": cannot be written";
    }
    path_ = target;
    modified_ = false;
    return "";
}

std::string SceneDocument::emitted_text() const {
    std::string head = io::leading_comments(text_);
    if (!head.empty()) head += "\n";
    return head + dump(root_) + "\n";
}

void SceneDocument::reemit() {
    text_ = emitted_text();
    root_.reset(YAML::Load(text_));
    reformatted_ = true;
}

// --- editing ------------------------------------------------------------------------------------

YAML::Node SceneDocument::node(const std::string& path) const {
    YAML::Node n = root_;
    std::vector<PathStep> steps;
    try {
        steps = parse_path(path);
    } catch (const std::exception&) {
        return YAML::Node(YAML::NodeType::Undefined);
    }
    for (const PathStep& s : steps) {
        const YAML::Node& c = n;  // const access: looking does not add keys
        if (!s.key.empty()) {
            if (!c.IsMap() || !c[s.key]) return YAML::Node(YAML::NodeType::Undefined);
            n.reset(c[s.key]);  // rebinds (operator= would overwrite the node in the tree)
        } else {
            if (!c.IsSequence() || s.index >= c.size()) return YAML::Node(YAML::NodeType::Undefined);
            n.reset(c[s.index]);
        }
    }
    return n;
}

std::string SceneDocument::value(const std::string& path) const {
    const YAML::Node n = node(path);
    if (!n.IsDefined()) return "";
    if (n.IsScalar()) return n.Scalar();
    return flow_text(n);
}

std::string SceneDocument::set(const std::string& path, const std::string& value) {
    YAML::Node v;
    try {
        v = YAML::Load(value);
    } catch (const YAML::Exception& e) {
        return "'" + value + "' is not a YAML value: " + e.msg;
    }
    if (!v.IsDefined() || v.IsNull()) return "an empty value: remove the key instead";
    return replace(path, v);
}

std::string SceneDocument::replace(const std::string& path, const YAML::Node& value) {
    std::vector<PathStep> steps;
    try {
        steps = parse_path(path);
    } catch (const std::exception& e) {
        return e.what();
    }
    if (steps.empty()) return "no path";
    const YAML::Node old = node(path);
    // In place: the old value's text replaced by the new one's, every other byte kept.
    if (old.IsDefined() && old.Mark().pos >= 0) {
        const std::size_t pos = static_cast<std::size_t>(old.Mark().pos);
        const std::size_t end = span_end(text_, pos, old);
        const std::string repl = flow_text(value);
        if (end != std::string::npos && repl.find('\n') == std::string::npos) {
            const std::string text = text_.substr(0, pos) + repl + text_.substr(end);
            try {
                const YAML::Node root = YAML::Load(text);
                SceneDocument probe;
                probe.root_.reset(root);
                if (dump(probe.node(path)) == dump(value)) {
                    text_ = text;
                    root_.reset(root);
                    modified_ = true;
                    return "";
                }
            } catch (const YAML::Exception&) {
                // not in place after all: written anew below
            }
        }
    }
    // The tree changed and written anew.
    std::string parent_path;
    for (std::size_t i = 0; i + 1 < steps.size(); ++i)
        parent_path =
            steps[i].key.empty() ? item_path(parent_path, steps[i].index) : child_path(parent_path, steps[i].key);
    YAML::Node parent = steps.size() == 1 ? root_ : node(parent_path);
    const PathStep& last = steps.back();
    if (!last.key.empty()) {
        if (!parent.IsMap())
            return "'" + (parent_path.empty() ? std::string("the scene") : parent_path) + "' is not a map";
        parent[last.key] = YAML::Clone(value);
    } else {
        if (!parent.IsSequence() || last.index >= parent.size()) return "'" + path + "': no such list item";
        parent[last.index] = YAML::Clone(value);
    }
    modified_ = true;
    reemit();
    return "";
}

std::string SceneDocument::remove(const std::string& path) {
    std::vector<PathStep> steps;
    try {
        steps = parse_path(path);
    } catch (const std::exception& e) {
        return e.what();
    }
    if (steps.empty() || !node(path).IsDefined()) return "'" + path + "': not in the scene";
    const std::size_t cut =
        path.size() - (steps.back().key.empty() ? path.size() - path.rfind('[') : steps.back().key.size());
    std::string parent_path = path.substr(0, cut);
    if (!parent_path.empty() && parent_path.back() == '.') parent_path.pop_back();
    YAML::Node parent = parent_path.empty() ? root_ : node(parent_path);
    if (!steps.back().key.empty()) {
        parent.remove(steps.back().key);
    } else {
        YAML::Node list(YAML::NodeType::Sequence);
        list.SetStyle(parent.Style());
        for (std::size_t i = 0; i < parent.size(); ++i)
            if (i != steps.back().index) list.push_back(YAML::Clone(parent[i]));
        if (parent_path.empty()) return "the scene is not a list";
        return replace(parent_path, list);
    }
    modified_ = true;
    reemit();
    return "";
}

std::string SceneDocument::duplicate(const std::string& path) {
    const std::size_t open = path.rfind('[');
    if (open == std::string::npos || path.back() != ']') return "";
    const std::string list_path = path.substr(0, open);
    const YAML::Node list = node(list_path);
    const YAML::Node item = node(path);
    if (!list.IsSequence() || !item.IsDefined()) return "";
    YAML::Node copy = YAML::Clone(item);
    if (copy.IsMap() && copy["name"] && copy["name"].IsScalar()) {
        auto taken = [&](const std::string& name) {
            for (std::size_t i = 0; i < list.size(); ++i)
                if (list[i].IsMap() && list[i]["name"] && list[i]["name"].IsScalar() &&
                    list[i]["name"].Scalar() == name)
                    return true;
            return false;
        };
        std::string name = copy["name"].Scalar() + "_copy";
        for (int k = 2; taken(name); ++k) name = copy["name"].Scalar() + "_copy" + std::to_string(k);
        copy["name"] = name;
    }
    YAML::Node bigger = YAML::Clone(list);
    bigger.push_back(copy);
    if (!replace(list_path, bigger).empty()) return "";
    return item_path(list_path, node(list_path).size() - 1);
}

std::string SceneDocument::set_text(const std::string& text) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        return e.what();
    }
    text_ = text;
    root_.reset(root);
    modified_ = true;
    reformatted_ = false;
    return "";
}

// --- models -------------------------------------------------------------------------------------

std::vector<std::string> SceneDocument::model_entries(catalog::Family family) const {
    const std::string key = "models." + family_key(family);
    const YAML::Node n = node(key);
    if (!n.IsDefined() || n.IsNull()) return {};
    if (!n.IsSequence()) return {key};
    std::vector<std::string> entries;
    for (std::size_t i = 0; i < n.size(); ++i) entries.push_back(item_path(key, i));
    return entries;
}

std::string SceneDocument::model_name(const std::string& entry) const {
    const YAML::Node n = node(entry);
    if (n.IsScalar()) return n.Scalar();
    if (n.IsMap() && n["name"] && n["name"].IsScalar()) return n["name"].Scalar();
    return "";
}

std::vector<ParameterField> SceneDocument::model_parameters(const std::string& entry) const {
    std::vector<PathStep> steps;
    try {
        steps = parse_path(entry);
    } catch (const std::exception&) {
        return {};
    }
    if (steps.size() < 2 || steps[0].key != "models") return {};
    const auto family = family_of_key(steps[1].key);
    if (!family) return {};
    const catalog::ModelInfo* info = catalog::find_model(*family, model_name(entry));
    if (!info) return {};
    std::vector<ParameterField> fields;
    for (const catalog::ParameterInfo& p : info->parameters)
        fields.push_back({p, value(entry + ".parameters." + p.name)});
    return fields;
}

std::string SceneDocument::set_model_parameter(const std::string& entry, const std::string& parameter,
                                               const std::string& value) {
    const YAML::Node n = node(entry);
    if (!n.IsDefined()) return "'" + entry + "': not in the scene";
    const std::string at = entry + ".parameters." + parameter;
    if (value.empty()) return node(at).IsDefined() ? remove(at) : "";
    if (n.IsScalar()) return set(entry, "{name: " + n.Scalar() + ", parameters: {" + parameter + ": " + value + "}}");
    if (!node(entry + ".parameters").IsDefined())
        return set(entry + ".parameters", "{" + parameter + ": " + value + "}");
    return set(at, value);
}

std::string SceneDocument::set_model_name(const std::string& entry, const std::string& name) {
    const YAML::Node n = node(entry);
    if (n.IsScalar() || !n.IsDefined()) return set(entry, name);
    YAML::Node m(YAML::NodeType::Map);
    m["name"] = name;
    return replace(entry, m);
}

std::string SceneDocument::add_model(catalog::Family family, const std::string& name) {
    const catalog::ModelInfo* info = catalog::find_model(family, name);
    if (!info) return "";
    const std::string key = "models." + family_key(family);
    if (!node("models").IsDefined() && !set("models", "{}").empty()) return "";
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    const YAML::Node old = node(key);
    if (old.IsSequence()) {
        list.reset(YAML::Clone(old));
    } else if (old.IsDefined() && !old.IsNull()) {
        list.push_back(YAML::Clone(old));
    } else if (info->role == catalog::Role::Additive) {
        // Without the family the reader takes the Scene's default contact model: keep it.
        const Scene defaults;
        const std::vector<ModelSpec>& d = family == catalog::Family::ParticleParticle ? defaults.particle_particle
                                          : family == catalog::Family::ParticleWall   ? defaults.particle_wall
                                          : family == catalog::Family::SolidBond      ? defaults.solid_bond
                                                                                      : defaults.external_fields;
        for (const ModelSpec& m : d) list.push_back(m.name);
    }
    list.push_back(name);
    if (!replace(key, list).empty()) return "";
    return item_path(key, node(key).size() - 1);
}

std::optional<SceneDocument::TimeStepAdvice> SceneDocument::time_step_advice() const {
    try {
        const Scene s = scene();
        const run::TimeStepAdvice a = run::time_step_advice(s);
        if (!std::isfinite(a.rayleigh_time)) return std::nullopt;
        return TimeStepAdvice{a.rayleigh_time, a.largest_step, s.time_step};
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace kiesel::gui
