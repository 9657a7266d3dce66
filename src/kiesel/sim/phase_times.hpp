#pragma once
#include <array>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace kiesel::sim {

// Wall seconds per phase of an engine's step since the start, for SimulatorOptions::profile
// (Engine::phase_seconds). Off, it costs a test per phase. The engine names the N phases,
// calls start() when a step begins and lap(k) when phase k ends (the device engine synchronises
// the device first, so that a phase's kernels count in it).
template <int N>
class PhaseTimes {
public:
    PhaseTimes(bool on, const std::array<const char*, N>& names) : on_(on), names_(names) {}

    bool on() const { return on_; }
    void start(std::chrono::steady_clock::time_point now) { start_ = now; }
    void lap(int k) {
        if (!on_) return;
        const auto now = std::chrono::steady_clock::now();
        seconds_[static_cast<std::size_t>(k)] += std::chrono::duration<double>(now - start_).count();
        start_ = now;
    }
    // Empty when off.
    std::vector<std::pair<std::string, double>> seconds() const {
        std::vector<std::pair<std::string, double>> out;
        if (on_)
            for (std::size_t k = 0; k < N; ++k) out.push_back({names_[k], seconds_[k]});
        return out;
    }

private:
    bool on_;
    std::array<const char*, N> names_;
    std::array<double, N> seconds_{};
    std::chrono::steady_clock::time_point start_;
};

}  // namespace kiesel::sim
