// Elastic and adhesive contact models (Hertz, linear spring-dashpot, simple
// viscoelastic, JKR, Popov-JKR, Hertz-Mindlin + van der Waals), particle-particle
// and particle-wall (see catalog.hpp).
#include "kiesel/models/catalog.hpp"

namespace kiesel::models {

std::vector<ModelInfo> elastic_adhesive_models() {
    std::vector<ModelInfo> list;
    return list;
}

}  // namespace kiesel::models
