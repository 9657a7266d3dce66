#include "kiesel/run/async_writer.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <exception>
#include <utility>

#include <fmt/format.h>

namespace kiesel::run {

AsyncWriter::AsyncWriter(io::ResultsWriter& writer, std::size_t max_pending,
                         std::function<void(const Frame&)> after_write)
    : writer_(writer), max_pending_(std::max<std::size_t>(1, max_pending)), after_write_(std::move(after_write)) {
    thread_ = std::thread([this] { run(); });
}

AsyncWriter::~AsyncWriter() {
    stop_and_join();
    // Only when unwinding from another error (else finish() has reported it): say it, at least.
    if (error_ && !error_reported_) {
        try {
            std::rethrow_exception(error_);
        } catch (const std::exception& e) {
            // fmt, not spdlog: the same "error: " line as the CLI's, without a logger in the library.
            fmt::print(stderr, "error: writing the frames still queued failed: {}\n", e.what());
        } catch (...) {
            fmt::print(stderr, "error: writing the frames still queued failed\n");
        }
    }
}

void AsyncWriter::run() {
    // Signals for the time loop's thread only (a program's stop handlers set its RunControl).
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
        if (queue_.empty() || error_) break;  // stopping with nothing left, or a write failed
        Frame frame = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
        lock.unlock();
        std::exception_ptr failure;
        try {
            writer_.write_frame(frame);
            if (after_write_) after_write_(frame);
        } catch (...) {
            failure = std::current_exception();
        }
        lock.lock();
        busy_ = false;
        if (failure) {
            error_ = failure;
            queue_.clear();  // nothing after a failed frame is written: the file ends at the last good one
        }
        changed_.notify_all();
        if (error_) break;
    }
    busy_ = false;
    changed_.notify_all();
}

void AsyncWriter::write(Frame frame) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return error_ || stopping_ || queue_.size() + (busy_ ? 1 : 0) < max_pending_; });
    if (error_) {
        error_reported_ = true;
        std::rethrow_exception(error_);
    }
    if (stopping_) return;  // after finish(): nothing is written any more
    queue_.push_back(std::move(frame));
    changed_.notify_all();
}

void AsyncWriter::finish() {
    stop_and_join();
    std::lock_guard lock(mutex_);
    if (error_ && !error_reported_) {
        error_reported_ = true;
        std::rethrow_exception(error_);
    }
}

void AsyncWriter::stop_and_join() noexcept {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

}  // namespace kiesel::run
