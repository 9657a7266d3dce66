// kiesel run at the edges of what a run can hold: a thermal blow-up ends with exit 1, its message and
// a file that `file check` calls OK; a scene too large for the memory available is refused with
// exit 2 before anything is allocated for it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/run/memory_check.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::testing::contains;

// The reproduction of D4 (RELIABILITY-2.md), shortened: 128 glass beads in a box whose walls are
// held at 400 K, with a heat capacity of 1e-9 J/(kg K). The thermal time step at the blow-up
// overlap is m c_p / (f h pi R^2 0.25) = 1.047e-14 J/K / (2e4 W/(m^2 K) * 7.85e-7 m^2) = 6.67e-13 s,
// far below time_step 1e-5 s: the temperatures of the beads touching the floor diverge within a few
// steps of their first contact.
constexpr const char* kThermalScene = R"(simulation: {time_step: 1.0e-5, end_time: 0.01, save_interval: 0.001, seed: 3}
materials:
  - name: glass
    density: 2500
    youngs_modulus: 1.0e7
    poisson_ratio: 0.25
    properties: {thermal_conductivity: 1.0, heat_capacity: 1.0e-9}
  - name: steel
    density: 7800
    youngs_modulus: 2.0e8
    poisson_ratio: 0.29
    properties: {thermal_conductivity: 45.0, heat_capacity: 0.46}
models:
  particle_particle: [hertz_mindlin, heat_conduction]
  particle_wall:
    - hertz_mindlin
    - {name: heat_transfer, parameters: {wall_temperature: 400, heat_transfer_coefficient: 1.0e5}}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0.002, 0.002, 0.0012], spacing: 0.0022, count: [8, 8, 2]}
walls:
  - {name: box, material: steel, box: {min: [0, 0, 0], max: [0.02, 0.02, 0.04], open_top: true}}
)";

class CliLimitsTest : public kiesel::testing::TempDirTest {
protected:
    CliLimitsTest() : TempDirTest("cli_limits") {}
    kiesel::testing::CliResult kiesel(const std::string& args, const std::string& env = "") {
        return kiesel::testing::run_kiesel(args, dir_, env);
    }
};

TEST_F(CliLimitsTest, ThermalBlowUpExitsOneAndLeavesASoundFileEndingOnTheLastGoodState) {
    std::ofstream(dir_ / "thermal.yaml") << kThermalScene;
    const auto r = kiesel("run thermal.yaml -o thermal.h5 -q");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    // Warned before the run, named when it happens.
    EXPECT_TRUE(contains(r.err, "warning: the thermal time step of particle")) << r.err;
    EXPECT_TRUE(contains(r.err, "error: numerical blow-up: temperature of particle ")) << r.err;
    EXPECT_TRUE(contains(r.err, "not finite or below 0 K")) << r.err;
    EXPECT_TRUE(contains(r.err, "m c_p / (h A)")) << r.err;
    EXPECT_TRUE(contains(r.err, "raise heat_capacity of material 'glass'")) << r.err;
    EXPECT_TRUE(contains(r.err, "saved the last good state")) << r.err;

    const auto check = kiesel("file check thermal.h5");
    EXPECT_EQ(check.code, 0) << check.out << check.err;
    EXPECT_TRUE(contains(check.out, "OK")) << check.out;

    // The last frame is the state just before the failing step, as the message says: finite
    // temperatures, at or above 0 K.
    std::smatch saved;
    ASSERT_TRUE(std::regex_search(r.err, saved, std::regex(R"(saved the last good state, t = \S+ s \(step (\d+)\))")))
        << r.err;
    std::smatch failed;
    ASSERT_TRUE(std::regex_search(r.err, failed, std::regex(R"(K at t = \S+ s \(step (\d+)\))"))) << r.err;
    EXPECT_EQ(std::stoull(saved[1]) + 1, std::stoull(failed[1])) << r.err;
    const kiesel::io::ResultsReader file((dir_ / "thermal.h5").string());
    ASSERT_GE(file.frame_count(), 1u);
    const kiesel::Frame last = file.read_frame(file.frame_count() - 1);
    EXPECT_EQ(last.step, std::stoull(saved[1]));
    ASSERT_EQ(last.temperature.size(), 128u);
    for (const double t : last.temperature) EXPECT_TRUE(std::isfinite(t) && t >= 0) << t;
    EXPECT_LT(last.time, 0.01);  // it did not reach the end
}

// 64 particles; with KIESEL_FAKE_AVAILABLE_MEMORY (memory_check.hpp) the machine has 1 MB.
constexpr const char* kSmallScene = R"(simulation: {time_step: 5.0e-6, end_time: 1.0e-4, save_interval: 1.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.1e-3, count: [4, 4, 4]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";

TEST_F(CliLimitsTest, TooLittleMemoryExitsTwoWithBothNumbersBeforeAnyStep) {
    std::ofstream(dir_ / "s.yaml") << kSmallScene;
    const auto r = kiesel("run s.yaml -o out.h5", "KIESEL_FAKE_AVAILABLE_MEMORY=1000000");
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.err,
                         "error: s.yaml: not enough memory: a run of 64 particles on the cpu engine needs "
                         "about "))
        << r.err;
    EXPECT_TRUE(contains(r.err, "but 976.6 KiB (1000000 B) are available")) << r.err;
    EXPECT_FALSE(contains(r.out, "Running")) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "out.h5"));

    const auto ok = kiesel("run s.yaml -o out.h5 -q", "KIESEL_FAKE_AVAILABLE_MEMORY=100000000000");
    EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(MemoryCheck, EstimateGrowsWithTheParticlesAndIsComparedWithTheAvailableBytes) {
    kiesel::Scene s;
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    const std::uint64_t empty = kiesel::run::estimate_run_memory_bytes(s, "cpu");
    s.particles.resize(1000);
    const std::uint64_t cpu = kiesel::run::estimate_run_memory_bytes(s, "cpu");
    const std::uint64_t device = kiesel::run::estimate_run_memory_bytes(s, "device-host");
    // The measured slopes (memory_check.cpp): at least 1440 B per particle on the CPU engine and
    // 2040 B on the device-host engine.
    EXPECT_GE(cpu - empty, 1000u * 1440u);
    EXPECT_GE(device - empty, 1000u * 2040u);
    EXPECT_EQ(kiesel::run::memory_shortage(s, "cpu", cpu), "");
    EXPECT_EQ(kiesel::run::memory_shortage(s, "cpu", std::nullopt), "");  // unknown: no refusal
    const std::string m = kiesel::run::memory_shortage(s, "cpu", cpu - 1);
    EXPECT_TRUE(contains(m, "not enough memory: a run of 1000 particles")) << m;
    EXPECT_TRUE(contains(m, std::to_string(cpu) + " B) (an estimate")) << m;
    EXPECT_TRUE(contains(m, std::to_string(cpu - 1) + " B) are available")) << m;
}

// Bonds count too: 876 B of arrays per bond (memory_check.cpp), so at least that much more, and the
// refusal names them.
TEST(MemoryCheck, EstimateCountsTheBonds) {
    kiesel::Scene s;
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    s.particles.resize(1000);
    const std::uint64_t without = kiesel::run::estimate_run_memory_bytes(s, "cpu");
    s.bonds.resize(3000);
    const std::uint64_t with = kiesel::run::estimate_run_memory_bytes(s, "cpu");
    EXPECT_GE(with - without, 3000u * 876u);
    const std::string m = kiesel::run::memory_shortage(s, "cpu", with - 1);
    EXPECT_TRUE(contains(m, "a run of 1000 particles and 3000 bonds on the cpu engine")) << m;
    EXPECT_TRUE(contains(m, "B per particle, 1024 B per bond)")) << m;
}

TEST(MemoryCheck, AvailableMemoryIsKnownHereAndAtLeastWhatThisProcessHolds) {
    // /proc/meminfo exists on the Linux machines the tests run on; the figure includes this
    // process's resident set, so it is positive.
    const auto a = kiesel::run::available_memory_bytes();
    ASSERT_TRUE(a.has_value());
    EXPECT_GT(*a, 0u);
}

}  // namespace
