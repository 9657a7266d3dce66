// Where results go and what happens there (RELIABILITY-2 D1, D2, D3, D5, D13; issue 13 item 14):
// an output that exists and is not a regular file is refused, a symbolic link is written through;
// --summary-json may not be an input or the output; a write that fails under a file-size limit
// leaves a file that reads up to its last complete frame, one line of error, exit 1 and no crash;
// a second writer of the same output is refused while the first holds its lock; HDF5's noise at
// exit is gone; missing directories of the output are created. Runs the built `kiesel`
// (KIESEL_CLI_PATH) and, for the library's failure path, a ResultsWriter in a child process.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/output_lock.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/run/results_contents.hpp"
#include "kiesel/sim/simulator.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::testing::contains;
using kiesel::testing::read_text;
using kiesel::testing::shell_quoted;
using Result = kiesel::testing::CliResult;

// 144 particles settling on a floor, 21 frames (0 .. 0.02 s every 1 ms, 4000 steps): about
// 430 KB of results, 20 KB per frame.
constexpr const char* kScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 0.02
  save_interval: 1.0e-3
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [6, 6, 4]
      velocity_jitter: 0.05
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
)";

// 4 particles, 2 frames: the quickest run that writes a results file.
constexpr const char* kTinyScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 1.0e-4
  save_interval: 1.0e-4
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [2, 2, 1]
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
)";

class CliOutputTest : public kiesel::testing::TempDirTest {
protected:
    CliOutputTest() : TempDirTest("cli_output") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "small.yaml") << kScene;
        std::ofstream(dir_ / "tiny.yaml") << kTinyScene;
    }
    Result kiesel(const std::string& args, const std::string& env = "") const {
        return kiesel::testing::run_kiesel(args, dir_, env);
    }
    // `kiesel ARGS` under a file-size limit of `blocks` 512-byte blocks (`ulimit -f`), so that a
    // write past the limit fails with EFBIG. With `trap_xfsz` the shell ignores SIGXFSZ first (as
    // batch systems and some shells do); else kiesel gets the default action (a kill) and must
    // ignore it itself.
    Result kiesel_limited(int blocks, const std::string& args, bool trap_xfsz = true) const {
        const std::string inner = std::string(trap_xfsz ? "trap '' XFSZ; " : "") + "ulimit -f " +
                                  std::to_string(blocks) + "; exec " + shell_quoted(KIESEL_CLI_PATH) + " " + args;
        return kiesel::testing::run_in_shell("OMP_NUM_THREADS=1 sh -c " + shell_quoted(inner), dir_);
    }
    std::size_t frames_in(const std::string& name) const { return kiesel::io::ResultsReader(path(name)).frame_count(); }
};

// HDF5's exit message after damaged files and failed writes (fuzz/hdf5_issues/README.md).
bool has_hdf5_noise(const std::string& err) {
    return contains(err, "infinite loop closing library") || contains(err, "FL,FL");
}

// --- D1: what is at the output path ------------------------------------------------------------

TEST_F(CliOutputTest, FifoAsOutputIsRefusedAndStaysAFifo) {
    ASSERT_EQ(::mkfifo(path("fifo.h5").c_str(), 0644), 0);
    const Result r = kiesel("run tiny.yaml -o fifo.h5 -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "fifo.h5")) << r.err;
    EXPECT_TRUE(contains(r.err, "FIFO")) << r.err;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir_ / "fifo.h5")));
    // The file tools write through the same writer.
    ASSERT_EQ(kiesel("run tiny.yaml -o a.h5 -q").code, 0);
    const Result thin = kiesel("file thin a.h5 --every 1 -o fifo.h5");
    EXPECT_EQ(thin.code, 2) << thin.err;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir_ / "fifo.h5")));
}

TEST_F(CliOutputTest, DirectoryAsOutputIsRefused) {
    fs::create_directory(dir_ / "d.h5");
    const Result r = kiesel("run tiny.yaml -o d.h5 -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "the output exists and is a directory, not a regular file")) << r.err;
    EXPECT_TRUE(fs::is_directory(dir_ / "d.h5"));
}

// A character device like /dev/null (1, 3) made in the test directory: only root may make one
// (the common case in containers and CI, where `-o /dev/null` replaced the real /dev/null).
TEST_F(CliOutputTest, CharacterDeviceAsOutputIsRefusedAndStaysADevice) {
    if (::mknod(path("fakenull").c_str(), S_IFCHR | 0644, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot make a device node here (not root): " << std::strerror(errno);
    const Result r = kiesel("run tiny.yaml -o fakenull -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "a character device")) << r.err;
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status(dir_ / "fakenull")));
}

TEST_F(CliOutputTest, SymlinkIsWrittenThroughAndStays) {
    fs::create_directory(dir_ / "store");
    fs::create_symlink("store/real.h5", dir_ / "link.h5");  // relative: to the link's directory
    const Result r = kiesel("run tiny.yaml -o link.h5 -q");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "link.h5")));
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir_ / "store/real.h5")));
    EXPECT_EQ(frames_in("link.h5"), 2u);
    // No staging or lock file is left next to the link or its target.
    for (const auto& e : fs::directory_iterator(dir_ / "store")) EXPECT_EQ(e.path().filename(), "real.h5");
    // A link to a FIFO is refused like the FIFO.
    ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0644), 0);
    fs::create_symlink("pipe", dir_ / "to_pipe.h5");
    const Result fifo = kiesel("run tiny.yaml -o to_pipe.h5 -q");
    EXPECT_EQ(fifo.code, 2) << fifo.err;
    EXPECT_TRUE(contains(fifo.err, "FIFO")) << fifo.err;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir_ / "pipe")));
}

// --- Item 14: missing directories of the output ---------------------------------------------

TEST_F(CliOutputTest, MissingOutputDirectoriesAreCreated) {
    const Result r = kiesel("run tiny.yaml -o out/deeper/x.h5 -q");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(frames_in("out/deeper/x.h5"), 2u);
    const Result thin = kiesel("file thin out/deeper/x.h5 --every 1 -o other/t.h5");
    ASSERT_EQ(thin.code, 0) << thin.err;
    EXPECT_EQ(frames_in("other/t.h5"), 2u);
}

// --- D2: --summary-json against the inputs and the output -----------------------------------

TEST_F(CliOutputTest, SummaryJsonOverTheSceneIsRefusedBeforeTruncating) {
    const Result r = kiesel("run tiny.yaml -o a.h5 -q --summary-json tiny.yaml");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "the scene file")) << r.err;
    EXPECT_EQ(read_text(dir_ / "tiny.yaml"), kTinyScene);
    EXPECT_FALSE(fs::exists(dir_ / "a.h5"));
}

TEST_F(CliOutputTest, SummaryJsonOverTheResumeInputIsRefused) {
    ASSERT_EQ(kiesel("run tiny.yaml -o a.h5 -q").code, 0);
    const std::string before = read_text(dir_ / "a.h5");
    const Result r = kiesel("run --resume a.h5 -o b.h5 --until 2e-4 -q --summary-json ./a.h5");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "the --resume input")) << r.err;
    EXPECT_EQ(read_text(dir_ / "a.h5"), before);
}

// The output does not exist yet: the same path, spelled alike or not, is refused too.
TEST_F(CliOutputTest, SummaryJsonOverTheOutputIsRefused) {
    fs::create_directory(dir_ / "sub");
    for (const char* json : {"d.h5", "./d.h5", "sub/../d.h5"}) {
        const Result r = kiesel(std::string("run tiny.yaml -o d.h5 -q --summary-json ") + json);
        EXPECT_EQ(r.code, 2) << json << ": " << r.err;
        EXPECT_TRUE(contains(r.err, "the results file")) << r.err;
        EXPECT_FALSE(fs::exists(dir_ / "d.h5")) << json;
    }
    const Result ok = kiesel("run tiny.yaml -o d.h5 -q --summary-json s.json");
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_TRUE(contains(read_text(dir_ / "s.json"), "\"completed\": true"));
}

// --- D3: a file-size limit ---------------------------------------------------------------------

// 200 blocks (100 KiB) are far below the results' upper bound (about 1.2 MB): refused before any
// step, nothing written.
TEST_F(CliOutputTest, FileSizeLimitBelowTheEstimateIsRefusedBeforeTheRun) {
    const Result r = kiesel_limited(200, "run small.yaml -o s.h5 -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "s.h5: file-size limit too low")) << r.err;
    EXPECT_TRUE(contains(r.err, "100.0 KiB (102400 B)")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "s.h5"));
}

// `file thin` has no estimate: its write fails at the limit. One line naming the output (not the
// staging name, nor HDF5's fields), exit 1, no crash, no HDF5 noise; the half-made output goes.
TEST_F(CliOutputTest, WriteFailingUnderAFileSizeLimitIsOneLineAndExitOne) {
    ASSERT_EQ(kiesel("run small.yaml -o full.h5 -q").code, 0);
    const Result r = kiesel_limited(200, "file thin full.h5 --every 1 -o t.h5");
    EXPECT_EQ(r.code, 1) << r.err;  // was 139 (SIGSEGV in HDF5's exit handler)
    EXPECT_TRUE(contains(r.err, "error: t.h5: write failed: File too large (errno 27)\n")) << r.err;
    EXPECT_FALSE(contains(r.err, ".partial-")) << r.err;
    EXPECT_FALSE(has_hdf5_noise(r.err)) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "t.h5"));
}

// Where the shell leaves SIGXFSZ at its default action (a kill with a core dump, exit 153 from the
// shell), kiesel ignores it itself: the write fails with EFBIG and is reported as above.
TEST_F(CliOutputTest, FileSizeSignalDoesNotKill) {
    ASSERT_EQ(kiesel("run small.yaml -o full.h5 -q").code, 0);
    const Result r = kiesel_limited(200, "file thin full.h5 --every 1 -o t.h5", false);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "error: t.h5: write failed: File too large (errno 27)\n")) << r.err;
}

// The library's path: a ResultsWriter in a child process under a 200 KiB limit writes frames
// until one fails, then closes and exits normally (HDF5's exit handler runs: it crashed before).
// The file must read up to the last complete frame, and `kiesel file check` call it OK.
TEST_F(CliOutputTest, ResultsWriterStoppedByAFileSizeLimitKeepsItsFrames) {
    const kiesel::Scene scene = kiesel::io::read_scene(path("small.yaml"));
    std::vector<kiesel::Frame> frames;
    {
        kiesel::sim::Simulator sim(scene, kiesel::sim::SimulatorOptions{1});
        for (int k = 0; k < 40; ++k) {
            frames.push_back(sim.frame());
            for (int s = 0; s < 50; ++s) sim.step();
        }
    }
    const std::string out = path("s.h5"), report = path("report.txt");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{200 * 1024, 200 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        int code = 3;  // every frame fit: the limit did not bite
        std::string message;
        std::size_t written = 0;
        {
            kiesel::io::ResultsWriter writer(out, scene, kiesel::run::results_contents_for(scene));
            try {
                for (const kiesel::Frame& f : frames) writer.write_frame(f);
            } catch (const std::runtime_error& e) {
                message = e.what();
                code = 10;
            }
            written = writer.frames_written();
            try {
                writer.close();
            } catch (const std::exception& e) {
                message += std::string("\nclose: ") + e.what();
                code = 4;
            }
        }
        std::ofstream(report) << written << "\n" << message << "\n";
        std::exit(code);  // runs HDF5's exit handler
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    std::ifstream in(report);
    std::size_t written = 0;
    std::string blank, message;
    in >> written;
    std::getline(in, blank);
    std::getline(in, message);
    EXPECT_EQ(WEXITSTATUS(status), 10) << message;
    EXPECT_EQ(message, out + ": write failed: File too large (errno 27)");
    // 204800 B hold the static part and about 10 frames of ~17 KB (deflated); not all 40.
    EXPECT_GE(written, 5u) << fs::file_size(out);
    EXPECT_LT(written, frames.size());
    EXPECT_EQ(kiesel::io::ResultsReader(out).frame_count(), written);
    const Result check = kiesel("file check s.h5");
    EXPECT_TRUE(contains(check.out, "Result: OK (" + std::to_string(written) + " complete frame")) << check.out;
}

// A full disk: a 256 KiB tmpfs, which only root may mount (skipped elsewhere). The free-space
// check is told there is room (KIESEL_FAKE_FREE_BYTES) so that the write itself fails: the error
// is one line with the operating system's reason (was HDF5's multi-field text naming the staging
// file), exit 1, and the file keeps its frames.
TEST_F(CliOutputTest, FullDiskIsOneLineAndKeepsTheFrames) {
    const fs::path tiny = dir_ / "tiny";
    fs::create_directory(tiny);
    if (::mount("tmpfs", tiny.c_str(), "tmpfs", 0, "size=256k") != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (not root): " << std::strerror(errno);
    const Result r = kiesel("run small.yaml -o tiny/r.h5 -q", "KIESEL_FAKE_FREE_BYTES=100000000");
    const bool file_there = fs::exists(tiny / "r.h5");
    const std::size_t frames = file_there ? frames_in("tiny/r.h5") : 0;
    ::umount2(tiny.c_str(), MNT_DETACH);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "error: tiny/r.h5: write failed: No space left on device (errno 28)\n")) << r.err;
    EXPECT_FALSE(contains(r.err, ".partial-")) << r.err;
    EXPECT_FALSE(has_hdf5_noise(r.err)) << r.err;
    ASSERT_TRUE(file_there);
    EXPECT_GE(frames, 5u);  // 256 KiB hold about 13 of the 21 frames
    EXPECT_LT(frames, 21u);
}

// --- D5: one writer per output ------------------------------------------------------------------

// The test holds the output's lock as a running kiesel does, with a pid in it.
TEST_F(CliOutputTest, SecondWriterOfTheSameOutputIsRefused) {
    const std::string lock = kiesel::io::OutputLock::lock_path(path("same.h5"));
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    ASSERT_EQ(::write(fd, "4242\n", 5), 5);
    const Result r = kiesel("run tiny.yaml -o same.h5 -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "same.h5: this output is being written by another kiesel run (pid 4242)")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "same.h5"));
    ASSERT_EQ(kiesel("run tiny.yaml -o a.h5 -q").code, 0);
    const Result thin = kiesel("file thin a.h5 --every 1 -o same.h5");
    EXPECT_EQ(thin.code, 2) << thin.err;
    EXPECT_TRUE(contains(thin.err, "being written by another kiesel run (pid 4242)")) << thin.err;
    // The holder dies (its lock goes with it) and leaves its lock file: the next run takes it over.
    ::close(fd);
    ASSERT_TRUE(fs::exists(lock));
    const Result after = kiesel("run tiny.yaml -o same.h5 -q");
    EXPECT_EQ(after.code, 0) << after.err;
    EXPECT_EQ(frames_in("same.h5"), 2u);
    EXPECT_FALSE(fs::exists(lock));  // removed by the writer that held it
}

// Two real runs: the first (10 s of simulated time, never done within the test) holds the lock
// while it runs; the second, with the same output, is refused naming the first's pid, and the
// first one's file is untouched (before, the second's rename unlinked it and both exited 0).
TEST_F(CliOutputTest, SecondRunWhileTheFirstRunsIsRefused) {
    std::string scene = kTinyScene;
    scene.replace(scene.find("end_time: 1.0e-4"), 16, "end_time: 10.0");
    std::ofstream(dir_ / "long.yaml") << scene;
    const std::string long_scene = path("long.yaml"), out = path("same.h5");
    const pid_t first = ::fork();
    ASSERT_GE(first, 0);
    if (first == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
        ::setenv("OMP_NUM_THREADS", "1", 1);
        const char* argv[] = {KIESEL_CLI_PATH, "run", long_scene.c_str(), "-o", out.c_str(), "-q", nullptr};
        ::execv(KIESEL_CLI_PATH, const_cast<char* const*>(argv));
        ::_exit(127);
    }
    // The file appears (renamed into place) once the first run's writer holds the lock.
    for (int i = 0; i < 500 && !fs::exists(out); ++i) ::usleep(10000);
    ASSERT_TRUE(fs::exists(out));
    const Result second = kiesel("run tiny.yaml -o same.h5 -q");
    // A frame is written only in the time loop, after the stop handlers are installed.
    for (int i = 0; i < 500; ++i) {
        try {
            if (kiesel::io::ResultsReader(out).frame_count() > 0) break;
        } catch (const std::exception&) {
        }
        ::usleep(10000);
    }
    ::kill(first, SIGINT);  // a graceful stop: saves and closes
    int status = 0;
    ::waitpid(first, &status, 0);
    EXPECT_EQ(second.code, 2) << second.err;
    EXPECT_TRUE(contains(
        second.err, "same.h5: this output is being written by another kiesel run (pid " + std::to_string(first) + ")"))
        << second.err;
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    kiesel::io::ResultsReader reader(out);
    EXPECT_GE(reader.frame_count(), 1u);
    EXPECT_EQ(reader.particle_count(), 4u);
}

// In-process: a second ResultsWriter of the same file, while the first lives, names this pid.
TEST_F(CliOutputTest, SecondResultsWriterInOneProcessIsRefused) {
    const kiesel::Scene scene = kiesel::io::read_scene(path("tiny.yaml"));
    kiesel::io::ResultsWriter first(path("same.h5"), scene);
    try {
        kiesel::io::ResultsWriter second(path("same.h5"), scene);
        FAIL() << "the second writer was not refused";
    } catch (const kiesel::InputError& e) {
        EXPECT_TRUE(contains(e.what(), "(pid " + std::to_string(::getpid()) + ")")) << e.what();
    }
    first.close();
}

// --- D13 ------------------------------------------------------------------------------------------

TEST_F(CliOutputTest, NoHdf5NoiseAtExitAfterADamagedFile) {
    const Result r =
        kiesel(std::string("info ") + shell_quoted(KIESEL_SOURCE_DIR "/fuzz/hdf5_issues/checksum_leak.h5"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "error: ")) << r.err;
    EXPECT_FALSE(has_hdf5_noise(r.err)) << r.err;
}

TEST(WriteFailedMessage, OneLineWithTheReasonAndErrno) {
    EXPECT_EQ(kiesel::io::write_failed_message("out.h5", ENOSPC),
              "out.h5: write failed: No space left on device (errno 28)");
    EXPECT_EQ(kiesel::io::write_failed_message("a/b.h5", EFBIG), "a/b.h5: write failed: File too large (errno 27)");
}

}  // namespace
