#pragma once
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_contents.hpp"

namespace kiesel::run {

// The optional data a run of `scene` saves (temperatures, contact aux values, rolling springs),
// from its models: in SWMR mode the results file gets these datasets when it is made, before the
// first frame. The one place that asks the models what they need. Throws InputError for a model
// list the engines cannot run.
io::ResultsContents results_contents_for(const Scene& scene);

}  // namespace kiesel::run
