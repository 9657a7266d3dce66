#pragma once
#include "kiesel/run/run_control.hpp"

namespace kiesel::cli {

// Graceful stop on SIGINT and SIGTERM. The handlers only store the signal number in a lock-free
// atomic and ask `control` to stop (RunControl::request_stop stores a lock-free atomic too: all a
// signal handler may safely do); the run's time loop looks at it between steps, saves the current
// state and closes the results file. The handlers are installed with SA_RESETHAND, so a second
// Ctrl-C while the run is saving falls back to the default action and kills the process at once;
// the results file stays readable up to its last complete frame.
void install_stop_handlers(run::RunControl& control);

// Puts the default actions back (after the time loop, so a slow summary can still be interrupted).
void remove_stop_handlers();

int stop_signal();  // the signal that asked to stop, 0 if none

// SIGXFSZ (a write past the file-size limit, `ulimit -f`) is ignored, so that the write fails with
// EFBIG and the writer reports it (exit 1, the results file keeps its frames) instead of the
// process being killed with a core dump (exit 153) mid-frame.
void ignore_file_size_signal();

}  // namespace kiesel::cli
