#include "progress.hpp"

#include "kiesel/run/run_summary.hpp"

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

ProgressReporter::ProgressReporter(ProgressMode mode, std::FILE* stream, std::uint64_t first_step,
                                   std::uint64_t last_step)
    : mode_(mode),
      stream_(stream),
      first_step_(first_step),
      last_step_(last_step),
      start_(Clock::now()),
      last_show_(start_),
      steps_at_last_show_(first_step),
      interval_(
          std::chrono::duration_cast<Clock::duration>(mode == ProgressMode::Bar ? kBarInterval : kPlainInterval)) {}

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
        s.time, s.end_time, 100 * fraction, run::format_duration(eta), steps_per_second_, s.stats.contacts_pp,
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
