#include "kiesel/nsearch/skin_tuner.hpp"

#include <algorithm>
#include <cmath>

namespace kiesel::nsearch {
namespace {
constexpr std::uint64_t kMinTrialSteps = 200;   // enough to average timer noise
constexpr std::uint64_t kMaxTrialSteps = 5000;  // cap for slow flows that rarely rebuild
constexpr std::uint64_t kMinTrialRebuilds = 2;  // the trial's first rebuild plus one natural one
constexpr std::uint64_t kReopenSteps = 100000;  // search again after this many steps
constexpr double kBetter = 0.98;                // 2 % gain needed to keep going (noise margin)
}  // namespace

SkinTuner::SkinTuner(real start_factor, bool enabled, real min_factor, real max_factor)
    : enabled_(enabled),
      factor_(start_factor),
      min_factor_(min_factor),
      max_factor_(max_factor),
      best_factor_(start_factor) {}

void SkinTuner::resume_at(real factor) {
    factor_ = best_factor_ = std::clamp(factor, min_factor_, max_factor_);
    if (!enabled_) return;
    stride_ = 1.1;
    best_cost_ = -1;
}

void SkinTuner::cap(real max_factor) {
    max_factor_ = std::max(min_factor_, std::min(max_factor_, max_factor));
    factor_ = std::min(factor_, max_factor_);
    best_factor_ = std::min(best_factor_, max_factor_);
}

bool SkinTuner::record_step(double seconds, bool rebuilt) {
    if (!enabled_) return false;
    if (converged_) {
        if (++steps_since_converged_ < kReopenSteps) return false;
        converged_ = false;
        stride_ = 1.5;
        best_cost_ = -1;
        trial_seconds_ = 0;
        trial_steps_ = trial_rebuilds_ = 0;
    }
    trial_seconds_ += seconds;
    ++trial_steps_;
    trial_rebuilds_ += rebuilt ? 1 : 0;
    const bool done =
        trial_steps_ >= kMaxTrialSteps || (trial_steps_ >= kMinTrialSteps && trial_rebuilds_ >= kMinTrialRebuilds);
    if (!done) return false;
    const real before = factor_;
    finish_trial();
    return factor_ != before;
}

void SkinTuner::finish_trial() {
    ++trials_;
    const double cost = trial_seconds_ / static_cast<double>(trial_steps_);
    trial_seconds_ = 0;
    trial_steps_ = trial_rebuilds_ = 0;
    if (best_cost_ < 0 || cost < kBetter * best_cost_) {
        best_cost_ = cost;
        best_factor_ = factor_;
    } else {
        // Worse: go back to the best factor and search the other way, finer.
        direction_ = -direction_;
        stride_ = std::sqrt(stride_);
        factor_ = best_factor_;
        if (stride_ < 1.05) {
            converged_ = true;
            steps_since_converged_ = 0;
            return;
        }
    }
    const real next = direction_ < 0 ? factor_ / stride_ : factor_ * stride_;
    factor_ = std::clamp(next, min_factor_, max_factor_);
    if (factor_ == best_factor_) {  // at a bound: turn round
        direction_ = -direction_;
        factor_ = std::clamp(direction_ < 0 ? factor_ / stride_ : factor_ * stride_, min_factor_, max_factor_);
    }
}

}  // namespace kiesel::nsearch
