// The run library driven from code, as a GUI or a Python module will: frames as they are saved,
// a stop from another thread, pause and resume, the progress cadence, setup errors and the last
// good state after a blow-up.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/run/results_contents.hpp"
#include "kiesel/run/run.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using kiesel::Frame;
using kiesel::io::ResultsReader;
namespace run = kiesel::run;

// 4 particles dropped onto a plane, 1000 steps, a frame every 300 steps and at the end.
constexpr const char* kFallingScene = R"(simulation: {time_step: 5.0e-6, end_time: 5.0e-3, save_interval: 1.5e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 1],
              velocity: [0, 0, -0.5]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";

// 64 particles settling in a box with friction (contacts with springs): 4000 steps, a frame every 200.
constexpr const char* kBoxScene = R"(simulation: {time_step: 5.0e-6, end_time: 0.02, save_interval: 1.0e-3}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
interactions:
  default: {restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.02}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [1.2e-3, 1.2e-3, 1.2e-3], spacing: 2.1e-3, count: [4, 4, 4],
              jitter: 0.05e-3, velocity_jitter: 0.05, seed: 3}
walls:
  - material: glass
    box: {min: [0, 0, 0], max: [9.6e-3, 9.6e-3, 0.03], open_top: true}
)";

// The falling scene for 10 s of simulated time (2 million steps): only ever ended by a stop.
constexpr const char* kLongScene = R"(simulation: {time_step: 5.0e-6, end_time: 10.0, save_interval: 2.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [4, 4, 2]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";

class RunLibraryTest : public kiesel::testing::TempDirTest {
protected:
    RunLibraryTest() : TempDirTest("run") {}

    std::string write_scene(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return path(name);
    }

    run::RunOptions options(const std::string& output) const {
        run::RunOptions o;
        o.output = path(output);
        o.threads = 1;
        return o;
    }
};

void expect_same_frames(const std::string& a_path, const std::string& b_path) {
    const ResultsReader a(a_path), b(b_path);
    ASSERT_EQ(a.frame_count(), b.frame_count());
    for (std::size_t k = 0; k < a.frame_count(); ++k) {
        const Frame fa = a.read_frame(k), fb = b.read_frame(k);
        EXPECT_EQ(fa.step, fb.step) << "frame " << k;
        EXPECT_EQ(fa.position, fb.position) << "frame " << k;
        EXPECT_EQ(fa.velocity, fb.velocity) << "frame " << k;
        EXPECT_EQ(fa.angular_velocity, fb.angular_velocity) << "frame " << k;
        EXPECT_EQ(fa.force, fb.force) << "frame " << k;
        EXPECT_EQ(fa.history.pair_ids, fb.history.pair_ids) << "frame " << k;
    }
}

TEST_F(RunLibraryTest, ARunFromCodeHandsOverEverySavedFrame) {
    run::Run job(run::setup_run(write_scene("fall.yaml", kFallingScene), options("fall.h5")));
    EXPECT_EQ(job.plan().last_step, 1000u);
    EXPECT_EQ(job.plan().save_every, 300u);
    std::vector<Frame> frames;
    const std::thread::id caller = std::this_thread::get_id();
    run::RunCallbacks callbacks;
    callbacks.on_frame = [&](const Frame& f) {
        EXPECT_EQ(std::this_thread::get_id(), caller) << "callbacks come from the run's thread";
        frames.push_back(f);
    };
    run::RunControl control;
    const run::RunSummary summary = job.execute(control, callbacks);
    EXPECT_TRUE(summary.completed);
    EXPECT_EQ(summary.steps, 1000u);
    EXPECT_EQ(summary.frames, 5u);
    EXPECT_EQ(summary.particles, 4u);
    EXPECT_EQ(summary.output, path("fall.h5"));
    ASSERT_EQ(frames.size(), 5u);
    const std::vector<std::uint64_t> steps = {0, 300, 600, 900, 1000};
    const ResultsReader results(path("fall.h5"));
    ASSERT_EQ(results.frame_count(), 5u);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        EXPECT_EQ(frames[k].step, steps[k]);
        const Frame saved = results.read_frame(k);  // the frame handed over is the one in the file
        EXPECT_EQ(saved.step, frames[k].step);
        EXPECT_EQ(saved.position, frames[k].position) << "frame " << k;
        EXPECT_EQ(saved.velocity, frames[k].velocity) << "frame " << k;
    }
    EXPECT_THROW(job.execute(control, callbacks), std::logic_error);
}

TEST_F(RunLibraryTest, AStopFromAnotherThreadEndsOnASavedCompletedStep) {
    run::Run job(run::setup_run(write_scene("long.yaml", kLongScene), options("long.h5")));
    run::RunControl control;
    std::atomic<int> frames_seen{0};
    std::uint64_t last_handed_over = 0;
    run::RunCallbacks callbacks;
    callbacks.on_frame = [&](const Frame& f) {
        last_handed_over = f.step;
        ++frames_seen;
    };
    std::thread stopper([&] {
        const auto deadline = std::chrono::steady_clock::now() + 60s;
        while (frames_seen < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
        control.request_stop();
    });
    const run::RunSummary summary = job.execute(control, callbacks);
    stopper.join();
    EXPECT_FALSE(summary.completed);
    EXPECT_GT(summary.steps, 0u);
    EXPECT_LT(summary.steps, job.plan().last_step);
    EXPECT_EQ(last_handed_over, summary.steps) << "the state at the stop is the last frame handed over";
    const ResultsReader results(path("long.h5"));
    EXPECT_EQ(results.frame_count(), summary.frames);
    const Frame last = results.read_frame(results.frame_count() - 1);
    EXPECT_EQ(last.step, summary.steps) << "the file ends on the state of the last completed step";
    EXPECT_TRUE(last.history.valid);
}

TEST_F(RunLibraryTest, PauseAndResumeGiveTheSameBitsAsAnUninterruptedRun) {
    const std::string scene = write_scene("box.yaml", kBoxScene);
    {
        run::Run whole(run::setup_run(scene, options("whole.h5")));
        run::RunControl control;
        ASSERT_TRUE(whole.execute(control).completed);
    }
    run::Run paused(run::setup_run(scene, options("paused.h5")));
    run::RunControl control;
    std::atomic<int> frames_seen{0};
    std::atomic<int> pauses{0};
    run::RunCallbacks callbacks;
    callbacks.on_frame = [&](const Frame&) { ++frames_seen; };
    callbacks.on_pause = [&](const run::Progress& p) {
        EXPECT_LT(p.step, p.last_step);
        ++pauses;
    };
    std::thread steering([&] {
        int n = 0;
        for (const int at : {3, 8, 12}) {
            while (frames_seen < at) std::this_thread::sleep_for(100us);
            control.pause();
            ++n;
            while (pauses < n) std::this_thread::sleep_for(100us);  // the run waits between two steps
            std::this_thread::sleep_for(30ms);
            control.resume();
        }
    });
    const run::RunSummary summary = paused.execute(control, callbacks);
    steering.join();
    EXPECT_TRUE(summary.completed);
    EXPECT_EQ(pauses.load(), 3);
    expect_same_frames(path("whole.h5"), path("paused.h5"));
    EXPECT_GT(ResultsReader(path("whole.h5")).read_frame(20).history.pair_count(), 10u)
        << "the test needs contacts with springs";
}

TEST_F(RunLibraryTest, AStopWhilePausedEndsTheRun) {
    run::Run job(run::setup_run(write_scene("long.yaml", kLongScene), options("long.h5")));
    run::RunControl control;
    control.pause();  // paused before the first step
    std::atomic<bool> paused{false};
    run::RunCallbacks callbacks;
    callbacks.on_pause = [&](const run::Progress& p) {
        EXPECT_EQ(p.step, 0u);
        paused = true;
    };
    std::thread stopper([&] {
        while (!paused) std::this_thread::sleep_for(100us);
        control.request_stop();  // as a signal handler would: no wake-up, the paused run looks
    });
    const run::RunSummary summary = job.execute(control, callbacks);
    stopper.join();
    EXPECT_FALSE(summary.completed);
    EXPECT_EQ(summary.steps, 0u);
    EXPECT_EQ(summary.frames, 1u);
}

TEST_F(RunLibraryTest, ProgressComesAtMostOncePerIntervalAndOnceAtTheEnd) {
    const std::string scene = write_scene("box.yaml", kBoxScene);
    struct Call {
        std::chrono::steady_clock::time_point at;
        std::uint64_t step;
        bool final;
    };
    const auto calls_with = [&](std::chrono::steady_clock::duration interval, const std::string& output) {
        run::Run job(run::setup_run(scene, options(output)));
        std::vector<Call> calls;
        run::RunCallbacks callbacks;
        callbacks.progress_interval = interval;
        callbacks.on_progress = [&](const run::Progress& p, bool final) {
            EXPECT_EQ(p.last_step, 4000u);
            EXPECT_EQ(p.first_step, 0u);
            calls.push_back({std::chrono::steady_clock::now(), p.step, final});
        };
        run::RunControl control;
        job.execute(control, callbacks);
        return calls;
    };

    // An interval longer than the run: the final report only.
    const std::vector<Call> once = calls_with(1h, "once.h5");
    ASSERT_EQ(once.size(), 1u);
    EXPECT_TRUE(once[0].final);
    EXPECT_EQ(once[0].step, 4000u);

    // A short interval: reports at least that far apart, at growing steps, the final one last.
    const auto interval = 5ms;
    const std::vector<Call> many = calls_with(interval, "many.h5");
    ASSERT_GE(many.size(), 1u);
    EXPECT_TRUE(many.back().final);
    EXPECT_EQ(many.back().step, 4000u);
    for (std::size_t k = 0; k + 1 < many.size(); ++k) {
        EXPECT_FALSE(many[k].final);
        if (k > 0) {
            EXPECT_GT(many[k].step, many[k - 1].step);
            EXPECT_GE(many[k].at - many[k - 1].at, interval) << "report " << k;
        }
    }
}

TEST_F(RunLibraryTest, SetupErrorsSayWhatIsWrongBeforeAnythingIsWritten) {
    const std::string scene = write_scene("fall.yaml", kFallingScene);
    run::RunOptions onto_scene = options("x.h5");
    onto_scene.output = scene;
    try {
        run::setup_run(scene, onto_scene);
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::OutputIsInput);
        EXPECT_EQ(std::string(e.what()), scene + ": the output file is the input file; choose another with -o");
        EXPECT_EQ(e.errors().size(), 1u);
    }

    try {
        run::setup_run(path("missing.yaml"), options("x.h5"));
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::Input);
        EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
    }

    // Two particles almost on top of each other: the run would blow up at once.
    const std::string overlap =
        write_scene("overlap.yaml", R"(simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4}
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles: [{list: {material: glass, radius: 1.0e-3, items: [{position: [0, 0, 0]}, {position: [1.0e-4, 0, 0]}]}}]
)");
    try {
        run::setup_run(overlap, options("overlap.h5"));
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::InitialState) << e.what();
        ASSERT_FALSE(e.errors().empty());
        EXPECT_EQ(e.errors().front(), e.what());
        EXPECT_EQ(e.file(), overlap);
    }
    EXPECT_FALSE(fs::exists(path("x.h5")));
    EXPECT_FALSE(fs::exists(path("overlap.h5")));

    // A finished run cannot be resumed to its own end time.
    {
        run::Run job(run::setup_run(scene, options("done.h5")));
        run::RunControl control;
        ASSERT_TRUE(job.execute(control).completed);
    }
    try {
        run::setup_resume(path("done.h5"), options("again.h5"));
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::AlreadyDone);
        EXPECT_NE(std::string(e.what()).find("already reached t = 0.005 s"), std::string::npos) << e.what();
    }
    run::RunOptions later = options("later.h5");
    later.until = 6e-3;
    const run::RunSetup resumed = run::setup_resume(path("done.h5"), later);
    EXPECT_EQ(resumed.resume->frame.step, 1000u);
    EXPECT_EQ(resumed.plan.last_step, 1200u);
}

// A particle accelerating without bound blows up in step 26; the run saves the last good state,
// step 25, recomputed from the frame of step 20, and says so.
TEST_F(RunLibraryTest, ABlowUpEndsOnTheLastGoodState) {
    const std::string scene =
        write_scene("blow.yaml", R"(simulation: {time_step: 1.0, end_time: 100.0, save_interval: 10.0}
gravity: [0, 0, -1.0e-5]
materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]
particles: [{list: {material: glass, radius: 1.0e-3, items: [{position: [0, 0, 0]}]}}]
)");
    run::Run job(run::setup_run(scene, options("blow.h5")));
    std::vector<std::uint64_t> steps;
    run::RunCallbacks callbacks;
    callbacks.on_frame = [&](const Frame& f) { steps.push_back(f.step); };
    run::RunControl control;
    try {
        job.execute(control, callbacks);
        ADD_FAILURE() << "no RunFailure";
    } catch (const run::RunFailure& e) {
        EXPECT_EQ(e.cause(), run::RunFailure::Cause::BlowUp);
        EXPECT_NE(std::string(e.what()).find("numerical blow-up"), std::string::npos) << e.what();
        ASSERT_TRUE(e.outcome().last_good_state.has_value());
        EXPECT_EQ(e.outcome().last_good_state->step, 25u);
        EXPECT_EQ(e.outcome().frames_written, 4u);
        EXPECT_TRUE(e.outcome().close_error.empty());
    }
    EXPECT_EQ(steps, (std::vector<std::uint64_t>{0, 10, 20, 25}));
    EXPECT_EQ(ResultsReader(path("blow.h5")).times(), (std::vector<double>{0.0, 10.0, 20.0, 25.0}));
}

TEST_F(RunLibraryTest, ASceneFromMemoryRunsLikeItsFile) {
    const std::string file = write_scene("fall.yaml", kFallingScene);
    {
        run::Run from_file(run::setup_run(file, options("file.h5")));
        run::RunControl control;
        from_file.execute(control);
    }
    run::RunSetup from_file = run::setup_run(file, options("unused.h5"));
    EXPECT_EQ(run::results_contents_for(from_file.scene), kiesel::io::ResultsContents{});  // no thermal model
    run::Run from_memory(run::setup_run(std::move(from_file.scene), options("memory.h5")));
    run::RunControl control;
    EXPECT_TRUE(from_memory.execute(control).completed);
    expect_same_frames(path("file.h5"), path("memory.h5"));
}

}  // namespace
