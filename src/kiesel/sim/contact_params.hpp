#pragma once
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/models/pp/hertz_mindlin.hpp"

namespace kiesel::sim {

// Hertz-Mindlin parameters of every ordered material pair, row-major
// [a * materials + b]; the same table serves particle-wall contacts, where
// b is the wall's material.
inline std::vector<models::HertzMindlin::Params> make_pair_params(const Scene& scene) {
    const std::size_t nm = scene.materials.size();
    std::vector<models::HertzMindlin::Params> params(nm * nm);
    for (std::size_t a = 0; a < nm; ++a)
        for (std::size_t b = 0; b < nm; ++b) {
            const Material &ma = scene.materials[a], &mb = scene.materials[b];
            const Interaction& in = scene.interactions.get(static_cast<int>(a), static_cast<int>(b));
            params[a * nm + b] =
                models::make_hertz_mindlin_params(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus,
                                                  mb.poisson_ratio, in.restitution, in.sliding_friction,
                                                  in.rolling_friction);
        }
    return params;
}

}  // namespace kiesel::sim
