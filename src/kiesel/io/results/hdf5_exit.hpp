#pragma once
// How a program using kiesel_results ends with HDF5 (RELIABILITY-2 D13).

namespace kiesel::io {

// Call first thing in main, before any HDF5 call: HDF5 then registers no exit handler. Its exit
// handler closes the library and, where HDF5 itself leaked a buffer (it does on some damaged
// files, fuzz/hdf5_issues/README.md: checksum_leak.h5, and after a failed write), prints
// "HDF5: infinite loop closing library" and a long line of "FL,FL,..." after the real error.
// Nothing is lost without it: every results file is closed by its owner before main returns, and
// a writer flushes each frame as it writes it (a file left open reads as a killed run's). Returns
// false if HDF5 was already initialised (the handler is then registered already).
bool skip_hdf5_exit_handler();

}  // namespace kiesel::io
