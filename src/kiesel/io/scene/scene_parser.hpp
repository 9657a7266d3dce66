#pragma once
// The scene reader's parser, private to io/scene/ (the public entry points are in
// scene_reader.hpp): Field and MapView, which carry a YAML node with its dotted path and line so
// that every error names them, the conversions that check a value's type and range, and the
// Parser whose methods read the sections.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/mesh.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/scene/agglomerate.hpp"

namespace kiesel::io::scene_detail {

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

// --- free helpers (yaml_fields.cpp) ------------------------------------------------------

std::string join(const std::vector<std::string>& items);
// The scene's `monitors` section as its lines in `text` (Scene::MonitorsSection), empty when
// `root` has none: from the line of its key to the line before the next top-level key.
Scene::MonitorsSection monitors_section(const YAML::Node& root, const std::string& text, const std::string& name);

// The 1-based line of a node, or `fallback` where it has none.
int mark_line(const YAML::Node& n, int fallback);
// What a node holds, for "expected ..., got ..." messages.
std::string describe(const YAML::Node& n);
std::string trim(std::string_view s);
// Locale-independent, whole-string number parsing (strtod depends on the locale).
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);
std::optional<std::uint64_t> parse_uint(std::string_view s);
// The Field of one entry of the map `parent`: path parent.key, the key's line, the value's line.
Field map_entry(const Field& parent, const YAML::Node& key, const YAML::Node& value);
// The YAML tree of the text of file `name`, which must be text (a NUL byte or UTF-16 is refused);
// syntax errors are InputErrors with the file and line (scene_reader.cpp).
YAML::Node load_yaml(const std::string& text, const std::string& name);
// At most this many particles in a scene, from all its particle blocks (particle_blocks.cpp says why).
inline constexpr std::int64_t kMaxSceneParticles = 100'000'000;

// Whether a vector (quaternion) of squared length n2 is a unit one to rounding, and is then taken as
// given rather than normalised: normalising a unit vector again can move its last bit, and the scene
// writer writes the normalised values, which must read back to the same bits.
inline bool unit_to_rounding(double n2) { return n2 >= 1 - 0x1p-50 && n2 <= 1 + 0x1p-50; }
// Portable uniform double in [0, 1): the top 53 bits of the 64-bit draw (particle_blocks.cpp).
double uniform01(std::mt19937_64& gen);
// The folders a shipped library's name is looked up in: KIESEL_LIBRARY_PATH, the installed and the
// source tree's data/libraries (library_files.cpp).
std::vector<std::string> library_search_dirs();
// One row of a CSV table split into its values (separators: commas, spaces, tabs; particle_blocks.cpp).
std::vector<std::string> split_csv_row(const std::string& row);

// Turns the YAML tree of one scene file into a Scene, section by section. One object per file
// read; every check that fails throws an InputError naming the file, line and dotted field.
// Declared here and defined across the .cpp files of io/scene/, one file per role (see below).
class Parser {
public:
    Parser(std::string file, std::string base_dir) : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

    Scene run(const YAML::Node& root);
    // The agglomerate of an agglomerate file's YAML tree, this Parser's file (agglomerate_file.cpp).
    Agglomerate read_agglomerate_file(const YAML::Node& root) const;
    // The same from the map `r` (an agglomerate file's root, or an inline agglomerate of a library
    // that may hold the further keys `also_allowed`).
    Agglomerate read_agglomerate_map(const Field& r, const std::vector<std::string>& also_allowed) const;
    // One entry of a `volumes` list (name and one shape key), checked to enclose a volume
    // (volume_section.cpp).
    VolumeSpec read_volume(const Field& item);
    // One entry of a `mixtures` list (name, fractions, components), its materials named from this
    // Parser's materials read so far, checked to be a distribution (mixture_section.cpp). The
    // materials library reads its named mixtures with it.
    Mixture read_mixture(const Field& f) const;

private:
    [[noreturn]] void fail(int line, const std::string& path, const std::string& why) const {
        throw InputError(file_, line, path, why);
    }
    [[noreturn]] void fail(const Field& f, const std::string& why) const { fail(f.line, f.path, why); }
    [[noreturn]] void missing(const Field& f) const { fail(f.line, f.path, "missing required field"); }

    // --- generic conversions (yaml_fields.cpp) ---------------------------------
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
    Quat quaternion(const Field& f) const;  // [w, x, y, z], not all zero; normalised
    std::string resolve(const std::string& path) const;

    // --- sections (scene_reader.cpp, in the order run() reads them) ----------------
    void read_simulation(const Field& f);
    void read_materials(const Field& f);
    // One material map (name, density, youngs_modulus, poisson_ratio, properties), each value a number or
    // a temperature law evaluated at the scene's initial_temperature.
    Material read_material(const Field& item, MaterialLaws& laws) const;
    Interaction read_interaction(const MapView& m, const Interaction& defaults) const;
    void read_interactions(const Field& f);
    void read_plugins(const Field& f);
    void read_contact_detection(const Field& f);
    void read_collisions(const Field& f);
    void read_domain(const Field& f);
    // --- periodic faces, moving boxes, Lees-Edwards (periodic_domain.cpp) ----------
    void read_periodic(const MapView& domain);
    Vec3 periodic_separation(Vec3 d) const;  // the minimum image of d in the box at t = 0
    // Walls are not repeated across Lees-Edwards (sliding) faces: one within contact reach of
    // them is an error (after the particles, whose contact radii give the reach).
    void check_walls_off_sliding_faces();
    int material_ref(const Field& f) const;

    // --- named volumes and mixtures (volume_section.cpp, mixture_section.cpp) -----------
    void read_volumes(const Field& f);
    int volume_ref(const Field& f) const;  // the index of the volume a field names
    void read_mixtures(const Field& f);
    int mixture_ref(const Field& f) const;  // the index of the mixture a field names
    SizeDistribution read_size(const Field& f) const;

    // --- models and what they need of the materials (model_specs.cpp) ---------------
    ModelSpec read_model(const Field& f, catalog::Family family) const;
    std::vector<ModelSpec> read_model_list(const Field& f, catalog::Family family) const;
    void read_models(const Field& f);
    void check_model_needs();  // adds the warning on temperature laws in thermal runs

    // --- particles: the list, csv and lattice generators (particle_blocks.cpp) ------
    void read_particles(const Field& f);
    void read_list_block(const Field& f);
    void read_csv_block(const Field& f);
    void read_lattice_block(const Field& f);
    void read_generate_block(const Field& f);  // the packing generator (generate_block.cpp)
    // --- particle blocks of agglomerate copies (agglomerate_blocks.cpp) --------------
    void read_agglomerate_block(const Field& f);
    SphereAgglomerateSpec read_sphere_agglomerate_spec(const Field& f) const;
    // An agglomerate as a particle block or an inflow names it: exactly one of file, generate and
    // library in `m` (the map `f`); `source` names it in errors and bond sources; `aliases` are
    // its material aliases in order of first use.
    struct AgglomerateSource {
        Agglomerate agglomerate;
        std::string source;
        std::vector<std::string> aliases;
    };
    AgglomerateSource read_agglomerate_source(const MapView& m, const Field& f);
    // What an alias maps to and where the map says so (for the errors and the bond materials' check).
    struct AliasTarget {
        int material = 0;
        Field at;
    };
    // Reads a map from the agglomerate's aliases to scene materials into `into` (entries override).
    void read_alias_map(const Field& mf, const AgglomerateSource& a, std::map<std::string, AliasTarget>& into) const;
    // The alias map's target of every alias; the error names `at` (or `otherwise` when `at` is absent).
    void check_aliases_mapped(const AgglomerateSource& a, const std::map<std::string, AliasTarget>& aliases_of,
                              const Field& at, const Field& otherwise) const;
    // The text of the CSV file that `file_f` names (resolved into `path`), checked to be a text
    // file, without a UTF-8 byte-order mark; the errors name the file field or, for the
    // contents, the CSV file and `block_path`. Shared with the bonds' csv blocks.
    std::string read_csv_text(const Field& file_f, const std::string& block_path, std::string& path) const;

    // --- bonds: the list, csv and generate blocks, bond materials (bond_blocks.cpp) ---
    void read_bonds(const Field& f);
    void read_bond_list_block(const Field& f);
    void read_bond_csv_block(const Field& f);
    void read_bond_generate_block(const Field& f);
    // Checks one bond (indices, diameter, length: the centre distance when not given), adds it and
    // notes it for the warnings; returns why it is refused ("" when added). `where` (an index into
    // bond_sources_) names it in a later duplicate's error; `repeat` lets it join a pair already bonded.
    std::string add_bond(BondSpec b, bool length_given, std::size_t where, bool repeat);
    void check_bond_materials();
    // The bond materials' checks and the bonds' warnings, once all bonds are read (run()).
    void finish_bonds();
    Field stop_when_;                // simulation.stop_when, for the checks after the bonds are read
    std::vector<Field> wall_items_;  // the walls' list items, for the checks after the particles

    // --- temperature laws of material values (temperature_laws.cpp) -----------------
    CorrelationPiece correlation_piece(const MapView& m, const std::string& law) const;
    Correlation correlation(const Field& f) const;
    // A material value: a number, or a law kept in laws[key] and evaluated at initial_temperature.
    double material_value(const Field& f, const std::string& key, MaterialLaws& laws) const;

    // --- libraries (library_files.cpp) ---------------------------------------------
    struct LibraryMaterial {
        Material material;
        MaterialLaws laws;
        int line = 0;
    };
    struct LibraryPair {
        Field item;
        std::string names[2];  // sorted
    };
    struct Library {
        std::string name;  // as the scene names it
        std::string path;  // where it was read
        Field named_by;    // the scene's field that names it
        std::string text;
        YAML::Node root;
        std::map<std::string, LibraryMaterial> materials;
        std::vector<LibraryPair> pairs;
        std::map<std::string, Field> meshes, agglomerates, mixtures;
    };
    void read_libraries(const Field& f);
    void index_library(std::size_t index);
    // The library (index) that holds entry `n` of `section`; an error at `at` when none or several do.
    std::size_t library_holding(const std::string& section, const std::string& n, const Field& at) const;
    // " (library 'x', named by library[0] at scene.yaml:3; used by walls[1].library at scene.yaml:20)".
    std::string pulled_by(std::size_t library, const Field& at) const;
    Field map_entry_of(const Field& item, const std::string& key) const;
    Material library_material(const Field& f, MaterialLaws& laws) const;
    void note_shadowed_material(const std::string& n, const Field& at);
    void add_library_pairs();
    TriangleMesh library_mesh(const Field& f);
    Agglomerate library_agglomerate(const Field& f, std::string& source) const;
    Mixture library_mixture(const Field& f) const;  // checked against the scene's materials
    std::vector<Library> libraries_;
    std::vector<bool> material_from_library_;    // per scene material
    std::set<std::pair<int, int>> scene_pairs_;  // the pairs the scene's interactions give
    // --- inflow: particles inserted during the run (inflow_blocks.cpp) ---------------
    void read_inflows(const Field& f);
    // An inflow written out by the scene writer (`insertions`: steps, reserved particles and bonds as
    // drawn), which re-reads to the same InflowSpec and reserved slots (inflow_insertions.cpp).
    void read_inflow_insertions(const MapView& m, const Field& item, InflowSpec& spec);

    // --- walls: plane, box, cylinder, stl (wall_shapes.cpp) -------------------------
    void read_walls(const Field& f);
    TriangleMesh read_wall_shape(const std::string& kind, const Field& f);  // adds STL warnings to scene_
    TriangleMesh read_inline_mesh(const Field& f) const;  // `mesh: {vertices, triangles}`, taken as given
    // --- wall motion programs (wall_motion.cpp) ----------------------------------------
    // Reads `motion` into w.motion (w's mesh and rotation_center are read already).
    void read_wall_motion(const Field& f, WallSpec& w) const;
    MotionRates motion_rates(const MapView& m, const WallSpec& w) const;
    TimeTable time_table(const Field& f) const;
    Vec3 wall_point(const Field& f, const TriangleMesh& mesh) const;  // [x, y, z] or `centroid`
    Vec3 axis_of(const Field& f) const;                               // x, -z, ... or a vector; unit

    std::string file_;
    std::string base_dir_;
    Scene scene_;
    std::vector<int> material_lines_;  // line of each material's entry
    int models_line_ = 0;              // line of the `models` section (0: absent)
    // Bonds read so far: where the first bond of each pair was given (key i * 2^32 + j, value an
    // index into bond_sources_: "file:line", one for a whole generator block), the bond materials
    // with the field that first names each, and what the warnings count.
    std::unordered_map<std::uint64_t, std::size_t> bond_where_;
    std::vector<std::string> bond_sources_;
    std::vector<std::pair<int, Field>> bond_materials_;
    struct BondNotes {
        std::size_t far = 0, strained = 0;
        std::string first_far, first_strained;
    } bond_notes_;
};

}  // namespace kiesel::io::scene_detail
