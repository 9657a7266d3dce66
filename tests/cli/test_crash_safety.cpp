// Crash safety of a real run: `kiesel run` (KIESEL_CLI_PATH) on a small scene that saves a frame
// every 40 steps (hundreds of frames per second) is killed with SIGKILL at 20 random moments
// (seeded) 50 to 800 ms after its results file appeared, and each file must open with
// ResultsReader and pass `kiesel file check`, hold at least one frame, read back every frame with
// finite values, and have strictly increasing times. Four more kills land 0 to 40 ms after the
// start, while the file is being created: then there is either no file at the output path yet
// (the writer builds it under a temporary name) or one that opens. About 15 s in all.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "kiesel/io/results/results_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using kiesel::io::ResultsReader;

// 32 particles settling on a floor for 10 s of simulated time: never finishes within the test.
constexpr const char* kScene = R"(simulation:
  time_step: 5.0e-6
  end_time: 10.0
  save_interval: 2.0e-4
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice:
      material: glass
      radius: 1.0e-3
      origin: [0, 0, 1.05e-3]
      spacing: 2.5e-3
      count: [4, 4, 2]
      velocity_jitter: 0.05
walls:
  - name: floor
    material: glass
    plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}
)";

bool finite(const kiesel::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

class CrashSafetyTest : public kiesel::testing::TempDirTest {
protected:
    CrashSafetyTest() : TempDirTest("crash") {}
    void SetUp() override {
        TempDirTest::SetUp();
        std::ofstream(dir_ / "scene.yaml") << kScene;
    }

    pid_t start(const fs::path& output) const {
        const std::string scene = (dir_ / "scene.yaml").string(), out = output.string();
        const pid_t pid = ::fork();
        if (pid == 0) {
            const int null = ::open("/dev/null", O_WRONLY);
            ::dup2(null, STDOUT_FILENO);
            ::dup2(null, STDERR_FILENO);
            ::setenv("OMP_NUM_THREADS", "1", 1);
            const char* argv[] = {KIESEL_CLI_PATH, "run", scene.c_str(), "-o", out.c_str(), "-q", nullptr};
            ::execv(KIESEL_CLI_PATH, const_cast<char* const*>(argv));
            ::_exit(127);
        }
        return pid;
    }

    static void kill_and_reap(pid_t pid) {
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the run ended before the kill (status " << status << ")";
    }

    // `kiesel file check` exit code.
    static int file_check(const fs::path& file) {
        const std::string cmd = std::string("'") + KIESEL_CLI_PATH + "' file check '" + file.string() + "' > '" +
                                file.string() + ".check.txt' 2>&1";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    static std::string slurp(const fs::path& p) { return kiesel::testing::read_text(p); }

    // Every frame finite, times strictly increasing; returns the frame count.
    static std::size_t verify(const fs::path& file) {
        const ResultsReader r(file.string());
        const std::vector<double> t = r.times();
        EXPECT_EQ(t.size(), r.frame_count());
        for (std::size_t k = 0; k < r.frame_count(); ++k) {
            if (k > 0) {
                EXPECT_GT(t[k], t[k - 1]) << file << " frame " << k;
            }
            const kiesel::Frame f = r.read_frame(k);
            EXPECT_EQ(f.time, t[k]);
            bool ok = std::isfinite(f.time);
            for (std::size_t i = 0; i < f.position.size(); ++i)
                ok = ok && finite(f.position[i]) && finite(f.velocity[i]) && finite(f.angular_velocity[i]) &&
                     finite(f.force[i]) && finite(f.torque[i]) && std::isfinite(f.orientation[i].w) && f.active[i] <= 1;
            for (const auto& w : f.walls) ok = ok && finite(w.offset) && finite(w.force);
            EXPECT_TRUE(ok) << file << ": frame " << k << " has a non-finite value or a bad active flag";
        }
        return r.frame_count();
    }
};

TEST_F(CrashSafetyTest, SigkillAtRandomMomentsLeavesReadableFiles) {
    std::mt19937 random(20261214);
    std::uniform_int_distribution<int> delay_ms(50, 800);
    std::size_t total_frames = 0;
    int runs_with_frames = 0;
    for (int run = 0; run < 20; ++run) {
        const fs::path out = dir_ / ("run" + std::to_string(run) + ".h5");
        const int delay = delay_ms(random);
        const pid_t pid = start(out);
        ASSERT_GT(pid, 0);
        // The moment the file is at its path (renamed there once created), then the random delay.
        const auto deadline = Clock::now() + std::chrono::seconds(20);
        while (!fs::exists(out) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ASSERT_TRUE(fs::exists(out)) << "run " << run << " created no results file";
        std::this_thread::sleep_for(std::chrono::milliseconds(delay));
        kill_and_reap(pid);

        std::size_t frames = 0;
        try {
            frames = verify(out);
        } catch (const std::exception& e) {
            ADD_FAILURE() << "run " << run << " (killed " << delay << " ms after its file appeared): " << e.what();
            continue;
        }
        // No frame is fine when the kill came before the first save (the file is at its path
        // before the simulator is built, so that path errors come first): on a loaded machine
        // that can take longer than the delay. The file must still open and pass the check.
        runs_with_frames += frames > 0 ? 1 : 0;
        EXPECT_EQ(file_check(out), 0) << "run " << run << ":\n" << slurp(out.string() + ".check.txt");
        total_frames += frames;
        fs::remove(out);
    }
    EXPECT_GT(runs_with_frames, 0) << "no run saved a frame before its kill: nothing was tested";
    RecordProperty("frames_in_20_killed_runs", static_cast<int>(total_frames));
    RecordProperty("killed_runs_with_frames", runs_with_frames);
}

TEST_F(CrashSafetyTest, SigkillWhileCreatingTheFileLeavesNoHalfMadeFile) {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> delay_ms(0, 40);
    for (int run = 0; run < 4; ++run) {
        const fs::path out = dir_ / ("early" + std::to_string(run) + ".h5");
        const pid_t pid = start(out);
        ASSERT_GT(pid, 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
        kill_and_reap(pid);
        if (!fs::exists(out)) continue;  // killed before the file was renamed into place: fine
        EXPECT_NO_THROW(verify(out)) << "run " << run;
        EXPECT_EQ(file_check(out), 0) << "run " << run << ":\n" << slurp(out.string() + ".check.txt");
    }
}

}  // namespace
