// Results file tools (cut, thin, merge), the integrity check and frame interpolation.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_tools.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "results_test_files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::Frame;
using kiesel::InputError;
using kiesel::Quat;
using kiesel::Scene;
using kiesel::Vec3;
using kiesel::io::CheckStatus;
using kiesel::io::ResultsReader;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;
using kiesel::testing::write_frames;
using kiesel::testing::write_tool_file;

class ResultsToolsTest : public kiesel::testing::TempDirTest {
protected:
    ResultsToolsTest() : TempDirTest("tools") {}
};

void expect_same_frame(const Frame& a, const Frame& b) {
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.angular_velocity, b.angular_velocity);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.torque, b.torque);
    EXPECT_EQ(a.active, b.active);
    ASSERT_EQ(a.walls.size(), b.walls.size());
    for (std::size_t w = 0; w < a.walls.size(); ++w) {
        EXPECT_EQ(a.walls[w].offset, b.walls[w].offset);
        EXPECT_EQ(a.walls[w].force, b.walls[w].force);
    }
}

void expect_same_static_data(const ResultsReader& a, const ResultsReader& b) {
    EXPECT_EQ(a.scene_text(), b.scene_text());
    EXPECT_EQ(a.source_file(), b.source_file());
    EXPECT_EQ(a.time_step(), b.time_step());
    EXPECT_EQ(a.seed(), b.seed());
    EXPECT_EQ(a.radius(), b.radius());
    EXPECT_EQ(a.contact_radius(), b.contact_radius());
    EXPECT_EQ(a.material(), b.material());
    ASSERT_EQ(a.materials().size(), b.materials().size());
    EXPECT_EQ(a.materials()[1].name, b.materials()[1].name);
    ASSERT_EQ(a.wall_count(), b.wall_count());
    EXPECT_EQ(a.walls()[0].mesh.vertices, b.walls()[0].mesh.vertices);
    EXPECT_EQ(a.walls()[0].name, b.walls()[0].name);
}

TEST_F(ResultsToolsTest, CutKeepsFramesInTheClosedRangeWithTheSameStaticData) {
    const Scene scene = tool_scene();
    write_tool_file(path("run.h5"), scene, 10);
    // 0.0045 and 0.012 are typed times; the saved ones are 900 dt and 2400 dt, not bit-equal to them.
    const auto s = kiesel::io::cut_results(path("run.h5"), path("cut.h5"), 0.0045, 0.012);
    EXPECT_EQ(s.frames_in, 10u);
    EXPECT_EQ(s.frames_out, 6u);  // frames 3..8
    const ResultsReader in(path("run.h5")), out(path("cut.h5"));
    expect_same_static_data(in, out);
    ASSERT_EQ(out.frame_count(), 6u);
    for (std::size_t k = 0; k < 6; ++k) expect_same_frame(out.read_frame(k), in.read_frame(k + 3));
    EXPECT_DOUBLE_EQ(s.first_time, 900 * 5e-6);
    EXPECT_DOUBLE_EQ(s.last_time, 2400 * 5e-6);
}

TEST_F(ResultsToolsTest, CutRejectsBadRangesAndOverwritingItsInput) {
    write_tool_file(path("run.h5"), tool_scene(), 4);
    EXPECT_THROW(kiesel::io::cut_results(path("run.h5"), path("c.h5"), 1.0, 0.5), InputError);
    EXPECT_THROW(kiesel::io::cut_results(path("run.h5"), path("c.h5"), 5.0, 6.0), InputError);  // no frame
    EXPECT_THROW(kiesel::io::cut_results(path("run.h5"), path("run.h5"), 0, 1), InputError);
    EXPECT_FALSE(fs::exists(path("c.h5")));
    EXPECT_EQ(ResultsReader(path("run.h5")).frame_count(), 4u);  // the input is untouched
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(kiesel::io::cut_results(path("run.h5"), path("all.h5"), -inf, inf).frames_out, 4u);
}

TEST_F(ResultsToolsTest, DerivedOutputIsNextToTheInput) {
    EXPECT_EQ(kiesel::io::derived_output_path("out/run.h5", "_cut.h5"), "out/run_cut.h5");
    EXPECT_EQ(kiesel::io::derived_output_path("run.h5", "_thin.h5"), "run_thin.h5");
    EXPECT_EQ(kiesel::io::derived_output_path("/a/b.c.h5", "_cut.h5"), "/a/b.c_cut.h5");
}

TEST_F(ResultsToolsTest, ThinKeepsEveryKthFrameAndTheLast) {
    const Scene scene = tool_scene();
    write_tool_file(path("run.h5"), scene, 10);
    auto steps = [](const std::string& p) {
        std::vector<std::uint64_t> s;
        const ResultsReader r(p);
        for (std::size_t k = 0; k < r.frame_count(); ++k) s.push_back(r.read_frame(k).step / 300);
        return s;
    };
    kiesel::io::thin_results(path("run.h5"), path("t3.h5"), 3);
    EXPECT_EQ(steps(path("t3.h5")), (std::vector<std::uint64_t>{0, 3, 6, 9}));
    kiesel::io::thin_results(path("run.h5"), path("t4.h5"), 4);
    EXPECT_EQ(steps(path("t4.h5")), (std::vector<std::uint64_t>{0, 4, 8, 9}));
    kiesel::io::thin_results(path("run.h5"), path("t1.h5"), 1);
    EXPECT_EQ(steps(path("t1.h5")).size(), 10u);
    EXPECT_THROW(kiesel::io::thin_results(path("run.h5"), path("t0.h5"), 0), InputError);
    const ResultsReader in(path("run.h5")), out(path("t4.h5"));
    expect_same_static_data(in, out);
    expect_same_frame(out.read_frame(2), in.read_frame(8));
}

TEST_F(ResultsToolsTest, MergeAppendsTheContinuationAfterTheFirstPartsLastTime) {
    const Scene scene = tool_scene(3, "# first\n");
    const Scene resumed = tool_scene(3, "# resumed\n");
    std::vector<Frame> a, b;
    for (std::uint64_t k = 0; k <= 4; ++k) a.push_back(tool_frame(scene, k));
    for (std::uint64_t k = 3; k <= 8; ++k)  // overlaps: frames 3 and 4 are at or before a's last time
        b.push_back(tool_frame(scene, k));
    b[1].position[0].x = 123;  // b's copy of frame 4 must be the one dropped
    write_frames(path("a.h5"), scene, a);
    write_frames(path("b.h5"), resumed, b);
    const auto s = kiesel::io::merge_results(path("a.h5"), path("b.h5"), path("ab.h5"));
    EXPECT_EQ(s.frames_in, 11u);
    EXPECT_EQ(s.frames_out, 9u);
    const ResultsReader out(path("ab.h5"));
    ASSERT_EQ(out.frame_count(), 9u);
    for (std::uint64_t k = 0; k <= 8; ++k) expect_same_frame(out.read_frame(k), tool_frame(scene, k));
    EXPECT_EQ(out.scene_text(), "# resumed\n");
    const std::vector<double> t = out.times();
    for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]);
}

TEST_F(ResultsToolsTest, MergeRefusesDifferentScenes) {
    const Scene scene = tool_scene(3);
    write_tool_file(path("a.h5"), scene, 2);
    write_tool_file(path("four.h5"), tool_scene(4), 2);
    Scene other_radius = scene;
    other_radius.particles[1].radius *= 2;
    other_radius.particles[1].contact_radius *= 2;
    write_tool_file(path("radius.h5"), other_radius, 2);
    Scene other_wall = scene;
    other_wall.walls[0].mesh.vertices[2].z = 1;
    write_tool_file(path("wall.h5"), other_wall, 2);
    for (const char* b : {"four.h5", "radius.h5", "wall.h5"}) {
        try {
            kiesel::io::merge_results(path("a.h5"), path(b), path("ab.h5"));
            ADD_FAILURE() << b << " merged";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("scenes differ"), std::string::npos) << e.what();
        }
        EXPECT_FALSE(fs::exists(path("ab.h5")));
    }
    EXPECT_THROW(kiesel::io::merge_results(path("a.h5"), path("a.h5"), path("a.h5")), InputError);
}

TEST_F(ResultsToolsTest, CheckPassesAGoodFile) {
    write_tool_file(path("run.h5"), tool_scene(), 5);
    const auto r = kiesel::io::check_results(path("run.h5"));
    EXPECT_EQ(r.status, CheckStatus::Ok) << r.text();
    EXPECT_EQ(r.frames, 5u);
    EXPECT_TRUE(r.closed_cleanly);
    EXPECT_TRUE(r.problems.empty());
    EXPECT_NE(r.text().find("Result: OK (5 complete frames)"), std::string::npos) << r.text();
}

// A writer that is never closed (its process ends without closing): the file of a killed run.
TEST_F(ResultsToolsTest, CheckPassesAnUnclosedFileAndSaysSo) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const Scene scene = tool_scene();
        auto* w = new kiesel::io::ResultsWriter(path("killed.h5"), scene);  // never destroyed
        for (std::uint64_t k = 0; k < 3; ++k) w->write_frame(tool_frame(scene, k));
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    const auto r = kiesel::io::check_results(path("killed.h5"));
    EXPECT_EQ(r.status, CheckStatus::Ok) << r.text();
    EXPECT_EQ(r.frames, 3u);
    EXPECT_FALSE(r.closed_cleanly);
    EXPECT_NE(r.text().find("did not close"), std::string::npos) << r.text();
}

TEST_F(ResultsToolsTest, CheckReportsBadValues) {
    const Scene scene = tool_scene();
    std::vector<Frame> frames;
    for (std::uint64_t k = 0; k < 4; ++k) frames.push_back(tool_frame(scene, k));
    frames[1].position[2].y = std::numeric_limits<double>::quiet_NaN();
    frames[2].active[0] = 7;
    frames[3].time = frames[2].time;  // not strictly increasing
    frames[3].walls[0].force.z = std::numeric_limits<double>::infinity();
    write_frames(path("bad.h5"), scene, frames);
    const auto r = kiesel::io::check_results(path("bad.h5"));
    EXPECT_EQ(r.status, CheckStatus::Damaged) << r.text();
    const std::string text = r.text();
    for (const char* what : {"frame 1", "non-finite position", "particle 2", "active flag", "value 7",
                             "does not come after frame 2", "wall 0", "Result: DAMAGED"})
        EXPECT_NE(text.find(what), std::string::npos) << "no '" << what << "' in\n" << text;
}

TEST_F(ResultsToolsTest, CheckLimitsTheLinesPerKind) {
    const Scene scene = tool_scene();
    std::vector<Frame> frames;
    for (std::uint64_t k = 0; k < 20; ++k) {
        frames.push_back(tool_frame(scene, k));
        frames.back().velocity[0].x = std::numeric_limits<double>::infinity();
    }
    write_frames(path("bad.h5"), scene, frames);
    const auto r = kiesel::io::check_results(path("bad.h5"), {}, 3);
    EXPECT_EQ(r.status, CheckStatus::Damaged);
    ASSERT_EQ(r.problems.size(), 4u) << r.text();
    EXPECT_NE(r.problems.back().find("17 more"), std::string::npos) << r.problems.back();
}

TEST_F(ResultsToolsTest, CheckTellsNotAResultsFileFromADamagedOne) {
    EXPECT_EQ(kiesel::io::check_results(path("missing.h5")).status, CheckStatus::NotResults);
    std::ofstream(path("text.h5")) << "not hdf5\n";
    EXPECT_EQ(kiesel::io::check_results(path("text.h5")).status, CheckStatus::NotResults);
    EXPECT_EQ(kiesel::io::check_results(dir_.string()).status, CheckStatus::NotResults);

    // A file cut in half: the HDF5 signature is there, the rest is not.
    write_tool_file(path("run.h5"), tool_scene(), 5);
    const auto size = fs::file_size(path("run.h5"));
    fs::copy_file(path("run.h5"), path("half.h5"));
    fs::resize_file(path("half.h5"), size / 2);
    const auto half = kiesel::io::check_results(path("half.h5"));
    EXPECT_EQ(half.status, CheckStatus::Damaged) << half.text();
    EXPECT_FALSE(half.problems.empty());
}

// Edits with h5py (the Debian Python): a foreign HDF5 file, a newer format version, a missing
// dataset and a dataset cut short.
TEST_F(ResultsToolsTest, CheckClassifiesFilesEditedWithH5py) {
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0) GTEST_SKIP() << "no h5py";
    const Scene scene = tool_scene();
    for (const char* name : {"version.h5", "missing.h5", "short.h5"}) write_tool_file(path(name), scene, 4);
    const std::string script =
        "import h5py, sys\n"
        "d = sys.argv[1]\n"
        "h5py.File(d + '/foreign.h5', 'w').attrs['format'] = 'something-else'\n"
        "h5py.File(d + '/plain.h5', 'w').create_dataset('x', data=[1, 2])\n"
        "with h5py.File(d + '/version.h5', 'a') as f: f.attrs['format_version'] = 3\n"
        "with h5py.File(d + '/missing.h5', 'a') as f: del f['frames/torque']\n"
        "with h5py.File(d + '/short.h5', 'a') as f: f['frames/force'].resize(2, axis=0)\n";
    std::ofstream(path("edit.py")) << script;
    ASSERT_EQ(std::system(("/usr/bin/python3 " + path("edit.py") + " " + dir_.string()).c_str()), 0);
    EXPECT_EQ(kiesel::io::check_results(path("foreign.h5")).status, CheckStatus::NotResults);
    EXPECT_EQ(kiesel::io::check_results(path("plain.h5")).status, CheckStatus::NotResults);
    const auto version = kiesel::io::check_results(path("version.h5"));
    EXPECT_EQ(version.status, CheckStatus::NotResults);
    EXPECT_NE(version.text().find("unsupported version 3"), std::string::npos) << version.text();
    const auto missing = kiesel::io::check_results(path("missing.h5"));
    EXPECT_EQ(missing.status, CheckStatus::Damaged);
    EXPECT_NE(missing.text().find("/frames/torque"), std::string::npos) << missing.text();
    const auto cut_short = kiesel::io::check_results(path("short.h5"));
    EXPECT_EQ(cut_short.status, CheckStatus::Damaged);
    EXPECT_NE(cut_short.text().find("/frames/force: 2 rows, fewer than the 4"), std::string::npos) << cut_short.text();
}

TEST_F(ResultsToolsTest, InterpolationIsLinearBetweenFramesAndExactOnThem) {
    const Scene scene = tool_scene();
    std::vector<Frame> frames = {tool_frame(scene, 0), tool_frame(scene, 1), tool_frame(scene, 2)};
    frames[1].active[1] = 0;
    // Orientation of particle 0: identity at frame 1, a rotation by 90 degrees about z at frame 2,
    // stored with w < 0 (the same rotation as +q): nlerp must take the short way.
    const double h = std::sqrt(0.5);
    frames[2].orientation[0] = {-h, 0, 0, -h};
    frames[2].walls[0].rotation = {-h, 0, 0, -h};
    write_frames(path("run.h5"), scene, frames);
    const ResultsReader r(path("run.h5"));

    for (std::size_t k = 0; k < 3; ++k) {
        const Frame exact = kiesel::io::interpolate_frame(r, r.times()[k]);
        expect_same_frame(exact, r.read_frame(k));
    }

    const double t0 = frames[1].time, t1 = frames[2].time;
    const double t = t0 + 0.25 * (t1 - t0);
    const Frame f = kiesel::io::interpolate_frame(r, t);
    EXPECT_EQ(f.time, t);
    EXPECT_EQ(f.step, 300u + 75u);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const Vec3 want = frames[1].position[i] + (frames[2].position[i] - frames[1].position[i]) * 0.25;
        EXPECT_NEAR(f.position[i].x, want.x, 1e-12);
        EXPECT_NEAR(f.position[i].y, want.y, 1e-12);
        EXPECT_NEAR(f.velocity[i].x, -1.25, 1e-12);
        EXPECT_NEAR(f.angular_velocity[i].x, 1.25 * static_cast<double>(i), 1e-12);
    }
    EXPECT_EQ(f.active[0], 1);
    EXPECT_EQ(f.active[1], 0);  // inactive in one of the two frames
    EXPECT_NEAR(f.walls[0].offset.z, 1.25e-3, 1e-15);
    EXPECT_NEAR(f.walls[0].force.z, 1.25, 1e-12);
    EXPECT_EQ(f.contacts_pp, 1u);  // the nearer frame's
    EXPECT_FALSE(f.history.valid);

    // nlerp of identity and +90 degrees at s = 1/4: a unit quaternion about +z with w > 0 (without
    // the hemisphere flip it would turn the long way), at about 22.5 degrees (nlerp, not slerp: 21.6).
    for (const Quat& q : {f.orientation[0], f.walls[0].rotation}) {
        EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, 1e-12);
        EXPECT_GT(q.w, 0.9);
        EXPECT_GT(q.z, 0.0);
        EXPECT_NEAR(q.x, 0.0, 1e-15);
        const double angle = 2 * std::atan2(q.z, q.w) * 180 / std::numbers::pi;
        EXPECT_NEAR(angle, 22.5, 3.0) << angle;
    }
}

TEST_F(ResultsToolsTest, InterpolationOutsideTheSavedRangeThrows) {
    write_tool_file(path("run.h5"), tool_scene(), 3);
    const ResultsReader r(path("run.h5"));
    const std::vector<double> t = r.times();
    EXPECT_THROW(kiesel::io::interpolate_frame(r, -1e-9), std::out_of_range);
    EXPECT_THROW(kiesel::io::interpolate_frame(r, t.back() * (1 + 1e-12)), std::out_of_range);
    EXPECT_THROW(kiesel::io::interpolate_frame(r, std::numeric_limits<double>::quiet_NaN()), std::out_of_range);
    EXPECT_NO_THROW(kiesel::io::interpolate_frame(r, t.back()));
    write_tool_file(path("empty.h5"), tool_scene(), 0);
    EXPECT_THROW(kiesel::io::interpolate_frame(ResultsReader(path("empty.h5")), 0.0), std::out_of_range);
}

}  // namespace
