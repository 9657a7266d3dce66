#pragma once
// The time step a scene's materials and particles allow, for callers above the run library (the
// GUI's scene editor) that may not reach into sim/: the Rayleigh time and the largest step the
// scene checks accept without a warning (sim/stability.hpp, sim/scene_checks.cpp).
#include "kiesel/core/scene.hpp"
#include "kiesel/sim/stability.hpp"

namespace kiesel::run {

struct TimeStepAdvice {
    double rayleigh_time;  // s; +infinity when the scene has no particles at the start
    double fraction;       // of rayleigh_time the checks accept (0.2)
    double largest_step;   // s; fraction * rayleigh_time
};

inline TimeStepAdvice time_step_advice(const Scene& scene) {
    const double tr = sim::rayleigh_time(scene);
    return {tr, sim::kMaxRayleighFraction, sim::kMaxRayleighFraction * tr};
}

}  // namespace kiesel::run
