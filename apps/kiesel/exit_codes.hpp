#pragma once

namespace kiesel::cli {

// Process exit codes of `kiesel`, documented in `kiesel --help` and docs/cli.md. Scripts and the
// benchmark harness branch on them, so they are part of the interface: never renumber.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1;   // simulation diverged, disk full, other failure while running
inline constexpr int kExitBadInput = 2;       // bad command line, scene, results file or output path
inline constexpr int kExitInterrupted = 130;  // SIGINT/SIGTERM: the run saved its state and closed the file

// The text for the --help footer, one line per code.
inline constexpr const char* kExitCodeHelp =
    "Exit codes:\n"
    "  0    success\n"
    "  1    simulation or runtime error (frames saved so far stay readable)\n"
    "  2    bad input or usage: command line, scene file, results file, output path\n"
    "  130  interrupted by SIGINT/SIGTERM after saving the current state";

}  // namespace kiesel::cli
