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
constexpr double kMoved = 4.0 / 3.0;            // a watched cost this far from the converged one reopens
constexpr real kStartStride = 1.5;              // of a search, and of one reopened
constexpr real kMaxStride = 4;                  // the widest a run of better candidates takes it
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
    other_side_worse_ = false;
    search_cost_ = -1;
    trial_ = Trial::Warmup;
    start_trial();
}

void SkinTuner::cap(real max_factor) {
    max_factor_ = std::max(min_factor_, std::min(max_factor_, max_factor));
    factor_ = std::min(factor_, max_factor_);
    best_factor_ = std::min(best_factor_, max_factor_);
    candidate_factor_ = std::min(candidate_factor_, max_factor_);  // capped during its trial
}

void SkinTuner::start_trial() {
    plain_seconds_ = rebuild_seconds_ = 0;
    timed_plain_ = timed_rebuilds_ = 0;
    first_rebuild_ = last_rebuild_ = 0;
    trial_steps_ = trial_rebuilds_ = 0;
}

double SkinTuner::trial_cost() const {
    const std::uint64_t plain = timed_plain_;
    if (plain == 0 || timed_rebuilds_ == 0)
        return (plain_seconds_ + rebuild_seconds_) /
               static_cast<double>(std::max<std::uint64_t>(1, plain + timed_rebuilds_));
    const double step = plain_seconds_ / static_cast<double>(plain);
    const double extra = rebuild_seconds_ / static_cast<double>(timed_rebuilds_) - step;
    // One rebuild only: the interval is at least the trial.
    const double interval = trial_rebuilds_ >= 2 ? static_cast<double>(last_rebuild_ - first_rebuild_) /
                                                       static_cast<double>(trial_rebuilds_ - 1)
                                                 : static_cast<double>(trial_steps_);
    return step + extra / interval;
}

bool SkinTuner::record_step(double seconds, bool rebuilt, bool timed) {
    if (!enabled_) return false;
    if (rebuilt) {
        if (timed) {
            rebuild_seconds_ += seconds;
            ++timed_rebuilds_;
        }
        if (trial_rebuilds_ == 0) first_rebuild_ = trial_steps_;
        last_rebuild_ = trial_steps_;
        ++trial_rebuilds_;
    } else if (timed) {
        plain_seconds_ += seconds;
        ++timed_plain_;
    }
    ++trial_steps_;
    if (trial_ == Trial::Watch) ++steps_since_converged_;
    if (trial_ == Trial::Warmup) {
        if (trial_steps_ < kMinTrialSteps) return false;
        // The first timed trial starts with a rebuild, as every candidate's does.
        ++trials_;
        start_trial();
        trial_ = Trial::Before;
        return true;
    }
    // kMinTrialSteps timed ones; without a timed step a trial goes on, even past kMaxTrialSteps.
    const std::uint64_t timed_steps = timed_plain_ + timed_rebuilds_;
    const bool done = timed_steps > 0 && (trial_steps_ >= kMaxTrialSteps ||
                                          (timed_steps >= kMinTrialSteps && trial_rebuilds_ >= kMinTrialRebuilds));
    if (!done) return false;
    const real before = factor_;
    finish_trial();
    return factor_ != before;
}

void SkinTuner::propose() {
    real next = std::clamp(direction_ < 0 ? best_factor_ / stride_ : best_factor_ * stride_, min_factor_, max_factor_);
    if (next == best_factor_) {  // at a bound: turn round
        direction_ = -direction_;
        next = std::clamp(direction_ < 0 ? best_factor_ / stride_ : best_factor_ * stride_, min_factor_, max_factor_);
    }
    factor_ = candidate_factor_ = next;
    trial_ = Trial::Candidate;
}

void SkinTuner::reopen(double reference_cost) {
    stride_ = kStartStride;
    other_side_worse_ = false;
    search_cost_ = reference_cost;
    before_cost_ = reference_cost;
    propose();
}

void SkinTuner::finish_trial() {
    ++trials_;
    const double cost = trial_cost();
    start_trial();
    switch (trial_) {
        case Trial::Warmup:  // ends in record_step
            return;
        case Trial::Before:
            before_cost_ = cost;
            if (search_cost_ < 0) search_cost_ = cost;
            propose();
            return;
        case Trial::Candidate:
            candidate_cost_ = cost;
            factor_ = best_factor_;
            trial_ = Trial::After;
            return;
        case Trial::After: {
            // The candidate against the best factor timed on either side of it.
            const double reference = 0.5 * (before_cost_ + cost);
            if (cost > kMoved * search_cost_ || kMoved * cost < search_cost_) {
                stride_ = std::max(stride_, kStartStride);
                other_side_worse_ = false;
                search_cost_ = cost;
            }
            if (candidate_cost_ < kBetter * reference) {
                // Better: it becomes the best, timed afresh before the next candidate, which goes
                // on the same way in a wider stride; the way back is worse.
                best_factor_ = factor_ = candidate_factor_;
                stride_ = std::min(kMaxStride, stride_ * stride_);
                search_cost_ = candidate_cost_;
                other_side_worse_ = true;
                trial_ = Trial::Before;
                return;
            }
            // Worse: try the other side at the same stride, unless it is known to be worse too.
            // Then the best lies within a stride of the best factor: the same way, nearer.
            if (other_side_worse_) {
                stride_ = std::sqrt(stride_);
                if (stride_ < 1.05) {
                    trial_ = Trial::Watch;
                    watch_cost_ = cost;
                    steps_since_converged_ = 0;
                    return;
                }
                other_side_worse_ = false;
            } else {
                direction_ = -direction_;
                other_side_worse_ = true;
            }
            before_cost_ = cost;
            propose();
            return;
        }
        case Trial::Watch:
            if (steps_since_converged_ >= kReopenSteps || cost > kMoved * watch_cost_ || kMoved * cost < watch_cost_)
                reopen(cost);
            return;
    }
}

}  // namespace kiesel::nsearch
