// `kiesel run --until` and `--resume`: a run stopped and continued gives the
// same bits as the run that never stopped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
#include "support/same_bits.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 0.02
  save_interval: 2.5e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.02}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [1.2e-3, 1.2e-3, 1.2e-3]
      spacing: 2.1e-3
      count: [4, 4, 4]
      jitter: 0.05e-3
      velocity_jitter: 0.05
      seed: 3
walls:
  - material: glass
    box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}
)";

int run(const fs::path& dir, const std::string& args) { return kiesel::testing::run_kiesel(args, dir).code; }

std::string text(const fs::path& p) { return kiesel::testing::read_text(p); }

class CliResume : public kiesel::testing::TempDirTest {
protected:
    CliResume() : TempDirTest("resume") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "scene.yaml") << kScene;
    }
};

// On both engines: the device engine (here compiled for the host) resumes the same way. The
// first frame of the resumed file is the state resumed from, forces and wall forces included.
class CliResumeOn : public CliResume, public ::testing::WithParamInterface<const char*> {};

TEST_P(CliResumeOn, StoppedAndResumedRunEqualsTheWholeRunBitwise) {
    const std::string device = std::string(" --device ") + GetParam();
    ASSERT_EQ(run(dir_, "run scene.yaml -o whole.h5 -q" + device), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run scene.yaml -o part.h5 -q --until 0.0075" + device), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run --resume part.h5 -q -t 2" + device), 0) << text(dir_ / "err.txt");  // -> part_resumed.h5

    const kiesel::io::ResultsReader whole((dir_ / "whole.h5").string()), part((dir_ / "part.h5").string()),
        rest((dir_ / "part_resumed.h5").string());
    ASSERT_EQ(part.frame_count(), 4u);  // 0, 2.5, 5, 7.5 ms
    ASSERT_EQ(rest.frame_count(), 6u);  // 7.5 ... 20 ms
    ASSERT_EQ(whole.frame_count(), 9u);
    for (std::size_t k = 0; k < rest.frame_count(); ++k) {
        const kiesel::Frame a = whole.read_frame(k + 3), b = rest.read_frame(k);
        EXPECT_EQ(a.step, b.step);
        ASSERT_EQ(a.position.size(), b.position.size());
        for (std::size_t i = 0; i < a.position.size(); ++i) {
            EXPECT_EQ(a.position[i], b.position[i]) << "frame " << k << " particle " << i;
            EXPECT_EQ(a.velocity[i], b.velocity[i]) << "frame " << k << " particle " << i;
            EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "frame " << k << " particle " << i;
            EXPECT_EQ(a.force[i], b.force[i]) << "frame " << k << " particle " << i;
        }
        ASSERT_EQ(a.walls.size(), b.walls.size());
        for (std::size_t w = 0; w < a.walls.size(); ++w) EXPECT_EQ(a.walls[w].force, b.walls[w].force) << "frame " << k;
        EXPECT_EQ(a.contacts_pp, b.contacts_pp) << "frame " << k;
        EXPECT_EQ(a.history.pair_ids, b.history.pair_ids);
    }
    EXPECT_GT(whole.read_frame(8).history.pair_count(), 20u) << "the test needs contacts with springs";
}

// Spheres rolling on a floor with the EPSD rolling model (rolling_model: epsd) in both families:
// four on the floor, side by side and touching, two resting in the grooves above, all with a
// little velocity and spin. The upper ones push the lower ones apart, so pair and wall contacts
// both carry a rolling spring (PairHistory::rolling) when the run stops; some pairs open and close.
constexpr const char* kRollingScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 0.02
  save_interval: 2.5e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.05}
models:
  particle_particle: {name: hertz_mindlin, parameters: {rolling_model: epsd}}
  particle_wall: {name: hertz_mindlin, parameters: {rolling_model: epsd}}
particles:
  - list:
      material: glass
      radius: 1.0e-3
      items:
        - {position: [0.0100, 0.010, 0.9998e-3], velocity: [0.004, 0, 0], angular_velocity: [0, 4, 0]}
        - {position: [0.0120, 0.010, 0.9998e-3], velocity: [-0.002, 0.001, 0], angular_velocity: [0, -2, 0]}
        - {position: [0.0140, 0.010, 0.9998e-3], velocity: [0.002, 0, 0], angular_velocity: [1, 2, 0]}
        - {position: [0.0160, 0.010, 0.9998e-3], velocity: [-0.004, 0, 0], angular_velocity: [0, -4, 0]}
        - {position: [0.0110, 0.010, 2.7316e-3], angular_velocity: [0, 0, 3]}
        - {position: [0.0150, 0.010, 2.7316e-3], velocity: [0, 0.002, 0]}
walls:
  - material: glass
    plane: {center: [0.013, 0.010, 0], normal: [0, 0, 1], size: 0.04}
)";

using kiesel::testing::same_bits;

// Largest |M_k| of a frame's rolling springs (N m).
double largest(const std::vector<kiesel::Vec3>& springs) {
    double m = 0;
    for (const kiesel::Vec3& s : springs) m = std::max(m, std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z));
    return m;
}

// The rolling springs are saved with every frame and restored on resume: the continued run's
// frames equal the whole run's bit for bit, springs included. Without them the resumed run would
// start every contact's spring from zero and its torques would differ from the first step on.
TEST_P(CliResumeOn, RollingSpringsOfEpsdResumeBitwise) {
    std::ofstream(dir_ / "rolling.yaml") << kRollingScene;
    const std::string device = std::string(" --device ") + GetParam();
    ASSERT_EQ(run(dir_, "run rolling.yaml -o whole.h5 -q" + device), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run rolling.yaml -o part.h5 -q --until 0.01" + device), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run --resume part.h5 -q -t 2" + device), 0) << text(dir_ / "err.txt");

    const kiesel::io::ResultsReader whole((dir_ / "whole.h5").string()), part((dir_ / "part.h5").string()),
        rest((dir_ / "part_resumed.h5").string());
    EXPECT_TRUE(whole.contents().pair_rolling && whole.contents().wall_rolling);
    EXPECT_EQ(rest.contents(), whole.contents());
    ASSERT_EQ(part.frame_count(), 5u);  // 0 ... 10 ms
    ASSERT_EQ(rest.frame_count(), 5u);  // 10 ... 20 ms
    ASSERT_EQ(whole.frame_count(), 9u);
    // The frame resumed from holds rolling springs that matter: the cap M_max = mu_r F_n R* is
    // 0.05 x 1e-4 N x 1e-3 m = 5e-9 N m for a sphere's weight on the floor (half that R* at a
    // pair); seen: 1.2e-9 N m at a pair, 2.9e-9 N m at the floor (0.7e-9 and 2.4e-9 at the end).
    const kiesel::Frame saved = part.read_frame(4);
    ASSERT_EQ(saved.history.pair_rolling.size(), saved.history.pair_count());
    ASSERT_EQ(saved.history.wall_rolling.size(), saved.history.wall_count());
    ASSERT_GE(saved.history.pair_count(), 2u);
    ASSERT_GE(saved.history.wall_count(), 4u);
    EXPECT_GT(largest(saved.history.pair_rolling), 1e-10) << "the pair contacts keep no rolling spring";
    EXPECT_GT(largest(saved.history.wall_rolling), 5e-10) << "the wall contacts keep no rolling spring";
    for (std::size_t k = 0; k < rest.frame_count(); ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const kiesel::Frame a = whole.read_frame(k + 4), b = rest.read_frame(k);
        EXPECT_EQ(a.step, b.step);
        EXPECT_TRUE(same_bits(a.position, b.position));
        EXPECT_TRUE(same_bits(a.velocity, b.velocity));
        EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
        EXPECT_TRUE(same_bits(a.force, b.force));
        EXPECT_TRUE(same_bits(a.torque, b.torque));
        EXPECT_EQ(a.history.pair_ids, b.history.pair_ids);
        EXPECT_EQ(a.history.wall_ids, b.history.wall_ids);
        EXPECT_TRUE(same_bits(a.history.pair_tangential, b.history.pair_tangential));
        EXPECT_TRUE(same_bits(a.history.wall_tangential, b.history.wall_tangential));
        EXPECT_TRUE(same_bits(a.history.pair_rolling, b.history.pair_rolling));
        EXPECT_TRUE(same_bits(a.history.wall_rolling, b.history.wall_rolling));
    }
    const kiesel::Frame last = whole.read_frame(8);
    EXPECT_GT(largest(last.history.pair_rolling), 1e-10);
    EXPECT_GT(largest(last.history.wall_rolling), 5e-10);
}

INSTANTIATE_TEST_SUITE_P(Engines, CliResumeOn, ::testing::Values("cpu", "device-host"),
                         [](const auto& info) { return std::string(info.param) == "cpu" ? "Cpu" : "DeviceHost"; });

// A hopper-like scene whose wall is an STL file next to it in a subfolder (a plate in millimetres,
// scaled like examples/hopper's funnel): 8 particles in two layers slide across it, the lower ones
// resting on it (their springs load), the upper ones falling onto them; 2000 steps, a frame every
// 200. Its STL path is relative to the scene file's folder.
constexpr const char* kStlScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 0.01
  save_interval: 1.0e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.2, sliding_friction: 0.5, rolling_friction: 0.02}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [8.0e-3, 8.0e-3, 0.9998e-3]
      spacing: 2.1e-3
      count: [2, 2, 2]
      velocity: [0.02, 0.01, 0]
walls:
  - name: plate
    material: glass
    stl: {file: plate.stl, scale: 1.0e-3}
)";

// A 20 mm square plate at z = 0, two facets.
constexpr const char* kPlateStl = R"(solid plate
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 20 0 0
      vertex 20 20 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 20 20 0
      vertex 0 20 0
    endloop
  endfacet
endsolid plate
)";

// Frames k0.. of `whole` equal every frame of `rest`, bit for bit.
void expect_continues_bitwise(const fs::path& whole_path, std::size_t k0, const fs::path& rest_path) {
    const kiesel::io::ResultsReader whole(whole_path.string()), rest(rest_path.string());
    ASSERT_EQ(whole.frame_count(), k0 + rest.frame_count());
    for (std::size_t k = 0; k < rest.frame_count(); ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const kiesel::Frame a = whole.read_frame(k0 + k), b = rest.read_frame(k);
        EXPECT_EQ(a.step, b.step);
        EXPECT_TRUE(same_bits(a.position, b.position));
        EXPECT_TRUE(same_bits(a.velocity, b.velocity));
        EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
        EXPECT_EQ(a.history.wall_ids, b.history.wall_ids);
        EXPECT_TRUE(same_bits(a.history.wall_tangential, b.history.wall_tangential));
    }
}

class CliResumeStl : public CliResume {
protected:
    void SetUp() override {
        CliResume::SetUp();
        fs::create_directories(dir_ / "proj" / "sub");
        fs::create_directories(dir_ / "other");
        std::ofstream(dir_ / "proj" / "sub" / "scene.yaml") << kStlScene;
        std::ofstream(dir_ / "proj" / "sub" / "plate.stl") << kPlateStl;
    }
};

// The stored scene path is relative to where the first run started (proj/): a resume from another
// directory finds the STL through the absolute path stored next to it (/scene/source_file_absolute),
// and continues bit for bit. Before, it looked for sub/plate.stl from the new directory (exit 2).
TEST_F(CliResumeStl, ResumesFromAnotherDirectoryBitwise) {
    const fs::path proj = dir_ / "proj";
    ASSERT_EQ(run(proj, "run sub/scene.yaml -o whole.h5 -q"), 0) << text(proj / "err.txt");
    ASSERT_EQ(run(proj, "run sub/scene.yaml -o part.h5 -q --until 0.005"), 0) << text(proj / "err.txt");
    const kiesel::io::ResultsReader part((proj / "part.h5").string());
    EXPECT_EQ(part.source_file(), "sub/scene.yaml");
    EXPECT_EQ(part.source_file_absolute(), (proj / "sub" / "scene.yaml").string());
    ASSERT_EQ(run(dir_ / "other", "run --resume ../proj/part.h5 -o rest.h5 -q"), 0) << text(dir_ / "other" / "err.txt");
    expect_continues_bitwise(proj / "whole.h5", 5, dir_ / "other" / "rest.h5");  // 5 ms: frames 5 ... 10
    // Seen: the 4 lower particles on the plate when the run stops, and pairs after.
    EXPECT_GE(part.read_frame(5).history.wall_count(), 4u) << "the test needs wall contacts with springs";
}

// A project moved as a whole (the folder the run started in renamed): the absolute path is gone,
// the scene's files are found by the stored relative path from the results file's folder. With
// the files gone from there too, exit 2 and the message says where it looked.
TEST_F(CliResumeStl, FindsTheScenesFilesNextToAMovedResultsFileOrSaysWhereItLooked) {
    ASSERT_EQ(run(dir_ / "proj", "run sub/scene.yaml -o part.h5 -q --until 0.005"), 0) << text(dir_ / "proj/err.txt");
    fs::rename(dir_ / "proj", dir_ / "moved");
    EXPECT_EQ(run(dir_, "run --resume moved/part.h5 -q"), 0) << text(dir_ / "err.txt");
    EXPECT_TRUE(fs::exists(dir_ / "moved" / "part_resumed.h5"));

    fs::rename(dir_ / "moved" / "sub", dir_ / "moved" / "elsewhere");
    EXPECT_EQ(run(dir_, "run --resume moved/part.h5 -o x.h5 -q"), 2);
    const std::string err = text(dir_ / "err.txt");
    EXPECT_NE(err.find("plate.stl' does not exist"), std::string::npos) << err;
    EXPECT_NE(err.find("looked for the scene's files in " + (dir_ / "proj" / "sub").string() +
                       " (where the scene file was), " + (dir_ / "moved" / "sub").string()),
              std::string::npos)
        << err;
}

// A file written before /scene/source_file_absolute existed (the attribute deleted with h5py): the
// reader gives "", and a resume takes the stored relative path from the current directory, then
// from the results file's folder, so it works both where the run started and elsewhere.
TEST_F(CliResumeStl, FilesWithoutTheAbsolutePathResumeByTheRelativeOne) {
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
        GTEST_SKIP() << "/usr/bin/python3 with h5py not available";
    const fs::path proj = dir_ / "proj";
    ASSERT_EQ(run(proj, "run sub/scene.yaml -o part.h5 -q --until 0.005"), 0) << text(proj / "err.txt");
    const std::string drop = "/usr/bin/python3 -c \"import h5py; del h5py.File('" + (proj / "part.h5").string() +
                             "', 'r+')['scene'].attrs['source_file_absolute']\"";
    ASSERT_EQ(std::system(drop.c_str()), 0);
    EXPECT_EQ(kiesel::io::ResultsReader((proj / "part.h5").string()).source_file_absolute(), "");
    EXPECT_EQ(run(proj, "run --resume part.h5 -o here.h5 -q"), 0) << text(proj / "err.txt");
    EXPECT_EQ(run(dir_ / "other", "run --resume ../proj/part.h5 -o there.h5 -q"), 0) << text(dir_ / "other/err.txt");
}

// An STL file changed after the run (one corner of the plate 0.8 mm further out): the mesh is no
// longer the run's own, so a resume would continue another simulation. Refused with exit 2, naming
// the wall, the file and the vertex; before, it resumed with exit 0.
TEST_F(CliResumeStl, AChangedStlFileIsRefusedSayingWhatDiffers) {
    const fs::path proj = dir_ / "proj";
    ASSERT_EQ(run(proj, "run sub/scene.yaml -o part.h5 -q --until 0.005"), 0) << text(proj / "err.txt");
    std::string stl = kPlateStl;
    for (std::size_t at = stl.find("vertex 20 20 0"); at != std::string::npos; at = stl.find("vertex 20 20 0", at))
        stl.replace(at, 14, "vertex 20.8 20 0");
    std::ofstream(proj / "sub" / "plate.stl") << stl;
    EXPECT_EQ(run(proj, "run --resume part.h5 -q"), 2);
    const std::string err = text(proj / "err.txt");
    EXPECT_NE(err.find("'/walls/0': wall 0 'plate': the mesh read from " + (proj / "sub" / "plate.stl").string() +
                       " differs from the one the run used (vertex "),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(" moved by 0.8 mm); restore the file or start a new run"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(proj / "part_resumed.h5"));

    std::ofstream(proj / "sub" / "plate.stl") << kPlateStl;  // restored: resumes
    EXPECT_EQ(run(proj, "run --resume part.h5 -q"), 0) << text(proj / "err.txt");
}

// A resumed run counts its own steps: the summary's steps are those done after the frame resumed
// from (1500 of the scene's 2000, from step 500), its rates come from them, and the start line
// gives this run's steps and frames (the resumed one, 600 ... 2000 every 200: 9). Before, the
// summary said 2000 steps and the start line 2000 steps and 11 frames.
TEST_F(CliResumeStl, AResumedRunReportsItsOwnStepsAndFrames) {
    const fs::path proj = dir_ / "proj";
    ASSERT_EQ(run(proj, "run sub/scene.yaml -o part.h5 -q --until 0.0025"), 0) << text(proj / "err.txt");
    const kiesel::testing::CliResult r =
        kiesel::testing::run_kiesel("run --resume part.h5 --summary-json s.json", proj);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(1500 steps, from step 500 to 2000)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(every 200 steps, 9 frames)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Finished: 1500 steps (from step 500 to 2000, t = 0.01 s), 9 frames saved to"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(kiesel::io::ResultsReader((proj / "part_resumed.h5").string()).frame_count(), 9u);
    const std::string json = text(proj / "s.json");
    EXPECT_NE(json.find("\"steps\": 1500,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"first_step\": 500,"), std::string::npos) << json;
    EXPECT_NE(json.find("\"final_step\": 2000,"), std::string::npos) << json;
}

// `--resume out/X.h5` writes out/X_resumed.h5 next to its input, as `file cut` and `thin` do, so
// the merge of --help works with folders. Before, it wrote ./X_resumed.h5.
TEST_F(CliResume, TheDefaultOutputIsNextToTheFileResumed) {
    fs::create_directories(dir_ / "out");
    ASSERT_EQ(run(dir_, "run scene.yaml -o out/part.h5 -q --until 0.0075"), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run --resume out/part.h5 -q"), 0) << text(dir_ / "err.txt");
    EXPECT_TRUE(fs::exists(dir_ / "out" / "part_resumed.h5"));
    EXPECT_FALSE(fs::exists(dir_ / "part_resumed.h5"));
    EXPECT_EQ(run(dir_, "file merge out/part.h5 out/part_resumed.h5 -o whole.h5"), 0) << text(dir_ / "err.txt");
}

// Step counts that do not fit (D7): llround beyond 2^63 gave LLONG_MIN, so `--until 1e15` ran 0
// steps or was "already reached", and `end_time: 1e15` finished 0 steps with exit 0. Now exit 2
// naming the field; an end time below half a step as well; a save interval beyond the end time
// saves only the first and the last frame (before: a frame every step).
TEST_F(CliResume, AScheduleThatCannotRunIsABadInput) {
    ASSERT_EQ(run(dir_, "run scene.yaml -o part.h5 -q --until 0.0075"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume part.h5 -o x.h5 -q --until 1e15"), 2);
    EXPECT_NE(text(dir_ / "err.txt").find("'--until': --until 1e+15 s is 2e+20 time steps of 5e-06 s"),
              std::string::npos)
        << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run scene.yaml -o x.h5 -q --until 1e15"), 2);

    auto scene_with = [&](const std::string& from, const std::string& to) {
        std::string s = kScene;
        s.replace(s.find(from), from.size(), to);
        std::ofstream(dir_ / "changed.yaml") << s;
    };
    scene_with("end_time: 0.02", "end_time: 1.0e15");
    EXPECT_EQ(run(dir_, "run changed.yaml -o x.h5 -q"), 2);
    EXPECT_NE(text(dir_ / "err.txt").find("'simulation.end_time': end_time 1e+15 s is 2e+20 time steps"),
              std::string::npos)
        << text(dir_ / "err.txt");
    scene_with("end_time: 0.02", "end_time: 1.0e-6");
    EXPECT_EQ(run(dir_, "run changed.yaml -o x.h5 -q"), 2);
    EXPECT_NE(text(dir_ / "err.txt")
                  .find("end_time 1e-06 s is less than one time step 5e-06 s: the run would do "
                        "nothing"),
              std::string::npos)
        << text(dir_ / "err.txt");
    scene_with("save_interval: 2.5e-3", "save_interval: 1.0e14");
    ASSERT_EQ(run(dir_, "run changed.yaml -o only_ends.h5 -q"), 0) << text(dir_ / "err.txt");
    const std::vector<double> times = kiesel::io::ResultsReader((dir_ / "only_ends.h5").string()).times();
    ASSERT_EQ(times.size(), 2u);
    EXPECT_EQ(times[0], 0.0);
    EXPECT_NEAR(times[1], 0.02, 1e-15);  // step 4000 x 5e-6 s
    EXPECT_FALSE(fs::exists(dir_ / "x.h5"));
}

TEST_F(CliResume, NeedsASceneOrAResultsFileAndALaterTime) {
    EXPECT_EQ(run(dir_, "run"), 2);
    ASSERT_EQ(run(dir_, "run scene.yaml -o done.h5 -q"), 0);
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q"), 2);  // already at the end time
    EXPECT_NE(text(dir_ / "err.txt").find("already reached"), std::string::npos) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q --until 0.025"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume missing.h5"), 2);
}

}  // namespace
