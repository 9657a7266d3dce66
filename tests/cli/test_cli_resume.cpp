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

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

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

TEST_F(CliResume, NeedsASceneOrAResultsFileAndALaterTime) {
    EXPECT_EQ(run(dir_, "run"), 2);
    ASSERT_EQ(run(dir_, "run scene.yaml -o done.h5 -q"), 0);
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q"), 2);  // already at the end time
    EXPECT_NE(text(dir_ / "err.txt").find("already reached"), std::string::npos) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume done.h5 -q --until 0.025"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "run --resume missing.h5"), 2);
}

}  // namespace
