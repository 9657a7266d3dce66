// External-field models of the catalogue (see catalog.hpp).
#include "kiesel/models/catalog.hpp"

namespace kiesel::models {

std::vector<ModelInfo> field_models() {
    std::vector<ModelInfo> list;
    return list;
}

}  // namespace kiesel::models
