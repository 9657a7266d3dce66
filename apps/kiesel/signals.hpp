#pragma once

namespace kiesel::cli {

// Graceful stop on SIGINT and SIGTERM. The handlers only store the signal number in a lock-free
// atomic (all a signal handler may safely do); the time loop polls stop_requested() between steps,
// saves the current state and closes the results file. The handlers are installed with
// SA_RESETHAND, so a second Ctrl-C while the run is saving falls back to the default action and
// kills the process at once; the results file stays readable up to its last complete frame.
void install_stop_handlers();

// Puts the default actions back (after the time loop, so a slow summary can still be interrupted).
void remove_stop_handlers();

bool stop_requested();
int stop_signal();  // the signal that asked to stop, 0 if none

}  // namespace kiesel::cli
