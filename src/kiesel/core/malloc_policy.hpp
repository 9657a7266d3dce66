#pragma once
#include <malloc.h>

namespace kiesel {

// The one glibc malloc setting of a Kiesel process, made once by the first Simulator or
// ResultsWriter (so the CLI, the benchmarks and the Python module all run with it).
//
// Freed memory stays in the process up to 64 MiB instead of going back to the kernel at once.
// Why: HDF5's deflate filter runs zlib's compress2 for every chunk, which allocates about 270 KB
// of state (window, hash tables), zeroes it and frees it. glibc returns the freed top of the
// writer thread's heap to the kernel every time (madvise), so the next chunk faults every page in
// again: a one-particle run with 2,501 frames spent 17-19 s (6.7 s of CPU) instead of 2.7 s, a
// fixed 2.7 ms a frame (docs/results-format.md, "Cost of a frame").
//
// The threshold for large blocks is fixed at glibc's default (mmap from 128 KiB, freed at once),
// which glibc would otherwise raise to the largest block freed so far (up to 32 MiB, and reading a
// scene frees large blocks before the first Simulator is made): then the
// engine's arrays that grow (lists, reaction buffers) stay in each thread's heap after they are
// freed, and a 2-thread run of 100k particles in a dense bed held 13 MB more (B2: 121 MB against
// 108 MB).
inline void set_malloc_policy() {
    static const bool once = [] {
        return mallopt(M_TRIM_THRESHOLD, 64 << 20) == 1 && mallopt(M_MMAP_THRESHOLD, 128 << 10) == 1;
    }();
    (void)once;
}

}  // namespace kiesel
