// Model plugins end to end: plugins/template is configured and built out of
// tree against this build tree (find_package(Kiesel)), loaded from a scene's
// `plugins:` list, and its force checked in a run; errors for bad plugins,
// bad parameters and the device engine.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/catalog/plugin_loader.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/sim/simulator.hpp"

namespace {

namespace fs = std::filesystem;

// Builds the template once per test run; returns the library's path ("" on failure, with the log).
const std::string& template_plugin(std::string* log_out = nullptr) {
    static std::string log;
    static const std::string path = [] {
        const fs::path dir = fs::temp_directory_path() / ("kiesel_plugin_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        // Removed when the test program exits (the library stays loaded until then).
        static const struct Cleanup {
            fs::path dir;
            ~Cleanup() {
                std::error_code ec;
                fs::remove_all(dir, ec);
            }
        } cleanup{dir};
        const fs::path log_file = dir / "build.log";
        const std::string configure =
            std::string("\"") + KIESEL_CMAKE_COMMAND + "\" -S \"" + KIESEL_SOURCE_DIR + "/plugins/template\" -B \"" +
            (dir / "build").string() + "\" -G \"" + KIESEL_CMAKE_GENERATOR + "\" -DCMAKE_CXX_COMPILER=\"" +
            KIESEL_CXX_COMPILER + "\" -DKiesel_DIR=\"" + KIESEL_BINARY_DIR + "\" > \"" + log_file.string() + "\" 2>&1";
        const std::string build = std::string("\"") + KIESEL_CMAKE_COMMAND + "\" --build \"" +
                                  (dir / "build").string() + "\" >> \"" + log_file.string() + "\" 2>&1";
        const bool ok = std::system(configure.c_str()) == 0 && std::system(build.c_str()) == 0;
        std::ifstream in(log_file);
        log.assign(std::istreambuf_iterator<char>(in), {});
        const fs::path lib = dir / "build" / "libmy_linear_spring.so";
        return ok && fs::exists(lib) ? lib.string() : std::string();
    }();
    if (log_out) *log_out = log;
    return path;
}

std::string scene_text(const std::string& plugin, const std::string& parameters) {
    // Two particles overlapping by 1e-5 m, at rest, no gravity: after one step
    // the contact force on each is k * delta along the line of centres.
    return "simulation: {time_step: 1.0e-7, end_time: 1.0e-7, save_interval: 1.0e-7}\n"
           "gravity: [0, 0, 0]\n"
           "materials:\n  - {name: m, density: 1000, youngs_modulus: 1.0e7, poisson_ratio: 0.3}\n"
           "plugins: ['" +
           plugin +
           "']\n"
           "models:\n  particle_particle: {name: my_linear_spring, parameters: " +
           parameters +
           "}\n"
           "particles:\n  - list:\n      material: m\n      radius: 1.0e-3\n      items:\n"
           "        - {position: [0, 0, 0]}\n        - {position: [1.99e-3, 0, 0]}\n";
}

TEST(Plugin, TemplateBuildsOutOfTreeLoadsAndGivesItsForce) {
    std::string log;
    const std::string lib = template_plugin(&log);
    ASSERT_FALSE(lib.empty()) << "building plugins/template failed:\n" << log;
    const kiesel::Scene scene = kiesel::io::parse_scene(scene_text(lib, "{stiffness: 2.0e5}"), "plugin.yaml", ".");
    ASSERT_EQ(scene.particle_particle.size(), 1u);
    EXPECT_EQ(scene.particle_particle[0].name, "my_linear_spring");
    EXPECT_DOUBLE_EQ(scene.particle_particle[0].parameters.at("damping"), 0.0);  // the plugin's default

    const kiesel::catalog::ModelInfo* info =
        kiesel::catalog::find_model(kiesel::catalog::Family::ParticleParticle, "my_linear_spring");
    ASSERT_NE(info, nullptr);
    EXPECT_FALSE(info->device);
    ASSERT_EQ(info->parameters.size(), 2u);
    EXPECT_EQ(info->parameters[0].unit, "N/m");

    kiesel::sim::Simulator sim(scene, {1, kiesel::sim::Backend::Cpu});
    sim.step();
    const kiesel::Frame f = sim.frame();
    // delta = 2e-3 - 1.99e-3 = 1e-5 m (to rounding of the positions); F = 2e5 * 1e-5 = 2 N on
    // particle 0 towards -x, and +2 N on particle 1 (the step moves them by ~1e-14 m only).
    EXPECT_NEAR(f.force[0].x, -2.0, 1e-6);
    EXPECT_NEAR(f.force[1].x, 2.0, 1e-6);
    EXPECT_EQ(f.force[0].y, 0.0);
    EXPECT_EQ(f.contacts_pp, 1u);
}

TEST(Plugin, ParametersTheModelRejectsAreInputErrors) {
    const std::string lib = template_plugin();
    ASSERT_FALSE(lib.empty());
    const kiesel::Scene scene = kiesel::io::parse_scene(scene_text(lib, "{stiffness: -1}"), "plugin.yaml", ".");
    try {
        kiesel::sim::Simulator sim(scene, {1, kiesel::sim::Backend::Cpu});
        FAIL() << "expected an InputError";
    } catch (const kiesel::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("stiffness must be > 0"), std::string::npos) << e.what();
    }
}

TEST(Plugin, UnknownParameterOfAPluginModelIsAnError) {
    const std::string lib = template_plugin();
    ASSERT_FALSE(lib.empty());
    try {
        kiesel::io::parse_scene(scene_text(lib, "{stifness: 1}"), "plugin.yaml", ".");
        FAIL() << "expected an InputError";
    } catch (const kiesel::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("unknown parameter 'stifness'"), std::string::npos) << what;
        EXPECT_NE(what.find("stiffness, damping"), std::string::npos) << what;
    }
}

TEST(Plugin, DeviceEngineRefusesPluginModels) {
    const std::string lib = template_plugin();
    ASSERT_FALSE(lib.empty());
    const kiesel::Scene scene = kiesel::io::parse_scene(scene_text(lib, "{stiffness: 2.0e5}"), "plugin.yaml", ".");
    try {
        kiesel::sim::Simulator sim(scene, {1, kiesel::sim::Backend::DeviceHost});
        FAIL() << "expected an InputError";
    } catch (const kiesel::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("CPU engine only"), std::string::npos) << e.what();
    }
}

TEST(Plugin, AFileThatIsNoPluginGivesAClearError) {
    const fs::path bogus = fs::temp_directory_path() / ("kiesel_not_a_plugin_" + std::to_string(::getpid()) + ".so");
    std::ofstream(bogus) << "not a library";
    try {
        kiesel::catalog::load_plugin(bogus.string());
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot load plugin"), std::string::npos) << e.what();
    }
    EXPECT_THROW(kiesel::catalog::load_plugin("/nonexistent/libnothing.so"), std::runtime_error);
    // Through a scene: file, line and field.
    try {
        kiesel::io::parse_scene(scene_text(bogus.string(), "{stiffness: 1}"), "plugin.yaml", ".");
        FAIL() << "expected an InputError";
    } catch (const kiesel::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("plugin.yaml:5: 'plugins[0]'"), std::string::npos) << e.what();
    }
    fs::remove(bogus);
}

// A plugin model keeps a per-contact aux value (the loader cannot know that it does not): `kiesel
// run` saves it in /history/pair_aux and wall_aux, and a resumed run continues from it bit for bit.
TEST(Plugin, RunSavesTheAuxValuesAndResumesFromThem) {
    const std::string lib = template_plugin();
    ASSERT_FALSE(lib.empty());
    const fs::path dir = fs::temp_directory_path() / ("kiesel_plugin_run_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string scene = scene_text(lib, "{stiffness: 2.0e5}");
    scene.replace(scene.find("end_time: 1.0e-7"), 16, "end_time: 6.0e-7");
    std::ofstream(dir / "plugin.yaml") << scene;
    const auto kiesel_cli = [&](const std::string& args) {
        const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 '" + KIESEL_CLI_PATH + "' " + args +
                                " > out.txt 2> err.txt";
        return std::system(cmd.c_str());
    };
    ASSERT_EQ(kiesel_cli("run plugin.yaml -o whole.h5 -q"), 0);
    ASSERT_EQ(kiesel_cli("run plugin.yaml -o part.h5 -q --until 3.0e-7"), 0);
    ASSERT_EQ(kiesel_cli("run --resume part.h5 -q"), 0);  // -> part_resumed.h5
    EXPECT_EQ(kiesel_cli("file check whole.h5"), 0);
    const kiesel::io::ResultsReader whole((dir / "whole.h5").string()), rest((dir / "part_resumed.h5").string());
    EXPECT_FALSE(whole.contents().temperature);
    EXPECT_TRUE(whole.contents().pair_aux);
    EXPECT_TRUE(whole.contents().wall_aux);
    ASSERT_EQ(whole.frame_count(), 7u);
    ASSERT_EQ(rest.frame_count(), 4u);  // 3e-7 .. 6e-7 s
    const kiesel::Frame a = whole.read_frame(6), b = rest.read_frame(3);
    ASSERT_TRUE(a.history.valid);
    EXPECT_EQ(a.history.pair_count(), 1u);
    EXPECT_EQ(a.history.pair_aux.size(), 1u);
    EXPECT_EQ(a.history.pair_aux, b.history.pair_aux);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    fs::remove_all(dir);
}

}  // namespace
