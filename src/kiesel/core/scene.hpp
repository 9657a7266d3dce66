#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kiesel/core/bond.hpp"
#include "kiesel/core/correlation.hpp"
#include "kiesel/core/mesh.hpp"
#include "kiesel/core/mixture.hpp"
#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/core/volume.hpp"
#include "kiesel/core/wall_motion.hpp"

namespace kiesel {

// The in-memory scene: what a scene file describes, fully resolved (all
// particles expanded, all meshes generated or loaded, all defaults applied).
// SI units throughout.

struct Material {
    std::string name;
    real density = 0;         // kg/m^3
    real youngs_modulus = 0;  // Pa
    real poisson_ratio = 0;   // -
    // Further named properties (surface energy, thermal conductivity, ...)
    // kept for models that need them.
    std::map<std::string, real> properties;
};

// The temperature laws of a material's values that were given as laws (docs/scene.md#temperature-laws),
// by field name (density, youngs_modulus, poisson_ratio or a property's name). The Material's values
// are these laws evaluated at the scene's initial_temperature, which is what the models read.
using MaterialLaws = std::map<std::string, Correlation>;

// A library file the scene read (`library:`), verbatim: results files store it and --resume
// refuses a library that changed since (docs/scene.md#libraries).
struct LibraryText {
    std::string name;  // as the scene names it
    std::string path;  // where it was read
    std::string text;
};

struct Interaction {
    real restitution = 0.5;       // -
    real sliding_friction = 0.5;  // -
    real rolling_friction = 0.0;  // - (dimensionless, torque = mu_r |Fn| R*)
};

// Pair interaction table over materials, symmetric, with a default for
// pairs not listed.
struct InteractionTable {
    Interaction fallback;
    std::map<std::pair<int, int>, Interaction> pairs;  // key (min, max) material index

    const Interaction& get(int a, int b) const {
        auto it = pairs.find({a < b ? a : b, a < b ? b : a});
        return it == pairs.end() ? fallback : it->second;
    }
};

struct ParticleInit {
    real radius = 0;          // m
    real contact_radius = 0;  // m (>= radius; == radius by default)
    int material = 0;         // index into Scene::materials
    Vec3 position;            // m
    Vec3 velocity;            // m/s
    Vec3 angular_velocity;    // rad/s
    Quat orientation;         // unit quaternion
    real temperature = 0;     // K; 0: the scene's initial_temperature
    // s: when an inflow inserts the particle (the time of its step, InflowSpec); 0 for the
    // scene's own particles. Written to results as /particles/insert_time.
    double insert_time = 0;
};

struct WallSpec {
    std::string name;
    int material = 0;
    TriangleMesh mesh;
    // Prescribed rigid motion (constant): translation velocity and rotation
    // about rotation_center; used when `motion` is of kind Constant.
    Vec3 velocity;          // m/s
    Vec3 angular_velocity;  // rad/s
    // The wall's reference point: its pose (WallState offset and rotation), velocity and torque
    // refer to it; the centre of the constant rotation and the default one of a motion program.
    Vec3 rotation_center;  // m
    WallMotion motion;     // the motion program (core/wall_motion.hpp)
};

struct Domain {
    bool enabled = false;
    Vec3 min, max;  // m
    // Axes (x, y, z) whose two faces are periodic (`domain.periodic`): what leaves through one
    // face enters through the other, and particles near one face touch those near the other.
    // The box length along a periodic axis is max - min.
    std::array<bool, 3> periodic{false, false, false};
    // Per axis, the engineering strain rate of a periodic length (`domain.strain_rate`, 1/s):
    // L(t) = L(0) (1 + rate t) about the box centre, in closed form in time (core/periodic_box.hpp).
    // Only periodic axes may move.
    Vec3 strain_rate;
    // Lees-Edwards (sliding) faces (`domain.lees_edwards`): the images across the two faces
    // normal to `gradient` slide along `shear` at shear_rate * L_gradient. -1: none.
    int shear_axis = -1;
    int gradient_axis = -1;
    real shear_rate = 0;  // 1/s

    bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
    bool lees_edwards() const { return gradient_axis >= 0; }
};

// Particles inserted during a run (an entry of `inflow:`, docs/scene.md "Inflow"). Each
// insertion is one sphere, or one agglomerate (a rigid body of `body.size()` bonded particles).
// Their slots are reserved when the scene is read: Scene::particles[first, first +
// particle_count()), insertion k owning unit_size() of them from first + k unit_size(), with
// material, radii and initial velocity drawn then from (seed, insertion index), since they do
// not depend on the dynamics; an agglomerate's bonds are reserved likewise, Scene::bonds[
// first_bond + k bonds_per_unit, ...), inactive (a bond of inactive particles does nothing).
// They are inactive until their step, when sim::Inflows::place puts each insertion at a random
// place (and an agglomerate in a random orientation) in the volume where it touches no active
// particle and no wall.
// The random streams of an inflow insertion (philox::Stream keyed on (seed, insertion index,
// stream)): its placement tries (sim::Inflows::place) and its random initial velocity (drawn
// when the scene is read). Sizes come from the mixture sampler's own stream.
inline constexpr std::uint32_t kInflowPositionStream = 0x494E4650u;  // "INFP"
inline constexpr std::uint32_t kInflowVelocityStream = 0x494E4656u;  // "INFV"

struct InflowSpec {
    std::string name;       // "inflow[k]" unless the scene names it; for messages
    VolumeSpec volume;      // where they go (a copy of the scene's volume), each wholly inside
    std::size_t first = 0;  // first reserved particle (index into Scene::particles)
    // Step at whose start each insertion enters (non-decreasing; the k-th entry belongs to
    // insertion k).
    std::vector<std::uint64_t> steps;
    std::uint64_t seed = 0;  // of the positions (and, at load, of sizes and velocities)
    int max_tries = 1000;    // random positions tried per insertion before the run stops
    // Agglomerate inflows: the particles' centres in the agglomerate's frame (m), about which it
    // is rotated; empty for an inflow of single spheres.
    std::vector<Vec3> body;
    std::size_t first_bond = 0;      // first reserved bond (index into Scene::bonds)
    std::size_t bonds_per_unit = 0;  // bonds of one agglomerate

    std::size_t count() const { return steps.size(); }  // insertions
    std::size_t unit_size() const { return body.empty() ? 1 : body.size(); }
    std::size_t particle_count() const { return steps.size() * unit_size(); }
};

// One model a scene names, with every parameter resolved (catalog defaults
// applied by the scene reader).
struct ModelSpec {
    std::string name;
    std::map<std::string, real> parameters;
};

// "hertz_mindlin+heat_conduction": how a list of models is named in results
// files and summaries.
inline std::string model_names(const std::vector<ModelSpec>& models) {
    std::string out;
    for (const ModelSpec& m : models) out += (out.empty() ? "" : "+") + m.name;
    return out.empty() ? "none" : out;
}

inline std::vector<ModelSpec> models_from_names(const std::string& names) {
    std::vector<ModelSpec> out;
    if (names == "none") return out;
    std::size_t start = 0;
    while (start <= names.size()) {
        const std::size_t end = std::min(names.find('+', start), names.size());
        out.push_back({names.substr(start, end - start), {}});
        start = end + 1;
    }
    return out;
}

// Criteria that end a run before end_time (`simulation.stop_when`); 0 = off. A run that meets
// one saves its state and ends as completed, saying which (run::RunSummary::stop_reason).
struct StopCriteria {
    std::uint64_t broken_bonds = 0;  // at least this many solid bonds broken
    real broken_bond_fraction = 0;   // at least this fraction of the scene's bonds broken, in (0, 1]

    bool any() const { return broken_bonds > 0 || broken_bond_fraction > 0; }
};

// Collision records (the `collisions` section, docs/scene.md): off unless the scene asks.
struct CollisionRecording {
    bool pairs = false;         // particle-particle contacts
    bool walls = false;         // particle-wall contacts
    real min_normal_force = 0;  // N: only records whose maximum normal force reaches it
    real min_impact_speed = 0;  // m/s: only records whose normal impact velocity reaches it

    bool any() const { return pairs || walls; }
};

struct ContactDetection {
    bool auto_skin = true;
    // skin = factor * smallest contact radius (the start value when auto). 0.1 is near where the
    // tuner ends on benches B1-B3 (0.05-0.1); starting at 0.2 cost B2 10k 3 % in its first trials.
    real skin_factor = 0.1;
};

struct Scene {
    std::string source_file;  // path the scene was read from ("" if built in code)
    std::string source_text;  // the scene file's text, stored in results
    std::vector<Material> materials;
    std::map<std::string, MaterialLaws> material_laws;  // by material name; materials with a law only
    InteractionTable interactions;
    std::vector<ParticleInit> particles;
    std::vector<WallSpec> walls;
    // Named regions (the `volumes` section) and particle mixtures (the `mixtures` section), in
    // reading order, for the generators and analysis; a mixture's materials index `materials`.
    std::vector<VolumeSpec> volumes;
    std::vector<Mixture> mixtures;
    // The particles that `generate` blocks made: [first, first + count) of `particles`, one range
    // per block in reading order (`kiesel generate` writes them).
    struct GeneratedRange {
        std::size_t first = 0, count = 0;
    };
    std::vector<GeneratedRange> generated;
    // Solid bonds between particles (the `bonds` section), in reading order: a bond's index here
    // is its id in results files.
    std::vector<BondSpec> bonds;
    // Whether bonded pairs also get the particle-particle contact force (MUSEN's
    // CONNECTED_PP_CONTACT; `interactions.bonded_contact`). Off: a bond replaces the contact.
    bool bonded_contact = false;
    Vec3 gravity{0, 0, -9.81};  // m/s^2
    Domain domain;
    real time_step = 0;  // s
    // Whether the engines turn each particle's orientation with its angular velocity
    // (`simulation.orientations`). Nothing of a sphere's dynamics reads it: off, every orientation
    // stays as it started and every other value keeps its bits (MUSEN's "consider anisotropy").
    bool orientations = true;
    real end_time = 0;       // s
    real save_interval = 0;  // s
    StopCriteria stop;       // early ends
    CollisionRecording collisions;
    // Models acting in each family, in the scene's order: at most one contact
    // model per contact family plus any number of additive ones (see
    // catalog/catalog.hpp); forces, torques and heat flows add up.
    std::vector<ModelSpec> particle_particle{{"hertz_mindlin", {}}};
    std::vector<ModelSpec> particle_wall{{"hertz_mindlin", {}}};
    std::vector<ModelSpec> external_fields;
    // The solid-bond law of every bond (`models.solid_bond`): one mechanical model plus any
    // additive ones (bond heat conduction), as the contact families. Unused without bonds.
    std::vector<ModelSpec> solid_bond{{"elastic", {}}};
    // Inflows, in the scene's order; their particles are reserved in `particles` (InflowSpec).
    std::vector<InflowSpec> inflows;
    // Thermal state: present when a model needs temperatures.
    real initial_temperature = 293.15;  // K, for particles that do not give one
    ContactDetection detection;
    std::uint64_t seed = 0;
    // Engine that runs the scene: "cpu", "gpu" (CUDA) or "device-host" (the
    // GPU engine compiled for the host); `kiesel run --device` overrides it.
    std::string device = "cpu";
    // Notes of the reader about input it accepted with a change (STL facets of
    // zero area dropped, ...); sim::scene_warnings shows them first.
    std::vector<std::string> warnings;
    // The library files the scene read, in the order it names them.
    std::vector<LibraryText> libraries;
    // The `monitors` section (docs/scene.md#monitors): analyses evaluated at every save of a run.
    // The scene reader keeps it as YAML text, the section's lines as the file gives them, and the
    // run library parses it with the analysis spec parser at setup: io does not depend on
    // analysis, and the errors still name the scene file's lines.
    struct MonitorsSection {
        std::string yaml;    // "monitors:\n  - name: ...": the section; "" = no monitors
        std::string file;    // the file it is from, for errors
        int first_line = 1;  // 1-based line in `file` of yaml's first line
        bool empty() const { return yaml.empty(); }
    };
    MonitorsSection monitors;

    int volume_index(const std::string& name) const {
        for (std::size_t i = 0; i < volumes.size(); ++i)
            if (volumes[i].name == name) return static_cast<int>(i);
        return -1;
    }
    int mixture_index(const std::string& name) const {
        for (std::size_t i = 0; i < mixtures.size(); ++i)
            if (mixtures[i].name == name) return static_cast<int>(i);
        return -1;
    }

    int material_index(const std::string& name) const {
        for (std::size_t i = 0; i < materials.size(); ++i)
            if (materials[i].name == name) return static_cast<int>(i);
        return -1;
    }
};

// Whether some wall moves by a motion program (beyond the constant velocity): results files then
// hold the motion state of every wall (io::ResultsContents::wall_motion).
inline bool has_motion_program(const Scene& scene) {
    return std::any_of(scene.walls.begin(), scene.walls.end(),
                       [](const WallSpec& w) { return w.motion.kind != WallMotion::Kind::Constant; });
}

}  // namespace kiesel
