#pragma once
// Private to kiesel_results (pulls in hdf5.h): the HDF5 file driver the ResultsWriter writes with.
//
// It is the POSIX driver (sec2) with one difference: after the first write (or extension) that
// fails, it writes nothing more to that file and reports success for every later write. HDF5 goes
// on trying to write after a failure -- it flushes its caches again, and closing rewrites the
// superblock with the larger end-of-file address it allocated and extends the file to it -- and
// when that extension fails too (EFBIG under a file-size limit: RELIABILITY-2 D3) the close fails
// half-way: the file's superblock records an end of file past the real one (the file no longer
// opens), and HDF5 keeps a half-closed file that crashes its exit handler. With this driver the
// file stays as it was when the first write failed, exactly as if the writer had been killed at
// that moment, which the SWMR write order keeps readable up to the last complete frame (the
// crash-safety tests), and HDF5's close succeeds in memory.
#include <hdf5.h>

namespace kiesel::io::detail {

// What happened to one file's writes; owned by the writer, filled in by the driver.
struct FailStopStatus {
    int error = 0;  // errno of the first failed write or extension; 0 while all succeeded
};

// Makes `fapl` use the fail-stop driver, reporting into `status` (which must outlive the file).
// Returns a negative value on failure, as HDF5 calls do.
herr_t set_fail_stop_driver(hid_t fapl, FailStopStatus* status);

}  // namespace kiesel::io::detail
