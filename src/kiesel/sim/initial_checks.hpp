#pragma once
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// What is wrong with the initial state before a run starts: overlapping
// particles (the largest overlap is named), particles outside the domain,
// particles cutting into walls. Overlaps past a few per cent of the radius
// are warnings (generated packings often start so), past the blow-up limit
// (kMaxOverlapFraction) errors: such a run would explode in its first steps.
struct InitialCheck {
    std::vector<std::string> warnings;
    std::vector<std::string> errors;
};

InitialCheck check_initial_state(const Scene& scene, int threads = 0);

}  // namespace kiesel::sim
