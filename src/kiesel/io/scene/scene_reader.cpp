// The scene reader: the public entry points, the order in which Parser::run() reads the sections
// (plugins included), and the sections that fit in a few lines. The rest of the parser, by role:
// scene_parser.hpp (Field, MapView, Parser), yaml_fields.cpp (the conversions), model_specs.cpp,
// particle_blocks.cpp, wall_shapes.cpp, bond_blocks.cpp.
#include "kiesel/io/scene/scene_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>

#include "kiesel/catalog/plugin_loader.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/limits.hpp"
#include "kiesel/core/user_text.hpp"
#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io {
namespace scene_detail {

Scene Parser::run(const YAML::Node& root) {
    static const std::vector<std::string> top = {
        "simulation", "gravity",  "materials", "interactions", "plugins", "models", "contact_detection",
        "domain",     "volumes",  "mixtures",  "particles",    "walls",   "bonds",  "library",
        "inflow",     "monitors", "collisions"};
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
    if (m.has("library")) read_libraries(m.get("library"));  // before everything that names its entries
    read_materials(required(m, "materials"));
    if (m.has("interactions")) read_interactions(m.get("interactions"));
    add_library_pairs();  // after the scene's own pairs, which win
    try {
        catalog::load_plugins_from_environment();
    } catch (const std::exception& e) {
        fail(0, "KIESEL_PLUGIN_PATH", e.what());
    }
    if (m.has("plugins")) read_plugins(m.get("plugins"));
    if (m.has("models")) read_models(m.get("models"));
    if (m.has("contact_detection")) read_contact_detection(m.get("contact_detection"));
    if (m.has("collisions")) read_collisions(m.get("collisions"));
    if (m.has("domain")) read_domain(m.get("domain"));
    if (m.has("volumes")) read_volumes(m.get("volumes"));
    if (m.has("mixtures")) read_mixtures(m.get("mixtures"));
    // Walls before particles: the packing generator keeps its particles out of the walls.
    if (m.has("walls")) read_walls(m.get("walls"));
    if (m.has("particles")) read_particles(m.get("particles"));
    if (m.has("bonds")) read_bonds(m.get("bonds"));  // after the particles, whose indices it names
    // After the particles and bonds: an inflow's reserved particles come last.
    if (m.has("inflow")) read_inflows(m.get("inflow"));
    // Only its shape here: the analysis spec parser reads the entries at run setup (monitors_section).
    if (m.has("monitors")) {
        const Field f = m.get("monitors");
        if (!f.node.IsSequence() || f.node.size() == 0)
            fail(f, "expected a non-empty list of monitors (analyses as in a `kiesel analyze` spec: docs/analysis.md)");
    }
    finish_bonds();  // the bond materials and warnings of the bonds section and the agglomerates
    check_walls_off_sliding_faces();
    if (scene_.bonded_contact && scene_.bonds.empty())
        scene_.warnings.push_back("interactions.bonded_contact is set, but the scene has no bonds");
    // A criterion on broken bonds that can never be met is a mistake, not a run to end_time.
    if (scene_.stop.any() && scene_.bonds.empty())
        fail(stop_when_, "the stop criteria count broken bonds, but the scene has no bonds");
    if (scene_.stop.broken_bonds > scene_.bonds.size())
        fail(stop_when_.line, stop_when_.path + ".broken_bonds",
             fmt::format("{} broken bonds can never be reached: the scene has {} bond{}", scene_.stop.broken_bonds,
                         scene_.bonds.size(), scene_.bonds.size() == 1 ? "" : "s"));
    check_model_needs();
    return std::move(scene_);
}

// --- sections -------------------------------------------------------------------

void Parser::read_simulation(const Field& f) {
    const MapView m = map(f, {"time_step", "end_time", "save_interval", "seed", "device", "initial_temperature",
                              "orientations", "stop_when"});
    if (m.has("initial_temperature")) scene_.initial_temperature = positive(m.get("initial_temperature"));
    scene_.time_step = positive(required(m, "time_step"));
    scene_.end_time = positive(required(m, "end_time"));
    scene_.save_interval = positive(required(m, "save_interval"));
    if (m.has("seed")) scene_.seed = seed(m.get("seed"));
    if (m.has("orientations")) scene_.orientations = boolean(m.get("orientations"));
    if (m.has("stop_when")) {
        stop_when_ = m.get("stop_when");
        const MapView s = map(stop_when_, {"broken_bonds", "broken_bond_fraction"});
        if (s.entries.empty()) fail(stop_when_, "expected at least one of broken_bonds, broken_bond_fraction");
        if (s.has("broken_bonds"))
            scene_.stop.broken_bonds =
                static_cast<std::uint64_t>(integer(s.get("broken_bonds"), 1, std::numeric_limits<std::int64_t>::max()));
        if (s.has("broken_bond_fraction")) {
            const Field fr = s.get("broken_bond_fraction");
            scene_.stop.broken_bond_fraction = number(fr);
            if (!(scene_.stop.broken_bond_fraction > 0 && scene_.stop.broken_bond_fraction <= 1))
                fail(fr, fmt::format("must lie in (0, 1], got {}", scene_.stop.broken_bond_fraction));
        }
    }
    if (m.has("device")) {
        const Field d = m.get("device");
        const std::string v = name(d);
        if (v != "cpu" && v != "gpu" && v != "device-host")
            fail(d, "unknown device '" + v + "' (valid: cpu, gpu, device-host)");
        scene_.device = v;
    }
}

Material Parser::read_material(const Field& item, MaterialLaws& laws) const {
    const MapView m = map(item, {"name", "density", "youngs_modulus", "poisson_ratio", "properties"});
    Material mat;
    mat.name = name(required(m, "name"));
    const Field rho_f = required(m, "density");
    mat.density = material_value(rho_f, "density", laws);
    if (!(mat.density > 0)) fail(rho_f, fmt::format("must be > 0, got {}", mat.density));
    const Field e_f = required(m, "youngs_modulus");
    mat.youngs_modulus = material_value(e_f, "youngs_modulus", laws);
    if (!(mat.youngs_modulus > 0)) fail(e_f, fmt::format("must be > 0, got {}", mat.youngs_modulus));
    const Field nu_f = required(m, "poisson_ratio");
    mat.poisson_ratio = material_value(nu_f, "poisson_ratio", laws);
    if (!(mat.poisson_ratio > -1 && mat.poisson_ratio < 0.5))
        fail(nu_f, fmt::format("must lie in (-1, 0.5), got {}", mat.poisson_ratio));
    if (m.has("properties")) {
        const Field props = m.get("properties");
        if (!props.node.IsMap()) fail(props, "expected a map of named numbers, got " + describe(props.node));
        for (auto it = props.node.begin(); it != props.node.end(); ++it) {
            const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
            const Field p = map_entry(props, it->first, it->second);
            if (!it->first.IsScalar() || key.empty())
                fail(p.key_line, props.path, "property names must be plain names");
            if (mat.properties.count(key)) fail(p.key_line, p.path, "duplicate property '" + key + "'");
            mat.properties[key] = material_value(p, key, laws);
        }
    }
    return mat;
}

void Parser::read_materials(const Field& f) {
    const std::vector<Field> items = list(f);
    if (items.empty()) fail(f, "at least one material is required");
    std::vector<int> name_lines;
    for (const Field& item : items) {
        // A plain name takes the material of that name from the scene's libraries.
        const bool from_library = item.node.IsScalar();
        MaterialLaws laws;
        Material mat = from_library ? library_material(item, laws) : read_material(item, laws);
        const Field name_f =
            from_library ? item
                         : map(item, {"name", "density", "youngs_modulus", "poisson_ratio", "properties"}).get("name");
        const int existing = scene_.material_index(mat.name);
        if (existing >= 0)
            fail(name_f, fmt::format("duplicate material name '{}' (first defined at line {})", mat.name,
                                     name_lines[static_cast<std::size_t>(existing)]));
        if (!from_library) note_shadowed_material(mat.name, name_f);
        if (!laws.empty()) scene_.material_laws[mat.name] = std::move(laws);
        scene_.materials.push_back(std::move(mat));
        name_lines.push_back(name_f.line);
        material_lines_.push_back(item.line);
        material_from_library_.push_back(from_library);
    }
}

int Parser::material_ref(const Field& f) const {
    const std::string n = name(f);
    const int index = scene_.material_index(n);
    if (index < 0) {
        std::vector<std::string> known;
        for (const auto& m : scene_.materials) known.push_back(m.name);
        std::string hint;
        for (const Library& lib : libraries_)
            if (lib.materials.count(n))
                hint = fmt::format(" (library '{}' has one: list it under materials, e.g. materials: [..., {}])",
                                   lib.name, n);
        fail(f, "unknown material '" + n + "'; known materials: " + join(known) + hint);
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
    const MapView m = map(f, {"default", "pairs", "bonded_contact"});
    if (m.has("bonded_contact")) scene_.bonded_contact = boolean(m.get("bonded_contact"));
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
        scene_pairs_.insert(key);
        scene_.interactions.pairs[key] = read_interaction(pm, scene_.interactions.fallback);
    }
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

// Collision records (docs/scene.md "Collision records"): the section turns them on.
void Parser::read_collisions(const Field& f) {
    const MapView m = map(f, {"enabled", "contacts", "min_normal_force", "min_impact_speed"});
    CollisionRecording c;
    const bool enabled = m.has("enabled") ? boolean(m.get("enabled")) : true;
    c.pairs = c.walls = true;
    if (m.has("contacts")) {
        const Field k = m.get("contacts");
        const std::string v = name(k);
        if (v == "particle-particle")
            c.walls = false;
        else if (v == "particle-wall")
            c.pairs = false;
        else if (v != "all")
            fail(k, "unknown contacts '" + v + "' (valid: all, particle-particle, particle-wall)");
    }
    if (m.has("min_normal_force")) c.min_normal_force = non_negative(m.get("min_normal_force"));
    if (m.has("min_impact_speed")) c.min_impact_speed = non_negative(m.get("min_impact_speed"));
    if (!enabled) c.pairs = c.walls = false;
    scene_.collisions = c;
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
    const MapView m = map(f, {"min", "max", "periodic", "strain_rate", "lees_edwards"});
    const Vec3 lo = vec3(required(m, "min"));
    const Field max_f = required(m, "max");
    const Vec3 hi = vec3(max_f);
    for (int i = 0; i < 3; ++i)
        if (!(hi[i] > lo[i])) fail(max_f, fmt::format("max must exceed min in every component (component {})", i));
    scene_.domain.enabled = true;
    scene_.domain.min = lo;
    scene_.domain.max = hi;
    read_periodic(m);
}

}  // namespace scene_detail

namespace fs = std::filesystem;

namespace {

// yaml-cpp takes a plain key of at most 1024 characters on one line (the YAML spec's limit for
// implicit keys) and says only "illegal map value" after a longer one.
constexpr std::size_t kMaxYamlKeyChars = 1024;

// The first line, up to `last_line` (1-based), that starts with a plain key longer than yaml-cpp
// takes, with that key's length; {0, 0} when there is none. A key is what comes before the
// first ": " (or a ':' at the end of the line), after the indentation and any "- " of a list
// item; comment lines are skipped.
std::pair<int, std::size_t> overlong_key(std::string_view text, int last_line) {
    int line = 0;
    for (std::size_t begin = 0; begin < text.size() && line < last_line;) {
        ++line;
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string_view l = text.substr(begin, end - begin);
        begin = end + 1;
        std::size_t k = 0;
        while (k < l.size() && (l[k] == ' ' || l[k] == '-' || l[k] == '\t')) ++k;
        if (k < l.size() && l[k] == '#') continue;
        for (std::size_t c = l.find(':', k); c != std::string_view::npos; c = l.find(':', c + 1)) {
            if (c + 1 < l.size() && l[c + 1] != ' ' && l[c + 1] != '\t' && l[c + 1] != '\r') continue;
            if (c - k > kMaxYamlKeyChars) return {line, c - k};
            break;
        }
    }
    return {0, 0};
}

// A scene is stored whole in its results file (/scene/text), which holds at most
// kMaxStoredTextBytes: refuse a larger one here, naming the scene rather than the output.
void check_scene_size(const std::string& name, std::uintmax_t bytes) {
    if (bytes <= kMaxStoredTextBytes) return;
    throw InputError(name, 0, "",
                     fmt::format("the scene is {:.1f} MiB ({} B), more than a results file stores of a scene "
                                 "({} MiB); keep long particle lists in a CSV file (particles: - csv: ...) and "
                                 "meshes in STL files",
                                 static_cast<double>(bytes) / (1 << 20), bytes, kMaxStoredTextBytes >> 20));
}

}  // namespace

YAML::Node scene_detail::load_yaml(const std::string& text, const std::string& name) {
    // yaml-cpp would stop at a NUL or quote binary bytes in its messages: say what the file is instead.
    if (const std::string problem = text_file_problem(text); !problem.empty()) throw InputError(name, 0, "", problem);
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
        if (const auto [key_line, length] = overlong_key(text, line > 0 ? line : INT_MAX); key_line > 0)
            throw InputError(name, key_line, "",
                             fmt::format("a key of {} characters: the YAML reader takes keys of at most {} "
                                         "characters",
                                         length, kMaxYamlKeyChars));
        throw InputError(name, line, "", "YAML syntax error: " + e.msg);
    }
}

Scene parse_scene(const std::string& text, const std::string& name, const std::string& base_dir) {
    check_scene_size(name, text.size());
    const YAML::Node root = scene_detail::load_yaml(text, name);
    Scene scene;
    try {
        scene = scene_detail::Parser(name, base_dir).run(root);
    } catch (const YAML::Exception& e) {
        // Not expected (the parser checks node types first), but never let it escape as a non-input error.
        throw InputError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", e.msg);
    }
    scene.source_file = name;
    scene.source_text = text;
    scene.monitors = scene_detail::monitors_section(root, text, name);
    return scene;
}

Scene read_scene(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path, 0, "", "scene file does not exist");
    if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, "", "scene file is not a regular file");
    if (const std::uintmax_t size = fs::file_size(path, ec); !ec) check_scene_size(path, size);  // before reading it
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "", std::string("cannot open scene file: ") + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "", "cannot read scene file");
    return parse_scene(buffer.str(), path, fs::path(path).parent_path().string());
}

}  // namespace kiesel::io
