#pragma once
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kiesel/analysis/monitor.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/run/resume.hpp"
#include "kiesel/run/run_plan.hpp"

namespace kiesel::run {

// How to run, besides the scene: what `kiesel run`'s options say.
struct RunOptions {
    std::string output;                   // results file (replaced); "" = the input's stem + .h5 (see setup_*)
    int threads = 0;                      // OpenMP threads; 0 = OpenMP's default
    std::string device;                   // cpu | gpu | device-host; "" = the scene's simulation.device
    double until = -1;                    // s; < 0: the scene's end time
    std::size_t device_memory_limit = 0;  // bytes; 0 = automatic (sim::SimulatorOptions)
};

// A run read, checked and planned, before anything is written: the scene, where it starts, what
// it will write. Make a Run from it to create the results file and the engine.
struct RunSetup {
    Scene scene;  // its end_time is the run's end (RunOptions::until applied)
    std::optional<ResumePoint> resume;
    // The file the run was read from (scene or results file); for a scene from memory its
    // source_file ("" if none). The output may not be this file.
    std::string input;
    RunOptions options;
    RunPlan plan;
    // The scene's monitors, parsed and checked (null when it names none): evaluated at every save.
    std::shared_ptr<const analysis::MonitorSet> monitors;
    std::vector<std::string> warnings;              // about the scene and its initial state, in the order found
    std::chrono::steady_clock::time_point started;  // when the setup began (RunSummary::wall_seconds)
};

// Why a setup failed, for a caller that words the problem its own way (a GUI): the messages are
// the CLI's and name its options (-o, --until) where those are the way out.
enum class SetupProblem {
    Input,          // the scene or results file cannot be read or resumed, or its schedule cannot run (InputError:
                    // file, line and field)
    InitialState,   // the initial state would blow up at once (errors(): every problem found)
    AlreadyDone,    // a resumed run is already at or past the end time
    OutputIsInput,  // the results file would replace the file read
    DiskSpace,      // the results would not fit on the disk (disk_check.hpp)
    Memory,         // the run would not fit in the memory available (memory_check.hpp)
};

// A run that cannot start. An InputError (the CLI's exit code 2) naming the first problem, with
// every problem (errors(), one line each, the first is what()) and the warnings found before.
class SetupError : public InputError {
public:
    SetupError(SetupProblem problem, const InputError& first, std::vector<std::string> errors,
               std::vector<std::string> warnings);
    SetupProblem problem() const { return problem_; }
    const std::vector<std::string>& errors() const { return errors_; }
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    SetupProblem problem_;
    std::vector<std::string> errors_;
    std::vector<std::string> warnings_;
};

// Reads the scene file, checks it and its initial state, plans the run (a schedule that cannot run,
// make_run_plan, is SetupProblem::Input) and checks its output (not the input file, room on the
// disk). Default output: the scene's stem + .h5 in the current directory. Throws SetupError;
// writes nothing.
RunSetup setup_run(const std::string& scene_file, const RunOptions& options);

// The same for a scene made in memory (a GUI's editor, a script). The initial state is checked as
// for a file; `scene.source_file`, when set, names it in messages and gives the default output.
RunSetup setup_run(Scene scene, const RunOptions& options);

// Continues the run saved in a results file from its last frame with a contact history, bit for
// bit as if it had not stopped (resume.hpp). Default output: its stem + _resumed.h5 in its folder
// ("out/run.h5" -> "out/run_resumed.h5"). An end time at or before that frame is a SetupError
// (SetupProblem::AlreadyDone).
RunSetup setup_resume(const std::string& results_file, const RunOptions& options);

}  // namespace kiesel::run
