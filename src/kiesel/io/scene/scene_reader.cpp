#include "kiesel/io/scene/scene_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <utility>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/catalog/plugin_loader.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/io/scene/stl_reader.hpp"

namespace kiesel::io {
namespace {

namespace fs = std::filesystem;

// Guards against input that would exhaust memory instead of failing cleanly.
constexpr std::int64_t kMaxLatticeParticles = 100'000'000;
constexpr std::int64_t kMaxPlaneSubdivisions = 1000;
constexpr std::int64_t kMaxCylinderSegments = 100'000;

// A YAML node together with where it is: its dotted path and its line.
struct Field {
    YAML::Node node;
    std::string path;
    int line = 0;      // 1-based line of the value; the key's line when the value is empty or absent
    int key_line = 0;  // 1-based line of the key (of the item, for list elements)
    bool present = false;
};

// A map whose keys were checked against the allowed ones (no unknown, no duplicate keys).
struct MapView {
    Field self;
    std::vector<std::pair<std::string, Field>> entries;

    const Field* find(const std::string& key) const {
        for (const auto& [k, f] : entries)
            if (k == key) return &f;
        return nullptr;
    }
    // The entry, or an absent Field whose line is that of the map's key (for "missing" errors).
    Field get(const std::string& key) const {
        if (const Field* f = find(key)) return *f;
        Field f;
        f.path = self.path.empty() ? key : self.path + "." + key;
        f.line = f.key_line = self.key_line;
        return f;
    }
    bool has(const std::string& key) const { return find(key) != nullptr; }
};

std::string join(const std::vector<std::string>& items) {
    std::string s;
    for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
    return s;
}

int mark_line(const YAML::Node& n, int fallback) {
    if (!n.IsDefined()) return fallback;
    const YAML::Mark m = n.Mark();
    return m.is_null() ? fallback : m.line + 1;
}

std::string describe(const YAML::Node& n) {
    switch (n.Type()) {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return "'" + n.Scalar() + "'";
        case YAML::NodeType::Sequence:
            return fmt::format("a list of {} item{}", n.size(), n.size() == 1 ? "" : "s");
        case YAML::NodeType::Map:
            return "a map";
        default:
            return "an undefined value";
    }
}

std::string trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(b, e - b + 1));
}

// Locale-independent, whole-string number parsing (strtod depends on the locale).
std::optional<double> parse_double(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::uint64_t> parse_uint(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

// Portable uniform double in [0, 1): the top 53 bits of the 64-bit draw. Not
// std::uniform_real_distribution, whose algorithm differs between standard
// libraries, so the same seed gives the same scene everywhere.
double uniform01(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

class Parser {
public:
    Parser(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

    Scene run(const YAML::Node& root);

private:
    [[noreturn]] void fail(int line, const std::string& path, const std::string& why) const {
        throw InputError(file_, line, path, why);
    }
    [[noreturn]] void fail(const Field& f, const std::string& why) const { fail(f.line, f.path, why); }
    [[noreturn]] void missing(const Field& f) const { fail(f.line, f.path, "missing required field"); }

    // --- generic conversions -------------------------------------------------
    MapView map(const Field& f, const std::vector<std::string>& allowed) const;
    std::vector<Field> list(const Field& f) const;
    Field required(const MapView& m, const std::string& key) const {
        Field f = m.get(key);
        if (!f.present) missing(f);
        return f;
    }
    double number(const Field& f) const;
    double positive(const Field& f) const;
    double non_negative(const Field& f) const;
    Vec3 vec3(const Field& f) const;
    std::string name(const Field& f) const;
    bool boolean(const Field& f) const;
    std::int64_t integer(const Field& f, std::int64_t min, std::int64_t max) const;
    std::uint64_t seed(const Field& f) const;
    std::string resolve(const std::string& path) const;

    // --- sections -------------------------------------------------------------
    void read_simulation(const Field& f);
    void read_materials(const Field& f);
    Interaction read_interaction(const MapView& m, const Interaction& defaults) const;
    void read_interactions(const Field& f);
    void read_plugins(const Field& f);
    ModelSpec read_model(const Field& f, catalog::Family family) const;
    std::vector<ModelSpec> read_model_list(const Field& f, catalog::Family family) const;
    void read_models(const Field& f);
    void check_model_needs() const;
    void read_contact_detection(const Field& f);
    void read_domain(const Field& f);
    int material_ref(const Field& f) const;
    void read_particles(const Field& f);
    void read_list_block(const Field& f);
    void read_csv_block(const Field& f);
    void read_lattice_block(const Field& f);
    void read_walls(const Field& f);
    geometry::TriangleMesh read_wall_shape(const std::string& kind, const Field& f) const;

    std::string file_;
    std::string base_dir_;
    Scene scene_;
    std::vector<int> material_lines_;  // line of each material's entry
    int models_line_ = 0;              // line of the `models` section (0: absent)
};

MapView Parser::map(const Field& f, const std::vector<std::string>& allowed) const {
    if (!f.node.IsMap()) fail(f, "expected a map with keys " + join(allowed) + ", got " + describe(f.node));
    MapView m;
    m.self = f;
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
        // A copy: `it->` returns a proxy that dies with the full expression, so a reference to its
        // `first` dangles (found by the fuzzer, ASan stack-use-after-scope).
        const YAML::Node key = it->first;
        const int key_line = mark_line(key, f.line);
        const std::string k = key.IsScalar() ? key.Scalar() : std::string();
        const std::string path = f.path.empty() ? k : f.path + "." + k;
        if (!key.IsScalar()) fail(key_line, f.path, "keys must be plain names, got " + describe(key));
        bool known = false;
        for (const auto& a : allowed) known = known || a == k;
        if (!known) fail(key_line, path, "unknown key '" + k + "'; allowed keys: " + join(allowed));
        if (const Field* first = m.find(k))
            fail(key_line, path, fmt::format("duplicate key '{}' (first given at line {})", k, first->key_line));
        Field child;
        child.node = it->second;
        child.path = path;
        child.key_line = key_line;
        child.line = it->second.IsNull() ? key_line : mark_line(it->second, key_line);
        child.present = true;
        m.entries.emplace_back(k, std::move(child));
    }
    return m;
}

std::vector<Field> Parser::list(const Field& f) const {
    if (!f.node.IsSequence()) fail(f, "expected a list, got " + describe(f.node));
    std::vector<Field> items;
    std::size_t i = 0;
    for (YAML::const_iterator it = f.node.begin(); it != f.node.end(); ++it) {
        const YAML::Node n = *it;
        Field item;
        item.node = n;
        item.path = fmt::format("{}[{}]", f.path, i++);
        item.line = item.key_line = n.IsNull() ? f.line : mark_line(n, f.line);
        item.present = true;
        items.push_back(std::move(item));
    }
    return items;
}

double Parser::number(const Field& f) const {
    if (!f.node.IsScalar()) fail(f, "expected a number, got " + describe(f.node));
    const auto v = parse_double(f.node.Scalar());
    if (!v) fail(f, "expected a number, got " + describe(f.node));
    if (!std::isfinite(*v)) fail(f, "expected a finite number, got " + describe(f.node));
    return *v;
}

double Parser::positive(const Field& f) const {
    const double v = number(f);
    if (!(v > 0)) fail(f, fmt::format("must be > 0, got {}", v));
    return v;
}

double Parser::non_negative(const Field& f) const {
    const double v = number(f);
    if (v < 0) fail(f, fmt::format("must be >= 0, got {}", v));
    return v;
}

Vec3 Parser::vec3(const Field& f) const {
    const char* want = "expected a list of 3 numbers";
    if (!f.node.IsSequence() || f.node.size() != 3) fail(f, std::string(want) + ", got " + describe(f.node));
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        const YAML::Node n = f.node[static_cast<std::size_t>(i)];
        const auto x = n.IsScalar() ? parse_double(n.Scalar()) : std::nullopt;
        if (!x || !std::isfinite(*x)) fail(f, fmt::format("{}, element {} is {}", want, i, describe(n)));
        v[i] = *x;
    }
    return v;
}

std::string Parser::name(const Field& f) const {
    if (!f.node.IsScalar() || trim(f.node.Scalar()).empty()) fail(f, "expected a name, got " + describe(f.node));
    return f.node.Scalar();
}

bool Parser::boolean(const Field& f) const {
    bool v = false;
    if (!f.node.IsScalar() || !YAML::convert<bool>::decode(f.node, v))
        fail(f, "expected true or false, got " + describe(f.node));
    return v;
}

std::int64_t Parser::integer(const Field& f, std::int64_t min, std::int64_t max) const {
    const auto v = f.node.IsScalar() ? parse_int(f.node.Scalar()) : std::nullopt;
    if (!v) fail(f, "expected an integer, got " + describe(f.node));
    if (*v < min || *v > max) fail(f, fmt::format("must be between {} and {}, got {}", min, max, *v));
    return *v;
}

std::uint64_t Parser::seed(const Field& f) const {
    const auto v = f.node.IsScalar() ? parse_uint(f.node.Scalar()) : std::nullopt;
    if (!v) fail(f, "expected a non-negative integer, got " + describe(f.node));
    return *v;
}

std::string Parser::resolve(const std::string& path) const {
    const fs::path p(path);
    if (p.is_absolute() || base_dir_.empty()) return p.lexically_normal().string();
    return (fs::path(base_dir_) / p).lexically_normal().string();
}

// --- sections -------------------------------------------------------------------

void Parser::read_simulation(const Field& f) {
    const MapView m = map(f, {"time_step", "end_time", "save_interval", "seed", "device", "initial_temperature"});
    if (m.has("initial_temperature")) scene_.initial_temperature = positive(m.get("initial_temperature"));
    scene_.time_step = positive(required(m, "time_step"));
    scene_.end_time = positive(required(m, "end_time"));
    scene_.save_interval = positive(required(m, "save_interval"));
    if (m.has("seed")) scene_.seed = seed(m.get("seed"));
    if (m.has("device")) {
        const Field d = m.get("device");
        const std::string v = name(d);
        if (v != "cpu" && v != "gpu" && v != "device-host")
            fail(d, "unknown device '" + v + "' (valid: cpu, gpu, device-host)");
        scene_.device = v;
    }
}

void Parser::read_materials(const Field& f) {
    const std::vector<Field> items = list(f);
    if (items.empty()) fail(f, "at least one material is required");
    std::vector<int> name_lines;
    for (const Field& item : items) {
        const MapView m = map(item, {"name", "density", "youngs_modulus", "poisson_ratio", "properties"});
        Material mat;
        const Field name_f = required(m, "name");
        mat.name = name(name_f);
        const int existing = scene_.material_index(mat.name);
        if (existing >= 0)
            fail(name_f, fmt::format("duplicate material name '{}' (first defined at line {})", mat.name,
                                     name_lines[static_cast<std::size_t>(existing)]));
        mat.density = positive(required(m, "density"));
        mat.youngs_modulus = positive(required(m, "youngs_modulus"));
        const Field nu_f = required(m, "poisson_ratio");
        mat.poisson_ratio = number(nu_f);
        if (!(mat.poisson_ratio > -1 && mat.poisson_ratio < 0.5))
            fail(nu_f, fmt::format("must lie in (-1, 0.5), got {}", mat.poisson_ratio));
        if (m.has("properties")) {
            const Field props = m.get("properties");
            if (!props.node.IsMap()) fail(props, "expected a map of named numbers, got " + describe(props.node));
            for (auto it = props.node.begin(); it != props.node.end(); ++it) {
                Field p;
                p.node = it->second;
                const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
                p.path = props.path + "." + key;
                p.key_line = mark_line(it->first, props.line);
                p.line = it->second.IsNull() ? p.key_line : mark_line(it->second, p.key_line);
                p.present = true;
                if (!it->first.IsScalar() || key.empty())
                    fail(p.key_line, props.path, "property names must be plain names");
                if (mat.properties.count(key)) fail(p.key_line, p.path, "duplicate property '" + key + "'");
                mat.properties[key] = number(p);
            }
        }
        scene_.materials.push_back(std::move(mat));
        name_lines.push_back(name_f.line);
        material_lines_.push_back(item.line);
    }
}

int Parser::material_ref(const Field& f) const {
    const std::string n = name(f);
    const int index = scene_.material_index(n);
    if (index < 0) {
        std::vector<std::string> known;
        for (const auto& m : scene_.materials) known.push_back(m.name);
        fail(f, "unknown material '" + n + "'; known materials: " + join(known));
    }
    return index;
}

Interaction Parser::read_interaction(const MapView& m, const Interaction& defaults) const {
    Interaction x = defaults;
    if (m.has("restitution")) {
        const Field e = m.get("restitution");
        x.restitution = number(e);
        if (!(x.restitution > 0 && x.restitution <= 1))
            fail(e, fmt::format("must lie in (0, 1], got {}", x.restitution));
    }
    if (m.has("sliding_friction")) x.sliding_friction = non_negative(m.get("sliding_friction"));
    if (m.has("rolling_friction")) x.rolling_friction = non_negative(m.get("rolling_friction"));
    return x;
}

void Parser::read_interactions(const Field& f) {
    const MapView m = map(f, {"default", "pairs"});
    const std::vector<std::string> keys = {"restitution", "sliding_friction", "rolling_friction"};
    if (m.has("default")) scene_.interactions.fallback = read_interaction(map(m.get("default"), keys), Interaction{});
    if (!m.has("pairs")) return;
    std::map<std::pair<int, int>, int> first_line;
    for (const Field& item : list(m.get("pairs"))) {
        std::vector<std::string> pair_keys = keys;
        pair_keys.insert(pair_keys.begin(), "materials");
        const MapView pm = map(item, pair_keys);
        const Field names = required(pm, "materials");
        if (!names.node.IsSequence() || names.node.size() != 2)
            fail(names, "expected a list of 2 material names, got " + describe(names.node));
        const std::vector<Field> two = list(names);
        const int a = material_ref(two[0]);
        const int b = material_ref(two[1]);
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        if (auto it = first_line.find(key); it != first_line.end())
            fail(names, fmt::format("duplicate pair ({}, {}) (first given at line {})", scene_.materials[a].name,
                                    scene_.materials[b].name, it->second));
        first_line[key] = names.line;
        scene_.interactions.pairs[key] = read_interaction(pm, scene_.interactions.fallback);
    }
}

ModelSpec Parser::read_model(const Field& f, catalog::Family family) const {
    ModelSpec spec;
    Field name_f = f;
    std::optional<MapView> params;
    if (f.node.IsMap()) {
        const MapView m = map(f, {"name", "parameters"});
        name_f = required(m, "name");
        if (m.has("parameters")) {
            const Field p = m.get("parameters");
            if (!p.node.IsMap()) fail(p, "expected a map of parameter values, got " + describe(p.node));
            params = MapView{};
            params->self = p;  // keys are checked below against the model's own list
        }
    } else if (!f.node.IsScalar()) {
        fail(f, "expected a model name or a map {name: ..., parameters: {...}}, got " + describe(f.node));
    }
    spec.name = name(name_f);
    const catalog::ModelInfo* info = catalog::find_model(family, spec.name);
    if (!info) {
        std::vector<std::string> valid;
        for (const auto& m : catalog::model_catalog())
            if (m.family == family) valid.push_back(m.name);
        fail(name_f,
             "unknown " + catalog::family_name(family) + " model '" + spec.name + "'; valid models: " + join(valid));
    }
    // Every parameter gets its catalog default so that the models see a complete set.
    std::vector<std::string> valid;
    for (const auto& p : info->parameters) {
        spec.parameters[p.name] = p.default_value;
        valid.push_back(p.name);
    }
    if (params) {
        const Field& p = params->self;
        for (auto it = p.node.begin(); it != p.node.end(); ++it) {
            const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
            Field v;
            v.node = it->second;
            v.path = p.path + "." + key;
            v.key_line = mark_line(it->first, p.line);
            v.line = it->second.IsNull() ? v.key_line : mark_line(it->second, v.key_line);
            v.present = true;
            bool known = false;
            for (const auto& n : valid) known = known || n == key;
            if (!known)
                fail(v.key_line, v.path,
                     "unknown parameter '" + key + "' of model '" + spec.name + "'; " +
                         (valid.empty() ? std::string("this model has no parameters")
                                        : "valid parameters: " + join(valid)));
            spec.parameters[key] = number(v);
            for (const auto& info_p : info->parameters)
                if (info_p.name == key && !catalog::satisfies(info_p.constraint, spec.parameters[key]))
                    fail(v, fmt::format("parameter '{}' of model '{}' must be {}, got {}", key, spec.name,
                                        catalog::constraint_text(info_p.constraint), spec.parameters[key]));
        }
    }
    return spec;
}

// A family's models: one model, or a list of them.
std::vector<ModelSpec> Parser::read_model_list(const Field& f, catalog::Family family) const {
    std::vector<ModelSpec> specs;
    if (f.node.IsSequence()) {
        for (const Field& item : list(f)) specs.push_back(read_model(item, family));
        if (specs.empty()) fail(f, "expected at least one model");
    } else {
        specs.push_back(read_model(f, family));
    }
    int contact_line = 0;
    std::string contact_name;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const catalog::ModelInfo* info = catalog::find_model(family, specs[i].name);
        for (std::size_t k = 0; k < i; ++k)
            if (specs[k].name == specs[i].name) fail(f, "model '" + specs[i].name + "' is named twice");
        if (family != catalog::Family::ExternalField && info->role == catalog::Role::Contact) {
            if (!contact_name.empty())
                fail(f, "two contact models, '" + contact_name + "' and '" + specs[i].name +
                            "': a family has one contact model, plus any number of additive ones");
            contact_name = specs[i].name;
            contact_line = f.line;
        }
    }
    if (family != catalog::Family::ExternalField && contact_name.empty()) {
        std::vector<std::string> contact;
        for (const auto& m : catalog::model_catalog())
            if (m.family == family && m.role == catalog::Role::Contact) contact.push_back(m.name);
        fail(f, "no contact model: name one of " + join(contact) + " besides the additive models");
    }
    (void)contact_line;
    return specs;
}

void Parser::read_plugins(const Field& f) {
    for (const Field& item : list(f)) {
        const std::string path = resolve(name(item));
        try {
            catalog::load_plugin(path);
        } catch (const std::exception& e) {
            fail(item, e.what());
        }
    }
}

void Parser::read_models(const Field& f) {
    models_line_ = f.line;
    const MapView m = map(f, {"particle_particle", "particle_wall", "external_fields"});
    if (m.has("particle_particle"))
        scene_.particle_particle = read_model_list(m.get("particle_particle"), catalog::Family::ParticleParticle);
    if (m.has("particle_wall"))
        scene_.particle_wall = read_model_list(m.get("particle_wall"), catalog::Family::ParticleWall);
    if (m.has("external_fields"))
        scene_.external_fields = read_model_list(m.get("external_fields"), catalog::Family::ExternalField);
}

// Every material a particle or wall uses must carry the properties its
// models need; a run whose models exchange heat needs heat capacities.
void Parser::check_model_needs() const {
    std::vector<bool> particle_material(scene_.materials.size()), wall_material(scene_.materials.size());
    for (const ParticleInit& p : scene_.particles) particle_material[static_cast<std::size_t>(p.material)] = true;
    for (const WallSpec& w : scene_.walls) wall_material[static_cast<std::size_t>(w.material)] = true;
    const auto need = [&](const std::string& model, const std::string& family, const catalog::PropertyInfo& prop,
                          const std::vector<bool>& used) {
        for (std::size_t i = 0; i < scene_.materials.size(); ++i) {
            if (!used[i] || scene_.materials[i].properties.count(prop.name)) continue;
            fail(material_lines_[i], "materials." + scene_.materials[i].name + ".properties",
                 fmt::format("material '{}' lacks property '{}' [{}] ({}), needed by the {} model '{}'",
                             scene_.materials[i].name, prop.name, prop.unit.empty() ? "-" : prop.unit, prop.description,
                             family, model));
        }
    };
    bool heat = false;
    const std::pair<const std::vector<ModelSpec>*, catalog::Family> families[] = {
        {&scene_.particle_particle, catalog::Family::ParticleParticle},
        {&scene_.particle_wall, catalog::Family::ParticleWall},
        {&scene_.external_fields, catalog::Family::ExternalField}};
    for (const auto& [specs, family] : families) {
        for (const ModelSpec& spec : *specs) {
            const catalog::ModelInfo* info = catalog::find_model(family, spec.name);
            if (!info) continue;
            heat = heat || info->exchanges_heat;
            for (const catalog::PropertyInfo& prop : info->material_properties) {
                need(spec.name, catalog::family_name(family), prop, particle_material);
                // Wall models read the wall's material too.
                if (family == catalog::Family::ParticleWall)
                    need(spec.name, catalog::family_name(family), prop, wall_material);
            }
        }
    }
    if (heat) {
        const catalog::PropertyInfo cp{"heat_capacity", "J/(kg K)", "specific heat capacity"};
        need("(temperature update)", "thermal", cp, particle_material);
    }
}

void Parser::read_contact_detection(const Field& f) {
    const MapView m = map(f, {"skin", "skin_start"});
    ContactDetection d;
    if (m.has("skin")) {
        const Field s = m.get("skin");
        if (s.node.IsScalar() && s.node.Scalar() == "auto") {
            d.auto_skin = true;
        } else {
            if (!s.node.IsScalar() || !parse_double(s.node.Scalar()))
                fail(s, "expected 'auto' or a number > 0, got " + describe(s.node));
            d.auto_skin = false;
            d.skin_factor = positive(s);
        }
    }
    if (m.has("skin_start")) {
        const Field s = m.get("skin_start");
        if (!d.auto_skin) fail(s, "skin_start applies only to 'skin: auto'");
        d.skin_factor = positive(s);
    }
    scene_.detection = d;
}

void Parser::read_domain(const Field& f) {
    const MapView m = map(f, {"min", "max"});
    const Vec3 lo = vec3(required(m, "min"));
    const Field max_f = required(m, "max");
    const Vec3 hi = vec3(max_f);
    for (int i = 0; i < 3; ++i)
        if (!(hi[i] > lo[i])) fail(max_f, fmt::format("max must exceed min in every component (component {})", i));
    scene_.domain = {true, lo, hi};
}

// Particle-block defaults: material, radius and contact_radius written once for the items.
struct BlockDefaults {
    std::optional<int> material;
    std::optional<double> radius;
    std::optional<std::pair<double, Field>> contact_radius;
};

void Parser::read_particles(const Field& f) {
    for (const Field& block : list(f)) {
        const MapView m = map(block, {"list", "csv", "lattice"});
        if (m.entries.size() != 1)
            fail(m.entries.empty() ? block : m.entries[1].second,
                 "each particle block has exactly one of the keys list, csv, lattice");
        const auto& [kind, body] = m.entries.front();
        if (kind == "list")
            read_list_block(body);
        else if (kind == "csv")
            read_csv_block(body);
        else
            read_lattice_block(body);
    }
}

void Parser::read_list_block(const Field& f) {
    const MapView m = map(f, {"material", "radius", "contact_radius", "temperature", "items"});
    BlockDefaults d;
    const real block_temperature = m.has("temperature") ? positive(m.get("temperature")) : 0;
    if (m.has("material")) d.material = material_ref(m.get("material"));
    if (m.has("radius")) d.radius = positive(m.get("radius"));
    if (m.has("contact_radius")) d.contact_radius = {{positive(m.get("contact_radius")), m.get("contact_radius")}};
    for (const Field& item : list(required(m, "items"))) {
        const MapView im = map(item, {"position", "velocity", "angular_velocity", "orientation", "radius",
                                      "contact_radius", "material", "temperature"});
        ParticleInit p;
        p.temperature = im.has("temperature") ? positive(im.get("temperature")) : block_temperature;
        p.position = vec3(required(im, "position"));
        if (im.has("velocity")) p.velocity = vec3(im.get("velocity"));
        if (im.has("angular_velocity")) p.angular_velocity = vec3(im.get("angular_velocity"));
        if (im.has("orientation")) {
            const Field q = im.get("orientation");
            const char* want = "expected a list of 4 numbers (w, x, y, z), not all zero";
            if (!q.node.IsSequence() || q.node.size() != 4) fail(q, std::string(want) + ", got " + describe(q.node));
            double c[4];
            for (std::size_t i = 0; i < 4; ++i) {
                const YAML::Node n = q.node[i];
                const auto x = n.IsScalar() ? parse_double(n.Scalar()) : std::nullopt;
                if (!x || !std::isfinite(*x)) fail(q, fmt::format("{}; element {} is {}", want, i, describe(n)));
                c[i] = *x;
            }
            if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) fail(q, want);
            p.orientation = normalized(Quat{c[0], c[1], c[2], c[3]});
        }
        if (im.has("material"))
            p.material = material_ref(im.get("material"));
        else if (d.material)
            p.material = *d.material;
        else
            fail(im.get("material").line, im.get("material").path,
                 "missing required field (no material here and no default material in the block)");
        if (im.has("radius"))
            p.radius = positive(im.get("radius"));
        else if (d.radius)
            p.radius = *d.radius;
        else
            fail(im.get("radius").line, im.get("radius").path,
                 "missing required field (no radius here and no default radius in the block)");
        std::optional<Field> cr_field;
        if (im.has("contact_radius")) {
            cr_field = im.get("contact_radius");
            p.contact_radius = positive(*cr_field);
        } else if (d.contact_radius) {
            cr_field = d.contact_radius->second;
            p.contact_radius = d.contact_radius->first;
        } else {
            p.contact_radius = p.radius;
        }
        if (p.contact_radius < p.radius)
            fail(*cr_field, fmt::format("contact_radius {} is smaller than radius {} (of {})", p.contact_radius,
                                        p.radius, item.path));
        scene_.particles.push_back(p);
    }
}

void Parser::read_csv_block(const Field& f) {
    const MapView m = map(f, {"file", "material", "radius", "contact_radius", "columns"});
    static const std::vector<std::string> known = {
        "x",        "y",  "z",  "vx", "vy", "vz",         "wx", "wy", "wz", "radius", "contact_radius",
        "material", "qw", "qx", "qy", "qz", "temperature"};
    BlockDefaults d;
    if (m.has("material")) d.material = material_ref(m.get("material"));
    if (m.has("radius")) d.radius = positive(m.get("radius"));
    if (m.has("contact_radius")) d.contact_radius = {{positive(m.get("contact_radius")), m.get("contact_radius")}};

    const Field file_f = required(m, "file");
    const std::string path = resolve(name(file_f));
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(file_f, "CSV file '" + path + "' does not exist");
    if (!fs::is_regular_file(path, ec)) fail(file_f, "CSV file '" + path + "' is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(file_f, "cannot open CSV file '" + path + "': " + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) fail(file_f, "cannot read CSV file '" + path + "'");
    const std::string text = buffer.str();

    // Columns: given in the scene (file without header) or the file's first row.
    std::vector<std::string> columns;
    int columns_line = 0;  // CSV line of the header, 0 when the columns come from the scene
    auto check_columns = [&](auto&& on_error) {
        for (std::size_t i = 0; i < columns.size(); ++i) {
            bool ok = false;
            for (const auto& k : known) ok = ok || k == columns[i];
            if (!ok) on_error("unknown column '" + columns[i] + "'; known columns: " + join(known));
            for (std::size_t j = 0; j < i; ++j)
                if (columns[j] == columns[i]) on_error("duplicate column '" + columns[i] + "'");
        }
        for (const char* c : {"x", "y", "z"})
            if (std::find(columns.begin(), columns.end(), c) == columns.end())
                on_error(std::string("column '") + c + "' is required");
    };
    if (m.has("columns")) {
        const Field cf = m.get("columns");
        for (const Field& c : list(cf)) columns.push_back(name(c));
        check_columns([&](const std::string& why) { fail(cf, why); });
    }

    auto column = [&](const char* c) -> int {
        const auto it = std::find(columns.begin(), columns.end(), c);
        return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
    };
    auto fail_csv = [&](int line, const std::string& why) { throw InputError(path, line, f.path, why); };

    std::istringstream lines(text);
    std::string raw;
    int line_no = 0;
    bool have_columns = !columns.empty();
    int ix = -1, iy = -1, iz = -1, ivx = -1, ivy = -1, ivz = -1, iwx = -1, iwy = -1, iwz = -1, ir = -1, icr = -1,
        imat = -1, iqw = -1, iqx = -1, iqy = -1, iqz = -1, itemp = -1;
    auto locate = [&] {
        ix = column("x"), iy = column("y"), iz = column("z");
        ivx = column("vx"), ivy = column("vy"), ivz = column("vz");
        iwx = column("wx"), iwy = column("wy"), iwz = column("wz");
        ir = column("radius"), icr = column("contact_radius"), imat = column("material");
        iqw = column("qw"), iqx = column("qx"), iqy = column("qy"), iqz = column("qz");
        itemp = column("temperature");
        if (ir < 0 && !d.radius)
            fail(m.get("radius").line, m.get("radius").path,
                 "missing required field: the CSV file '" + path + "' has no radius column");
        if (imat < 0 && !d.material)
            fail(m.get("material").line, m.get("material").path,
                 "missing required field: the CSV file '" + path + "' has no material column");
    };
    if (have_columns) locate();

    while (std::getline(lines, raw)) {
        ++line_no;
        const std::string row = trim(raw);
        if (row.empty() || row.front() == '#') continue;
        std::vector<std::string> tokens;
        std::size_t pos = 0;
        while (pos < row.size()) {
            const auto b = row.find_first_not_of(", \t\r", pos);
            if (b == std::string::npos) break;
            const auto e = row.find_first_of(", \t\r", b);
            tokens.push_back(row.substr(b, e == std::string::npos ? std::string::npos : e - b));
            pos = e == std::string::npos ? row.size() : e;
        }
        if (!have_columns) {
            columns = tokens;
            columns_line = line_no;
            check_columns([&](const std::string& why) { fail_csv(columns_line, "header: " + why); });
            have_columns = true;
            locate();
            continue;
        }
        if (tokens.size() != columns.size())
            fail_csv(line_no,
                     fmt::format("expected {} values ({}), found {}", columns.size(), join(columns), tokens.size()));
        auto value = [&](int i, double fallback) {
            if (i < 0) return fallback;
            const auto v = parse_double(tokens[static_cast<std::size_t>(i)]);
            if (!v || !std::isfinite(*v))
                fail_csv(line_no,
                         fmt::format("column '{}': expected a number, got '{}'", columns[static_cast<std::size_t>(i)],
                                     tokens[static_cast<std::size_t>(i)]));
            return *v;
        };
        ParticleInit p;
        p.position = {value(ix, 0), value(iy, 0), value(iz, 0)};
        p.velocity = {value(ivx, 0), value(ivy, 0), value(ivz, 0)};
        p.angular_velocity = {value(iwx, 0), value(iwy, 0), value(iwz, 0)};
        p.radius = value(ir, d.radius.value_or(0));
        if (!(p.radius > 0)) fail_csv(line_no, fmt::format("radius must be > 0, got {}", p.radius));
        p.contact_radius = value(icr, d.contact_radius ? d.contact_radius->first : p.radius);
        p.temperature = value(itemp, 0);
        if (itemp >= 0 && !(p.temperature > 0))
            fail_csv(line_no, fmt::format("temperature must be > 0 K, got {}", p.temperature));
        if (p.contact_radius < p.radius)
            fail_csv(line_no, fmt::format("contact_radius {} is smaller than radius {}", p.contact_radius, p.radius));
        if (imat >= 0) {
            const std::string& t = tokens[static_cast<std::size_t>(imat)];
            p.material = scene_.material_index(t);
            if (p.material < 0) {
                const auto idx = parse_int(t);
                if (idx && *idx >= 0 && *idx < static_cast<std::int64_t>(scene_.materials.size())) {
                    p.material = static_cast<int>(*idx);
                } else {
                    std::vector<std::string> names;
                    for (const auto& mat : scene_.materials) names.push_back(mat.name);
                    fail_csv(line_no, fmt::format("column 'material': unknown material '{}'; known materials "
                                                  "(by name or 0-based index): {}",
                                                  t, join(names)));
                }
            }
        } else {
            p.material = *d.material;
        }
        if (iqw >= 0 || iqx >= 0 || iqy >= 0 || iqz >= 0) {
            const Quat q{value(iqw, 1), value(iqx, 0), value(iqy, 0), value(iqz, 0)};
            if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
                fail_csv(line_no, "orientation quaternion (qw, qx, qy, qz) is zero");
            p.orientation = normalized(q);
        }
        scene_.particles.push_back(p);
    }
    if (!have_columns) fail_csv(0, "no header row (and no 'columns' in the scene)");
}

void Parser::read_lattice_block(const Field& f) {
    const MapView m = map(f, {"material", "radius", "contact_radius", "origin", "spacing", "count", "jitter",
                              "velocity", "velocity_jitter", "seed", "temperature"});
    ParticleInit proto;
    if (m.has("temperature")) proto.temperature = positive(m.get("temperature"));
    proto.material = material_ref(required(m, "material"));
    proto.radius = positive(required(m, "radius"));
    proto.contact_radius = proto.radius;
    if (m.has("contact_radius")) {
        const Field cr = m.get("contact_radius");
        proto.contact_radius = positive(cr);
        if (proto.contact_radius < proto.radius)
            fail(cr, fmt::format("contact_radius {} is smaller than radius {}", proto.contact_radius, proto.radius));
    }
    const Vec3 origin = vec3(required(m, "origin"));
    const Field sf = required(m, "spacing");
    Vec3 spacing;
    if (sf.node.IsScalar()) {
        const double s = positive(sf);
        spacing = {s, s, s};
    } else {
        spacing = vec3(sf);
        for (int i = 0; i < 3; ++i)
            if (!(spacing[i] > 0)) fail(sf, fmt::format("every spacing must be > 0, got {}", spacing[i]));
    }
    const Field cf = required(m, "count");
    if (!cf.node.IsSequence() || cf.node.size() != 3)
        fail(cf, "expected a list of 3 positive integers, got " + describe(cf.node));
    std::int64_t count[3];
    std::int64_t total = 1;
    {
        const std::vector<Field> c = list(cf);
        for (int i = 0; i < 3; ++i) {
            count[i] = integer(c[static_cast<std::size_t>(i)], 1, kMaxLatticeParticles);
            total *= count[i];
            if (total > kMaxLatticeParticles)
                fail(cf, fmt::format("too many particles; at most {} per lattice", kMaxLatticeParticles));
        }
    }
    const double jitter = m.has("jitter") ? non_negative(m.get("jitter")) : 0.0;
    if (m.has("velocity")) proto.velocity = vec3(m.get("velocity"));
    const double vjitter = m.has("velocity_jitter") ? non_negative(m.get("velocity_jitter")) : 0.0;
    const std::uint64_t block_seed = m.has("seed") ? seed(m.get("seed")) : scene_.seed;

    // Six draws per particle, always (position then velocity), so that the
    // pattern for one amplitude does not depend on whether the other is zero.
    std::mt19937_64 gen(block_seed);
    scene_.particles.reserve(scene_.particles.size() + static_cast<std::size_t>(total));
    for (std::int64_t k = 0; k < count[2]; ++k)
        for (std::int64_t j = 0; j < count[1]; ++j)
            for (std::int64_t i = 0; i < count[0]; ++i) {
                ParticleInit p = proto;
                p.position = origin + Vec3{static_cast<real>(i) * spacing.x, static_cast<real>(j) * spacing.y,
                                           static_cast<real>(k) * spacing.z};
                Vec3 dx, dv;
                for (int c = 0; c < 3; ++c) dx[c] = jitter * (2 * uniform01(gen) - 1);
                for (int c = 0; c < 3; ++c) dv[c] = vjitter * (2 * uniform01(gen) - 1);
                p.position += dx;
                p.velocity += dv;
                scene_.particles.push_back(p);
            }
}

geometry::TriangleMesh Parser::read_wall_shape(const std::string& kind, const Field& f) const {
    // The shape functions may reject arguments themselves: report that at the shape, not as a crash.
    auto guarded = [&](auto&& make) -> geometry::TriangleMesh {
        geometry::TriangleMesh mesh;
        try {
            mesh = make();
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            fail(f, std::string("cannot build the ") + kind + ": " + e.what());
        }
        if (mesh.triangles.empty()) fail(f, "the " + kind + " has no triangles");
        return mesh;
    };
    if (kind == "plane") {
        const MapView m = map(f, {"center", "normal", "size", "subdivisions"});
        const Vec3 center = vec3(required(m, "center"));
        const Field nf = required(m, "normal");
        const Vec3 normal = vec3(nf);
        if (norm2(normal) == 0) fail(nf, "the normal must not be zero");
        const double size = positive(required(m, "size"));
        const int n =
            m.has("subdivisions") ? static_cast<int>(integer(m.get("subdivisions"), 1, kMaxPlaneSubdivisions)) : 1;
        return guarded([&] { return geometry::make_plane(center, normal / norm(normal), size, n); });
    }
    if (kind == "box") {
        const MapView m = map(f, {"min", "max", "open_top"});
        const Vec3 lo = vec3(required(m, "min"));
        const Field max_f = required(m, "max");
        const Vec3 hi = vec3(max_f);
        for (int i = 0; i < 3; ++i)
            if (!(hi[i] > lo[i])) fail(max_f, fmt::format("max must exceed min in every component (component {})", i));
        const bool open_top = m.has("open_top") ? boolean(m.get("open_top")) : false;
        return guarded([&] { return geometry::make_box(lo, hi, open_top); });
    }
    if (kind == "cylinder") {
        const MapView m = map(f, {"base", "axis", "radius", "height", "segments", "bottom_cap", "top_cap"});
        const Vec3 base = vec3(required(m, "base"));
        const Field af = required(m, "axis");
        const Vec3 axis = vec3(af);
        if (norm2(axis) == 0) fail(af, "the axis must not be zero");
        const double radius = positive(required(m, "radius"));
        const double height = positive(required(m, "height"));
        const int segments =
            m.has("segments") ? static_cast<int>(integer(m.get("segments"), 3, kMaxCylinderSegments)) : 64;
        const bool bottom = m.has("bottom_cap") ? boolean(m.get("bottom_cap")) : false;
        const bool top = m.has("top_cap") ? boolean(m.get("top_cap")) : false;
        return guarded(
            [&] { return geometry::make_cylinder(base, axis / norm(axis), radius, height, segments, bottom, top); });
    }
    // stl
    const MapView m = map(f, {"file", "scale", "offset"});
    const Field file_f = required(m, "file");
    const std::string path = resolve(name(file_f));
    const double scale = m.has("scale") ? positive(m.get("scale")) : 1.0;
    const Vec3 offset = m.has("offset") ? vec3(m.get("offset")) : Vec3{};
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(file_f, "STL file '" + path + "' does not exist");
    if (!fs::is_regular_file(path, ec)) fail(file_f, "STL file '" + path + "' is not a regular file");
    if (!std::ifstream(path, std::ios::binary))
        fail(file_f, "cannot open STL file '" + path + "': " + std::strerror(errno));
    geometry::TriangleMesh mesh;
    try {
        mesh = read_stl(path, scale);
    } catch (const InputError& e) {
        // Keep the STL file and line (where the problem is); the field says which wall refers to it.
        throw InputError(e.file(), e.line(), file_f.path,
                         e.why() + fmt::format(" (STL of {}, {}:{})", file_f.path, file_, file_f.line));
    } catch (const std::exception& e) {
        fail(file_f, "cannot read STL file '" + path + "': " + e.what());
    }
    for (auto& v : mesh.vertices) v += offset;
    return mesh;
}

void Parser::read_walls(const Field& f) {
    static const std::vector<std::string> shapes = {"plane", "box", "cylinder", "stl"};
    std::map<std::string, int> name_lines;
    std::size_t k = 0;
    for (const Field& item : list(f)) {
        const MapView m = map(item, {"name", "material", "plane", "box", "cylinder", "stl", "velocity",
                                     "angular_velocity", "rotation_center"});
        WallSpec w;
        const Field name_f = m.get("name");
        w.name = m.has("name") ? name(name_f) : fmt::format("wall{}", k);
        if (auto it = name_lines.find(w.name); it != name_lines.end())
            fail(m.has("name") ? name_f : item,
                 fmt::format("duplicate wall name '{}' (first used at line {})", w.name, it->second));
        name_lines[w.name] = m.has("name") ? name_f.line : item.line;
        w.material = material_ref(required(m, "material"));
        const Field* shape = nullptr;
        std::string kind;
        for (const auto& s : shapes) {
            if (!m.has(s)) continue;
            if (shape)
                fail(*m.find(s),
                     "a wall has exactly one shape key (plane, box, cylinder, stl); '" + kind + "' is already given");
            shape = m.find(s);
            kind = s;
        }
        if (!shape) fail(item.line, item.path, "missing shape: a wall needs one of the keys plane, box, cylinder, stl");
        w.mesh = read_wall_shape(kind, *shape);
        if (m.has("velocity")) w.velocity = vec3(m.get("velocity"));
        if (m.has("angular_velocity")) w.angular_velocity = vec3(m.get("angular_velocity"));
        if (m.has("rotation_center")) w.rotation_center = vec3(m.get("rotation_center"));
        scene_.walls.push_back(std::move(w));
        ++k;
    }
}

Scene Parser::run(const YAML::Node& root) {
    static const std::vector<std::string> top = {"simulation", "gravity", "materials",         "interactions",
                                                 "plugins",    "models",  "contact_detection", "domain",
                                                 "particles",  "walls"};
    Field r;
    r.node = root;
    r.line = r.key_line = 1;
    r.present = true;
    if (root.IsNull()) fail(1, "", "the scene is empty; expected a map with keys " + join(top));
    const MapView m = map(r, top);
    // Fixed order, whatever the file's order: materials before everything that names them,
    // simulation.seed before the generators that default to it.
    read_simulation(required(m, "simulation"));
    if (m.has("gravity")) scene_.gravity = vec3(m.get("gravity"));
    read_materials(required(m, "materials"));
    if (m.has("interactions")) read_interactions(m.get("interactions"));
    try {
        catalog::load_plugins_from_environment();
    } catch (const std::exception& e) {
        fail(0, "KIESEL_PLUGIN_PATH", e.what());
    }
    if (m.has("plugins")) read_plugins(m.get("plugins"));
    if (m.has("models")) read_models(m.get("models"));
    if (m.has("contact_detection")) read_contact_detection(m.get("contact_detection"));
    if (m.has("domain")) read_domain(m.get("domain"));
    if (m.has("particles")) read_particles(m.get("particles"));
    if (m.has("walls")) read_walls(m.get("walls"));
    check_model_needs();
    return std::move(scene_);
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name, const std::string& base_dir) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    }
    Scene scene;
    try {
        scene = Parser(name, base_dir).run(root);
    } catch (const YAML::Exception& e) {
        // Not expected (the parser checks node types first), but never let it escape as a non-input error.
        throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", e.msg);
    }
    scene.source_file = name;
    scene.source_text = text;
    return scene;
}

Scene read_scene(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path, 0, "", "scene file does not exist");
    if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, "", "scene file is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "", std::string("cannot open scene file: ") + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "", "cannot read scene file");
    return parse_scene(buffer.str(), path, fs::path(path).parent_path().string());
}

}  // namespace kiesel::io
