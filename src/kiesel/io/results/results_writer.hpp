#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_contents.hpp"

namespace kiesel::io {

// Writes one run's results to an HDF5 file (layout: docs/results-format.md).
//
// The file is in SWMR (single-writer/multiple-reader) mode from the start, and
// every write_frame ends with a flush, so a run killed at any moment (SIGKILL,
// power loss after the OS wrote back) leaves a file that reads correctly up to
// the last completed frame, and a ResultsReader can follow the run live.
// /frames/time is extended last in each frame: its length is the count of
// complete frames.
class ResultsWriter {
public:
    // Creates (or replaces) `path` and stores the scene's static data, with
    // datasets for the optional per-frame data in `contents` (and none for the
    // rest); the bond table and per-bond datasets when the scene has bonds
    // (contents.bonds is set from the scene). A symbolic link at `path` is followed: the file is written at its
    // target and the link stays. The directories above the file are created.
    // Throws InputError(path, 0, field, reason) if the file cannot be created,
    // if `path` exists and is not a regular file (a device node, FIFO,
    // directory or socket would be replaced), if another process holds the
    // output's lock (output_lock.hpp; held until this writer is destroyed), or
    // if a string (e.g. the scene text) is over 64 MiB.
    //
    // A failed write stops all writing to the file (fail_stop_driver.hpp): it
    // keeps the frames written before, readable as a killed run's file, and the
    // error says "<path>: write failed: <reason> (errno N)".
    ResultsWriter(const std::string& path, const Scene& scene, const ResultsContents& contents = {});
    ResultsWriter(const ResultsWriter&) = delete;
    ResultsWriter& operator=(const ResultsWriter&) = delete;
    ResultsWriter(ResultsWriter&&) noexcept;
    ResultsWriter& operator=(ResultsWriter&&) noexcept;
    ~ResultsWriter();  // closes; errors are swallowed (call close() to see them)

    // Appends one frame and flushes it to disk. The frame's arrays must hold
    // one entry per scene particle and `walls` one per scene wall; the optional
    // ones (temperature, the history's aux values and rolling springs) that
    // much where `contents` has them, else nothing; bond_state, bond_force and
    // bond_strain one per scene bond (none without bonds): otherwise
    // std::invalid_argument (nothing is written). I/O failure and use after close() throw
    // std::runtime_error.
    void write_frame(const Frame& frame);

    // Flushes HDF5's buffers to the file (write_frame already does).
    void flush();

    // Flushes and closes the file; idempotent. Throws std::runtime_error if
    // HDF5 reports a failure.
    void close();

    // Closes (errors swallowed) and removes the file: for a run that failed
    // before its first frame. Removes the file written, i.e. a symbolic link's
    // target, not the link.
    void discard() noexcept;

    std::size_t frames_written() const;
    const ResultsContents& contents() const;
    const std::string& path() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The one-line message of a failed write of `output` with errno `error`:
// "out.h5: write failed: No space left on device (errno 28)".
std::string write_failed_message(const std::string& output, int error);

}  // namespace kiesel::io
