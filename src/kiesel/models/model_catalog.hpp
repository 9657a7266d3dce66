#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace kiesel::models {

// Metadata of the contact models a scene may name: used to validate scene
// files (unknown names and parameters are errors listing the valid ones),
// by `kiesel models`, and by the docs. The physics itself lives in the
// per-model headers (pp/, pw/).
struct ParameterInfo {
    std::string name;
    std::string unit;
    double default_value;
    std::string description;
};

enum class Family { ParticleParticle, ParticleWall };

struct ModelInfo {
    std::string name;
    Family family;
    std::string law;  // one line
    std::vector<ParameterInfo> parameters;
};

inline const std::vector<ModelInfo>& model_catalog() {
    static const std::vector<ModelInfo> catalog = {
        {"hertz_mindlin", Family::ParticleParticle,
         "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb cap, "
         "constant-torque rolling resistance",
         {}},
        {"hertz_mindlin", Family::ParticleWall,
         "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb cap, "
         "constant-torque rolling resistance; wall as a rigid body of its material",
         {}},
    };
    return catalog;
}

inline const ModelInfo* find_model(Family family, std::string_view name) {
    for (const auto& m : model_catalog())
        if (m.family == family && m.name == name) return &m;
    return nullptr;
}

inline std::string family_name(Family f) {
    return f == Family::ParticleParticle ? "particle_particle" : "particle_wall";
}

}  // namespace kiesel::models
