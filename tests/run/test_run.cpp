// The run library driven from code, as a GUI or a Python module will: frames as they are saved,
// a stop from another thread, pause and resume, the progress cadence, setup errors and the last
// good state after a blow-up.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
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

// The schedule in steps, checked before rounding (D7): llround(end_time / dt) beyond 2^63 gave
// LLONG_MIN, which max(0, ...) turned into a run of 0 steps, and llround(save_interval / dt) into
// a frame every step.
TEST(RunPlan, RefusesStepCountsThatDoNotFitAndEmptyRuns) {
    kiesel::Scene scene;
    scene.source_file = "s.yaml";
    scene.time_step = 1.0e-5;
    scene.end_time = 0.02;
    scene.save_interval = 1.0e14;  // "only at the end"
    run::RunPlan plan = run::make_run_plan(scene, 1, "cpu", "x.h5");
    EXPECT_EQ(plan.last_step, 2000u);
    EXPECT_EQ(plan.save_every, 2000u);
    EXPECT_EQ(plan.expected_frames(), 2u);  // t = 0 and the end
    scene.save_interval = 1.0e300;
    EXPECT_EQ(run::make_run_plan(scene, 1, "cpu", "x.h5").save_every, 2000u);

    // A resumed run's frames: the one resumed from, the multiples of 300 after step 550 (600 ...
    // 1800) and the last step, 2000: 1 + 6 - 1 + 1 = 7 frames and 1450 steps.
    scene.save_interval = 3.0e-3;
    plan = run::make_run_plan(scene, 1, "cpu", "x.h5", 550);
    EXPECT_EQ(plan.first_step, 550u);
    EXPECT_EQ(plan.steps(), 1450u);
    EXPECT_EQ(plan.expected_frames(), 7u);
    EXPECT_EQ(run::make_run_plan(scene, 1, "cpu", "x.h5").expected_frames(), 8u);  // 0, 300 ... 1800, 2000

    auto refused = [&](run::EndTimeSource end) -> std::string {
        try {
            run::make_run_plan(scene, 1, "cpu", "x.h5", 0, end);
        } catch (const kiesel::InputError& e) {
            EXPECT_EQ(e.file(), "s.yaml");
            return e.field() + ": " + e.why();
        }
        return "no error";
    };
    scene.end_time = 1.0e15;
    EXPECT_EQ(refused(run::EndTimeSource::Scene),
              "simulation.end_time: end_time 1e+15 s is 1e+20 time steps of 1e-05 s (simulation.time_step), more "
              "than a run can count (2^53 = 9007199254740992); give a larger time_step or a shorter end_time");
    EXPECT_EQ(refused(run::EndTimeSource::Until).rfind("--until: --until 1e+15 s is 1e+20 time steps", 0), 0u);
    scene.end_time = 0.02;
    scene.time_step = 4.0e-324;  // end_time / dt = inf
    EXPECT_EQ(refused(run::EndTimeSource::Scene).rfind("simulation.end_time: end_time 0.02 s is over 1e308 time", 0),
              0u);
    // 2^53 steps and one more double: the first count that does not fit.
    scene.time_step = 1.0;
    scene.end_time = 9007199254740992.0;
    EXPECT_NE(refused(run::EndTimeSource::Scene), "no error");
    scene.end_time = 9007199254740990.0;
    EXPECT_EQ(run::make_run_plan(scene, 1, "cpu", "x.h5").last_step, 9007199254740990u);
    // Below half a step rounds to 0 steps: a run that would do nothing (exit 0, "0 steps" before).
    scene.time_step = 1.0e-5;
    scene.end_time = 1.0e-6;
    EXPECT_EQ(refused(run::EndTimeSource::Scene),
              "simulation.end_time: end_time 1e-06 s is less than one time step 1e-05 s: the run would do nothing");
    scene.end_time = 0.6e-5;  // rounds to 1 step
    EXPECT_EQ(run::make_run_plan(scene, 1, "cpu", "x.h5").last_step, 1u);
}

// Through the setup, a schedule that cannot run is a SetupError (the CLI's exit code 2) naming
// the file and the field: the scene's end_time, or --until for a resumed run.
TEST_F(RunLibraryTest, AScheduleThatCannotRunIsASetupError) {
    std::string text = kFallingScene;
    text.replace(text.find("end_time: 5.0e-3"), 16, "end_time: 1.0e15");
    const std::string scene = write_scene("long.yaml", text);
    try {
        run::setup_run(scene, options("x.h5"));
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::Input);
        EXPECT_EQ(e.file(), scene);
        EXPECT_EQ(e.field(), "simulation.end_time");
    }
    {
        run::Run job(run::setup_run(write_scene("fall.yaml", kFallingScene), options("done.h5")));
        run::RunControl control;
        ASSERT_TRUE(job.execute(control).completed);
    }
    run::RunOptions far = options("far.h5");
    far.until = 1.0e15;
    try {
        run::setup_resume(path("done.h5"), far);
        ADD_FAILURE() << "no SetupError";
    } catch (const run::SetupError& e) {
        EXPECT_EQ(e.problem(), run::SetupProblem::Input);  // before: AlreadyDone, "give a later --until"
        EXPECT_EQ(e.file(), path("done.h5"));
        EXPECT_EQ(e.field(), "--until");
    }
    EXPECT_FALSE(fs::exists(path("x.h5")));
    EXPECT_FALSE(fs::exists(path("far.h5")));
}

// Two materials, so that a particle's material can differ from what the scene's text gives.
constexpr const char* kTwoMaterialScene = R"(simulation: {time_step: 5.0e-6, end_time: 5.0e-4, save_interval: 2.5e-4}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  - {name: steel, density: 7800, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.05e-3], spacing: 2.5e-3, count: [2, 2, 1]}
walls:
  - {name: floor, material: glass, plane: {center: [0, 0, 0], normal: [0, 0, 1], size: 0.05}}
)";

// What load_resume_point says when the file's particles are not what its scene text gives, and
// when it has no frame: the field that differs with both values (D15: a material mismatch named
// '/particles/radius'; contact radii were not compared at all; a file without frames "held no
// contact history").
TEST_F(RunLibraryTest, AResumeSaysWhichParticleFieldDiffersAndWhenTheFileHasNoFrame) {
    auto resume_error = [&](const std::string& file) -> std::string {
        try {
            run::setup_resume(path(file), options(file + ".resumed.h5"));
        } catch (const run::SetupError& e) {
            EXPECT_EQ(e.problem(), run::SetupProblem::Input);
            EXPECT_EQ(e.file(), path(file));
            return e.field() + ": " + e.why();
        }
        return "no error";
    };
    // Results of a scene whose particles were changed in memory after reading: the file stores
    // the changed particles and the unchanged text.
    auto run_changed = [&](const std::string& file, const std::function<void(kiesel::Scene&)>& change) {
        kiesel::Scene scene = kiesel::io::read_scene(write_scene("two.yaml", kTwoMaterialScene));
        change(scene);
        run::Run job(run::setup_run(std::move(scene), options(file)));
        run::RunControl control;
        ASSERT_TRUE(job.execute(control).completed);
    };
    run_changed("material.h5", [](kiesel::Scene& s) { s.particles[3].material = 1; });
    EXPECT_EQ(resume_error("material.h5"),
              "/particles/material: particle 3: the stored scene now gives material 0 ('glass'), the file has 1 "
              "('steel'); restore the scene's CSV file or start a new run");
    run_changed("contact.h5", [](kiesel::Scene& s) { s.particles[2].contact_radius = 1.1e-3; });
    EXPECT_EQ(resume_error("contact.h5"),
              "/particles/contact_radius: particle 2: the stored scene now gives contact radius 0.001 m, the file "
              "has 0.0011 m (did its CSV file change?); restore the file or start a new run");

    // A material index beyond the file's materials (a damaged file): said as such.
    {
        kiesel::Scene scene = kiesel::io::read_scene(path("two.yaml"));
        const Frame first = kiesel::sim::Simulator(scene).frame();
        scene.particles[1].material = 7;
        kiesel::io::ResultsWriter writer(path("index.h5"), scene);
        writer.write_frame(first);
        writer.close();
    }
    EXPECT_EQ(resume_error("index.h5"),
              "/particles/material: particle 1 has material index 7, but the file holds 2 materials: the file is "
              "damaged (kiesel file check FILE says where)");

    // A run that stopped before its first frame.
    kiesel::io::ResultsWriter(path("empty.h5"), kiesel::io::read_scene(path("two.yaml"))).close();
    EXPECT_EQ(resume_error("empty.h5"),
              "/frames: the file has no complete frame to resume from (its run stopped before saving the first "
              "one); start a new run");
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
