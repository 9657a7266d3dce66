// The /collisions tables of a results file (docs/results-format.md): written with each frame,
// read back bit for bit, only the records of complete frames, the open contacts per frame,
// checked by `file check`, and absent from files of scenes without `collisions`.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <vector>

#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "results_test_files.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using kiesel::CollisionRecord;
using kiesel::Frame;
using kiesel::OpenCollision;
using kiesel::Scene;
using kiesel::io::CheckStatus;
using kiesel::io::ResultsReader;
using kiesel::io::ResultsWriter;
using kiesel::testing::contains;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;

Scene collision_scene() {
    Scene s = tool_scene(3);
    s.collisions.pairs = s.collisions.walls = true;
    return s;
}

// Record r of frame k: distinct values, ending by the frame's time.
CollisionRecord record(const Frame& f, int r) {
    CollisionRecord c;
    c.kind = static_cast<std::uint8_t>(r % 2);
    c.i = 0;
    c.j = c.kind == 0 ? 1 + static_cast<std::uint32_t>(r % 2) : 0;
    c.end_time = f.time - 1e-6 * (3 - r);
    c.start_time = c.end_time - 1e-5;
    c.max_normal_force = 1.5 + r;
    c.max_force = 2.5 + r;
    c.impact_normal_velocity = 0.25 * (r + 1);
    c.impact_tangential_velocity = 0.125;
    c.rebound_normal_velocity = 0.1 * (r + 1);
    c.rebound_tangential_velocity = 0.0625;
    c.dissipated_energy = 1e-7 * (r + 1);
    return c;
}

Frame collision_frame(const Scene& s, std::uint64_t k) {
    Frame f = tool_frame(s, k);
    f.history.valid = true;  // with no contacts of its own: the counts say none
    f.contacts_pp = f.contacts_pw = 0;
    if (k > 0)
        for (int r = 0; r < static_cast<int>(k); ++r) f.collisions.push_back(record(f, r));
    OpenCollision o;
    o.i = 1;
    o.j = 2;
    o.first_step = f.step >= 3 ? f.step - 3 : 0;
    o.last_step = f.step;
    o.max_normal_force = 0.5 * static_cast<double>(k);
    o.last_rel_velocity = {0.1, -0.2, 0.3};
    f.history.open_collisions = {o};
    return f;
}

std::vector<CollisionRecord> all_records(const Scene& s, std::uint64_t frames) {
    std::vector<CollisionRecord> out;
    for (std::uint64_t k = 0; k < frames; ++k) {
        const Frame f = collision_frame(s, k);
        out.insert(out.end(), f.collisions.begin(), f.collisions.end());
    }
    return out;
}

class ResultsCollisions : public kiesel::testing::TempDirTest {
protected:
    ResultsCollisions() : TempDirTest("results_collisions") {}
    std::string write(const std::string& name, std::uint64_t frames) const {
        const Scene s = collision_scene();
        ResultsWriter w((dir_ / name).string(), s);
        for (std::uint64_t k = 0; k < frames; ++k) w.write_frame(collision_frame(s, k));
        w.close();
        return (dir_ / name).string();
    }
};

TEST_F(ResultsCollisions, RecordsAndOpenContactsRoundTripBitForBit) {
    const std::string p = write("run.h5", 4);
    const ResultsReader r(p);
    ASSERT_TRUE(r.contents().collisions);
    const std::vector<CollisionRecord> expected = all_records(collision_scene(), 4);
    EXPECT_EQ(r.collisions(), expected);  // 0 + 1 + 2 + 3 records
    EXPECT_EQ(r.collisions().size(), 6u);
    // Those written with frames 2 and 3 only.
    EXPECT_EQ(r.collisions_between(2, 4), std::vector<CollisionRecord>(expected.begin() + 1, expected.end()));
    EXPECT_TRUE(r.collisions_between(3, 3).empty());
    const Frame f = r.read_frame(3);
    ASSERT_EQ(f.history.open_collisions.size(), 1u);
    const OpenCollision& o = f.history.open_collisions[0];
    EXPECT_EQ(o.first_step, 900u - 3);
    EXPECT_EQ(o.last_step, 900u);
    EXPECT_EQ(o.max_normal_force, 1.5);
    EXPECT_EQ(o.last_rel_velocity.z, 0.3);
    EXPECT_TRUE(f.collisions.empty());  // records are read through collisions(), not with frames
    const auto report = kiesel::io::check_results(p);
    EXPECT_EQ(report.status, CheckStatus::Ok) << report.text();
    EXPECT_TRUE(contains(report.text(), "collisions  6 records")) << report.text();
}

TEST_F(ResultsCollisions, OnlyTheRecordsOfCompleteFramesAreRead) {
    // A run killed after writing frame 2's records but before /frames/time grew: the writer
    // extends time last, so the reader sees 2 frames and their records. Shrinking /frames/time
    // by one row gives such a file.
    const std::string p = write("killed.h5", 3);
    const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, "/frames/time", H5P_DEFAULT);
    const hsize_t two = 2;
    EXPECT_GE(H5Dset_extent(d, &two), 0);
    H5Dclose(d);
    H5Fclose(f);
    const ResultsReader r(p);
    EXPECT_EQ(r.frame_count(), 2u);
    EXPECT_EQ(r.collisions(), all_records(collision_scene(), 2));
}

TEST_F(ResultsCollisions, CheckFindsBadRecords) {
    const Scene s = collision_scene();
    struct Case {
        const char* what;
        CollisionRecord bad;
        const char* expected;
    };
    const Frame f1 = tool_frame(s, 1);
    CollisionRecord ids = record(f1, 0), kind = record(f1, 0), times = record(f1, 0), value = record(f1, 0);
    ids.j = 7;
    kind.kind = 3;
    times.start_time = times.end_time + 1;
    value.max_force = -1;
    const std::vector<Case> cases = {
        {"a particle that does not exist", ids, "names particle 0 and particle 7"},
        {"an unknown kind", kind, "has kind 3"},
        {"a start after the end", times, "not 0 <= start <= end"},
        {"a negative magnitude", value, "negative magnitude"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const std::string p = (dir_ / "bad.h5").string();
        {
            ResultsWriter w(p, s);
            w.write_frame(collision_frame(s, 0));
            Frame f = collision_frame(s, 1);
            f.collisions = {c.bad};
            w.write_frame(f);
            w.close();
        }
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Damaged) << report.text();
        EXPECT_TRUE(contains(report.text(), c.expected)) << report.text();
    }
}

TEST_F(ResultsCollisions, FilesOfScenesWithoutCollisionsHaveNone) {
    const Scene s = tool_scene(3);
    const std::string p = (dir_ / "plain.h5").string();
    kiesel::testing::write_tool_file(p, s, 2);
    const ResultsReader r(p);
    EXPECT_FALSE(r.contents().collisions);
    EXPECT_TRUE(r.collisions().empty());
    EXPECT_TRUE(r.read_frame(1).history.open_collisions.empty());
}

}  // namespace
