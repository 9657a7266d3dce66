#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace kiesel::cli {

namespace {

using Seconds = std::chrono::duration<double>;

// At most ~5 redraws per second on a terminal; a log gets a line every ~10 s.
constexpr Seconds kBarInterval{0.2};
constexpr Seconds kPlainInterval{10.0};
// Target wall time between two clock reads.
constexpr double kCheckSeconds = 0.02;
constexpr int kBarWidth = 20;

int terminal_columns(std::FILE* stream) {
    winsize size{};
    if (ioctl(fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
}

}  // namespace

ProgressMode progress_mode_from(const std::string& name, std::FILE* stream) {
    if (name == "bar") return ProgressMode::Bar;
    if (name == "plain") return ProgressMode::Plain;
    if (name == "none") return ProgressMode::None;
    if (name == "auto") return isatty(fileno(stream)) ? ProgressMode::Bar : ProgressMode::Plain;
    throw std::invalid_argument("unknown progress mode '" + name + "'");
}

std::string format_duration(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--";
    if (seconds < 10) return fmt::format("{:.1f} s", seconds);
    const auto total = static_cast<long long>(std::llround(seconds));
    if (total < 60) return fmt::format("{} s", total);
    if (total < 3600) return fmt::format("{} min {:02} s", total / 60, total % 60);
    return fmt::format("{} h {:02} min", total / 3600, (total % 3600) / 60);
}

ProgressReporter::ProgressReporter(ProgressMode mode, std::FILE* stream, std::uint64_t first_step,
                                   std::uint64_t last_step)
    : mode_(mode),
      stream_(stream),
      first_step_(first_step),
      last_step_(last_step),
      start_(Clock::now()),
      last_check_(start_),
      last_show_(start_),
      steps_at_last_check_(first_step),
      steps_at_last_show_(first_step),
      next_check_(first_step + 1),
      interval_(
          std::chrono::duration_cast<Clock::duration>(mode == ProgressMode::Bar ? kBarInterval : kPlainInterval)) {}

bool ProgressReporter::due(std::uint64_t step) {
    if (mode_ == ProgressMode::None || step < next_check_) return false;
    const Clock::time_point now = Clock::now();
    const double elapsed = Seconds(now - last_check_).count();
    if (elapsed > 0) {
        const double steps = static_cast<double>(step - steps_at_last_check_);
        // Grow at most 4x per check so that one fast burst (e.g. the first steps before contacts
        // form) cannot push the next clock read far into a slower phase.
        const double wanted = std::clamp(steps / elapsed * kCheckSeconds, 1.0, 4.0 * static_cast<double>(check_every_));
        check_every_ = static_cast<std::uint64_t>(wanted);
    }
    last_check_ = now;
    steps_at_last_check_ = step;
    next_check_ = step + check_every_;
    return now - last_show_ >= interval_;
}

std::string ProgressReporter::line(const ProgressSample& s, bool with_bar) const {
    const double fraction =
        s.last_step > 0 ? std::clamp(static_cast<double>(s.step) / static_cast<double>(s.last_step), 0.0, 1.0) : 1.0;
    // ETA from the average rate of the whole loop: steadier than the recent rate, and DEM step
    // costs drift slowly (packing, contacts) rather than jump.
    const double elapsed = Seconds(Clock::now() - start_).count();
    const double done = static_cast<double>(s.step - std::min(s.step, first_step_));
    const double remaining = static_cast<double>(s.last_step - std::min(s.step, s.last_step));
    const double eta = done > 0 ? elapsed / done * remaining : -1;

    std::string out;
    if (with_bar) {
        const int filled = static_cast<int>(fraction * kBarWidth);
        out = fmt::format("[{}{}] ", std::string(filled, '#'), std::string(kBarWidth - filled, '.'));
    } else {
        out = "progress: ";
    }
    out += fmt::format(
        "t {:.4g} / {:.4g} s  {:5.1f} %  ETA {}  {:.3g} steps/s  contacts pp {} pw {}  active {}  "
        "skin {:.3g} m",
        s.time, s.end_time, 100 * fraction, format_duration(eta), steps_per_second_, s.stats.contacts_pp,
        s.stats.contacts_pw, s.stats.active_particles, s.stats.skin);
    return out;
}

void ProgressReporter::show(const ProgressSample& sample) {
    if (mode_ == ProgressMode::None) return;
    const Clock::time_point now = Clock::now();
    const double elapsed = Seconds(now - last_show_).count();
    if (elapsed > 0 && sample.step > steps_at_last_show_)
        steps_per_second_ = static_cast<double>(sample.step - steps_at_last_show_) / elapsed;
    last_show_ = now;
    steps_at_last_show_ = sample.step;

    if (mode_ == ProgressMode::Bar) {
        std::string text = line(sample, true);
        // A line wider than the terminal wraps, and \r then redraws only its last part.
        const auto columns = static_cast<std::size_t>(terminal_columns(stream_));
        if (text.size() >= columns) text.resize(columns - 1);
        fmt::print(stream_, "\r{}\x1b[K", text);
        line_open_ = true;
    } else {
        fmt::print(stream_, "{}\n", line(sample, false));
    }
    std::fflush(stream_);
}

void ProgressReporter::finish(const ProgressSample& sample) {
    if (mode_ == ProgressMode::None) return;
    // The rate of the final partial interval would be noisy; show the whole loop's average.
    const double elapsed = Seconds(Clock::now() - start_).count();
    if (elapsed > 0) steps_per_second_ = static_cast<double>(sample.step - first_step_) / elapsed;
    last_show_ = Clock::now();
    steps_at_last_show_ = sample.step;
    if (mode_ == ProgressMode::Bar) {
        std::string text = line(sample, true);
        const auto columns = static_cast<std::size_t>(terminal_columns(stream_));
        if (text.size() >= columns) text.resize(columns - 1);
        fmt::print(stream_, "\r{}\x1b[K\n", text);
        line_open_ = false;
    } else {
        fmt::print(stream_, "{}\n", line(sample, false));
    }
    std::fflush(stream_);
}

void ProgressReporter::interrupt_line() {
    if (!line_open_) return;
    fmt::print(stream_, "\r\x1b[K");
    std::fflush(stream_);
    line_open_ = false;
}

}  // namespace kiesel::cli
