// Collision records end to end (docs/scene.md "collisions", docs/results-format.md "/collisions"):
// a resumed run writes the records of the uninterrupted one, the file tools keep them, `file
// check` validates them, `export collisions` writes them as CSV, `analyze collisions` counts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::CollisionRecord;

// 64 beads bouncing in a box (restitution 0.5): particle-particle and wall collisions.
constexpr const char* kScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 0.01
  save_interval: 2.5e-3
gravity: [0, 0, -9.81]
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5}
collisions: {contacts: all}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [1.2e-3, 1.2e-3, 1.2e-3]
      spacing: 2.1e-3
      count: [4, 4, 4]
      jitter: 0.05e-3
      velocity_jitter: 0.3
      seed: 3
walls:
  - material: glass
    box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}
)";

int run(const fs::path& dir, const std::string& args) { return kiesel::testing::run_kiesel(args, dir).code; }
std::string text(const fs::path& p) { return kiesel::testing::read_text(p); }

std::vector<std::uint64_t> bits(const std::vector<CollisionRecord>& v) {
    std::vector<std::uint64_t> out;
    for (const CollisionRecord& r : v) {
        out.insert(out.end(), {r.i, r.j, r.kind});
        for (double x : {r.start_time, r.end_time, r.max_normal_force, r.max_force, r.impact_normal_velocity,
                         r.impact_tangential_velocity, r.rebound_normal_velocity, r.rebound_tangential_velocity,
                         r.dissipated_energy})
            out.push_back(std::bit_cast<std::uint64_t>(x));
    }
    return out;
}

class CliCollisions : public kiesel::testing::TempDirTest {
protected:
    CliCollisions() : TempDirTest("collisions") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "scene.yaml") << kScene;
    }
};

TEST_F(CliCollisions, ResumedRunWritesTheRecordsOfTheWholeRunBitwise) {
    ASSERT_EQ(run(dir_, "run scene.yaml -o whole.h5 -q"), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run scene.yaml -o part.h5 -q --until 0.005"), 0) << text(dir_ / "err.txt");
    ASSERT_EQ(run(dir_, "run --resume part.h5 -q -t 2 --device device-host"), 0) << text(dir_ / "err.txt");
    const kiesel::io::ResultsReader whole((dir_ / "whole.h5").string()), part((dir_ / "part.h5").string()),
        rest((dir_ / "part_resumed.h5").string());
    ASSERT_TRUE(whole.contents().collisions);
    ASSERT_EQ(part.frame_count(), 3u);  // 0, 2.5, 5 ms
    ASSERT_EQ(rest.frame_count(), 3u);  // 5, 7.5, 10 ms
    const std::vector<CollisionRecord> all = whole.collisions();
    ASSERT_GT(all.size(), 20u) << "the test needs collisions";
    std::size_t walls = 0;
    for (const CollisionRecord& r : all) walls += r.kind;
    EXPECT_GT(walls, 0u);
    EXPECT_LT(walls, all.size());
    // The part's records are the whole run's first ones; the resumed file's, those after 5 ms.
    EXPECT_EQ(bits(part.collisions()), bits(whole.collisions_between(0, 3)));
    EXPECT_EQ(bits(rest.collisions()), bits(whole.collisions_between(3, 5)));
    EXPECT_FALSE(rest.collisions().empty());
    // Open contacts at the resume frame: saved, and continued.
    EXPECT_FALSE(part.read_frame(2).history.open_collisions.empty());
    // merge joins them into the whole run's records.
    ASSERT_EQ(run(dir_, "file merge part.h5 part_resumed.h5 -o merged.h5"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(bits(kiesel::io::ResultsReader((dir_ / "merged.h5").string()).collisions()), bits(all));
}

TEST_F(CliCollisions, ToolsKeepCheckAndExportTheRecords) {
    ASSERT_EQ(run(dir_, "run scene.yaml -o run.h5 -q"), 0) << text(dir_ / "err.txt");
    const kiesel::io::ResultsReader in((dir_ / "run.h5").string());
    const std::vector<CollisionRecord> all = in.collisions();
    ASSERT_GT(all.size(), 0u);
    // cut keeps the records written with the frames it keeps: those that ended before its last
    // frame's time (a contact whose last step ends at a frame's time is seen to have ended in the
    // step after, and comes with the next frame).
    ASSERT_EQ(run(dir_, "file cut run.h5 --to 0.005 -o cut.h5"), 0) << text(dir_ / "err.txt");
    const kiesel::io::ResultsReader cut((dir_ / "cut.h5").string());
    std::vector<CollisionRecord> expected;
    for (const CollisionRecord& r : all)
        if (r.end_time < 0.005 - 1e-12) expected.push_back(r);
    EXPECT_EQ(bits(cut.collisions()), bits(expected));
    ASSERT_EQ(run(dir_, "file thin run.h5 --every 2 -o thin.h5"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(bits(kiesel::io::ResultsReader((dir_ / "thin.h5").string()).collisions()), bits(all));
    // check says how many and finds nothing wrong.
    const kiesel::io::CheckReport report = kiesel::io::check_results((dir_ / "run.h5").string());
    EXPECT_EQ(report.status, kiesel::io::CheckStatus::Ok) << report.text();
    EXPECT_TRUE(kiesel::testing::contains(report.text(), "collisions  " + std::to_string(all.size()) + " records"))
        << report.text();
    // export: a header with units, one line per record.
    ASSERT_EQ(run(dir_, "export collisions run.h5 c.csv"), 0) << text(dir_ / "err.txt");
    const std::string csv = text(dir_ / "c.csv");
    EXPECT_TRUE(csv.starts_with("i,j,kind,start_time [s],end_time [s],duration [s],max_normal_force [N]")) << csv;
    EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), all.size() + 1);
    // analyze counts them.
    ASSERT_EQ(run(dir_, "analyze run.h5 collisions number -o n.csv"), 0) << text(dir_ / "err.txt");
    const std::string count = std::to_string(all.size());
    EXPECT_TRUE(kiesel::testing::contains(text(dir_ / "n.csv"), std::string(1, ',').append(count)))
        << text(dir_ / "n.csv");
    // A file without records: export says so (exit 2).
    std::string plain = kScene;
    plain.erase(plain.find("collisions:"), std::string("collisions: {contacts: all}").size());
    std::ofstream(dir_ / "plain.yaml") << plain;
    ASSERT_EQ(run(dir_, "run plain.yaml -o plain.h5 -q --until 0.0025"), 0) << text(dir_ / "err.txt");
    EXPECT_EQ(run(dir_, "export collisions plain.h5 p.csv"), 2);
    EXPECT_TRUE(kiesel::testing::contains(text(dir_ / "err.txt"), "no collision records")) << text(dir_ / "err.txt");
}

}  // namespace
