// kiesel run's saving end to end: with the writer thread every frame arrives, in order, with the
// state of its own step; frame 0 holds the contacts the run starts from; a disk too small for the
// estimated output stops the run before any step.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::io::ResultsReader;

// 64 particles with random velocities falling onto a floor; 400 steps.
std::string scene(double save_interval) {
    std::ostringstream s;
    s << "simulation: {time_step: 5.0e-6, end_time: 2.0e-3, save_interval: " << save_interval << "}\n"
      << R"(materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.1e-3, count: [4, 4, 4],
              velocity: [0, 0, -0.5], velocity_jitter: 0.2}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";
    return s.str();
}

using Result = kiesel::testing::CliResult;

class CliSavingTest : public kiesel::testing::TempDirTest {
protected:
    CliSavingTest() : TempDirTest("cli_saving") {}

    Result kiesel(const std::string& args, const std::string& env = "") const {
        return kiesel::testing::run_kiesel(args, dir_, env);
    }
};

TEST_F(CliSavingTest, EveryFrameArrivesInOrderWithTheStateOfItsStep) {
    std::ofstream(dir_ / "every.yaml") << scene(5.0e-6);   // a frame every step: 401 frames
    std::ofstream(dir_ / "sparse.yaml") << scene(5.0e-4);  // every 100 steps: 5 frames
    ASSERT_EQ(kiesel("run every.yaml -q").code, 0);
    ASSERT_EQ(kiesel("run sparse.yaml -q").code, 0);
    const ResultsReader every((dir_ / "every.h5").string()), sparse((dir_ / "sparse.h5").string());
    ASSERT_EQ(every.frame_count(), 401u);
    ASSERT_EQ(sparse.frame_count(), 5u);
    for (std::size_t k = 0; k < every.frame_count(); ++k)
        ASSERT_EQ(every.read_frame(k).step, k) << "frame " << k << " out of order";
    // The same physics (deterministic): frames at steps 0, 100, ..., 400 are bit for bit those of the sparse run,
    // so each saved snapshot is the state of its own step, not a later one.
    for (std::size_t j = 0; j < 5; ++j) {
        const kiesel::Frame a = every.read_frame(100 * j), b = sparse.read_frame(j);
        EXPECT_EQ(a.time, b.time);
        EXPECT_EQ(a.position, b.position) << "step " << 100 * j;
        EXPECT_EQ(a.velocity, b.velocity) << "step " << 100 * j;
        EXPECT_EQ(a.force, b.force) << "step " << 100 * j;
    }
}

// A 3 x 3 layer of particles (radius R) pressed 0.01 R into each other (spacing 1.99 R) and
// into the floor: 12 touching neighbour pairs (2 x 3 along x, 3 x 2 along y; the diagonals are
// 2.8 R apart) and 9 floor contacts, one each although the plane's two triangles share the
// diagonal some of them sit on. Frame 0 of the file must say so, not 0.
TEST_F(CliSavingTest, FrameZeroHoldsTheStartingContacts) {
    std::ofstream(dir_ / "pressed.yaml") <<
        R"(simulation: {time_step: 5.0e-6, end_time: 1.0e-4, save_interval: 5.0e-5}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 0.99e-3], spacing: 1.99e-3, count: [3, 3, 1]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";
    for (const char* device : {"cpu", "device-host"}) {
        const std::string out = std::string("pressed_") + device + ".h5";
        const Result r = kiesel("run pressed.yaml -o " + out + " --device " + device + " -q");
        ASSERT_EQ(r.code, 0) << r.out << r.err;
        const ResultsReader results((dir_ / out).string());
        ASSERT_EQ(results.frame_count(), 3u);
        const kiesel::Frame f0 = results.read_frame(0);
        EXPECT_EQ(f0.step, 0u);
        EXPECT_EQ(f0.contacts_pp, 12u) << device;
        EXPECT_EQ(f0.contacts_pw, 9u) << device;
    }
}

TEST_F(CliSavingTest, TooLittleDiskSpaceExitsTwoBeforeAnyStep) {
    std::ofstream(dir_ / "s.yaml") << scene(5.0e-6);
    const Result r = kiesel("run s.yaml -o out.h5 --summary-json s.json", "KIESEL_FAKE_FREE_BYTES=100000");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("error: out.h5: not enough disk space"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("but 97.7 KiB (100000 B) are free"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("401 frames of 64 particles and 1 wall"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("Running"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out.h5"));
    EXPECT_FALSE(fs::exists(dir_ / "s.json"));

    const Result ok = kiesel("run s.yaml -o out.h5 -q", "KIESEL_FAKE_FREE_BYTES=100000000000");
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_TRUE(fs::exists(dir_ / "out.h5"));
}

}  // namespace
