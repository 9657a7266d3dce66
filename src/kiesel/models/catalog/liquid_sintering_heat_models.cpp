// Liquid bridges, lubrication, sintering and heat conduction models,
// particle-particle and particle-wall (see catalog.hpp).
#include "kiesel/models/catalog.hpp"

namespace kiesel::models {

std::vector<ModelInfo> liquid_sintering_heat_models() {
    std::vector<ModelInfo> list;
    return list;
}

}  // namespace kiesel::models
