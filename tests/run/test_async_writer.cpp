// The run library's writer thread (kiesel/run/async_writer.hpp) and disk-space estimate
// (kiesel/run/disk_check.hpp): frames arrive complete and in order, a failed write reaches the
// caller and leaves the frames before it readable, the destructor writes what is queued; the
// estimate bounds real files from above.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/results_test_files.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/run/async_writer.hpp"
#include "kiesel/run/disk_check.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::Frame;
using kiesel::io::ResultsReader;
using kiesel::io::ResultsWriter;
using kiesel::run::AsyncWriter;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;

class AsyncWriterTest : public kiesel::testing::TempDirTest {
protected:
    AsyncWriterTest() : TempDirTest("async") {}
};

TEST_F(AsyncWriterTest, AllFramesArriveInOrder) {
    const auto scene = tool_scene(50);
    ResultsWriter writer(path("r.h5"), scene);
    {
        AsyncWriter saver(writer);  // at most 2 pending
        for (std::uint64_t k = 0; k < 200; ++k) saver.write(tool_frame(scene, k));
        saver.finish();
    }
    EXPECT_EQ(writer.frames_written(), 200u);
    writer.close();
    const ResultsReader r(path("r.h5"));
    ASSERT_EQ(r.frame_count(), 200u);
    for (std::uint64_t k = 0; k < 200; ++k) {
        const Frame f = r.read_frame(k);
        const Frame want = tool_frame(scene, k);
        ASSERT_EQ(f.step, want.step) << "frame " << k;
        EXPECT_EQ(f.time, want.time);
        EXPECT_EQ(f.position, want.position) << "frame " << k;
        EXPECT_EQ(f.force, want.force) << "frame " << k;
    }
}

TEST_F(AsyncWriterTest, DestructorWritesWhatIsQueued) {
    const auto scene = tool_scene(3);
    ResultsWriter writer(path("r.h5"), scene);
    {
        AsyncWriter saver(writer, 8);
        for (std::uint64_t k = 0; k < 8; ++k) saver.write(tool_frame(scene, k));
    }  // as when an exception unwinds the time loop
    EXPECT_EQ(writer.frames_written(), 8u);
}

TEST_F(AsyncWriterTest, AFailedWriteReachesTheCallerAndKeepsTheFramesBefore) {
    const auto scene = tool_scene(3);
    ResultsWriter writer(path("r.h5"), scene);
    bool thrown = false;
    {
        AsyncWriter saver(writer);
        try {
            for (std::uint64_t k = 0; k < 20; ++k) {
                Frame f = tool_frame(scene, k);
                if (k == 5) f.position.pop_back();  // write_frame refuses it: std::invalid_argument
                saver.write(std::move(f));
            }
            saver.finish();
        } catch (const std::invalid_argument& e) {
            thrown = true;
            EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
        }
        EXPECT_NO_THROW(saver.finish());  // reported once
    }
    EXPECT_TRUE(thrown);
    EXPECT_EQ(writer.frames_written(), 5u);  // nothing after the failed frame
    writer.close();
    const ResultsReader r(path("r.h5"));
    EXPECT_EQ(r.frame_count(), 5u);
    EXPECT_EQ(r.read_frame(4).step, tool_frame(scene, 4).step);
}

// The estimate is an upper bound of files written by the writer (for scenes where its contact
// bound holds; these frames carry no contact history).
TEST_F(AsyncWriterTest, DiskEstimateBoundsRealFiles) {
    for (std::size_t n : {0u, 1u, 200u, 5000u}) {
        const auto scene = tool_scene(n);
        const std::size_t frames = 20;
        kiesel::testing::write_tool_file(dir_ / "e.h5", scene, frames);
        const auto actual = fs::file_size(dir_ / "e.h5");
        const auto estimate = kiesel::run::estimate_results_bytes(scene, frames);
        EXPECT_GE(estimate, actual) << n << " particles";
        // Per frame: 161 B per particle (temperature included), 152 B per wall, 72 B of scalars, 9 x 40 B of
        // contact history per particle (aux values included), 8 KiB of overhead.
        EXPECT_EQ(kiesel::run::estimate_results_bytes(scene, frames + 1) - estimate, n * (161 + 360) + 152 + 72 + 8192);
    }
    // A run with rolling_model: epsd saves a rolling spring (3 doubles) per contact too: 9 x 64 B.
    auto epsd = tool_scene(200);
    epsd.particle_wall = {{"hertz_mindlin", {{"rolling_model", 1}}}};
    EXPECT_EQ(kiesel::run::estimate_results_bytes(epsd, 21) - kiesel::run::estimate_results_bytes(epsd, 20),
              200 * (161 + 576) + 152 + 72 + 8192);
    // Saturates instead of wrapping.
    EXPECT_EQ(kiesel::run::estimate_results_bytes(tool_scene(10), std::numeric_limits<std::size_t>::max()),
              std::numeric_limits<std::uint64_t>::max());
}

TEST_F(AsyncWriterTest, FakeFreeBytesOverrideTheFileSystem) {
    ::setenv("KIESEL_FAKE_FREE_BYTES", "12345", 1);
    EXPECT_EQ(kiesel::run::free_bytes_for(path("x.h5")), 12345u);
    const std::string problem = kiesel::run::disk_space_problem(tool_scene(10), 100, path("x.h5"));
    EXPECT_NE(problem.find("not enough disk space"), std::string::npos) << problem;
    EXPECT_NE(problem.find("but 12.1 KiB (12345 B) are free"), std::string::npos) << problem;
    ::setenv("KIESEL_FAKE_FREE_BYTES", "1000000000000", 1);
    EXPECT_EQ(kiesel::run::disk_space_problem(tool_scene(10), 100, path("x.h5")), "");
    ::unsetenv("KIESEL_FAKE_FREE_BYTES");
    const auto real = kiesel::run::free_bytes_for(path("x.h5"));
    ASSERT_TRUE(real.has_value());
    EXPECT_GT(*real, 0u);
}

}  // namespace
