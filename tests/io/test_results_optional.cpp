// The optional per-frame data of results format 2 (temperature, the contact history's aux values and
// rolling springs): bit-exact round trip where a file holds it, absent (no dataset, empty in frames)
// where it does not (files from before a dataset existed still read), refused by the writer where
// frame and file disagree, checked by `kiesel file check`, and carried through
// `kiesel file cut|thin|merge`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_summary.hpp"
#include "kiesel/io/results/results_tools.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "results_test_files.hpp"
#include "support/same_bits.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::Frame;
using kiesel::Scene;
using kiesel::Vec3;
using kiesel::io::CheckStatus;
using kiesel::io::ResultsContents;
using kiesel::io::ResultsReader;
using kiesel::io::ResultsWriter;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;

constexpr ResultsContents kAll{true, true, true, true, true};
// What files held before the rolling springs were saved: their layout, the datasets of today's
// files less those two.
constexpr ResultsContents kWithoutRolling{true, true, true, false, false};

// tool_frame with temperatures and, for odd k, a contact history whose aux values are awkward doubles
// (signed zero, subnormal, NaN with a payload: bit flags stored in a double must survive), and
// rolling springs alike (signed zero, subnormal components).
Frame thermal_frame(const Scene& scene, std::uint64_t k, const ResultsContents& contents = kAll) {
    Frame f = tool_frame(scene, k);
    if (contents.temperature)
        for (std::size_t i = 0; i < scene.particles.size(); ++i)
            f.temperature.push_back(293.15 + static_cast<double>(k) + 0.125 * static_cast<double>(i));
    if (k % 2 == 1) {
        f.history.valid = true;
        f.history.skin_factor = 0.25;
        f.history.pair_ids = {0, 1, 1, 2};
        f.history.pair_tangential = {{1e-7, 0, 0}, {0, -2e-8, 0}};
        f.history.wall_ids = {2, 0};
        f.history.wall_tangential = {{0, 0, 3e-9}};
        // Touching contacts: at most those with a history (`kiesel file check` holds files to that).
        f.contacts_pp = 2;
        f.contacts_pw = 1;
        std::uint64_t flags = 0x7ff8000000000abcULL + k;
        double nan_with_payload = 0;
        std::memcpy(&nan_with_payload, &flags, sizeof flags);
        if (contents.pair_aux) f.history.pair_aux = {-0.0, nan_with_payload};
        if (contents.wall_aux) f.history.wall_aux = {4.9e-320 * static_cast<double>(k)};
        if (contents.pair_rolling)
            f.history.pair_rolling = {{1.5e-9, -0.0, 2e-10 * static_cast<double>(k)}, {-3.25e-11, 4.9e-321, 0}};
        if (contents.wall_rolling) f.history.wall_rolling = {{-0.0, -7e-9 * static_cast<double>(k), 1e-300}};
    }
    return f;
}

using kiesel::testing::same_bits;

class ResultsOptionalTest : public kiesel::testing::TempDirTest {
protected:
    ResultsOptionalTest() : TempDirTest("optional") {}

    // Frames 0 .. n-1 of thermal_frame, in a file created with `contents`.
    std::string write(const std::string& name, std::uint64_t n, const ResultsContents& contents = kAll,
                      std::uint64_t first = 0) {
        const Scene scene = tool_scene();
        ResultsWriter w(path(name), scene, contents);
        EXPECT_EQ(w.contents(), contents);
        for (std::uint64_t k = first; k < first + n; ++k) w.write_frame(thermal_frame(scene, k, contents));
        w.close();
        return path(name);
    }
};

TEST_F(ResultsOptionalTest, RoundTripIsBitExactWhenPresent) {
    const Scene scene = tool_scene();
    const ResultsReader r(write("run.h5", 4));
    EXPECT_EQ(r.contents(), kAll);
    ASSERT_EQ(r.frame_count(), 4u);
    for (std::uint64_t k = 0; k < 4; ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const Frame want = thermal_frame(scene, k), got = r.read_frame(k);
        EXPECT_TRUE(same_bits(got.temperature, want.temperature));
        EXPECT_EQ(got.history.valid, want.history.valid);
        EXPECT_TRUE(same_bits(got.history.pair_aux, want.history.pair_aux));
        EXPECT_TRUE(same_bits(got.history.wall_aux, want.history.wall_aux));
        EXPECT_TRUE(same_bits(got.history.pair_rolling, want.history.pair_rolling));
        EXPECT_TRUE(same_bits(got.history.wall_rolling, want.history.wall_rolling));
        EXPECT_EQ(got.history.pair_rolling.size(), k % 2 == 1 ? 2u : 0u);
        EXPECT_EQ(got.history.pair_ids, want.history.pair_ids);
        EXPECT_EQ(got.position, want.position);
    }
    const auto report = kiesel::io::check_results(r.path());
    EXPECT_EQ(report.status, CheckStatus::Ok) << report.text();
    EXPECT_NE(report.text().find("with temperature, pair_aux, wall_aux, pair_rolling, wall_rolling"), std::string::npos)
        << report.text();
    EXPECT_NE(kiesel::io::summarize_results(r).find(
                  "Optional data:  temperature, pair_aux, wall_aux, pair_rolling, wall_rolling"),
              std::string::npos);
}

TEST_F(ResultsOptionalTest, AbsentWhenNotAsked) {
    const ResultsReader r(write("run.h5", 3, ResultsContents{}));
    EXPECT_EQ(r.contents(), ResultsContents{});
    for (std::size_t k = 0; k < r.frame_count(); ++k) {
        const Frame f = r.read_frame(k);
        EXPECT_TRUE(f.temperature.empty());
        EXPECT_TRUE(f.history.pair_aux.empty());
        EXPECT_TRUE(f.history.wall_aux.empty());
        EXPECT_TRUE(f.history.pair_rolling.empty());
        EXPECT_TRUE(f.history.wall_rolling.empty());
    }
    EXPECT_EQ(r.read_frame(1).history.pair_count(), 2u);
    EXPECT_EQ(kiesel::io::summarize_results(r).find("Optional data"), std::string::npos);
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0) GTEST_SKIP() << "no h5py";
    std::ofstream(path("absent.py")) << "import h5py, sys\n"
                                        "f = h5py.File(sys.argv[1], 'r')\n"
                                        "assert 'temperature' not in f['frames']\n"
                                        "assert 'pair_aux' not in f['history'] and 'wall_aux' not in f['history']\n"
                                        "assert 'pair_rolling' not in f['history']\n"
                                        "assert 'wall_rolling' not in f['history']\n";
    EXPECT_EQ(std::system(("/usr/bin/python3 " + path("absent.py") + " " + r.path()).c_str()), 0);
}

TEST_F(ResultsOptionalTest, EachKindOnItsOwn) {
    for (const ResultsContents c :
         {ResultsContents{true, false, false}, ResultsContents{false, true, false}, ResultsContents{false, false, true},
          ResultsContents{false, false, false, true, false}, ResultsContents{false, false, false, false, true}}) {
        const ResultsReader r(write("one.h5", 2, c));
        EXPECT_EQ(r.contents(), c);
        const Frame f = r.read_frame(1);
        EXPECT_EQ(f.temperature.size(), c.temperature ? 3u : 0u);
        EXPECT_EQ(f.history.pair_aux.size(), c.pair_aux ? 2u : 0u);
        EXPECT_EQ(f.history.wall_aux.size(), c.wall_aux ? 1u : 0u);
        EXPECT_EQ(f.history.pair_rolling.size(), c.pair_rolling ? 2u : 0u);
        EXPECT_EQ(f.history.wall_rolling.size(), c.wall_rolling ? 1u : 0u);
    }
}

// A file written before the rolling springs were saved (the same layout as one of today's runs
// without rolling_model: epsd, but with every other optional dataset) reads: no rolling springs,
// everything else as written; the check passes and says nothing of them.
TEST_F(ResultsOptionalTest, FilesWithoutRollingSpringsStillRead) {
    const Scene scene = tool_scene();
    const ResultsReader r(write("old.h5", 4, kWithoutRolling));
    EXPECT_EQ(r.contents(), kWithoutRolling);
    for (std::uint64_t k = 0; k < 4; ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const Frame want = thermal_frame(scene, k, kWithoutRolling), got = r.read_frame(k);
        EXPECT_TRUE(got.history.pair_rolling.empty());
        EXPECT_TRUE(got.history.wall_rolling.empty());
        EXPECT_TRUE(same_bits(got.history.pair_aux, want.history.pair_aux));
        EXPECT_TRUE(same_bits(got.history.pair_tangential, want.history.pair_tangential));
        EXPECT_EQ(got.history.pair_count(), k % 2 == 1 ? 2u : 0u);
    }
    const auto report = kiesel::io::check_results(r.path());
    EXPECT_EQ(report.status, CheckStatus::Ok) << report.text();
    EXPECT_EQ(report.text().find("rolling"), std::string::npos) << report.text();
}

TEST_F(ResultsOptionalTest, ReadableByH5py) {
    if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0) GTEST_SKIP() << "no h5py";
    const std::string file = write("run.h5", 4);
    std::ofstream(path("shapes.py"))
        << "import h5py, sys\n"
           "f = h5py.File(sys.argv[1], 'r')\n"
           "assert f['frames/temperature'].shape == (4, 3)\n"
           "assert f['frames/temperature'][2, 1] == 293.15 + 2 + 0.125\n"
           "assert f['history/pair_aux'].shape == (4,)\n"
           "assert f['history/wall_aux'].shape == (2,)\n"
           "assert f['history/pair_rolling'].shape == (4, 3)\n"
           "assert f['history/wall_rolling'].shape == (2, 3)\n"
           "assert f['history/pair_rolling'][2, 0] == 1.5e-9\n"
           "first, count = f['frames/history_pair_first'][3], f['frames/history_pair_count'][3]\n"
           "assert (first, count) == (2, 2)\n";
    EXPECT_EQ(std::system(("/usr/bin/python3 " + path("shapes.py") + " " + file).c_str()), 0);
}

TEST_F(ResultsOptionalTest, WriterRefusesFramesThatDisagreeWithTheFile) {
    const Scene scene = tool_scene();
    auto refused = [&](const ResultsContents& contents, const Frame& f, const char* field) {
        ResultsWriter w(path("w.h5"), scene, contents);
        try {
            w.write_frame(f);
            ADD_FAILURE() << "accepted a frame without a valid '" << field << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
        EXPECT_EQ(w.frames_written(), 0u);
    };
    // Data the file has no dataset for is not dropped silently.
    refused(ResultsContents{}, thermal_frame(scene, 0), "temperature");
    refused(ResultsContents{true, false, false}, thermal_frame(scene, 1), "history.pair_aux");
    refused(ResultsContents{true, true, false}, thermal_frame(scene, 1), "history.wall_aux");
    refused(kWithoutRolling, thermal_frame(scene, 1), "history.pair_rolling");
    refused(ResultsContents{true, true, true, true, false}, thermal_frame(scene, 1), "history.wall_rolling");
    // A file with a dataset needs its data in every frame.
    refused(kAll, tool_frame(scene, 0), "temperature");
    Frame short_aux = thermal_frame(scene, 1);
    short_aux.history.pair_aux.pop_back();
    refused(kAll, short_aux, "history.pair_aux");
    Frame short_rolling = thermal_frame(scene, 1);
    short_rolling.history.wall_rolling.clear();
    refused(kAll, short_rolling, "history.wall_rolling");
    Frame long_temperature = thermal_frame(scene, 0);
    long_temperature.temperature.push_back(300);
    refused(kAll, long_temperature, "temperature");
    // A frame saved without history writes no aux values, whatever it holds.
    Frame no_history = thermal_frame(scene, 0);
    no_history.history.pair_aux = {1.0};
    ResultsWriter w(path("w.h5"), scene, kAll);
    w.write_frame(no_history);
    w.close();
    EXPECT_FALSE(ResultsReader(path("w.h5")).read_frame(0).history.valid);
}

TEST_F(ResultsOptionalTest, CheckReportsBadTemperatures) {
    const Scene scene = tool_scene();
    Frame f = thermal_frame(scene, 0);
    f.temperature[1] = std::numeric_limits<double>::quiet_NaN();
    Frame g = thermal_frame(scene, 1);
    g.temperature[2] = -1;
    {
        ResultsWriter w(path("hot.h5"), scene, kAll);
        w.write_frame(f);
        w.write_frame(g);
    }
    const auto report = kiesel::io::check_results(path("hot.h5"));
    EXPECT_EQ(report.status, CheckStatus::Damaged) << report.text();
    EXPECT_NE(report.text().find("frame 0 (t = 0 s): 1 temperature not finite or below 0 K (first: particle 1"),
              std::string::npos)
        << report.text();
    EXPECT_NE(report.text().find("particle 2, -1 K"), std::string::npos) << report.text();
}

TEST_F(ResultsOptionalTest, FileToolsCarryIt) {
    const Scene scene = tool_scene();
    const std::string run = write("run.h5", 6);
    const auto expect_carried = [&](const std::string& file, const std::vector<std::uint64_t>& frames) {
        SCOPED_TRACE(file);
        const ResultsReader r(file);
        EXPECT_EQ(r.contents(), kAll);
        ASSERT_EQ(r.frame_count(), frames.size());
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const Frame want = thermal_frame(scene, frames[i]), got = r.read_frame(i);
            EXPECT_TRUE(same_bits(got.temperature, want.temperature)) << i;
            EXPECT_TRUE(same_bits(got.history.pair_aux, want.history.pair_aux)) << i;
            EXPECT_TRUE(same_bits(got.history.wall_aux, want.history.wall_aux)) << i;
            EXPECT_TRUE(same_bits(got.history.pair_rolling, want.history.pair_rolling)) << i;
            EXPECT_TRUE(same_bits(got.history.wall_rolling, want.history.wall_rolling)) << i;
        }
    };
    const double dt = scene.time_step;
    kiesel::io::cut_results(run, path("cut.h5"), 300 * dt, 900 * dt);
    expect_carried(path("cut.h5"), {1, 2, 3});
    kiesel::io::thin_results(run, path("thin.h5"), 4);
    expect_carried(path("thin.h5"), {0, 4, 5});
    const std::string rest = write("rest.h5", 4, kAll, 5);  // frames 5..8: 5 repeats the end of run.h5
    kiesel::io::merge_results(run, rest, path("merged.h5"));
    expect_carried(path("merged.h5"), {0, 1, 2, 3, 4, 5, 6, 7, 8});
    // Without them in both parts, a merge would lose data: refused.
    const std::string plain = write("plain.h5", 4, ResultsContents{}, 5);
    try {
        kiesel::io::merge_results(run, plain, path("lossy.h5"));
        ADD_FAILURE() << "merged files with different optional data";
    } catch (const kiesel::InputError& e) {
        EXPECT_NE(e.why().find("temperatures only in the first file"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path("lossy.h5")));
    const std::string no_aux = write("no_aux.h5", 4, ResultsContents{true, false, false}, 5);
    EXPECT_THROW(kiesel::io::merge_results(run, no_aux, path("lossy.h5")), kiesel::InputError);
    // A continuation without the rolling springs (as a file from before they were saved).
    const std::string no_rolling = write("no_rolling.h5", 4, kWithoutRolling, 5);
    try {
        kiesel::io::merge_results(run, no_rolling, path("lossy.h5"));
        ADD_FAILURE() << "merged a file without rolling springs with one that has them";
    } catch (const kiesel::InputError& e) {
        EXPECT_NE(e.why().find("rolling springs are not in both files"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path("lossy.h5")));
}

// The results fuzzer's seed with every optional dataset (fuzz/corpus/results/optional_data.h5):
// scripts/make_results_seeds.sh names the file in KIESEL_WRITE_FUZZ_SEED; otherwise it goes to
// the test directory. Either way it must read back and pass the check.
TEST_F(ResultsOptionalTest, FuzzSeed) {
    const char* seed = std::getenv("KIESEL_WRITE_FUZZ_SEED");
    const std::string file = seed && *seed ? std::string(seed) : path("optional_data.h5");
    const Scene scene = tool_scene(
        3, "# optional_data: tool_scene(3) with temperature, pair_aux, wall_aux, pair_rolling, wall_rolling\n");
    {
        ResultsWriter w(file, scene, kAll);
        for (std::uint64_t k = 0; k < 3; ++k) w.write_frame(thermal_frame(scene, k));
    }
    const ResultsReader r(file);
    EXPECT_EQ(r.contents(), kAll);
    EXPECT_EQ(r.frame_count(), 3u);
    EXPECT_EQ(kiesel::io::check_results(file).status, CheckStatus::Ok);
}

}  // namespace
