// `kiesel run --until` and `--resume`: a run stopped and continued gives the
// same bits as the run that never stopped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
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

INSTANTIATE_TEST_SUITE_P(Engines, CliResumeOn, ::testing::Values("cpu", "device-host"),
                         [](const auto& info) { return std::string(info.param) == "cpu" ? "Cpu" : "DeviceHost"; });

TEST_F(CliResume, NeedsASceneOrAResultsFileAndALaterTime) {
    EXPECT_EQ(run(dir_, "run"), 2);
    ASSERT_EQ(run(dir_, "run scene.yaml -o done.h5 -q"), 0);
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q"), 2);  // already at the end time
    EXPECT_NE(text(dir_ / "err.txt").find("already reached"), std::string::npos) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q --until 0.025"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume missing.h5"), 2);
}

}  // namespace
