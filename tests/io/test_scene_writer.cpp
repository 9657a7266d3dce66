// The scene writer (io/scene/scene_writer.hpp): every scene the project ships or tests with reads,
// writes and reads back to the same Scene in every field (scene_dump.hpp), writes the same text
// again (idempotent), and a change of one field in any section survives the round trip, so that a
// field the writer leaves out fails here. A run of the written scene gives the original's frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "io/scene_dump.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/scene_writer.hpp"
#include "kiesel/run/run.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::Scene;
using kiesel::io::parse_scene;
using kiesel::io::read_scene;
using kiesel::io::write_scene_yaml;
using kiesel::test::dump_scene;

const std::string kScenes = std::string(KIESEL_TEST_DATA_DIR) + "/scenes";

// The scene files of the examples and of the tests (the C++ tests' data and the Python tests').
std::vector<std::string> shipped_scenes() {
    std::vector<std::string> out;
    for (const auto& dir : fs::directory_iterator(std::string(KIESEL_SOURCE_DIR) + "/examples"))
        if (fs::exists(dir.path() / "scene.yaml")) out.push_back((dir.path() / "scene.yaml").string());
    for (const std::string& folder :
         std::vector<std::string>{kScenes, std::string(KIESEL_SOURCE_DIR) + "/python/tests/scenes"})
        for (const auto& f : fs::directory_iterator(folder))
            if (f.path().extension() == ".yaml") out.push_back(f.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

// A scene with every section and most of their options (what the examples leave out: temperature
// laws of every kind, choice parameters, a fixed skin, Lees-Edwards faces, the four motion
// programs, a mesh volume, mixtures of every size law, inflows of particles and of agglomerates).
// Read with base_dir kScenes (its STL volume).
const char* const kRichScene = R"(# A scene for the writer's tests.
# Its header: kept when the writer is given the text.

simulation: {time_step: 1.0e-6, end_time: 0.01, save_interval: 1.0e-3, seed: 5, initial_temperature: 300,
             stop_when: {broken_bonds: 1}}
gravity: [0, -1, -9.81]
materials:
  - name: glass
    density: 2500
    youngs_modulus: {law: linear, a: 5.0e7, b: -1.0e3, range: [200, 900]}
    poisson_ratio: 0.3
    properties:
      heat_capacity: {law: table, points: [[250, 700], [400, 900]]}
      thermal_conductivity: {law: piecewise, pieces: [{law: constant, value: 1.1, range: [0, 350]},
                                                      {law: polynomial, coefficients: [1, 0.001], range: [350, 1000]}]}
      surface_energy: {law: exponential, a: -3, b: 10, c: 5}
      tensile_strength: 1.0e6
      shear_strength: 5.0e5
  - name: steel
    density: {law: power_law, a: 7000, b: 0.01}
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
    properties: {heat_capacity: 460, thermal_conductivity: 40}
interactions:
  default: {restitution: 0.4, sliding_friction: 0.45, rolling_friction: 0.01}
  pairs:
    - {materials: [glass, steel], restitution: 0.6}
  bonded_contact: true
models:
  particle_particle: [{name: hertz_mindlin, parameters: {tangential_law: musen}}, heat_conduction]
  particle_wall: hertz_mindlin
  external_fields: [{name: viscous_drag, parameters: {medium_viscosity: 1.0e-3, medium_density: 1000}}]
contact_detection: {skin: 0.3}
domain:
  min: [-0.02, -0.02, -0.02]
  max: [0.02, 0.02, 0.04]
  periodic: [x, y]
  lees_edwards: {shear_rate: 2, shear: x, gradient: y}
volumes:
  - {name: top, box: {min: [-0.01, -0.01, 0.02], max: [0.01, 0.01, 0.03]}}
  - {name: can, cylinder: {base: [0, 0, 0], axis: [1, 1, 0], radius: 0.005, height: 0.01}}
  - {name: ball, sphere: {center: [0, 0, 0.01], radius: 0.004}}
  - {name: tetra, stl: {file: tetra.stl, scale: 1.0e-3}}
mixtures:
  - name: beads
    fractions: mass
    components:
      - {material: glass, fraction: 0.5, size: {distribution: lognormal, median: 1.0e-3, sigma: 0.1, min: 0.8e-3, max: 1.3e-3}}
      - {material: steel, fraction: 0.3, size: {distribution: normal, mean: 1.0e-3, std_dev: 1.0e-4}}
      - {material: glass, fraction: 0.2, size: {distribution: table, table: [[0.8e-3, 0], [1.2e-3, 1]]}}
particles:
  - list:
      material: glass
      radius: 0.5e-3
      items:
        - {position: [0, 0, 0.01], velocity: [0, 0, -1], angular_velocity: [1, 2, 3], orientation: [2, 0, 0, 1],
           temperature: 310}
        - {position: [0.0011, 0, 0.01], radius: 0.6e-3, contact_radius: 0.7e-3, material: steel}
  - lattice: {material: glass, radius: 0.4e-3, origin: [0.005, 0.005, 0.005], spacing: 1.0e-3, count: [2, 2, 1],
              jitter: 0.05e-3, velocity_jitter: 0.01}
bonds:
  - list: {items: [{particles: [0, 1], diameter: 0.5e-3, material: glass}]}
walls:
  - name: floor
    material: steel
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.02}
    motion: {free: {mass: 0.1, translate: [z], rotation_axis: z, moment_of_inertia: 1.0e-6, external_force: [0, 0, 1],
                    velocity: [0, 0, 0.1], angular_velocity: 2}}
  - name: plate
    material: steel
    box: {min: [-0.005, -0.005, 0.015], max: [0.005, 0.005, 0.016]}
    motion:
      force_intervals:
        axis: [0, 0, -2]
        intervals:
          - {velocity: [0, 0, -0.01], until: {force_above: 0.5}}
          - {velocity: [0, 0, 0.01], rotation_center: [0, 0, 0.015], until: {force_below: -1}}
          - {angular_velocity: [0, 0, 1]}
  - name: piston
    material: steel
    plane: {center: [0, 0, 0.018], normal: [0, 0, -1], size: 0.01}
    motion: {servo: {axis: -z, target_stress: [[0, 0], [0.01, 1.0e4]], gain: 1.0e-6, max_speed: 0.05}}
  - name: paddle
    material: steel
    cylinder: {base: [0, 0, 0.001], axis: [0, 0, 1], radius: 0.008, height: 0.005, segments: 8}
    rotation_center: centroid
    motion: {intervals: [{end: 0.002, angular_velocity: [0, 0, 1]}, {start: 0.003, velocity: [0, 0, 0.1]}]}
  - material: glass
    plane: {center: [0, 0, 0.03], normal: [0, 0.1, -1], size: 0.005, subdivisions: 2}
    velocity: [0.1, 0, 0]
    angular_velocity: [0, 0, 0.5]
    rotation_center: [0, 0, 0.03]
inflow:
  - name: feed
    volume: top
    mixture: beads
    start: 0.001
    end: 0.003
    rate: 2000
    velocity: {mean: [0, 0, -0.5], spread: 0.05}
    angular_velocity: [0, 0, 3]
    max_tries: 50
  - volume: can
    agglomerate:
      generate: {sphere_radius: 1.6e-3, particle_radius: 0.5e-3, max_distance: 0.05e-3, bond_diameter_fraction: 0.5}
      materials: {particle: glass, bond: glass}
      temperature: 320
    total: 2
    seed: 9
collisions: {contacts: particle-wall, min_impact_speed: 0.05}
monitors:
  - {name: speed, target: particles, quantity: velocity, statistics: [mean, max]}
)";

Scene rich() { return parse_scene(kRichScene, "rich.yaml", kScenes); }

// What the reader derives from other fields, derived again after a change to those: the material
// values of temperature laws (at initial_temperature) and the insert times of inflow particles
// (their steps times time_step). The writer writes the laws and the steps, not these.
void derive_again(Scene& s) {
    for (kiesel::Material& m : s.materials) {
        const auto laws = s.material_laws.find(m.name);
        if (laws == s.material_laws.end()) continue;
        for (const auto& [key, law] : laws->second) {
            const double v = kiesel::evaluate(law, s.initial_temperature);
            if (key == "density")
                m.density = v;
            else if (key == "youngs_modulus")
                m.youngs_modulus = v;
            else if (key == "poisson_ratio")
                m.poisson_ratio = v;
            else
                m.properties[key] = v;
        }
    }
    for (const kiesel::InflowSpec& in : s.inflows)
        for (std::size_t k = 0; k < in.particle_count(); ++k)
            s.particles[in.first + k].insert_time = static_cast<double>(in.steps[k / in.unit_size()]) * s.time_step;
}

// Written, then read back from a folder of its own: the text must need no file beside it.
Scene round_trip(const Scene& s, std::string* text = nullptr) {
    const std::string written = write_scene_yaml(s);
    if (text) *text = written;
    return parse_scene(written, "written.yaml", (fs::temp_directory_path() / "kiesel-writer-none").string());
}

TEST(SceneWriter, EveryShippedSceneReadsBackToTheSameSceneAndText) {
    const std::vector<std::string> scenes = shipped_scenes();
    ASSERT_GE(scenes.size(), 13u) << "the examples, tests/data/scenes and python/tests/scenes";
    for (const std::string& path : scenes) {
        SCOPED_TRACE(path);
        const Scene first = read_scene(path);
        std::string text;
        Scene second;
        ASSERT_NO_THROW(second = round_trip(first, &text)) << text.substr(0, 4000);
        EXPECT_EQ(dump_scene(first), dump_scene(second));
        EXPECT_EQ(write_scene_yaml(second), text) << "writing is idempotent";
    }
}

TEST(SceneWriter, TheRichSceneReadsBackToTheSameScene) {
    const Scene first = rich();
    ASSERT_EQ(first.inflows.size(), 2u);
    ASSERT_GT(first.inflows[1].bonds_per_unit, 0u) << "the agglomerate inflow needs bonds";
    ASSERT_EQ(first.material_laws.at("glass").size(), 4u);
    std::string text;
    const Scene second = round_trip(first, &text);
    EXPECT_EQ(dump_scene(first), dump_scene(second)) << text;
    EXPECT_EQ(write_scene_yaml(second), text);
}

// Each change is to a value that the Scene holds and the reader reads; leaving it out of the writer
// makes the round trip lose it. One at least in every section.
TEST(SceneWriter, AChangeInAnySectionSurvivesTheRoundTrip) {
    using Change = std::pair<const char*, std::function<void(Scene&)>>;
    const std::vector<Change> changes = {
        {"simulation.time_step", [](Scene& s) { s.time_step = 1.1e-6; }},
        {"simulation.end_time", [](Scene& s) { s.end_time = 0.0125; }},
        {"simulation.save_interval", [](Scene& s) { s.save_interval = 2e-3; }},
        {"simulation.seed", [](Scene& s) { s.seed = 18446744073709551615u; }},
        {"simulation.initial_temperature", [](Scene& s) { s.initial_temperature = 301.5; }},
        {"simulation.device", [](Scene& s) { s.device = "device-host"; }},
        {"simulation.orientations", [](Scene& s) { s.orientations = false; }},
        {"simulation.stop_when", [](Scene& s) { s.stop.broken_bond_fraction = 0.5; }},
        {"gravity",
         [](Scene& s) {
             s.gravity = {0.1, 0.2, -9.7};
         }},
        {"materials.density", [](Scene& s) { s.materials[0].density = 2400.5; }},
        {"materials.poisson_ratio", [](Scene& s) { s.materials[0].poisson_ratio = 0.1 + 0.2; }},
        {"materials.properties", [](Scene& s) { s.materials[1].properties["viscosity"] = 3; }},
        {"materials.name",
         [](Scene& s) {
             s.materials[1].name = "iron";
             s.material_laws["iron"] = s.material_laws.at("steel");  // the laws are kept by name
             s.material_laws.erase("steel");
         }},
        {"materials.law", [](Scene& s) { s.material_laws["glass"]["heat_capacity"].table_v[1] = 901; }},
        {"interactions.default", [](Scene& s) { s.interactions.fallback.rolling_friction = 0.03; }},
        {"interactions.pairs",
         [](Scene& s) {
             s.interactions.pairs[{1, 1}] = {0.7, 0.2, 0.0};
         }},
        {"interactions.bonded_contact", [](Scene& s) { s.bonded_contact = false; }},
        {"models.particle_particle", [](Scene& s) { s.particle_particle[0].parameters["tangential_law"] = 0; }},
        {"models.particle_wall", [](Scene& s) { s.particle_wall[0].parameters.at("rolling_damping_ratio") = 0.125; }},
        {"models.external_fields", [](Scene& s) { s.external_fields.clear(); }},
        {"models.solid_bond",
         [](Scene& s) {
             s.solid_bond = {{"elastic", {{"breakage", 2}}}};
         }},
        {"contact_detection",
         [](Scene& s) {
             s.detection = {true, 0.25};
         }},
        {"domain.strain_rate",
         [](Scene& s) {
             s.domain = {}, s.domain.enabled = true, s.domain.max = {1, 1, 1}, s.domain.periodic = {false, true, false},
             s.domain.strain_rate.y = -1;
         }},
        {"domain.shear_rate", [](Scene& s) { s.domain.shear_rate = -3; }},
        {"volumes", [](Scene& s) { s.volumes[2].radius = 0.0035; }},
        {"mixtures", [](Scene& s) { s.mixtures[0].components[1].size.min_diameter = 1e-4; }},
        {"particles.position", [](Scene& s) { s.particles[3].position.x = -0.0; }},
        {"particles.velocity",
         [](Scene& s) {
             s.particles[3].velocity = {1, 2, 3};
         }},
        {"particles.angular_velocity", [](Scene& s) { s.particles[2].angular_velocity.z = 7; }},
        {"particles.orientation",
         [](Scene& s) {
             s.particles[2].orientation = {0, 0, 1, 0};
         }},
        {"particles.radius", [](Scene& s) { s.particles[1].radius = 0.55e-3; }},
        {"particles.contact_radius", [](Scene& s) { s.particles[2].contact_radius = 0.45e-3; }},
        {"particles.material", [](Scene& s) { s.particles[2].material = 1; }},
        {"particles.temperature", [](Scene& s) { s.particles[2].temperature = 333; }},
        {"walls.name", [](Scene& s) { s.walls[4].name = "lid"; }},
        {"walls.material", [](Scene& s) { s.walls[4].material = 1; }},
        {"walls.mesh", [](Scene& s) { s.walls[4].mesh.vertices[0].z += 1e-4; }},
        {"walls.velocity",
         [](Scene& s) {
             s.walls[4].velocity = {0, 0, -0.25};
         }},
        {"walls.rotation_center",
         [](Scene& s) {
             s.walls[0].rotation_center = {0.1, 0.2, 0.3};
         }},
        {"walls.motion.free", [](Scene& s) { s.walls[0].motion.free.external_force.x = 2; }},
        {"walls.motion.force_intervals", [](Scene& s) { s.walls[1].motion.force_intervals[0].force = 0.75; }},
        {"walls.motion.servo", [](Scene& s) { s.walls[2].motion.servo.area = 5e-5; }},
        {"walls.motion.intervals", [](Scene& s) { s.walls[3].motion.intervals[1].start = 0.0025; }},
        {"bonds.diameter", [](Scene& s) { s.bonds[0].diameter = 0.4e-3; }},
        {"bonds.initial_length", [](Scene& s) { s.bonds[0].initial_length = 1.5e-3; }},
        {"inflow.steps", [](Scene& s) { s.inflows[0].steps.back() += 1; }},
        {"inflow.seed", [](Scene& s) { s.inflows[0].seed = 77; }},
        {"inflow.max_tries", [](Scene& s) { s.inflows[1].max_tries = 12; }},
        {"inflow.particles", [](Scene& s) { s.particles[s.inflows[0].first].velocity.x = 0.125; }},
        {"inflow.bonds",
         [](Scene& s) {
             for (std::size_t k = 0; k < s.inflows[1].count(); ++k)
                 s.bonds[s.inflows[1].first_bond + k * s.inflows[1].bonds_per_unit].diameter = 0.3e-3;
         }},
        {"collisions.contacts", [](Scene& s) { s.collisions.pairs = true; }},
        {"collisions.min_normal_force", [](Scene& s) { s.collisions.min_normal_force = 0.25; }},
        {"monitors",
         [](Scene& s) {
             s.monitors.yaml = "monitors:\n  - {name: floor, target: walls, quantity: force, component: z}\n";
         }},
    };
    const Scene base = rich();
    for (const auto& [what, change] : changes) {
        SCOPED_TRACE(what);
        Scene changed = base;
        change(changed);
        derive_again(changed);
        ASSERT_NE(dump_scene(changed), dump_scene(base)) << "the dump must see the change";
        Scene back;
        ASSERT_NO_THROW(back = round_trip(changed));
        EXPECT_EQ(dump_scene(back), dump_scene(changed));
    }
}

TEST(SceneWriter, TheHeaderCommentsOfTheOriginalTextAreKept) {
    const Scene s = rich();
    const std::string text = write_scene_yaml(s, {s.source_text, {"saved by a test"}});
    EXPECT_EQ(text.rfind("# A scene for the writer's tests.\n# Its header: kept when the writer is given the text.\n"
                         "# saved by a test\nsimulation:\n",
                         0),
              0u)
        << text.substr(0, 300);
    EXPECT_EQ(kiesel::io::leading_comments("simulation: {}\n# not a header\n"), "");
    EXPECT_EQ(kiesel::io::leading_comments("\n# one\n\n#two\n\n\nsimulation:\n"), "\n# one\n\n#two\n");
    EXPECT_EQ(dump_scene(parse_scene(text, "t.yaml", kScenes)), dump_scene(s));
}

TEST(SceneWriter, ASceneItCannotWriteIsRefusedNamingWhy) {
    Scene s = rich();
    kiesel::ParticleInit late;
    late.radius = late.contact_radius = 1e-3;
    s.particles.push_back(late);  // after the inflows' reserved particles
    try {
        (void)write_scene_yaml(s);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("inflow"), std::string::npos) << e.what();
    }
}

class SceneWriterRun : public kiesel::testing::TempDirTest {
protected:
    SceneWriterRun() : TempDirTest("scene-writer") {}
};

// The written scene is the same scene to the engine: its run writes the original's frames, bit for
// bit (the files differ only in the scene text they store).
TEST_F(SceneWriterRun, TheWrittenSceneRunsToTheSameBits) {
    Scene original = read_scene(std::string(KIESEL_SOURCE_DIR) + "/python/tests/scenes/box.yaml");
    original.end_time = 2.0e-3;  // 400 steps
    kiesel::io::save_scene(original, path("saved.yaml"));
    const auto run = [&](const std::string& scene, const std::string& out) {
        kiesel::run::RunOptions o;
        o.output = path(out);
        o.threads = 1;
        kiesel::run::Run job(kiesel::run::setup_run(scene, o));
        kiesel::run::RunControl control;
        ASSERT_TRUE(job.execute(control).completed);
    };
    // The original as read, with only end_time changed in its text:
    {
        std::string text = original.source_text;
        const std::string from = "end_time: 0.02", to = "end_time: 2.0e-3";
        ASSERT_NE(text.find(from), std::string::npos);
        text.replace(text.find(from), from.size(), to);
        std::ofstream(path("original.yaml")) << text;
    }
    run(path("original.yaml"), "a.h5");
    run(path("saved.yaml"), "b.h5");
    const kiesel::io::ResultsReader a(path("a.h5")), b(path("b.h5"));
    ASSERT_EQ(a.frame_count(), b.frame_count());
    ASSERT_GT(a.frame_count(), 2u);
    for (std::size_t k = 0; k < a.frame_count(); ++k) {
        const kiesel::Frame fa = a.read_frame(k), fb = b.read_frame(k);
        EXPECT_EQ(fa.step, fb.step);
        EXPECT_EQ(fa.position, fb.position) << "frame " << k;
        EXPECT_EQ(fa.velocity, fb.velocity) << "frame " << k;
        EXPECT_EQ(fa.angular_velocity, fb.angular_velocity) << "frame " << k;
        EXPECT_EQ(fa.force, fb.force) << "frame " << k;
        EXPECT_EQ(fa.history.pair_ids, fb.history.pair_ids) << "frame " << k;
    }
}

// A scene built in code is stored as the writer's text, so that its run can be resumed (issue 17).
TEST_F(SceneWriterRun, ARunOfASceneBuiltInCodeStoresItsYamlAndResumesToTheSameBits) {
    Scene built = read_scene(std::string(KIESEL_SOURCE_DIR) + "/python/tests/scenes/box.yaml");
    built.source_text.clear();  // as a scene changed in code
    built.source_file.clear();
    built.end_time = 2.0e-3;
    const auto run = [&](kiesel::run::RunSetup setup) {
        kiesel::run::Run job(std::move(setup));
        kiesel::run::RunControl control;
        ASSERT_TRUE(job.execute(control).completed);
    };
    kiesel::run::RunOptions o;
    o.threads = 1;
    o.output = path("whole.h5");
    run(kiesel::run::setup_run(built, o));
    o.output = path("first.h5");
    o.until = 1.0e-3;
    run(kiesel::run::setup_run(built, o));
    EXPECT_EQ(kiesel::io::ResultsReader(path("first.h5")).scene_text(),
              write_scene_yaml(built, {{}, {"written by the scene writer for this run"}}));
    o.output = path("resumed.h5");
    o.until = -1;
    run(kiesel::run::setup_resume(path("first.h5"), o));
    const kiesel::io::ResultsReader whole(path("whole.h5")), resumed(path("resumed.h5"));
    const kiesel::Frame fa = whole.read_frame(whole.frame_count() - 1);
    const kiesel::Frame fb = resumed.read_frame(resumed.frame_count() - 1);
    EXPECT_EQ(fa.step, fb.step);
    EXPECT_EQ(fa.position, fb.position);
    EXPECT_EQ(fa.velocity, fb.velocity);
    EXPECT_EQ(fa.history.pair_ids, fb.history.pair_ids);
}

}  // namespace
