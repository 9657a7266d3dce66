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
    // The tools store where the scene file was, absolute (a resume from their output finds its files).
    EXPECT_EQ(a.source_file_absolute(), b.source_file_absolute());
    EXPECT_EQ(b.source_file(), b.source_file_absolute().empty() ? a.source_file() : b.source_file_absolute());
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

// A resumed run's file starts with the frame it resumed from, bit for bit: A's last frame.
TEST_F(ResultsToolsTest, MergeAppendsTheContinuationAfterTheFrameItStartsAt) {
    const Scene scene = tool_scene(3, "# first\n");
    const Scene resumed = tool_scene(3, "# resumed\n");
    std::vector<Frame> a, b;
    for (std::uint64_t k = 0; k <= 4; ++k) a.push_back(tool_frame(scene, k));
    for (std::uint64_t k = 4; k <= 8; ++k) b.push_back(tool_frame(scene, k));
    b[0].force[0].x = 123;  // only the state must agree: A's copy of the shared frame is kept
    write_frames(path("a.h5"), scene, a);
    write_frames(path("b.h5"), resumed, b);
    const auto s = kiesel::io::merge_results(path("a.h5"), path("b.h5"), path("ab.h5"));
    EXPECT_EQ(s.frames_in, 10u);
    EXPECT_EQ(s.frames_out, 9u);
    EXPECT_TRUE(s.warnings.empty());
    const ResultsReader out(path("ab.h5"));
    ASSERT_EQ(out.frame_count(), 9u);
    for (std::uint64_t k = 0; k <= 8; ++k) expect_same_frame(out.read_frame(k), tool_frame(scene, k));
    EXPECT_EQ(out.scene_text(), "# resumed\n");
}

// A run resumes from its last frame with a contact history, an earlier one when the last frames
// were saved without: B starts at A's frame 3, and A's frame 4 (after it) gives way to B's.
TEST_F(ResultsToolsTest, MergeFromAnEarlierFrameDropsTheFramesOfAAfterItAndWarns) {
    const Scene scene = tool_scene();
    std::vector<Frame> a, b;
    for (std::uint64_t k = 0; k <= 4; ++k) a.push_back(tool_frame(scene, k));
    for (std::uint64_t k = 3; k <= 8; ++k) b.push_back(tool_frame(scene, k));
    b[1].force[0].x = 123;  // B's frame 4 is the one kept
    write_frames(path("a.h5"), scene, a);
    write_frames(path("b.h5"), scene, b);
    const auto s = kiesel::io::merge_results(path("a.h5"), path("b.h5"), path("ab.h5"));
    EXPECT_EQ(s.frames_out, 9u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("resumes from frame 3 (t = 0.0045 s), not from the last"), std::string::npos)
        << s.warnings[0];
    EXPECT_NE(s.warnings[0].find("frame 4 (t = 0.006 s) is dropped"), std::string::npos) << s.warnings[0];
    const ResultsReader out(path("ab.h5"));
    ASSERT_EQ(out.frame_count(), 9u);
    EXPECT_EQ(out.read_frame(4).force[0].x, 123);
    for (std::uint64_t k : {0, 3, 5, 8}) expect_same_frame(out.read_frame(k), tool_frame(scene, k));
}

// D8: files that are not a run and its continuation are refused, each with why, and no output.
TEST_F(ResultsToolsTest, MergeRefusesWhatIsNotAContinuation) {
    const Scene scene = tool_scene();
    auto frames = [&](const Scene& s, std::uint64_t from, std::uint64_t to) {
        std::vector<Frame> f;
        for (std::uint64_t k = from; k <= to; ++k) f.push_back(tool_frame(s, k));
        return f;
    };
    write_frames(path("a.h5"), scene, frames(scene, 0, 4));     // steps 0 .. 1200
    write_frames(path("rest.h5"), scene, frames(scene, 4, 8));  // its continuation
    write_frames(path("gap.h5"), scene, frames(scene, 6, 8));
    Scene seed = scene;
    seed.seed = 43;
    write_frames(path("seed.h5"), seed, frames(seed, 4, 8));
    Scene dt = scene;
    dt.time_step = 2.5e-6;
    write_frames(path("dt.h5"), dt, frames(dt, 8, 12));
    Scene models = scene;
    models.particle_particle = kiesel::models_from_names("hertz");
    write_frames(path("models.h5"), models, frames(models, 4, 8));
    Scene gravity = scene;
    gravity.gravity = {0, 0, -1.62};
    write_frames(path("gravity.h5"), gravity, frames(gravity, 4, 8));
    std::vector<Frame> other_state = frames(scene, 4, 8);
    other_state[0].velocity[2].z = std::nextafter(other_state[0].velocity[2].z, 2.0);  // one bit
    write_frames(path("state.h5"), scene, other_state);
    std::vector<Frame> between = frames(scene, 4, 6);
    between[0].step = 1050;  // between A's frames 3 and 4
    between[0].time = 1050 * scene.time_step;
    write_frames(path("between.h5"), scene, between);
    write_frames(path("empty.h5"), scene, {});

    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"gap.h5", {"it starts at t = 0.009 s (step 1800), but", "a.h5 ends at t = 0.006 s (step 1200): a gap"}},
        {"seed.h5", {"another seed (43 against 42)"}},
        {"dt.h5", {"another time step (2.5e-06 s against 5e-06 s)"}},
        {"models.h5", {"other particle-particle models"}},
        {"gravity.h5", {"another gravity ((0, 0, -1.62) against (0, 0, -9.81) m/s^2)"}},
        {"state.h5", {"as", "a.h5's frame 4, but not in its state: particle 2's velocity differs"}},
        {"between.h5", {"it starts at t = 0.00525 s (step 1050), the time of no frame of"}},
        {"empty.h5", {"holds no frames"}},
    };
    for (const auto& [b, words] : cases) {
        try {
            kiesel::io::merge_results(path("a.h5"), path(b), path("ab.h5"));
            ADD_FAILURE() << b << " merged";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), path(b));
            EXPECT_NE(e.why().find("not a continuation of " + path("a.h5")), std::string::npos) << e.what();
            for (const std::string& w : words) EXPECT_NE(e.why().find(w), std::string::npos) << b << ": " << e.what();
        }
        EXPECT_FALSE(fs::exists(path("ab.h5"))) << b;
    }
    // The two swapped: A's continuation given first.
    try {
        kiesel::io::merge_results(path("rest.h5"), path("a.h5"), path("ab.h5"));
        ADD_FAILURE() << "merged B before A";
    } catch (const InputError& e) {
        EXPECT_NE(e.why().find("it starts at t = 0 s (step 0), before"), std::string::npos) << e.what();
        EXPECT_NE(e.why().find("swap the two"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path("ab.h5")));
    kiesel::io::merge_results(path("a.h5"), path("rest.h5"), path("ab.h5"));  // the valid case still merges
    EXPECT_EQ(ResultsReader(path("ab.h5")).frame_count(), 9u);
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

// The scalars of a frame against the run and the history they index: time = step x dt (the
// engines round the product once; the check allows 4 ulps), contacts counted <= contacts with a
// history (the history also holds pairs only within their contact radius), except at step 0
// (counted before any contact has a history).
TEST_F(ResultsToolsTest, CheckCrossChecksTheScalarsOfEachFrame) {
    const Scene scene = tool_scene();
    std::vector<Frame> frames;
    for (std::uint64_t k = 0; k < 5; ++k) frames.push_back(kiesel::testing::history_frame(scene, k));
    frames[0].contacts_pp = 64;                              // step 0: allowed
    frames[4].contacts_pp = frames[4].history.pair_count();  // equal: allowed
    write_frames(path("good.h5"), scene, frames);
    const auto good = kiesel::io::check_results(path("good.h5"));
    EXPECT_EQ(good.status, CheckStatus::Ok) << good.text();
    EXPECT_NE(good.text().find("checksums   Fletcher-32 on 26 of 26 datasets"), std::string::npos) << good.text();

    frames[1].step += 1;        // still after step 0 and before step 600, but not t / dt
    frames[2].contacts_pp = 6;  // 5 with a history
    frames[3].contacts_pw = 2;  // 1 with a history
    frames[3].history.skin_factor = std::numeric_limits<double>::quiet_NaN();
    write_frames(path("bad.h5"), scene, frames);
    const auto bad = kiesel::io::check_results(path("bad.h5"));
    EXPECT_EQ(bad.status, CheckStatus::Damaged) << bad.text();
    for (const char* what :
         {"frame 1 (t = 0.0015 s) is step 301, which at a time step of 5e-06 s is t = 0.001505 s, not 0.0015 s",
          "frame 2 (t = 0.003 s) counts 6 particle-particle contacts but holds the history of 5",
          "frame 3 (t = 0.0045 s) counts 2 particle-wall contacts but holds the history of 1",
          "history_skin_factor: frame 3 (t = 0.0045 s) has skin factor nan"})
        EXPECT_NE(bad.text().find(what), std::string::npos) << "no '" << what << "' in\n" << bad.text();
    EXPECT_EQ(bad.problems.size(), 4u) << bad.text();
}

// D9: a flipped bit in an uncompressed per-frame scalar (here frame 4's history_pair_count, 7 ->
// 3: four contact springs lost on a resume) fails the chunk's Fletcher-32 checksum: `file check`
// reports it, and the reader refuses the frame naming the dataset.
TEST_F(ResultsToolsTest, AFlippedBitInAScalarFailsItsChecksum) {
    const Scene scene = tool_scene();
    std::vector<Frame> frames;
    for (std::uint64_t k = 0; k < 6; ++k) frames.push_back(kiesel::testing::history_frame(scene, k));
    write_frames(path("run.h5"), scene, frames);
    ASSERT_TRUE(kiesel::testing::flip_stored_bits(path("run.h5"), {3, 4, 5, 6, 7, 8}, 4, 0, 0x04));
    const auto r = kiesel::io::check_results(path("run.h5"));
    EXPECT_EQ(r.status, CheckStatus::Damaged) << r.text();
    EXPECT_NE(r.text().find("'/frames/history_pair_count': cannot read frame 4: checksum mismatch"), std::string::npos)
        << r.text();
    const ResultsReader reader(path("run.h5"));
    try {
        (void)reader.read_frame(4);
        ADD_FAILURE() << "read a frame whose chunk fails its checksum";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "/frames/history_pair_count");
        EXPECT_NE(e.why().find("checksum mismatch"), std::string::npos) << e.what();
    }
}

// The history index as stored, edited with h5py (which rewrites the chunks with their checksums):
// frames whose contacts do not follow the previous frame's, reach past the tables, or are fewer
// than the frame counts touching.
TEST_F(ResultsToolsTest, CheckFollowsTheHistoryIndex) {
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0) GTEST_SKIP() << "no h5py";
    const Scene scene = tool_scene();
    std::vector<Frame> frames;
    for (std::uint64_t k = 0; k < 5; ++k) frames.push_back(kiesel::testing::history_frame(scene, k));
    for (const char* name : {"first.h5", "short.h5", "past.h5"}) write_frames(path(name), scene, frames);
    const std::string script =
        "import h5py, sys\n"
        "d = sys.argv[1]\n"
        "with h5py.File(d + '/first.h5', 'a') as f: f['frames/history_pair_first'][2] += 1\n"
        "with h5py.File(d + '/short.h5', 'a') as f: f['frames/history_pair_count'][4] = 2\n"
        "with h5py.File(d + '/past.h5', 'a') as f: f['frames/history_wall_count'][4] = 3\n";
    std::ofstream(path("edit.py")) << script;
    ASSERT_EQ(std::system(("/usr/bin/python3 " + path("edit.py") + " " + dir_.string()).c_str()), 0);
    const std::vector<std::pair<std::string, std::string>> cases = {
        // Frame k holds k + 3 pair contacts: frame 2's start at row 3 + 4 = 7.
        {"first.h5", "/frames/history_pair_first: frame 2's contacts start at row 8, not at row 7 where the previous"},
        // The last frame's 7 contacts read as 2: fewer than the 5 it counts touching.
        {"short.h5", "frame 4 (t = 0.006 s) counts 5 particle-particle contacts but holds the history of 2"},
        {"past.h5",
         "/frames/history_wall_count: frame 4's 3 contacts from row 4 reach past the end of the "
         "/history/wall_* tables (5 rows)"},
    };
    for (const auto& [file, what] : cases) {
        const auto r = kiesel::io::check_results(path(file));
        EXPECT_EQ(r.status, CheckStatus::Damaged) << r.text();
        EXPECT_NE(r.text().find(what), std::string::npos) << "no '" << what << "' in\n" << r.text();
    }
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
