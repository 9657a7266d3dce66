#pragma once
#include <cstdint>

#include "kiesel/core/real.hpp"

namespace kiesel::nsearch {

// Automatic Verlet skin, after MUSEN: a 1-D search over the skin factor
// (skin = factor * smallest contact radius) for the lowest measured wall
// time per step, rebuild cost included. A trial starts at a rebuild with a
// new factor and ends after enough steps and rebuilds to amortise the
// rebuild. The search walks downhill in log space: each step that pays widens
// the stride (squared, up to kMaxStride), a worse candidate first sends it the
// other way at the same stride, and only a candidate worse on both sides (or
// worse on the side it has not come from) narrows the stride. Results never
// depend on the skin (sorted contact sums), so tuning from wall-clock time is
// safe. (Narrowed at the first worse candidate, the search climbed from its
// start at 0.1 in strides of 1.22, three trials of 200 steps or more each: the
// hopper example, whose best factor is near 1, ran its 8,000 steps at 0.1-0.2
// and took 3.8-4.0 s against 2.6-3.1 s at a fixed 0.8.) A search still under way
// whose best factor's cost has moved by a third since its stride was set wide
// widens it to the start's again: the flow has changed, and so has the best
// skin (the hopper's step cost grows tenfold in its first 2,000 steps, while
// the particles start to fall: narrowed in them, the search crept at strides of
// 1.05-1.1 for the rest of the run).
//
// The cost of a step drifts as the flow changes (a column that lands makes contacts, a falling
// one rebuilds ever more often), so a candidate is never compared with a trial long past: each
// candidate trial runs between two reference trials of the best factor so far, and is judged
// against their mean, which cancels a linear drift. (Compared one after another, the trials of
// bench B1, whose cost per step grows fourfold over the run, ended at skins from 0.044 to 0.1 mm
// from run to run, and the run took 75 to 102 s.) Once converged, the tuner keeps timing windows
// of the best factor and searches again when a window's cost has moved by more than a third, as
// the best skin moves with the flow; and after kReopenSteps in any case.
//
// The first steps of a run (and of a resumed one) are a warm-up that is not timed for the search:
// they hold the first lists, the rebuild that sorts the particles one step later, and the first
// touches of fresh memory, 20-30 times a plain step each. Timed, they made the first trial of the
// start factor look 25 times dearer than it was (bench B2: 24 ms a step against 0.93 ms), so that
// the first candidate won whatever it cost.
class SkinTuner {
public:
    SkinTuner(real start_factor, bool enabled, real min_factor = 0.02, real max_factor = 2.0);

    real factor() const { return factor_; }
    // The cheapest factor found so far (factor() is a candidate's while one is on trial).
    real best_factor() const { return best_factor_; }
    bool enabled() const { return enabled_; }

    // Called after every step with the step's wall time and whether the
    // Verlet lists were rebuilt in it. Returns true when the caller must rebuild
    // before the next step: the factor changed, or a trial starts that must time a rebuild.
    // `timed` false: the step counts (towards the trial's length and its rebuild interval) but
    // its time does not, as it measured something else: the CPU engine's steps that probe
    // another thread count (sim/cpu/thread_tuner.hpp), which beside a busy process took several
    // times as long and made the hopper example's skin trials pick a factor with 3.5 times the
    // rebuilds.
    bool record_step(double seconds, bool rebuilt, bool timed = true);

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
    void reopen(double reference_cost);
    void propose();  // the next candidate from best_factor_ along direction_ by stride_

    // What the trial under way measures: nothing (the warm-up), the best factor before a
    // candidate, a candidate, the best factor after it, or (converged) a window of the best factor.
    enum class Trial { Warmup, Before, Candidate, After, Watch };

    bool enabled_;
    real factor_, min_factor_, max_factor_;
    real stride_ = 1.5;   // multiplicative step of the factor
    int direction_ = -1;  // -1: try smaller skins first
    // The side opposite direction_, at this stride from the best factor, is known to be worse:
    // tried and worse, or the side the search came from.
    bool other_side_worse_ = false;
    // The best factor's cost when the stride was last set wide; < 0: not yet. A search whose best
    // has since cost a third more or less searches wide again (below).
    double search_cost_ = -1;
    real best_factor_;
    real candidate_factor_ = 0;
    Trial trial_ = Trial::Warmup;
    double before_cost_ = -1, candidate_cost_ = -1;  // s per step
    double watch_cost_ = -1;                         // s per step of the best factor at convergence
    // The trial's steps without and with a rebuild, and where its first and last rebuild fell:
    // its cost is the plain step plus the rebuild's extra time over the mean interval between
    // rebuilds (trial_cost), not the trial's mean, which counts two rebuilds in 200 steps for
    // any interval from 100 to 199 steps and so favoured the smaller skin there.
    double plain_seconds_ = 0, rebuild_seconds_ = 0;      // of the timed steps
    std::uint64_t timed_plain_ = 0, timed_rebuilds_ = 0;  // their numbers
    std::uint64_t first_rebuild_ = 0, last_rebuild_ = 0;
    std::uint64_t trial_steps_ = 0, trial_rebuilds_ = 0, steps_since_converged_ = 0, trials_ = 0;
    double trial_cost() const;
    void start_trial();
};

}  // namespace kiesel::nsearch
