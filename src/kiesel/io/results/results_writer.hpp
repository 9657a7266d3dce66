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
    // Creates (or truncates) `path` and stores the scene's static data, with
    // datasets for the optional per-frame data in `contents` (and none for the
    // rest). Throws InputError(path, 0, field, reason) if the file cannot be
    // created, or a string (e.g. the scene text) is over 64 MiB.
    ResultsWriter(const std::string& path, const Scene& scene, const ResultsContents& contents = {});
    ResultsWriter(const ResultsWriter&) = delete;
    ResultsWriter& operator=(const ResultsWriter&) = delete;
    ResultsWriter(ResultsWriter&&) noexcept;
    ResultsWriter& operator=(ResultsWriter&&) noexcept;
    ~ResultsWriter();  // closes; errors are swallowed (call close() to see them)

    // Appends one frame and flushes it to disk. The frame's arrays must hold
    // one entry per scene particle and `walls` one per scene wall; the optional
    // ones (temperature, the history's aux values and rolling springs) that
    // much where `contents` has them, else nothing: otherwise std::invalid_argument
    // (nothing is written). I/O failure and use after close() throw
    // std::runtime_error.
    void write_frame(const Frame& frame);

    // Flushes HDF5's buffers to the file (write_frame already does).
    void flush();

    // Flushes and closes the file; idempotent. Throws std::runtime_error if
    // HDF5 reports a failure.
    void close();

    std::size_t frames_written() const;
    const ResultsContents& contents() const;
    const std::string& path() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace kiesel::io
