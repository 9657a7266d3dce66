// libFuzzer target: io::ResultsReader on arbitrary bytes, then every frame read back, and
// io::check_results (`kiesel file check`) on the files the reader opens. HDF5 itself
// is not built with the sanitizers; our code path is. Every rejection must be an InputError (or
// std::out_of_range from read_frame beyond the count, which the harness never asks for); any other
// exception, a crash, a leak or undefined behaviour is a bug (a crash inside libhdf5 is reported
// upstream, not worked around).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <hdf5.h>

#include "fuzz_util.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // Let HDF5 keep and reuse freed "regular" blocks up to 4 MiB each: every open allocates a
    // metadata cache of about a megabyte, which under ASan would otherwise be a fresh mmap (and page
    // faults) per input, 5x slower. Bounded (16 MiB in all per kind; the other kinds at HDF5's
    // defaults): without limits the lists of odd-sized blocks grew past libFuzzer's 2 GiB RSS limit.
    H5set_free_list_limits(16 << 20, 4 << 20, 4 << 20, 256 << 10, 16 << 20, 1 << 20);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = kiesel::fuzz::write_scratch(data, size, ".h5");
    // One metadata read attempt: damaged checksums are the rule here, not a racing writer, and
    // each retry sleeps.
    kiesel::io::ResultsReadOptions options;
    options.metadata_read_attempts = 1;
    try {
        kiesel::io::ResultsReader reader(path, options);
        const auto times = reader.times();
        if (times.size() != reader.frame_count()) __builtin_trap();
        // A few frames: the seed files hold at most a handful; a mutated count cannot make the
        // harness read thousands.
        for (std::size_t k = 0; k < reader.frame_count() && k < 8; ++k) {
            const kiesel::Frame f = reader.read_frame(k);
            if (f.position.size() != reader.particle_count() || f.walls.size() != reader.wall_count() ||
                f.bond_state.size() != reader.bond_count())
                __builtin_trap();
        }
        reader.refresh();
    } catch (const kiesel::InputError&) {
        // Rejected with a message naming the file and field: fine.
        return 0;
    }
    // Only for files the reader opened (about as costly again): the check never throws, and a file
    // the reader accepts is never "not a results file".
    const auto report = kiesel::io::check_results(path, options);
    if (report.status == kiesel::io::CheckStatus::NotResults) __builtin_trap();
    return 0;
}
