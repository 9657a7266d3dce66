// Live monitors (docs/analysis.md "Monitors"): the scene's `monitors` analyses evaluated at every
// save into <results>_monitors.csv. Their errors name the scene's lines before a run starts; their
// table holds one row per saved frame, the same numbers as `kiesel analyze` on the results file
// afterwards, the same bytes on either engine and any thread count, and after a resume the bytes
// of the run that never stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/run/monitor_log.hpp"
#include "kiesel/run/run.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace run = kiesel::run;
namespace analysis = kiesel::analysis;
using kiesel::InputError;
using kiesel::io::ResultsReader;

// 64 particles settling in a box with friction: 4000 steps, a frame every 200 (21 frames).
constexpr const char* kBoxScene = R"(simulation: {time_step: 5.0e-6, end_time: 0.02, save_interval: 1.0e-3}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  - {name: steel, density: 7800, youngs_modulus: 1.0e8, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.02}
volumes:
  - {name: bottom, box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 6.0e-3]}}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [1.2e-3, 1.2e-3, 1.2e-3], spacing: 2.1e-3, count: [4, 4, 2],
              jitter: 0.05e-3, velocity_jitter: 0.05, seed: 3}
  - lattice: {material: steel, radius: 0.9e-3, origin: [1.2e-3, 1.2e-3, 5.4e-3], spacing: 2.1e-3, count: [4, 4, 2],
              jitter: 0.05e-3, velocity_jitter: 0.05, seed: 4}
walls:
  - name: box
    material: glass
    box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}
)";

// The monitors of the tests: every kind of value (statistics over particles and contacts, a
// scalar, per-wall columns, a filter by material and by a named volume, a mixing index).
constexpr const char* kMonitors = R"(monitors:
  # the speed of the bed
  - name: speed
    target: particles
    quantity: velocity
    statistics: [mean, max]
  - name: steel_in_bottom
    target: particles
    quantity: number
    filter: {materials: steel, volume: bottom}
  - name: wall
    target: walls
    quantity: force
    component: z
  - name: overlap
    target: contacts_pp
    quantity: overlap
    statistics: [max, count]
  - name: mixing
    target: mixing
    quantity: lacey
    cell_size: 4.8e-3
    min_per_cell: 1
  - {name: energy, target: particles, quantity: kinetic_energy, statistics: sum}
)";

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<double> fields_of(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(std::strtod(f.c_str(), nullptr));
    return out;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

class MonitorTest : public kiesel::testing::TempDirTest {
protected:
    MonitorTest() : TempDirTest("monitors") {}

    std::string write_scene(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return path(name);
    }

    run::RunOptions options(const std::string& output, int threads = 1, const std::string& device = "cpu") const {
        run::RunOptions o;
        o.output = path(output);
        o.threads = threads;
        o.device = device;
        return o;
    }

    run::RunSummary run_to_end(run::RunSetup setup) const {
        run::Run job(std::move(setup));
        run::RunControl control;
        return job.execute(control);
    }

    // The line of `monitors` appended to the box scene.
    static int first_line() { return static_cast<int>(lines_of(kBoxScene).size()) + 1; }

    // The setup error of `monitors`, appended to the box scene (at first_line()).
    InputError setup_error(const std::string& monitors) const {
        const std::string scene = write_scene("bad.yaml", std::string(kBoxScene) + monitors);
        try {
            run::setup_run(scene, options("bad.h5"));
        } catch (const run::SetupError& e) {
            EXPECT_EQ(e.problem(), run::SetupProblem::Input);
            return e;
        } catch (const InputError& e) {
            return e;
        }
        ADD_FAILURE() << "no error for\n" << monitors;
        return InputError("", 0, "", "");
    }
};

TEST_F(MonitorTest, TheSceneKeepsItsMonitorsSectionAsTheFileGivesIt) {
    const kiesel::Scene scene = kiesel::io::parse_scene(std::string(kBoxScene) + kMonitors, "box.yaml", "");
    EXPECT_EQ(scene.monitors.first_line, 18);
    EXPECT_EQ(scene.monitors.file, "box.yaml");
    EXPECT_EQ(scene.monitors.yaml, kMonitors) << "the section's lines as the file gives them";
}

TEST_F(MonitorTest, ErrorsNameTheSceneFileLineAndFieldBeforeTheRunStarts) {
    InputError e = setup_error("monitors:\n  - {name: a, target: particles, quantity: speed}\n");
    EXPECT_EQ(e.line(), first_line() + 1);
    EXPECT_EQ(e.field(), "monitors[0].quantity");
    EXPECT_NE(e.why().find("unknown quantity 'speed'"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path("bad.yaml"));

    e = setup_error(
        "monitors:\n  - name: a\n    target: particles\n    quantity: number\n"
        "    filter:\n      materials: [glass, copper]\n");
    EXPECT_EQ(e.line(), first_line() + 5) << e.what();
    EXPECT_EQ(e.field(), "monitors[0].filter.materials");
    EXPECT_NE(e.why().find("no material 'copper'"), std::string::npos) << e.what();

    e = setup_error("monitors:\n  - {target: particles, quantity: number, filter: {volume: top}}\n");
    EXPECT_EQ(e.line(), first_line() + 1) << e.what();
    EXPECT_EQ(e.field(), "monitors[0].filter.volume");
    EXPECT_NE(e.why().find("no volume named 'top'"), std::string::npos) << e.what();

    e = setup_error(
        "monitors:\n  - {target: particles, quantity: number}\n\n  - target: particles\n"
        "    quantity: velocity\n    statistics: distribution\n");
    EXPECT_EQ(e.line(), first_line() + 5) << e.what();
    EXPECT_EQ(e.field(), "monitors[1].statistics");

    e = setup_error("monitors:\n  - {target: particles, quantity: number, output: n.csv}\n");
    EXPECT_EQ(e.field(), "monitors[0].output");
    EXPECT_EQ(e.line(), first_line() + 1);

    e = setup_error("monitors:\n  - {target: particles, quantity: number, filter: {time: [0, 1]}}\n");
    EXPECT_EQ(e.field(), "monitors[0].filter.time");

    e = setup_error("monitors:\n  - {target: particles, quantity: number, typo: 1}\n");
    EXPECT_EQ(e.field(), "monitors[0].typo");
    EXPECT_EQ(e.line(), first_line() + 1);

    e = setup_error(
        "monitors:\n  - {target: particles, quantity: number}\n  - {target: particles, quantity: number}\n");
    EXPECT_EQ(e.field(), "monitors[1].name");
    EXPECT_NE(e.why().find("a second column 'number'"), std::string::npos) << e.what();

    // The section's shape is the scene reader's: found by every command that reads the scene.
    e = setup_error("monitors: 3\n");
    EXPECT_EQ(e.field(), "monitors");
    EXPECT_EQ(e.line(), first_line());
    EXPECT_FALSE(std::filesystem::exists(path("bad.h5"))) << "nothing is written";
    EXPECT_FALSE(std::filesystem::exists(path("bad_monitors.csv")));
}

// The table has a row per saved frame, each the numbers `kiesel analyze` finds on the finished
// file for the same analysis, value for value.
TEST_F(MonitorTest, TheTableHoldsARowPerSaveWithTheNumbersOfAnalyze) {
    const std::string scene = write_scene("box.yaml", std::string(kBoxScene) + kMonitors);
    run::RunSetup setup = run::setup_run(scene, options("box.h5"));
    EXPECT_EQ(setup.plan.monitors_output, path("box_monitors.csv"));
    const run::RunSummary summary = run_to_end(std::move(setup));
    EXPECT_EQ(summary.monitors, path("box_monitors.csv"));
    EXPECT_NE(run::summary_json(summary).find("\"monitors\": \"" + path("box_monitors.csv") + "\""), std::string::npos);

    const std::vector<std::string> lines = lines_of(read_text(path("box_monitors.csv")));
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0],
              "time [s],speed.velocity_magnitude_mean [m/s],speed.velocity_magnitude_max [m/s],"
              "steel_in_bottom.number,wall.box_force_z [N],overlap.overlap_max [m],overlap.overlap_count,"
              "mixing.lacey [-],energy.kinetic_energy_total_sum [J]");
    const ResultsReader results(path("box.h5"));
    ASSERT_EQ(results.frame_count(), 21u);
    ASSERT_EQ(lines.size(), 1 + results.frame_count());
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 1; k < lines.size(); ++k) rows.push_back(fields_of(lines[k]));
    for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(rows[k][0], results.times()[k]) << "row " << k;

    // The same analyses, from the spec parser, over the file.
    const std::vector<analysis::SpecEntry> entries = analysis::parse_monitors(kMonitors, "m.yaml", 1);
    std::size_t column = 1;
    bool nonzero_steel = false, contacts = false;
    for (const analysis::SpecEntry& e : entries) {
        const analysis::Table t = analysis::analyze(path("box.h5"), e.request);
        ASSERT_EQ(t.rows(), rows.size()) << e.name;
        for (std::size_t c = 1; c < t.columns.size(); ++c, ++column) {
            EXPECT_EQ(lines[0].find(e.name + "." + t.names[c]) != std::string::npos, true) << t.names[c];
            for (std::size_t k = 0; k < rows.size(); ++k)
                EXPECT_TRUE(same(rows[k][column], t.columns[c][k]))
                    << e.name << " " << t.names[c] << " row " << k << ": " << rows[k][column]
                    << " != " << t.columns[c][k];
        }
        for (std::size_t k = 0; k < rows.size(); ++k) {
            if (e.name == "steel_in_bottom" && t.columns[1][k] > 0) nonzero_steel = true;
            if (e.name == "overlap" && t.columns[2][k] > 10) contacts = true;
        }
    }
    EXPECT_EQ(column, rows[0].size());
    EXPECT_TRUE(nonzero_steel) << "the test needs steel in the bottom volume";
    EXPECT_TRUE(contacts) << "the test needs contacts";
}

// Bitwise the same table with 2 threads and on the device engine compiled for the host.
TEST_F(MonitorTest, TheTableIsTheSameOnEitherEngineAndAnyThreadCount) {
    const std::string scene = write_scene("box.yaml", std::string(kBoxScene) + kMonitors);
    run_to_end(run::setup_run(scene, options("one.h5", 1, "cpu")));
    run_to_end(run::setup_run(scene, options("two.h5", 2, "cpu")));
    run_to_end(run::setup_run(scene, options("host.h5", 2, "device-host")));
    const std::string one = read_text(path("one_monitors.csv"));
    EXPECT_EQ(lines_of(one).size(), 22u);
    EXPECT_EQ(read_text(path("two_monitors.csv")), one);
    EXPECT_EQ(read_text(path("host_monitors.csv")), one);
}

// A run stopped at 10 ms and resumed: the resumed run's table is the whole run's, byte for byte
// (the rows before the resume time copied, the rest computed again), and a table cut short by a
// kill loses only its torn last line.
TEST_F(MonitorTest, AResumedRunContinuesTheTableToTheBytesOfTheWholeRun) {
    const std::string scene = write_scene("box.yaml", std::string(kBoxScene) + kMonitors);
    run_to_end(run::setup_run(scene, options("whole.h5")));
    run::RunOptions part = options("part.h5");
    part.until = 0.01;
    run_to_end(run::setup_run(scene, part));
    EXPECT_EQ(lines_of(read_text(path("part_monitors.csv"))).size(), 12u);  // header, 0 ... 10 ms

    // The table as a kill would leave it: a row after the resume point and a torn one.
    { std::ofstream(path("part_monitors.csv"), std::ios::app) << "0.0105,1,2,3,4,5,6,7,8\n0.011,1,2"; }
    run::RunSetup resumed = run::setup_resume(path("part.h5"), options("rest.h5"));
    EXPECT_EQ(resumed.plan.monitors_output, path("rest_monitors.csv"));
    run_to_end(std::move(resumed));
    EXPECT_EQ(read_text(path("rest_monitors.csv")), read_text(path("whole_monitors.csv")));
}

// A stop and a blow-up write the row of the last state saved, like any frame.
TEST_F(MonitorTest, AStopAndABlowUpWriteTheRowOfTheirLastFrame) {
    const std::string scene =
        write_scene("long.yaml", R"(simulation: {time_step: 5.0e-6, end_time: 10.0, save_interval: 2.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [4, 4, 2]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
monitors:
  - {name: height, target: particles, quantity: position, component: z, statistics: [min, mean]}
)");
    run::Run job(run::setup_run(scene, options("long.h5")));
    run::RunControl control;
    int frames = 0;
    run::RunCallbacks callbacks;
    callbacks.on_frame = [&](const kiesel::Frame&) {
        if (++frames == 3) control.request_stop();
    };
    const run::RunSummary summary = job.execute(control, callbacks);
    EXPECT_FALSE(summary.completed);
    const ResultsReader results(path("long.h5"));
    const std::vector<std::string> lines = lines_of(read_text(path("long_monitors.csv")));
    ASSERT_EQ(lines.size(), 1 + results.frame_count());
    EXPECT_EQ(fields_of(lines.back())[0], results.times().back()) << "the state at the stop has its row";
    EXPECT_EQ(lines[0], "time [s],height.position_z_min [m],height.position_z_mean [m]");

    const std::string blow =
        write_scene("blow.yaml", R"(simulation: {time_step: 1.0, end_time: 100.0, save_interval: 10.0}
gravity: [0, 0, -1.0e-5]
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles: [{list: {material: glass, radius: 1.0e-3, items: [{position: [0, 0, 0]}]}}]
monitors: [{target: particles, quantity: number}]
)");
    run::Run failing(run::setup_run(blow, options("blow.h5")));
    run::RunControl c2;
    EXPECT_THROW(failing.execute(c2), run::RunFailure);
    const std::vector<std::string> rows = lines_of(read_text(path("blow_monitors.csv")));
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0], "time [s],number");
    EXPECT_EQ(rows[4], "25,1") << "the last good state, recomputed after the blow-up";
}

TEST_F(MonitorTest, ARunWithoutMonitorsWritesNoTable) {
    const std::string scene = write_scene("box.yaml", kBoxScene);
    run::RunOptions o = options("box.h5");
    o.until = 1e-3;
    const run::RunSummary summary = run_to_end(run::setup_run(scene, o));
    EXPECT_EQ(summary.monitors, "");
    EXPECT_FALSE(std::filesystem::exists(path("box_monitors.csv")));
    EXPECT_NE(run::summary_json(summary).find("\"monitors\": null"), std::string::npos);
    EXPECT_EQ(run::monitors_path_for("out/run.h5"), "out/run_monitors.csv");
}

}  // namespace
