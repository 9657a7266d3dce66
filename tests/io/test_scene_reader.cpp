#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/core/limits.hpp"
#include "kiesel/core/user_text.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/scene_checks.hpp"
#include "support/scene_file.hpp"

namespace kiesel::io {
namespace {

const std::string kScenes = std::string(KIESEL_TEST_DATA_DIR) + "/scenes";

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A valid head of 9 lines; the cases below append from line 10 or replace a line.
const std::string kHead = kiesel::testing::kGlassHead;

std::string head_with(const std::string& from, const std::string& to) {
    std::string s = kHead;
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) s.replace(pos, from.size(), to);
    return s;
}

TEST(SceneReader, FullSceneParsesIntoExpectedValues) {
    const std::string path = kScenes + "/full.yaml";
    const Scene s = read_scene(path);
    EXPECT_EQ(s.source_file, path);
    EXPECT_EQ(s.source_text, read_text(path));

    EXPECT_DOUBLE_EQ(s.time_step, 1e-6);
    EXPECT_DOUBLE_EQ(s.end_time, 0.02);
    EXPECT_DOUBLE_EQ(s.save_interval, 1e-3);
    EXPECT_EQ(s.seed, 12345u);
    EXPECT_EQ(s.gravity, (Vec3{0, 0, -9.81}));

    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].name, "glass");
    EXPECT_DOUBLE_EQ(s.materials[0].density, 2500);
    EXPECT_DOUBLE_EQ(s.materials[0].youngs_modulus, 5e7);
    EXPECT_DOUBLE_EQ(s.materials[0].poisson_ratio, 0.3);
    ASSERT_EQ(s.materials[0].properties.size(), 1u);
    EXPECT_DOUBLE_EQ(s.materials[0].properties.at("surface_energy"), 0.05);
    EXPECT_EQ(s.materials[1].name, "steel");
    EXPECT_DOUBLE_EQ(s.materials[1].youngs_modulus, 2e11);
    EXPECT_TRUE(s.materials[1].properties.empty());

    // Default given partly: the missing rolling_friction keeps the built-in 0.
    const Interaction& fb = s.interactions.fallback;
    EXPECT_DOUBLE_EQ(fb.restitution, 0.4);
    EXPECT_DOUBLE_EQ(fb.sliding_friction, 0.45);
    EXPECT_DOUBLE_EQ(fb.rolling_friction, 0.0);
    // Pairs: unspecified keys take the default's values.
    const Interaction& gs = s.interactions.get(1, 0);
    EXPECT_DOUBLE_EQ(gs.restitution, 0.6);
    EXPECT_DOUBLE_EQ(gs.sliding_friction, 0.45);
    EXPECT_DOUBLE_EQ(gs.rolling_friction, 0.01);
    const Interaction& ss = s.interactions.get(1, 1);
    EXPECT_DOUBLE_EQ(ss.restitution, 0.4);
    EXPECT_DOUBLE_EQ(ss.sliding_friction, 0.3);
    EXPECT_DOUBLE_EQ(ss.rolling_friction, 0.0);
    EXPECT_EQ(&s.interactions.get(0, 0), &s.interactions.fallback);

    EXPECT_EQ(model_names(s.particle_particle), "hertz_mindlin");
    EXPECT_EQ(model_names(s.particle_wall), "hertz_mindlin");
    EXPECT_TRUE(s.detection.auto_skin);
    EXPECT_DOUBLE_EQ(s.detection.skin_factor, 0.3);
    EXPECT_TRUE(s.domain.enabled);
    EXPECT_EQ(s.domain.min, (Vec3{-0.1, -0.1, -0.1}));
    EXPECT_EQ(s.domain.max, (Vec3{0.1, 0.1, 0.2}));

    // 2 list + 2 csv (header) + 2 csv (columns) + 3*2*2 lattice, in file order.
    ASSERT_EQ(s.particles.size(), 18u);
    const ParticleInit& l0 = s.particles[0];
    EXPECT_EQ(l0.position, (Vec3{0, 0, 0.01}));
    EXPECT_EQ(l0.velocity, (Vec3{0, 0, -1}));
    EXPECT_EQ(l0.angular_velocity, (Vec3{1, 2, 3}));
    EXPECT_DOUBLE_EQ(l0.orientation.w, 1.0);  // [2, 0, 0, 0] normalised
    EXPECT_DOUBLE_EQ(l0.radius, 0.5e-3);
    EXPECT_DOUBLE_EQ(l0.contact_radius, 0.6e-3);  // the block default
    EXPECT_EQ(l0.material, 0);
    const ParticleInit& l1 = s.particles[1];
    EXPECT_DOUBLE_EQ(l1.radius, 1e-3);
    EXPECT_DOUBLE_EQ(l1.contact_radius, 1.2e-3);
    EXPECT_EQ(l1.material, 1);

    const ParticleInit& c0 = s.particles[2];
    EXPECT_EQ(c0.position, (Vec3{0.001, 0.002, 0.003}));
    EXPECT_EQ(c0.velocity, (Vec3{0.1, 0.2, 0.3}));
    EXPECT_DOUBLE_EQ(c0.radius, 0.7e-3);
    EXPECT_DOUBLE_EQ(c0.contact_radius, 0.7e-3);
    EXPECT_EQ(c0.material, 1);  // by name
    const ParticleInit& c1 = s.particles[3];
    EXPECT_EQ(c1.position, (Vec3{0.004, 0.005, 0.006}));  // whitespace-separated row
    EXPECT_DOUBLE_EQ(c1.radius, 0.8e-3);
    EXPECT_EQ(c1.material, 0);  // by index
    const ParticleInit& n0 = s.particles[4];
    EXPECT_EQ(n0.position, (Vec3{1e-3, 0, 0}));
    EXPECT_EQ(s.particles[5].velocity, (Vec3{0, 0, -2}));  // CRLF line endings
    EXPECT_DOUBLE_EQ(n0.radius, 0.25e-3);
    EXPECT_EQ(n0.material, 1);

    // Lattice: x fastest, then y, then z.
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) {
                const ParticleInit& p = s.particles[static_cast<std::size_t>(6 + i + 3 * j + 6 * k)];
                EXPECT_DOUBLE_EQ(p.position.x, 0.6e-3 + i * 1.2e-3);
                EXPECT_DOUBLE_EQ(p.position.y, 0.6e-3 + j * 1.3e-3);
                EXPECT_DOUBLE_EQ(p.position.z, 0.6e-3 + k * 1.4e-3);
                EXPECT_EQ(p.velocity, (Vec3{0, 0, -0.5}));
                EXPECT_EQ(p.material, 1);
                EXPECT_DOUBLE_EQ(p.contact_radius, 0.5e-3);
            }

    ASSERT_EQ(s.walls.size(), 4u);
    EXPECT_EQ(s.walls[0].name, "floor");
    EXPECT_EQ(s.walls[1].name, "wall1");
    EXPECT_EQ(s.walls[2].name, "wall2");
    EXPECT_EQ(s.walls[3].name, "wall3");
    EXPECT_EQ(s.walls[0].material, 0);
    EXPECT_EQ(s.walls[1].material, 1);
    EXPECT_EQ(s.walls[0].mesh.size(), 8u);   // 2 * 2 * 2
    EXPECT_EQ(s.walls[1].mesh.size(), 10u);  // box without its top
    EXPECT_GE(s.walls[2].mesh.size(), 16u);  // at least the side facets
    for (const auto& w : s.walls) EXPECT_GT(w.mesh.vertices.size(), 0u) << w.name;
    // STL: scaled by 1e-3 and shifted by the offset.
    ASSERT_EQ(s.walls[3].mesh.size(), 4u);
    double zmax = -1;
    for (const auto& v : s.walls[3].mesh.vertices) zmax = std::max(zmax, v.z);
    EXPECT_NEAR(zmax, 0.06, 1e-15);
    EXPECT_EQ(s.walls[3].velocity, (Vec3{0, 0, -0.1}));
    EXPECT_EQ(s.walls[3].angular_velocity, (Vec3{0, 0, 1}));
    EXPECT_EQ(s.walls[3].rotation_center, (Vec3{0.05, 0.05, 0}));
    EXPECT_EQ(s.walls[0].velocity, (Vec3{}));
}

TEST(SceneReader, DefaultsAndNumericSkin) {
    const Scene s = parse_scene(kHead + "contact_detection: {skin: 0.5}\n", "s.yaml", "");
    EXPECT_FALSE(s.detection.auto_skin);
    EXPECT_DOUBLE_EQ(s.detection.skin_factor, 0.5);
    EXPECT_EQ(s.gravity, (Vec3{0, 0, -9.81}));
    EXPECT_EQ(s.seed, 0u);
    EXPECT_TRUE(s.orientations);
    EXPECT_FALSE(s.domain.enabled);
    EXPECT_DOUBLE_EQ(s.interactions.fallback.restitution, 0.5);
    EXPECT_DOUBLE_EQ(s.interactions.fallback.sliding_friction, 0.5);
    EXPECT_DOUBLE_EQ(s.interactions.fallback.rolling_friction, 0.0);
    EXPECT_EQ(model_names(s.particle_particle), "hertz_mindlin");
    EXPECT_EQ(s.source_file, "s.yaml");

    // Choice parameters are stored as the index of the option; unnamed ones take the default.
    const Scene d = parse_scene(kHead + "models:\n  particle_particle: hertz_mindlin\n", "d.yaml", "");
    EXPECT_EQ(d.particle_particle[0].parameters.at("tangential_law"), 0);
    EXPECT_EQ(d.particle_particle[0].parameters.at("rolling_model"), 0);
    EXPECT_DOUBLE_EQ(d.particle_particle[0].parameters.at("rolling_damping_ratio"), 0.3);
    const Scene c = parse_scene(kHead +
                                    "models:\n  particle_particle: {name: hertz_mindlin, parameters: "
                                    "{tangential_law: musen, rolling_model: epsd, rolling_damping_ratio: 0.5}}\n",
                                "c.yaml", "");
    EXPECT_EQ(c.particle_particle[0].parameters.at("tangential_law"), 1);
    EXPECT_EQ(c.particle_particle[0].parameters.at("rolling_model"), 1);
    EXPECT_DOUBLE_EQ(c.particle_particle[0].parameters.at("rolling_damping_ratio"), 0.5);

    EXPECT_FALSE(parse_scene(head_with("  end_time: 0.02\n", "  end_time: 0.02\n  orientations: false\n"), "o.yaml", "")
                     .orientations);

    const Scene a = parse_scene(kHead, "a.yaml", "");
    EXPECT_TRUE(a.detection.auto_skin);
    EXPECT_DOUBLE_EQ(a.detection.skin_factor, 0.1);
    EXPECT_TRUE(a.particles.empty());
    EXPECT_TRUE(a.walls.empty());
}

std::string lattice_scene(const std::string& seed_line, const std::string& sim_seed = "") {
    return "simulation: {time_step: 1e-6, end_time: 1e-3, save_interval: 1e-4" + sim_seed + "}\n" +
           "materials: [{name: glass, density: 2500, youngs_modulus: 5e7, poisson_ratio: 0.3}]\n"
           "particles:\n"
           "  - lattice:\n"
           "      material: glass\n"
           "      radius: 0.5e-3\n"
           "      origin: [0, 0, 0]\n"
           "      spacing: 2e-3\n"
           "      count: [4, 3, 2]\n"
           "      jitter: 1e-4\n"
           "      velocity: [0, 0, -1]\n"
           "      velocity_jitter: 0.5\n" +
           seed_line;
}

TEST(SceneReader, LatticeJitterIsSeededAndReproducible) {
    const Scene a = parse_scene(lattice_scene("      seed: 7\n"), "a.yaml", "");
    const Scene b = parse_scene(lattice_scene("      seed: 7\n"), "b.yaml", "");
    const Scene c = parse_scene(lattice_scene("      seed: 8\n"), "c.yaml", "");
    const Scene d = parse_scene(lattice_scene("", ", seed: 7"), "d.yaml", "");  // default: simulation.seed
    ASSERT_EQ(a.particles.size(), 24u);
    int differ = 0;
    for (std::size_t n = 0; n < a.particles.size(); ++n) {
        EXPECT_EQ(a.particles[n].position, b.particles[n].position);
        EXPECT_EQ(a.particles[n].velocity, b.particles[n].velocity);
        EXPECT_EQ(a.particles[n].position, d.particles[n].position);
        EXPECT_EQ(a.particles[n].velocity, d.particles[n].velocity);
        differ += a.particles[n].position != c.particles[n].position;
        const int i = static_cast<int>(n % 4), j = static_cast<int>(n / 4 % 3), k = static_cast<int>(n / 12);
        const Vec3 grid{i * 2e-3, j * 2e-3, k * 2e-3};
        for (int q = 0; q < 3; ++q) {
            EXPECT_LE(std::abs(a.particles[n].position[q] - grid[q]), 1e-4);
            EXPECT_LE(std::abs(a.particles[n].velocity[q] - (q == 2 ? -1.0 : 0.0)), 0.5);
        }
    }
    EXPECT_EQ(differ, 24);
    // The documented generator: std::mt19937_64(seed), (x >> 11) * 2^-53, six draws per particle
    // (3 position, then 3 velocity). mt19937_64 is fully specified by the standard.
    std::mt19937_64 gen(7);
    double u[6];
    for (double& x : u) x = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    EXPECT_DOUBLE_EQ(a.particles[0].position.x, 1e-4 * (2 * u[0] - 1));
    EXPECT_DOUBLE_EQ(a.particles[0].position.z, 1e-4 * (2 * u[2] - 1));
    EXPECT_DOUBLE_EQ(a.particles[0].velocity.x, 0.5 * (2 * u[3] - 1));
    EXPECT_DOUBLE_EQ(a.particles[0].velocity.z, -1 + 0.5 * (2 * u[5] - 1));
}

const std::string kMat2 = kiesel::testing::kSteelEntry;

TEST(SceneReader, BadInputGivesInputErrorWithFileLineAndField) {
    const std::vector<kiesel::testing::BadScene> cases = {
        {"unknown top key", kHead + "gravty: [0, 0, -9.81]\n", 10, "gravty",
         "unknown key 'gravty'; allowed keys: simulation, gravity, materials"},
        {"unknown nested key", head_with("  end_time: 0.02\n", "  end_tme: 0.02\n"), 3, "simulation.end_tme",
         "allowed keys: time_step, end_time, save_interval, seed"},
        {"duplicate key", kHead + "gravity: [0, 0, 0]\ngravity: [0, 0, 1]\n", 11, "gravity", "duplicate key"},
        {"not a number", head_with("time_step: 1.0e-6", "time_step: fast"), 2, "simulation.time_step",
         "expected a number, got 'fast'"},
        {"empty value", head_with("time_step: 1.0e-6", "time_step:"), 2, "simulation.time_step",
         "expected a number, got nothing"},
        {"vector of 2", kHead + "gravity: [0, -9.81]\n", 10, "gravity", "expected a list of 3 numbers"},
        {"vector element", kHead + "gravity: [0, a, 1]\n", 10, "gravity", "expected a list of 3 numbers"},
        {"missing required", head_with("  save_interval: 1.0e-3\n", ""), 1, "simulation.save_interval",
         "missing required field"},
        {"missing materials", "simulation: {time_step: 1, end_time: 1, save_interval: 1}\n", 1, "materials",
         "missing required field"},
        {"empty materials", "simulation: {time_step: 1, end_time: 1, save_interval: 1}\nmaterials: []\n", 2,
         "materials", "at least one material"},
        {"orientations not a bool", head_with("  end_time: 0.02\n", "  end_time: 0.02\n  orientations: some\n"), 4,
         "simulation.orientations", "expected true or false"},
        {"time_step 0", head_with("time_step: 1.0e-6", "time_step: 0"), 2, "simulation.time_step", "must be > 0"},
        {"end_time < 0", head_with("end_time: 0.02", "end_time: -1"), 3, "simulation.end_time", "must be > 0"},
        {"save_interval 0", head_with("save_interval: 1.0e-3", "save_interval: 0.0"), 4, "simulation.save_interval",
         "must be > 0"},
        {"density 0", head_with("density: 2500", "density: 0"), 7, "materials[0].density", "must be > 0"},
        {"youngs < 0", head_with("youngs_modulus: 5.0e7", "youngs_modulus: -5"), 8, "materials[0].youngs_modulus",
         "must be > 0"},
        {"poisson 0.5", head_with("poisson_ratio: 0.3", "poisson_ratio: 0.5"), 9, "materials[0].poisson_ratio",
         "(-1, 0.5)"},
        {"poisson -1", head_with("poisson_ratio: 0.3", "poisson_ratio: -1"), 9, "materials[0].poisson_ratio",
         "(-1, 0.5)"},
        {"duplicate material", kHead + "  - name: glass\n    density: 1\n    youngs_modulus: 1\n    poisson_ratio: 0\n",
         10, "materials[1].name", "duplicate material name 'glass' (first defined at line 6)"},
        {"property not a number",
         head_with("    poisson_ratio: 0.3\n", "    poisson_ratio: 0.3\n    properties: {surface_energy: high}\n"), 10,
         "materials[0].properties.surface_energy", "expected a number"},
        {"restitution 0", kHead + "interactions:\n  default: {restitution: 0}\n", 11,
         "interactions.default.restitution", "(0, 1]"},
        {"restitution > 1",
         kHead + kMat2 +
             "interactions:\n  pairs:\n    - materials: [glass, steel]\n"
             "      restitution: 1.5\n",
         17, "interactions.pairs[0].restitution", "(0, 1]"},
        {"negative sliding", kHead + "interactions:\n  default:\n    sliding_friction: -0.1\n", 12,
         "interactions.default.sliding_friction", "must be >= 0"},
        {"negative rolling",
         kHead + "interactions:\n  pairs:\n    - {materials: [glass, glass], rolling_friction: -1}\n", 12,
         "interactions.pairs[0].rolling_friction", "must be >= 0"},
        {"pair unknown material", kHead + kMat2 + "interactions:\n  pairs:\n    - materials: [glass, iron]\n", 16,
         "interactions.pairs[0].materials[1]", "unknown material 'iron'; known materials: glass, steel"},
        {"pair of 3", kHead + "interactions:\n  pairs:\n    - materials: [glass, glass, glass]\n", 12,
         "interactions.pairs[0].materials", "expected a list of 2 material names"},
        {"duplicate pair",
         kHead + kMat2 +
             "interactions:\n  pairs:\n    - materials: [glass, steel]\n"
             "    - materials: [steel, glass]\n",
         17, "interactions.pairs[1].materials", "duplicate pair"},
        {"unknown model", kHead + "models:\n  particle_particle: hooke\n", 11, "models.particle_particle",
         "unknown particle_particle model 'hooke'; valid models: hertz_mindlin"},
        {"unknown model in map", kHead + "models:\n  particle_wall: {name: lubrication}\n", 11,
         "models.particle_wall.name", "unknown particle_wall model 'lubrication'; valid models: hertz_mindlin"},
        {"unknown model in a list", kHead + "models:\n  particle_particle: [hertz_mindlin, {name: hooke}]\n", 11,
         "models.particle_particle[1].name", "unknown particle_particle model 'hooke'"},
        {"model named twice", kHead + "models:\n  particle_particle: [hertz_mindlin, hertz_mindlin]\n", 11,
         "models.particle_particle[1]", "model 'hertz_mindlin' is named twice (first as models.particle_particle[0])"},
        {"two contact models", kHead + "models:\n  particle_particle:\n    - hertz_mindlin\n    - sintering\n", 13,
         "models.particle_particle[1]", "two contact models, 'hertz_mindlin' and 'sintering'"},
        // The property a model needs is missing from the material's entry (line 6), by its list path.
        {"material lacks a property",
         kHead + "models:\n  particle_particle: jkr\n"
                 "particles:\n  - list: {material: glass, radius: 1e-3, items: [{position: [0, 0, 0]}]}\n",
         6, "materials[0].properties", "material 'glass' lacks property 'surface_energy'"},
        {"no contact model", kHead + "models:\n  particle_particle: [heat_conduction]\n", 11,
         "models.particle_particle", "no contact model: name one of hertz_mindlin"},
        {"external field in the wrong family", kHead + "models:\n  external_fields: hertz_mindlin\n", 11,
         "models.external_fields", "unknown external_fields model 'hertz_mindlin'"},
        {"plugin that is missing", kHead + "plugins: [no_such_plugin.so]\n", 10, "plugins[0]",
         "plugin file does not exist"},
        {"unknown model parameter",
         kHead + "models:\n  particle_wall:\n    name: hertz_mindlin\n    parameters:\n"
                 "      stiffness: 3\n",
         14, "models.particle_wall.parameters.stiffness", "unknown parameter 'stiffness'"},
        {"unknown option of a choice parameter",
         kHead + "models:\n  particle_wall: {name: hertz_mindlin, parameters: {rolling_model: spring}}\n", 11,
         "models.particle_wall.parameters.rolling_model", "must be one of constant_torque, epsd, got 'spring'"},
        {"number for a choice parameter",
         kHead + "models:\n  particle_particle: {name: jkr, parameters: {tangential_law: 1}}\n", 11,
         "models.particle_particle.parameters.tangential_law", "must be one of coulomb, musen"},
        {"skin negative", kHead + "contact_detection: {skin: -0.1}\n", 10, "contact_detection.skin", "must be > 0"},
        {"skin word", kHead + "contact_detection: {skin: big}\n", 10, "contact_detection.skin",
         "expected 'auto' or a number > 0"},
        {"domain max <= min", kHead + "domain:\n  min: [0, 0, 0]\n  max: [1, 0, 1]\n", 12, "domain.max",
         "max must exceed min"},
        {"lattice radius < 0",
         kHead + "particles:\n  - lattice:\n      material: glass\n      radius: -1e-3\n"
                 "      origin: [0, 0, 0]\n      spacing: 1e-3\n      count: [1, 1, 1]\n",
         13, "particles[0].lattice.radius", "must be > 0"},
        {"lattice radius 0",
         kHead + "particles:\n  - lattice: {material: glass, radius: 0, origin: [0, 0, 0], "
                 "spacing: 1, count: [1, 1, 1]}\n",
         11, "particles[0].lattice.radius", "must be > 0"},
        {"lattice unknown material", kHead + "particles:\n  - lattice:\n      material: sand\n", 12,
         "particles[0].lattice.material", "unknown material 'sand'; known materials: glass"},
        {"lattice count not integer",
         kHead + "particles:\n  - lattice: {material: glass, radius: 1, "
                 "origin: [0, 0, 0], spacing: 1,\n      count: [2, 2.5, 1]}\n",
         12, "particles[0].lattice.count[1]", "expected an integer"},
        {"lattice count zero",
         kHead + "particles:\n  - lattice: {material: glass, radius: 1, origin: [0, 0, 0], "
                 "spacing: 1, count: [2, 0, 1]}\n",
         11, "particles[0].lattice.count[1]", "must be between 1 and"},
        {"lattice spacing 0",
         kHead + "particles:\n  - lattice: {material: glass, radius: 1, origin: [0, 0, 0], "
                 "spacing: [1, 0, 1], count: [1, 1, 1]}\n",
         11, "particles[0].lattice.spacing", "must be > 0"},
        {"lattice missing count",
         kHead + "particles:\n  - lattice: {material: glass, radius: 1, origin: [0, 0, 0], "
                 "spacing: 1}\n",
         11, "particles[0].lattice.count", "missing required field"},
        {"contact_radius < radius",
         kHead + "particles:\n  - list:\n      material: glass\n      radius: 1e-3\n"
                 "      items:\n        - position: [0, 0, 0]\n"
                 "          contact_radius: 0.9e-3\n",
         16, "particles[0].list.items[0].contact_radius", "contact_radius 0.0009 is smaller than radius 0.001"},
        {"list item without radius",
         kHead + "particles:\n  - list:\n      material: glass\n      items:\n"
                 "        - position: [0, 0, 0]\n",
         14, "particles[0].list.items[0].radius", "missing required field"},
        {"list item unknown key",
         kHead + "particles:\n  - list:\n      material: glass\n      items:\n"
                 "        - {position: [0, 0, 0], mass: 1}\n",
         14, "particles[0].list.items[0].mass", "allowed keys: position, velocity"},
        {"two block kinds", kHead + "particles:\n  - list: {items: []}\n    csv: {file: a.csv}\n", 12,
         "particles[0].csv", "exactly one of the keys list, csv, lattice"},
        {"csv missing file",
         kHead + "particles:\n  - csv:\n      file: nothere.csv\n      material: glass\n"
                 "      radius: 1e-3\n",
         12, "particles[0].csv.file", "nothere.csv' does not exist"},
        {"csv directory", kHead + "particles:\n  - csv: {file: ., material: glass, radius: 1e-3}\n", 11,
         "particles[0].csv.file", "is not a regular file"},
        {"csv without radius",
         kHead + "particles:\n  - csv: {file: particles_noheader.csv, material: glass,\n"
                 "            columns: [x, y, z, vx, vy, vz]}\n",
         11, "particles[0].csv.radius", "has no radius column"},
        {"csv unknown column",
         kHead + "particles:\n  - csv:\n      file: particles_noheader.csv\n"
                 "      columns: [x, y, z, u, v, w]\n",
         13, "particles[0].csv.columns", "unknown column 'u'; known columns: x, y, z"},
        {"wall without shape", kHead + "walls:\n  - material: glass\n", 11, "walls[0]", "missing shape"},
        {"wall with two shapes",
         kHead + "walls:\n  - material: glass\n    plane: {center: [0, 0, 0], normal: [0, 0, 1], "
                 "size: 1}\n    box: {min: [0, 0, 0], max: [1, 1, 1]}\n",
         13, "walls[0].box", "exactly one shape key"},
        {"wall missing material", kHead + "walls:\n  - box: {min: [0, 0, 0], max: [1, 1, 1]}\n", 11,
         "walls[0].material", "missing required field"},
        {"wall unknown material", kHead + "walls:\n  - {material: rubber, box: {min: [0, 0, 0], max: [1, 1, 1]}}\n", 11,
         "walls[0].material", "unknown material 'rubber'; known materials: glass"},
        {"plane zero normal",
         kHead + "walls:\n  - material: glass\n    plane:\n      center: [0, 0, 0]\n"
                 "      normal: [0, 0, 0]\n      size: 1\n",
         14, "walls[0].plane.normal", "must not be zero"},
        {"box open_top not bool",
         kHead + "walls:\n  - material: glass\n    box: {min: [0, 0, 0], max: [1, 1, 1], "
                 "open_top: maybe}\n",
         12, "walls[0].box.open_top", "expected true or false"},
        {"cylinder segments",
         kHead + "walls:\n  - material: glass\n    cylinder: {base: [0, 0, 0], axis: [0, 0, 1], "
                 "radius: 1, height: 1, segments: 2}\n",
         12, "walls[0].cylinder.segments", "must be between 3 and"},
        {"stl missing", kHead + "walls:\n  - material: glass\n    stl:\n      file: nothere.stl\n", 13,
         "walls[0].stl.file", "nothere.stl' does not exist"},
        {"yaml syntax", "simulation:\n  time_step: [1, 2\n  end_time: 3\n", 3, "", "YAML syntax error"},
        {"yaml bad indent", "simulation:\n  time_step: 1\n   end_time: 3\n", 3, "", "YAML syntax error"},
        {"not a map", "- 1\n- 2\n", 1, "", "expected a map with keys simulation"},
        {"empty", "# nothing here\n", 1, "", "the scene is empty"},
    };
    for (const auto& c : cases) kiesel::testing::expect_scene_error(c, "bad.yaml", kScenes);
}

// Errors inside a CSV file name the CSV file and its line.
TEST(SceneReader, MalformedCsvNamesCsvFileAndLine) {
    struct Csv {
        std::string file;
        int line;
        std::string why;
    };
    for (const Csv& c : {Csv{"bad_row.csv", 4, "column 'y': expected a number, got 'abc'"},
                         Csv{"bad_count.csv", 3, "expected 4 values (x, y, z, radius), found 3"},
                         Csv{"bad_header.csv", 2, "unknown column 'colour'"}}) {
        SCOPED_TRACE(c.file);
        const std::string text = kHead + "particles:\n  - list: {items: []}\n  - csv: {file: " + c.file +
                                 ", material: glass, radius: 1e-3}\n";
        const InputError e = kiesel::testing::scene_error(text, "bad.yaml", kScenes);
        const std::string what = e.what();
        EXPECT_EQ(e.file(), kScenes + "/" + c.file);
        EXPECT_EQ(e.line(), c.line);
        EXPECT_EQ(e.field(), "particles[1].csv");
        EXPECT_NE(what.find(c.file + ":" + std::to_string(c.line) + ":"), std::string::npos) << what;
        EXPECT_NE(what.find(c.why), std::string::npos) << what;
    }
}

TEST(SceneReader, MalformedStlNamesStlFileAndWall) {
    const std::string text = kHead + "walls:\n  - material: glass\n    stl: {file: bad.stl}\n";
    const InputError e = kiesel::testing::scene_error(text, "bad.yaml", kScenes);
    const std::string what = e.what();
    EXPECT_EQ(e.file(), kScenes + "/bad.stl") << what;
    EXPECT_EQ(e.line(), 5) << what;
    EXPECT_EQ(e.field(), "walls[0].stl.file") << what;
    EXPECT_NE(what.find("bad.yaml:12"), std::string::npos) << what;
}

// A wall whose STL coordinates overflow when scaled: the scale is the field to change, not the file.
TEST(SceneReader, StlScaleOverflowNamesTheScale) {
    const std::string text = kHead + "walls:\n  - material: glass\n    stl: {file: tetra.stl, scale: 1e308}\n";
    const InputError e = kiesel::testing::scene_error(text, "bad.yaml", kScenes);
    EXPECT_EQ(e.field(), "walls[0].stl.scale") << e.what();
    EXPECT_NE(std::string(e.what()).find("overflows after scaling"), std::string::npos) << e.what();
}

// No byte below 0x20 (but for none at all: messages are one line) and no DEL reaches the terminal.
void expect_printable(const std::string& what) {
    for (char c : what)
        EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f)
            << "control byte " << +static_cast<unsigned char>(c) << " in: " << printable(what);
}

TEST(UserText, PrintableEscapesControlBytesAndKeepsUtf8) {
    using namespace std::string_literals;
    EXPECT_EQ(printable("\x7f"
                        "ELF\x02\x01\x01"),
              "\\x7fELF\\x02\\x01\\x01");
    EXPECT_EQ(printable("a\0b"s), "a\\x00b");  // the NUL does not end the text
    EXPECT_EQ(printable("tab\there\nnew\r"), "tab\\there\\nnew\\r");
    EXPECT_EQ(printable("Gr\xc3\xb6\xc3\x9f"
                        "e \xe6\xb0\xb4 \xf0\x9f\x98\x80"),
              "Gr\xc3\xb6\xc3\x9f"
              "e \xe6\xb0\xb4 \xf0\x9f\x98\x80");  // UTF-8 stays: ö ß 水 😀
    // Bytes that are no UTF-8: Latin-1 é, a lone continuation byte, an overlong '/', a surrogate, a cut sequence.
    EXPECT_EQ(printable("caf\xe9"), "caf\\xe9");
    EXPECT_EQ(printable("\x80"), "\\x80");
    EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");
    EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");
    EXPECT_EQ(printable("\xe6\xb0"), "\\xe6\\xb0");
    EXPECT_EQ(printable("\xff\xfex\0"s), "\\xff\\xfex\\x00");
    // Escaping twice changes nothing (InputError escapes a message that may quote another), and
    // backslashes of Windows paths stay.
    EXPECT_EQ(printable(printable("\x01 C:\\dir")), "\\x01 C:\\dir");
}

TEST(UserText, TextFileProblemNamesBinaryAndUtf16) {
    using namespace std::string_literals;
    EXPECT_EQ(text_file_problem("x, y, z\n1, 2, 3\n"), "");
    EXPECT_EQ(text_file_problem("\xef\xbb\xbfx,y,z\n"), "");  // UTF-8 with a byte-order mark is text
    EXPECT_EQ(text_file_problem("name: Stra\xc3\x9f"
                                "e\n"),
              "");
    EXPECT_EQ(text_file_problem(""), "");
    EXPECT_NE(text_file_problem("\xff\xfex\0,\0y\0"s).find("UTF-16"), std::string::npos);
    EXPECT_NE(text_file_problem("\xfe\xff\0x\0,"s).find("UTF-16"), std::string::npos);
    EXPECT_NE(text_file_problem("x\0,\0y\0,\0z\0\n\0"s).find("UTF-16"), std::string::npos);  // no mark
    EXPECT_EQ(text_file_problem("x,y\n1,2\n3,\0"s), "not a text file (a NUL byte on line 3)");
    // Binary without a NUL: 200 of 256 bytes are no text (>10 %).
    std::string noise;
    for (int i = 0; i < 256; ++i) noise += static_cast<char>(i < 200 ? 0x80 + i % 64 : 'a');
    EXPECT_EQ(text_file_problem(noise), "not a text file (200 of the first 256 bytes are binary)");
    // A few stray Latin-1 bytes in a long text are text (their escapes then show in messages).
    EXPECT_EQ(text_file_problem("columns: x, y, z, caf\xe9, th\xe9, and some more text to be long\n"), "");
}

class SceneReaderFiles : public kiesel::testing::TempDirTest {
protected:
    SceneReaderFiles() : TempDirTest("scene_reader") {}

    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream(path(name), std::ios::binary) << bytes;
        return path(name);
    }
    // The InputError of the scene kHead + a CSV block of `csv`, read from the test's directory.
    InputError csv_error(const std::string& csv) const {
        write("p.csv", csv);
        const std::string text = kHead + "particles:\n  - csv: {file: p.csv, material: glass, radius: 1e-3}\n";
        return kiesel::testing::scene_error(text, "s.yaml", dir_.string());
    }
};

// D14: a CSV that is an ELF binary gave "header: unknown column '^?ELF^B^A^A..." with the raw
// control bytes; it is now "not a text file", in one line without control bytes.
TEST_F(SceneReaderFiles, BinaryCsvIsNotATextFile) {
    using namespace std::string_literals;
    const InputError e = csv_error(
        "\x7f"
        "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0>\0\x01\0\0\0"s);
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path("p.csv"));
    EXPECT_EQ(e.field(), "particles[0].csv");
    EXPECT_NE(what.find("not a text file (a NUL byte on line 1)"), std::string::npos) << what;
    expect_printable(what);
}

TEST_F(SceneReaderFiles, Utf16CsvSaysSaveAsUtf8) {
    using namespace std::string_literals;
    const std::string what = csv_error("\xff\xfex\0,\0y\0,\0z\0\n\0"s).what();
    EXPECT_NE(what.find("UTF-16"), std::string::npos) << what;
    EXPECT_NE(what.find("save it as UTF-8"), std::string::npos) << what;
    expect_printable(what);
}

// A NUL inside a value cut the message at the NUL ("got '0.01" and nothing after).
TEST_F(SceneReaderFiles, NulInACsvValueIsNamedWithItsLine) {
    using namespace std::string_literals;
    const std::string what = csv_error("x,y,z\n0,0,0\n0,0.01\0,0\n"s).what();
    EXPECT_NE(what.find("p.csv: 'particles[0].csv': not a text file (a NUL byte on line 3)"), std::string::npos)
        << what;
    expect_printable(what);
}

// Stray bytes that are no UTF-8 (too few for "not a text file") are quoted as escapes.
TEST_F(SceneReaderFiles, NonUtf8BytesInACsvHeaderAreEscaped) {
    const std::string what = csv_error("x, y, z, temp\xe9rature_in_kelvin_of_the_particle\n0, 0, 0, 300\n").what();
    EXPECT_NE(what.find("header: unknown column 'temp\\xe9rature_in_kelvin_of_the_particle'"), std::string::npos)
        << what;
    expect_printable(what);
}

// "CSV UTF-8" as spreadsheets save it: the byte-order mark is not part of the first column's name.
TEST_F(SceneReaderFiles, Utf8ByteOrderMarkInACsvIsSkipped) {
    write("p.csv", "\xef\xbb\xbfx,y,z\n0.001,0.002,0.003\n");
    const Scene s = parse_scene(kHead + "particles:\n  - csv: {file: p.csv, material: glass, radius: 1e-3}\n", "s.yaml",
                                dir_.string());
    ASSERT_EQ(s.particles.size(), 1u);
    EXPECT_EQ(s.particles[0].position, (Vec3{0.001, 0.002, 0.003}));
}

TEST_F(SceneReaderFiles, BinaryOrUtf16SceneIsNamed) {
    using namespace std::string_literals;
    for (const auto& [bytes, why] : {std::pair{"\x7f"
                                               "ELF\x02\x01\x01\0\0\0"s,
                                               "not a text file (a NUL byte on line 1)"s},
                                     std::pair{"\xff\xfes\0i\0m\0:\0"s, "UTF-16"s}}) {
        const InputError e = kiesel::testing::input_error_of([&] { read_scene(write("s.yaml", bytes)); });
        const std::string what = e.what();
        EXPECT_EQ(what.find(path("s.yaml") + ": "), 0u) << what;
        EXPECT_NE(what.find(why), std::string::npos) << what;
        expect_printable(what);
    }
}

// A value with control bytes (a YAML escape) is quoted escaped.
TEST(SceneReader, ControlBytesOfAValueAreEscaped) {
    const std::string text = head_with("time_step: 1.0e-6", "time_step: \"\\x01\\x1b[31mfast\"");
    const InputError e = kiesel::testing::scene_error(text, "bad.yaml", kScenes);
    const std::string what = e.what();
    EXPECT_NE(what.find("expected a number, got '\\x01\\x1b[31mfast'"), std::string::npos) << what;
    expect_printable(what);
}

// D15: yaml-cpp takes keys of at most 1024 characters and said only "illegal map value".
TEST(SceneReader, OverlongKeyIsNamedWithItsLine) {
    const std::string text = kHead + "gravity: [0, 0, -9.81]\n" + std::string(100'000, 'k') + ": 1\n";
    const InputError e = kiesel::testing::scene_error(text, "bad.yaml", kScenes);
    const std::string what = e.what();
    EXPECT_EQ(e.line(), 11) << what;
    EXPECT_NE(what.find("a key of 100000 characters: the YAML reader takes keys of at most 1024 characters"),
              std::string::npos)
        << what.substr(0, 300);
    // 1024 characters are still a key (here an unknown one).
    const InputError at_limit =
        kiesel::testing::scene_error(kHead + std::string(1024, 'k') + ": 1\n", "bad.yaml", kScenes);
    EXPECT_NE(std::string(at_limit.what()).find("unknown key"), std::string::npos)
        << std::string(at_limit.what()).substr(0, 300);
}

// D15: a scene larger than a results file stores (64 MiB of /scene/text) was refused by the
// writer, naming the output; it is refused when read, naming the scene and its size.
TEST_F(SceneReaderFiles, SceneLargerThanAResultsFileStoresIsRefusedNamingIt) {
    const std::size_t bytes = kMaxStoredTextBytes + 1;
    std::string text = kHead + "# ";
    text += std::string(bytes - text.size() - 1, 'c') + "\n";
    ASSERT_EQ(text.size(), bytes);
    // The file reader goes by the file's size, before reading: a sparse file of that size will do.
    const std::string scene = write("big.yaml", kHead);
    std::filesystem::resize_file(scene, bytes);
    for (const bool from_file : {true, false}) {
        const InputError e = kiesel::testing::input_error_of([&] {
            if (from_file)
                read_scene(scene);
            else
                parse_scene(text, scene, dir_.string());
        });
        const std::string what = e.what();
        EXPECT_EQ(e.file(), scene);
        EXPECT_NE(what.find("the scene is 64.0 MiB (67108865 B), more than a results file stores of a scene (64 MiB)"),
                  std::string::npos)
            << what;
    }
    // At the limit the size passes; the NUL put last then stops the reading at once (parsing 64 MiB of
    // comment would take seconds).
    text.erase(text.size() - 2, 1);
    text.back() = '\0';
    ASSERT_EQ(text.size(), kMaxStoredTextBytes);
    const InputError e = kiesel::testing::scene_error(text, scene, dir_.string());
    EXPECT_NE(std::string(e.what()).find("not a text file (a NUL byte on line 10)"), std::string::npos) << e.what();
}

// Each lattice below the one-lattice cap (1e8), together over the scene's cap (1e8): refused while
// reading ahead, before the first one is generated (6e7 particles would take 8 GB), at the lattice
// whose count crosses the total.
TEST(SceneReader, LatticesOverTheScenesTotalCapAreRefusedBeforeAnyIsGenerated) {
    const std::string lattice =
        "  - lattice: {material: glass, radius: 1.0e-4, origin: [0, 0, 0], spacing: 3.0e-4, count: [1000, 600, 100]}\n";
    const std::string text = kHead + "particles:\n" + lattice + lattice;  // the second at line 12
    const InputError e = kiesel::testing::scene_error(text, "two.yaml", "");
    const std::string what = e.what();
    EXPECT_EQ(e.line(), 12) << what;
    EXPECT_EQ(e.field(), "particles[1].lattice.count") << what;
    EXPECT_NE(what.find("120000000 particles in all (this one 60000000); at most 100000000 in a scene"),
              std::string::npos)
        << what;
}

TEST(SceneReader, MissingSceneFile) {
    const InputError e = kiesel::testing::input_error_of([&] { read_scene(kScenes + "/no_such_scene.yaml"); });
    EXPECT_NE(std::string(e.what()).find("no_such_scene.yaml"), std::string::npos);
}

// Every prefix and many single-byte corruptions of a valid scene either parse or give an
// InputError: nothing else escapes, nothing crashes.
TEST(SceneReader, NeverCrashesOnCorruptedInput) {
    const std::string text = read_text(kScenes + "/full.yaml");
    auto check = [&](const std::string& t) {
        try {
            parse_scene(t, "fuzz.yaml", kScenes);
        } catch (const InputError&) {
        } catch (const std::exception& e) {
            ADD_FAILURE() << "non-input error " << e.what() << " for:\n" << t;
        }
    };
    for (std::size_t n = 0; n < text.size(); n += 7) check(text.substr(0, n));
    std::mt19937_64 gen(1);
    const std::string alphabet = "-:[]{},#&*!|>'\"%@ \n\t0.5e-x";
    for (int k = 0; k < 400; ++k) {
        std::string t = text;
        t[gen() % t.size()] = alphabet[gen() % alphabet.size()];
        check(t);
    }
}

Scene b1_scene(double dt) {
    Scene s;
    s.materials.push_back({"b1", 2500, 5e7, 0.3, {}});
    ParticleInit p;
    p.radius = p.contact_radius = 0.5e-3;
    s.particles.push_back(p);
    p.radius = p.contact_radius = 1e-3;  // the larger one does not set T_R
    s.particles.push_back(p);
    s.time_step = dt;
    s.end_time = 1;
    s.save_interval = 1e-3;
    return s;
}

TEST(SceneChecks, RayleighTimeAgainstHandValue) {
    // G = 5e7 / 2.6; T_R = pi 0.5e-3 sqrt(2500 / G) / (0.1631 * 0.3 + 0.8766) = 1.935e-5 s.
    EXPECT_NEAR(sim::rayleigh_time(b1_scene(1e-6)), 1.935e-5, 1.935e-5 * 1e-3);
    EXPECT_TRUE(std::isinf(sim::rayleigh_time(Scene{})));
}

TEST(SceneChecks, Warnings) {
    const auto big = sim::scene_warnings(b1_scene(5e-6));
    ASSERT_EQ(big.size(), 1u);
    EXPECT_NE(big[0].find("T_R = 1.935e-05 s"), std::string::npos) << big[0];
    EXPECT_NE(big[0].find("recommended time_step <= 3.87e-06 s"), std::string::npos) << big[0];
    EXPECT_TRUE(sim::scene_warnings(b1_scene(1e-6)).empty());

    Scene s = b1_scene(1e-6);
    s.save_interval = 1e-7;
    const auto w = sim::scene_warnings(s);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("save_interval"), std::string::npos);

    Scene empty = b1_scene(1e-6);
    empty.particles.clear();
    const auto e = sim::scene_warnings(empty);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("no particles"), std::string::npos);
}

TEST(SceneChecks, DragFieldTimeStepAgainstItsRelaxationTime) {
    // Stokes time of the 0.5 mm particle in a liquid of 1 Pa s: m / (6 pi mu R) with
    // m = 2500 * 4/3 pi (0.5e-3)^3 = 1.309e-6 kg: 1.309e-6 / (6 pi * 1 * 0.5e-3) = 1.389e-4 s;
    // the rotational time is 6/20 of it, 4.167e-5 s, and sets the limit (0.2 of it: 8.33e-6 s).
    Scene s = b1_scene(1e-6);
    s.external_fields = {{"viscous_drag", {{"medium_viscosity", 1.0}, {"medium_density", 1000}}}};
    EXPECT_TRUE(sim::scene_warnings(s).empty());
    s.time_step = 2e-5;  // also above 0.2 T_R: two warnings
    const auto w = sim::scene_warnings(s);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[1].find("relaxation time 4.167e-05 s of field 'viscous_drag' for particle 0"), std::string::npos)
        << w[1];
    EXPECT_NE(w[1].find("recommended time_step <= 8.33e-06 s"), std::string::npos) << w[1];
    s.external_fields[0].parameters["rotational_drag"] = 0;  // translational only: 1.389e-4 s
    s.time_step = 1e-6;
    EXPECT_TRUE(sim::scene_warnings(s).empty());
    s.time_step = 5e-5;
    const auto t = sim::scene_warnings(s);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_NE(t[1].find("relaxation time 0.0001389 s"), std::string::npos) << t[1];
}

}  // namespace
}  // namespace kiesel::io

namespace {

// Every example the README points to must stay a valid scene whose models the engines accept.
TEST(Examples, EverySceneReadsAndItsModelsBuild) {
    int scenes = 0;
    for (const auto& dir : std::filesystem::directory_iterator(std::string(KIESEL_SOURCE_DIR) + "/examples")) {
        const std::filesystem::path file = dir.path() / "scene.yaml";
        if (!std::filesystem::exists(file)) continue;
        SCOPED_TRACE(file.string());
        try {
            const kiesel::Scene scene = kiesel::io::read_scene(file.string());
            EXPECT_FALSE(scene.particles.empty());
            (void)kiesel::sim::make_law_tables(scene);
            ++scenes;
        } catch (const std::exception& e) {
            ADD_FAILURE() << e.what();
        }
    }
    EXPECT_GE(scenes, 4);
}

}  // namespace
