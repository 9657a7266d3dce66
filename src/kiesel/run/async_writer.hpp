#pragma once
// A run's saving overlaps its computing. The time loop (run.hpp) hands each snapshot to a writer
// thread, which compresses and writes it (ResultsWriter::write_frame: deflate, I/O, flushes) while
// the simulation goes on.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "kiesel/core/frame.hpp"
#include "kiesel/io/results/results_writer.hpp"

namespace kiesel::run {

// Owns a thread that writes frames to `writer` in the order they were queued. At most
// `max_pending` frames (default 2) are in its hands, queued or being written; write() blocks
// only when that many are, i.e. when the writer is that far behind. While an AsyncWriter is
// alive nobody else may use `writer` (HDF5 here is not thread-safe); destroy or finish() it first.
//
// A write that fails stops the thread: the frames written before stay complete on disk (each is
// flushed), later ones are dropped, and the error is rethrown by the next write() or finish().
// SIGINT and SIGTERM are blocked in the writer thread, so that a program's stop handlers run in the
// thread of the time loop.
class AsyncWriter {
public:
    // `after_write`, when given, is called on the writer thread with each frame once it is
    // written (the run's monitors: their analyses cost the engine nothing); an exception it throws
    // is a failed write.
    explicit AsyncWriter(io::ResultsWriter& writer, std::size_t max_pending = 2,
                         std::function<void(const Frame&)> after_write = {});
    AsyncWriter(const AsyncWriter&) = delete;
    AsyncWriter& operator=(const AsyncWriter&) = delete;
    // Writes what is still queued (unless a write failed), then joins. Never throws: call
    // finish() to see errors. During stack unwinding (a SimulationError in the loop) this
    // writes the frames saved before the error.
    ~AsyncWriter();

    // Queues `frame`; blocks while `max_pending` frames are pending. Rethrows a failed write.
    void write(Frame frame);

    // Waits until every queued frame is written and stops the thread; rethrows a failed write.
    // Idempotent. After it the ResultsWriter may be used directly again.
    void finish();

private:
    void run();
    void stop_and_join() noexcept;

    io::ResultsWriter& writer_;
    const std::size_t max_pending_;
    const std::function<void(const Frame&)> after_write_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Frame> queue_;
    bool busy_ = false;         // the thread holds a frame it is writing
    bool stopping_ = false;     // no more frames will come
    std::exception_ptr error_;  // the first failed write
    bool error_reported_ = false;
    std::thread thread_;
};

}  // namespace kiesel::run
