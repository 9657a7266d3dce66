#pragma once
#include <cstdint>

#include "kiesel/core/real.hpp"

namespace kiesel::nsearch {

// Automatic Verlet skin, after MUSEN: a 1-D search over the skin factor
// (skin = factor * smallest contact radius) for the lowest measured wall
// time per step, rebuild cost included. A trial starts at a rebuild with a
// new factor and ends after enough steps and rebuilds to amortise the
// rebuild; the search walks downhill in log space, reverses and narrows
// its stride when a trial is worse, and reopens periodically because the
// best skin changes as the flow does. Results never depend on the skin
// (sorted contact sums), so tuning from wall-clock time is safe.
class SkinTuner {
public:
    SkinTuner(real start_factor, bool enabled, real min_factor = 0.02, real max_factor = 2.0);

    real factor() const { return factor_; }
    bool enabled() const { return enabled_; }

    // Called after every step with the step's wall time and whether the
    // Verlet lists were rebuilt in it. Returns true when the factor changed:
    // the caller must then rebuild before the next step.
    bool record_step(double seconds, bool rebuilt);

    std::uint64_t trials() const { return trials_; }

    // Continues a resumed run from a factor found before, with a narrow search.
    void resume_at(real factor);

    // Lowers the largest factor allowed (never below the smallest), and the
    // factor itself if it is above: for a memory limit that the lists of a
    // larger skin would break. Applies to a fixed skin too. Results do not
    // depend on the skin, so this costs speed only.
    void cap(real max_factor);
    real max_factor() const { return max_factor_; }
    real min_factor() const { return min_factor_; }

private:
    void finish_trial();

    bool enabled_;
    real factor_, min_factor_, max_factor_;
    real stride_ = 1.5;      // multiplicative step of the factor
    int direction_ = -1;     // -1: try smaller skins first
    double best_cost_ = -1;  // s per step of the last accepted trial
    real best_factor_;
    double trial_seconds_ = 0;
    std::uint64_t trial_steps_ = 0, trial_rebuilds_ = 0, steps_since_converged_ = 0, trials_ = 0;
    bool converged_ = false;
};

}  // namespace kiesel::nsearch
