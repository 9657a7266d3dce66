// The `kiesel` program end to end: help texts, a small run and its frames, input and usage errors
// with their exit codes, info, export vtk, and a graceful stop on SIGINT/SIGTERM. Runs the built
// binary (KIESEL_CLI_PATH) as a child process, so it tests exactly what users get.
#include <fcntl.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/sim/simulator.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::io::ResultsReader;

// 4 particles dropped onto a plane: 1000 steps (dt 5 us to 5 ms); save every 300 steps, so the
// frames are at steps 0, 300, 600, 900 and the end step 1000, which is no multiple of 300.
constexpr const char* kFallingScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 5.0e-3
  save_interval: 1.5e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [2, 2, 1]
      velocity: [0, 0, -0.5]
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
)";

// The same for 10 s of simulated time (2 million steps, minutes of wall time): only ever stopped by
// a signal. Saves every 40 steps so that frames appear within milliseconds.
constexpr const char* kLongScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 10.0
  save_interval: 2.0e-4
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [4, 4, 2]
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
)";

using Result = kiesel::testing::CliResult;
using kiesel::testing::contains;
using kiesel::testing::read_text;

class CliTest : public kiesel::testing::TempDirTest {
protected:
    CliTest() : TempDirTest("cli") {}

    fs::path write_file(const std::string& name, const std::string& text) const {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p;
    }

    // Runs `kiesel ARGS` in `cwd` (default: the test's directory), output captured in the test's directory.
    Result kiesel(const std::string& args, const fs::path& cwd = {}) const {
        return kiesel::testing::run_kiesel(args, cwd.empty() ? dir_ : cwd, "", dir_);
    }
};

TEST_F(CliTest, HelpOfEveryCommandExitsZeroAndNamesItsOptions) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"--help", {"run", "info", "export", "models", "--version", "Example", "Exit codes", "130"}},
        {"run --help", {"SCENE", "--output", "--threads", "--quiet", "--progress", "--summary-json", "Example", "130"}},
        {"info --help", {"FILE", "Example"}},
        {"export --help", {"vtk", "Example"}},
        {"export vtk --help", {"FILE", "DIR", ".pvd", "Example"}},
        {"models --help", {"Example"}},
    };
    for (const auto& [args, words] : cases) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
        for (const std::string& w : words) EXPECT_TRUE(contains(r.out, w)) << "'kiesel " << args << "' lacks " << w;
    }
}

TEST_F(CliTest, VersionExitsZero) {
    const Result r = kiesel("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(contains(r.out, "kiesel ")) << r.out;
}

// Waiting OpenMP threads sleep unless the environment chose a policy (core/omp_wait_policy.hpp):
// libgomp's own report (OMP_DISPLAY_ENV=verbose, on stderr at its start) shows the spin count it
// runs with, 0 for PASSIVE, and the program's output comes once although it started itself again.
TEST_F(CliTest, OpenMpThreadsSleepWhileTheyWaitUnlessTheUserChose) {
    const auto spin_counts = [&](const std::string& env) {
        const Result r = kiesel::testing::run_in_shell(
            "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT " + env + " OMP_DISPLAY_ENV=verbose " +
                kiesel::testing::shell_quoted(KIESEL_CLI_PATH) + " --version",
            dir_);
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(r.out.find("kiesel "), r.out.rfind("kiesel ")) << "printed more than once:\n" << r.out;
        std::vector<std::string> counts;
        for (std::size_t at = r.err.find("GOMP_SPINCOUNT = '"); at != std::string::npos;
             at = r.err.find("GOMP_SPINCOUNT = '", at + 1))
            counts.push_back(r.err.substr(at + 18, r.err.find('\'', at + 18) - at - 18));
        return counts;
    };
    // The first start runs with libgomp's default, the second (the program again) with PASSIVE.
    EXPECT_EQ(spin_counts(""), (std::vector<std::string>{"300000", "0"}));
    EXPECT_EQ(spin_counts("OMP_WAIT_POLICY=ACTIVE"), (std::vector<std::string>{"30000000000"}));
    EXPECT_EQ(spin_counts("GOMP_SPINCOUNT=1000"), (std::vector<std::string>{"1000"}));
}

TEST_F(CliTest, UsageErrorsExitTwo) {
    for (const std::string args : {"", "frobnicate", "run", "run x.yaml --threads -1", "run x.yaml --progress fancy",
                                   "run x.yaml --no-such-option", "export", "export vtk only_one_arg"}) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 2) << "kiesel " << args << "\n" << r.out << r.err;
        EXPECT_FALSE(r.err.empty()) << "kiesel " << args;
    }
}

// Every line on stderr is a diagnostic: "error: " or "warning: " first (docs/cli.md).
void expect_error_lines(const std::string& args, const Result& r) {
    std::istringstream lines(r.err);
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
        ++n;
        EXPECT_EQ(line.rfind("error: ", 0), 0u) << "kiesel " << args << ": stderr line " << n << ": " << line;
    }
    EXPECT_GT(n, 0) << "kiesel " << args << ": nothing on stderr";
}

// D12: CLI11's messages lacked the "error: " prefix, an unknown command was "A subcommand is
// required", numeric values wrapped ("--every -3") or passed unchecked ("--until nan"), and the
// --until range was printed with DBL_MAX in 309 digits.
TEST_F(CliTest, UsageErrorsAreOneErrorLineNamingOptionValueAndRange) {
    write_file("fall.yaml", kFallingScene);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"frobnicate",
         "error: unknown command 'frobnicate'; the commands are run, info, export, models, file, agglomerate, "
         "generate, "
         "analyze, scene (see "
         "'kiesel --help')"},
        {"frobnicate --threads 2", "error: unknown command 'frobnicate'"},
        {"", "error: missing command: give one of run, info, export, models, file"},
        {"export pdf x.h5", "error: unknown subcommand 'pdf' of 'kiesel export'; the subcommands are vtk"},
        {"file", "error: missing subcommand of 'kiesel file': give one of cut, thin, merge, check"},
        {"run fall.yaml --threads 5000",
         "error: --threads: got '5000'; expected a whole number from 0 to 4096 (see 'kiesel run --help')"},
        {"run fall.yaml --threads -1", "error: --threads: got '-1'; expected a whole number from 0 to 4096"},
        {"run fall.yaml --threads 2.5", "error: --threads: got '2.5'; expected a whole number from 0 to 4096"},
        {"run fall.yaml --threads 4294967297", "error: --threads: got '4294967297'"},
        {"run fall.yaml --until -1", "error: --until: got '-1'; expected a time in s, a finite number > 0"},
        {"run fall.yaml --until 0", "error: --until: got '0'; expected a time in s, a finite number > 0"},
        {"run fall.yaml --until nan", "error: --until: got 'nan'"},
        {"run fall.yaml --until inf", "error: --until: got 'inf'"},
        {"run fall.yaml --until 1e400", "error: --until: got '1e400'"},
        {"run fall.yaml --until soon", "error: --until: got 'soon'"},
        {"run fall.yaml --device-memory-limit -5GB",
         "error: --device-memory-limit: got '-5GB'; expected a size from 0 to 1 PiB such as 20GB or 512MiB"},
        {"run fall.yaml --device-memory-limit 1e30", "error: --device-memory-limit: got '1e30'"},
        {"run fall.yaml --device-memory-limit 2PiB", "error: --device-memory-limit: got '2PiB'"},
        {"run fall.yaml --device-memory-limit 5XB", "error: --device-memory-limit: got '5XB'"},
        {"run fall.yaml --progress fancy", "error: --progress: fancy not in {auto,bar,plain,none}"},
        {"run fall.yaml --no-such-option", "error: The following argument was not expected: --no-such-option"},
        {"run fall.yaml other.yaml", "error: The following argument was not expected: other.yaml"},
        {"run fall.yaml --threads", "error: --threads: the value is missing (see 'kiesel run --help')"},
        {"--frobnicate", "error: '--frobnicate' is not an option of 'kiesel'; give a command first: run, info"},
        {"export vtk only_one_arg", "error: DIR is required (see 'kiesel export vtk --help')"},
    };
    for (const auto& [args, message] : cases) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 2) << "kiesel " << args << "\n" << r.err;
        EXPECT_TRUE(contains(r.err, message)) << "kiesel " << args << "\nexpected: " << message << "\ngot: " << r.err;
        EXPECT_LT(r.err.size(), 300u) << "kiesel " << args << ": " << r.err;  // no 309-digit numbers
        expect_error_lines(args, r);
        EXPECT_TRUE(r.out.empty()) << "kiesel " << args << ": " << r.out;
    }
    EXPECT_FALSE(fs::exists(dir_ / "fall.h5")) << "a rejected command line ran";
}

// The values at the ends of the ranges are taken, in the spellings users type.
TEST_F(CliTest, NumericOptionsTakeTheirWholeRange) {
    write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml -o a.h5 -q --threads 1 --until 1.5e-3 --device-memory-limit 1.5GiB");
    ASSERT_EQ(r.code, 0) << r.err;
    const ResultsReader results((dir_ / "a.h5").string());
    EXPECT_NEAR(results.times().back(), 1.5e-3, 1e-12);  // stopped at --until, step 300
    for (const std::string args :
         {"--threads 0", "--threads 4096", "--threads +1", "--until +2e-3", "--device-memory-limit 0",
          "--device-memory-limit 1PiB", "--device-memory-limit 512mib", "--device-memory-limit 2000"}) {
        // --help after the options: CLI11 checks the values, then prints the help instead of running.
        const Result h = kiesel("run fall.yaml " + args + " --help");
        EXPECT_EQ(h.code, 0) << args << "\n" << h.err;
    }
    EXPECT_EQ(kiesel("run fall.yaml --threads 5000 --help").code, 2) << "--help did not check the values";
}

TEST_F(CliTest, RunWritesFramesAtZeroEverySaveAndEnd) {
    write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml -o out.h5 --summary-json summary.json");
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "4 particles")) << r.out;
    EXPECT_TRUE(contains(r.out, "out.h5")) << r.out;
    EXPECT_TRUE(contains(r.out, "Finished")) << r.out;
    EXPECT_TRUE(contains(r.out, "particle-steps/s")) << r.out;

    const ResultsReader results((dir_ / "out.h5").string());
    EXPECT_EQ(results.particle_count(), 4u);
    const std::vector<double> times = results.times();
    const std::vector<double> expected = {0, 300 * 5e-6, 600 * 5e-6, 900 * 5e-6, 1000 * 5e-6};
    ASSERT_EQ(times.size(), expected.size());
    for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], expected[k], 1e-12) << "frame " << k;
    EXPECT_EQ(results.read_frame(times.size() - 1).step, 1000u);

    const std::string json = read_text(dir_ / "summary.json");
    for (const char* key :
         {"stop_reason", "particles", "steps", "loop_seconds", "wall_seconds", "particle_steps_per_second",
          "contacts_pp", "contacts_pw", "lost_particles", "bonds", "broken_bonds", "verlet_rebuilds", "skin_m",
          "skin_memory_cap_m", "device_memory_bytes", "device_memory_peak_bytes", "threads", "device"})
        EXPECT_TRUE(contains(json, std::string("\"") + key + "\":")) << key << " missing in\n" << json;
    EXPECT_TRUE(std::regex_search(json, std::regex("\"steps\": 1000,"))) << json;
    EXPECT_TRUE(std::regex_search(json, std::regex("\"particles\": 4,"))) << json;
    EXPECT_TRUE(std::regex_search(json, std::regex("\"bonds\": 0,"))) << "a scene without bonds\n" << json;
    EXPECT_TRUE(std::regex_search(json, std::regex("\"completed\": true,"))) << json;
    EXPECT_TRUE(std::regex_search(json, std::regex("\"device_memory_peak_bytes\": 0,"))) << "the CPU engine\n" << json;
}

TEST_F(CliTest, DeviceHostGivesTheSameFramesAsCpu) {
    write_file("fall.yaml", kFallingScene);
    ASSERT_EQ(kiesel("run fall.yaml -o cpu.h5 --device cpu -q").code, 0);
    const Result r = kiesel("run fall.yaml -o dev.h5 --device device-host");
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "device device-host")) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("device memory +[0-9.]+ MB at the end, [0-9.]+ MB at the peak")))
        << r.out;
    const ResultsReader a((dir_ / "cpu.h5").string()), b((dir_ / "dev.h5").string());
    ASSERT_EQ(a.frame_count(), b.frame_count());
    const kiesel::Frame fa = a.read_frame(a.frame_count() - 1), fb = b.read_frame(b.frame_count() - 1);
    for (std::size_t i = 0; i < fa.position.size(); ++i) EXPECT_EQ(fa.position[i], fb.position[i]) << i;
}

TEST_F(CliTest, DeviceMemoryLimitTooSmallIsAClearRuntimeError) {
    write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml -o small.h5 --device device-host --device-memory-limit 2kB -q");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "device memory limit of 0.002 MB is too small")) << r.err;
    EXPECT_FALSE(contains(r.err, "last good state")) << "not a blow-up: nothing to recompute\n" << r.err;
    const Result bad = kiesel("run fall.yaml -o bad.h5 --device device-host --device-memory-limit lots");
    EXPECT_EQ(bad.code, 2) << bad.err;
    const Result ok = kiesel("run fall.yaml -o ok.h5 --device device-host --device-memory-limit 1GiB -q");
    EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST_F(CliTest, GpuWithoutAGpuExitsOneWithAMessage) {
    if (kiesel::sim::cuda_device_available()) GTEST_SKIP() << "a GPU is present";
    write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml -o gpu.h5 --device gpu");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "CUDA")) << r.err;
}

TEST_F(CliTest, UnknownDeviceInTheSceneIsAnInputError) {
    std::string scene = kFallingScene;
    const auto at = scene.find("simulation:");
    ASSERT_NE(at, std::string::npos);
    scene.insert(scene.find('\n', at) + 1, "  device: tpu\n");
    write_file("bad.yaml", scene);
    const Result r = kiesel("run bad.yaml -o x.h5");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "simulation.device")) << r.err;
    EXPECT_TRUE(contains(r.err, "tpu")) << r.err;
}

TEST_F(CliTest, DefaultOutputIsSceneStemInCurrentDirectory) {
    fs::create_directories(dir_ / "scenes");
    fs::create_directories(dir_ / "work");
    write_file("scenes/fall.yaml", kFallingScene);
    const Result r = kiesel("run ../scenes/fall.yaml --quiet", dir_ / "work");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "work" / "fall.h5"));
    EXPECT_FALSE(fs::exists(dir_ / "scenes" / "fall.h5"));
    EXPECT_TRUE(r.out.empty()) << "--quiet printed: " << r.out;
}

TEST_F(CliTest, PlainProgressHasNoControlCharacters) {
    write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml --progress plain");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "100.0 %")) << r.err;
    for (char c : r.err) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "control character " << +c;
    // Not a terminal: auto means plain too.
    const Result automatic = kiesel("run fall.yaml");
    EXPECT_EQ(automatic.err.find('\r'), std::string::npos);
}

TEST_F(CliTest, UnknownKeyExitsTwoNamingFileLineAndField) {
    std::string text = kFallingScene;
    text.replace(text.find("save_interval"), 13, "save_intervall");
    write_file("typo.yaml", text);
    const Result r = kiesel("run typo.yaml");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "error: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "typo.yaml:4:")) << r.err;
    EXPECT_TRUE(contains(r.err, "simulation.save_intervall")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "typo.h5"));
}

TEST_F(CliTest, MissingSceneExitsTwo) {
    const Result r = kiesel("run no_such_scene.yaml");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "no_such_scene.yaml")) << r.err;
}

TEST_F(CliTest, UnwritableOutputExitsTwoBeforeRunning) {
    write_file("fall.yaml", kFallingScene);
    // A directory cannot be made under a regular file (missing directories are created).
    const Result r = kiesel("run fall.yaml -o fall.yaml/dir/x.h5");
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "fall.yaml/dir/x.h5")) << r.err;
    EXPECT_FALSE(contains(r.out, "Running")) << r.out;
    const Result json = kiesel("run fall.yaml --summary-json /nonexistent/dir/s.json");
    EXPECT_EQ(json.code, 2);
    EXPECT_FALSE(fs::exists(dir_ / "fall.h5"));
}

TEST_F(CliTest, OutputOverSceneIsRefused) {
    const fs::path scene = write_file("fall.yaml", kFallingScene);
    const Result r = kiesel("run fall.yaml -o fall.yaml");
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(read_text(scene), kFallingScene);
}

// A particle accelerating without bound: at step 26 it moves more than a quarter of its radius per
// step (an absurd speed for dt = 1 s) and the run stops. The last frame is the last good state,
// step 25, recomputed from the frame saved at step 20.
TEST_F(CliTest, SimulationErrorExitsOneAndEndsOnTheLastGoodState) {
    write_file("blow.yaml", R"(simulation: {time_step: 1.0, end_time: 100.0, save_interval: 10.0}
gravity: [0, 0, -1.0e-5]
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles: [{list: {material: glass, radius: 1.0e-3, items: [{position: [0, 0, 0]}]}}]
)");
    const Result r = kiesel("run blow.yaml --summary-json blow.json");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "error: numerical blow-up")) << r.err;
    EXPECT_TRUE(contains(r.err, "particle 0")) << r.err;
    EXPECT_TRUE(contains(r.err, "Rayleigh")) << r.err;
    EXPECT_TRUE(contains(r.err, "last good state")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "blow.json"));
    const ResultsReader results((dir_ / "blow.h5").string());
    EXPECT_EQ(results.times(), (std::vector<double>{0.0, 10.0, 20.0, 25.0}));
}

TEST_F(CliTest, InfoPrintsParticleCount) {
    write_file("fall.yaml", kFallingScene);
    ASSERT_EQ(kiesel("run fall.yaml -q").code, 0);
    const Result r = kiesel("info fall.h5");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("Particles:\\s+4\\b"))) << r.out;

    EXPECT_EQ(kiesel("info missing.h5").code, 2);
    EXPECT_EQ(kiesel("info fall.yaml").code, 2);  // not a results file
}

TEST_F(CliTest, ExportVtkWritesPvd) {
    write_file("fall.yaml", kFallingScene);
    ASSERT_EQ(kiesel("run fall.yaml -q").code, 0);
    const Result r = kiesel("export vtk fall.h5 vtk");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir_ / "vtk" / "particles.pvd"));
    EXPECT_TRUE(fs::exists(dir_ / "vtk" / "walls.pvd"));
    EXPECT_TRUE(fs::exists(dir_ / "vtk" / "particles_000004.vtp"));
    EXPECT_TRUE(contains(r.out, "12 files")) << r.out;  // 5 frames x 2 + 2 series
    EXPECT_TRUE(contains(r.out, "particles.pvd")) << r.out;
}

TEST_F(CliTest, ModelsListsTheCatalog) {
    const Result r = kiesel("models");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(contains(r.out, "particle_particle")) << r.out;
    EXPECT_TRUE(contains(r.out, "particle_wall")) << r.out;
    EXPECT_TRUE(contains(r.out, "hertz_mindlin")) << r.out;
}

// Starts the long run with fork/exec, waits until its results file holds a few frames (read live,
// SWMR), sends `signal_number` and expects exit code 130 and a closed, readable file whose last
// frame is the state at the stop.
void expect_graceful_stop(const fs::path& dir, int signal_number) {
    const std::string scene = (dir / "long.yaml").string();
    const std::string output = (dir / "long.h5").string();
    const std::string json = (dir / "long.json").string();
    std::ofstream(scene) << kLongScene;

    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
        ::setenv("OMP_NUM_THREADS", "1", 1);
        const char* argv[] = {KIESEL_CLI_PATH,  "run",        scene.c_str(), "-o", output.c_str(),
                              "--summary-json", json.c_str(), nullptr};
        ::execv(KIESEL_CLI_PATH, const_cast<char* const*>(argv));
        ::_exit(127);
    }

    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::size_t frames = 0;
    while (frames < 3 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (!fs::exists(output)) continue;
        try {
            frames = ResultsReader(output).frame_count();
        } catch (const std::exception&) {
            // Not yet a complete results file.
        }
    }
    ASSERT_GE(frames, 3u) << "the run wrote no frames";
    ::kill(pid, signal_number);

    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            FAIL() << "kiesel did not stop after the signal";
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 130);

    const ResultsReader results(output);
    ASSERT_GE(results.frame_count(), frames);
    const kiesel::Frame last = results.read_frame(results.frame_count() - 1);
    EXPECT_GT(last.time, 0.0);
    EXPECT_LT(last.time, 10.0);
    // The last frame is the state at the stop: its step is the summary's step count.
    const std::string summary = read_text(json);
    EXPECT_TRUE(contains(summary, "\"completed\": false")) << summary;
    EXPECT_TRUE(contains(summary, "\"steps\": " + std::to_string(last.step) + ",")) << summary;
}

TEST_F(CliTest, SigintSavesClosesAndExits130) { expect_graceful_stop(dir_, SIGINT); }

TEST_F(CliTest, SigtermSavesClosesAndExits130) { expect_graceful_stop(dir_, SIGTERM); }

}  // namespace
