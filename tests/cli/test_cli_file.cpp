// `kiesel file cut|thin|merge|check` end to end: help texts, outputs, default names, exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "io/results_test_files.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::io::ResultsReader;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;
using kiesel::testing::write_frames;
using kiesel::testing::write_tool_file;

using Result = kiesel::testing::CliResult;
using kiesel::testing::contains;

class CliFileTest : public kiesel::testing::TempDirTest {
protected:
    CliFileTest() : TempDirTest("cli_file") {}

    // `kiesel ARGS` in the test's directory.
    Result kiesel(const std::string& args) const { return kiesel::testing::run_kiesel(args, dir_); }
};

TEST_F(CliFileTest, HelpOfEverySubcommandHasItsOptionsAndAnExample) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"--help", {"file"}},
        {"file --help", {"cut", "thin", "merge", "check", "Example"}},
        {"file cut --help", {"FILE", "--from", "--to", "--output", "_cut.h5", "Example"}},
        {"file thin --help", {"FILE", "--every", "--output", "_thin.h5", "Example"}},
        {"file merge --help", {"A", "B", "--output", "Example"}},
        {"file check --help", {"FILE", "Exit codes", "Example"}},
    };
    for (const auto& [args, words] : cases) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
        for (const std::string& w : words)
            EXPECT_TRUE(contains(r.out, w)) << "'kiesel " << args << "' lacks " << w << "\n" << r.out;
    }
}

TEST_F(CliFileTest, CutAndThinWriteNextToTheInputByDefault) {
    fs::create_directories(dir_ / "out");
    write_tool_file(path("out/run.h5"), tool_scene(), 10);
    const Result cut = kiesel("file cut out/run.h5 --from 0.003 --to 0.009");
    ASSERT_EQ(cut.code, 0) << cut.err;
    EXPECT_TRUE(contains(cut.out, "out/run_cut.h5: 5 of 10 frames")) << cut.out;
    EXPECT_EQ(ResultsReader(path("out/run_cut.h5")).frame_count(), 5u);  // frames 2..6

    const Result thin = kiesel("file thin out/run.h5 --every 4");
    ASSERT_EQ(thin.code, 0) << thin.err;
    EXPECT_EQ(ResultsReader(path("out/run_thin.h5")).frame_count(), 4u);  // 0, 4, 8 and the last, 9

    const Result named = kiesel("file cut out/run.h5 --to 0 -o first.h5");
    ASSERT_EQ(named.code, 0) << named.err;
    EXPECT_EQ(ResultsReader(path("first.h5")).frame_count(), 1u);
}

TEST_F(CliFileTest, MergeJoinsAndRefusesOtherScenes) {
    const auto scene = tool_scene();
    std::vector<kiesel::Frame> a, b;
    for (std::uint64_t k = 0; k <= 3; ++k) a.push_back(tool_frame(scene, k));
    for (std::uint64_t k = 3; k <= 6; ++k) b.push_back(tool_frame(scene, k));
    write_frames(path("a.h5"), scene, a);
    write_frames(path("b.h5"), scene, b);
    const Result r = kiesel("file merge a.h5 b.h5 -o ab.h5");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "ab.h5: 7 of 8 frames")) << r.out;
    EXPECT_EQ(ResultsReader(path("ab.h5")).frame_count(), 7u);

    write_tool_file(path("other.h5"), tool_scene(5), 2);
    const Result bad = kiesel("file merge a.h5 other.h5 -o x.h5");
    EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
    EXPECT_TRUE(contains(bad.err, "scenes differ")) << bad.err;
    EXPECT_TRUE(contains(bad.err, "3 particles against 5")) << bad.err;
    EXPECT_FALSE(fs::exists(path("x.h5")));
    EXPECT_EQ(kiesel("file merge a.h5 b.h5").code, 2);  // -o is required
}

TEST_F(CliFileTest, CheckExitCodesZeroOneTwo) {
    write_tool_file(path("good.h5"), tool_scene(), 3);
    const Result good = kiesel("file check good.h5");
    EXPECT_EQ(good.code, 0) << good.out << good.err;
    EXPECT_TRUE(contains(good.out, "Result: OK (3 complete frames)")) << good.out;

    auto scene = tool_scene();
    std::vector<kiesel::Frame> frames = {tool_frame(scene, 0), tool_frame(scene, 1)};
    frames[1].force[0].z = std::numeric_limits<double>::quiet_NaN();
    write_frames(path("bad.h5"), scene, frames);
    const Result bad = kiesel("file check bad.h5");
    EXPECT_EQ(bad.code, 1) << bad.out << bad.err;
    EXPECT_TRUE(contains(bad.out, "non-finite force")) << bad.out;
    EXPECT_TRUE(contains(bad.out, "Result: DAMAGED")) << bad.out;

    std::ofstream(path("notes.txt")) << "hello\n";
    const Result text = kiesel("file check notes.txt");
    EXPECT_EQ(text.code, 2) << text.out;
    EXPECT_TRUE(contains(text.out, "not an HDF5 file")) << text.out;
    EXPECT_EQ(kiesel("file check missing.h5").code, 2);
}

TEST_F(CliFileTest, BadArgumentsExitTwo) {
    write_tool_file(path("run.h5"), tool_scene(), 3);
    for (const std::string args :
         {"file", "file cut", "file thin run.h5", "file thin run.h5 --every 0", "file cut run.h5 --from 1 --to 0",
          "file cut run.h5 --from 5", "file cut run.h5 -o run.h5", "file cut missing.h5", "file frobnicate x"}) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 2) << "kiesel " << args << "\n" << r.out << r.err;
        EXPECT_FALSE(r.err.empty()) << "kiesel " << args;
    }
    EXPECT_EQ(ResultsReader(path("run.h5")).frame_count(), 3u);
}

// D12: "--every -3" and "--every 18446744073709551617" were taken (they wrap to a huge K and to
// 1) and wrote a file; "--from nan" reached the tool. Each is now a usage error naming the option,
// the value and the range, and writes nothing.
TEST_F(CliFileTest, NumericOptionsAreCheckedAsTyped) {
    write_tool_file(path("run.h5"), tool_scene(), 3);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"file thin run.h5 --every -3",
         "error: --every: got '-3'; expected a whole number from 1 to 1000000000 (see 'kiesel file thin --help')"},
        {"file thin run.h5 --every 18446744073709551617", "error: --every: got '18446744073709551617'"},
        {"file thin run.h5 --every 1000000001", "error: --every: got '1000000001'"},
        {"file thin run.h5 --every 0", "error: --every: got '0'"},
        {"file thin run.h5 --every 2.5", "error: --every: got '2.5'"},
        {"file thin run.h5 --every 1e3", "error: --every: got '1e3'"},
        {"file thin run.h5", "error: --every is required (see 'kiesel file thin --help')"},
        {"file cut run.h5 --from nan", "error: --from: got 'nan'; expected a time in s, a finite number >= 0"},
        {"file cut run.h5 --to inf", "error: --to: got 'inf'"},
        {"file cut run.h5 --to -1", "error: --to: got '-1'"},
        {"file cut run.h5 --from 1x", "error: --from: got '1x'"},
    };
    for (const auto& [args, message] : cases) {
        const Result r = kiesel(args);
        EXPECT_EQ(r.code, 2) << "kiesel " << args << "\n" << r.out << r.err;
        EXPECT_EQ(r.err.rfind(message, 0), 0u) << "kiesel " << args << "\nexpected: " << message << "\ngot: " << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    }
    EXPECT_FALSE(fs::exists(path("run_thin.h5")));
    EXPECT_FALSE(fs::exists(path("run_cut.h5")));
    // The largest K keeps the first and the last frame.
    const Result big = kiesel("file thin run.h5 --every 1000000000");
    ASSERT_EQ(big.code, 0) << big.err;
    EXPECT_EQ(ResultsReader(path("run_thin.h5")).frame_count(), 2u);
}

}  // namespace
