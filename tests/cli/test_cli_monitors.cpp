// `kiesel run` with a scene's monitors (docs/analysis.md "Monitors"): it says where the table is,
// --summary-json names it, `--resume` continues it to the bytes of the run that never stopped, and
// `kiesel analyze` with the same entries as a spec prints the same numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::testing::contains;
using kiesel::testing::read_text;
using kiesel::testing::run_kiesel;

constexpr const char* kScene = R"(simulation: {time_step: 5.0e-6, end_time: 0.01, save_interval: 2.5e-3}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.02}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [1.2e-3, 1.2e-3, 1.2e-3], spacing: 2.1e-3, count: [4, 4, 3],
              jitter: 0.05e-3, velocity_jitter: 0.05, seed: 3}
walls:
  - {name: box, material: glass, box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}}
)";

constexpr const char* kMonitors = R"(monitors:
  - {name: speed, target: particles, quantity: velocity, statistics: [mean, max]}
  - {name: floor, target: walls, quantity: force, component: z}
)";

class CliMonitors : public kiesel::testing::TempDirTest {
protected:
    CliMonitors() : TempDirTest("cli_monitors") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "scene.yaml") << kScene << kMonitors;
        std::ofstream(dir_ / "spec.yaml") << "analyses:\n" << std::string(kMonitors).substr(10);
    }
};

TEST_F(CliMonitors, RunPrintsTheTableAndResumeContinuesItToTheWholeRunsBytes) {
    const auto r = run_kiesel("run scene.yaml -o whole.h5 --progress none --summary-json whole.json", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Monitors: 4 columns, a row per saved frame in whole_monitors.csv")) << r.out;
    EXPECT_TRUE(contains(r.out, "  monitors         whole_monitors.csv")) << r.out;
    EXPECT_TRUE(contains(read_text(dir_ / "whole.json"), "\"monitors\": \"whole_monitors.csv\""));
    const std::string whole = read_text(dir_ / "whole_monitors.csv");
    EXPECT_EQ(whole.substr(0, whole.find('\n')),
              "time [s],speed.velocity_magnitude_mean [m/s],speed.velocity_magnitude_max [m/s],floor.box_force_z [N]");

    ASSERT_EQ(run_kiesel("run scene.yaml -o part.h5 -q --until 0.005", dir_).code, 0);
    const auto resumed = run_kiesel("run --resume part.h5 -q -t 2 --device device-host", dir_);
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(read_text(dir_ / "part_resumed_monitors.csv"), whole);

    // kiesel analyze with the same entries: the same numbers in the same CSV form.
    fs::create_directories(dir_ / "tables");
    ASSERT_EQ(run_kiesel("analyze whole.h5 spec.yaml -o tables", dir_).code, 0);
    const std::string speed = read_text(dir_ / "tables" / "speed.csv"),
                      floor = read_text(dir_ / "tables" / "floor.csv");
    std::istringstream a(speed), b(floor), m(whole);
    std::string la, lb, lm;
    std::getline(a, la), std::getline(b, lb), std::getline(m, lm);  // headers
    int rows = 0;
    while (std::getline(m, lm)) {
        ASSERT_TRUE(std::getline(a, la) && std::getline(b, lb));
        EXPECT_EQ(lm, la + lb.substr(lb.find(','))) << "row " << rows;
        ++rows;
    }
    EXPECT_EQ(rows, 5);  // 0, 2.5, 5, 7.5, 10 ms
}

TEST_F(CliMonitors, AMonitorErrorIsAnInputErrorNamingTheLine) {
    std::ofstream(dir_ / "bad.yaml") << kScene << "monitors:\n  - {target: walls, quantity: force, wall: 3}\n";
    const auto r = run_kiesel("run bad.yaml -o bad.h5", dir_);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "bad.yaml:12: 'monitors[0].wall': wall 3 of 1")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad.h5"));
}

// The shipped example with monitors runs and fills its table.
TEST_F(CliMonitors, TheSettlingBoxExampleWritesItsMonitors) {
    kiesel::testing::run_example("settling_box", "0.001", dir_);
    const std::string table = read_text(dir_ / "settling_box_monitors.csv");
    EXPECT_TRUE(contains(table, "time [s],speed.velocity_magnitude_mean [m/s],")) << table;
    EXPECT_TRUE(contains(table, ",mixing.lacey [-]\n")) << table;
    int lines = 0;
    for (char c : table) lines += c == '\n';
    EXPECT_EQ(lines, 3);  // header, t = 0 and t = 1 ms
}

}  // namespace
