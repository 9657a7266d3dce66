#include "kiesel/catalog/catalog.hpp"

#include <mutex>
#include <stdexcept>

namespace kiesel::models {
namespace {

std::vector<ModelInfo>& registry() {
    static std::vector<ModelInfo> models = [] {
        std::vector<ModelInfo> all;
        for (auto&& list :
             {hertz_mindlin_models(), elastic_adhesive_models(), liquid_sintering_heat_models(), field_models()})
            all.insert(all.end(), list.begin(), list.end());
        return all;
    }();
    return models;
}

std::mutex& registry_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace

const std::vector<ModelInfo>& model_catalog() { return registry(); }

const ModelInfo* find_model(Family family, std::string_view name) {
    for (const auto& m : registry())
        if (m.family == family && m.name == name) return &m;
    return nullptr;
}

void register_model(ModelInfo info) {
    const std::lock_guard<std::mutex> lock(registry_mutex());
    if (find_model(info.family, info.name))
        throw std::runtime_error("a " + family_name(info.family) + " model named '" + info.name + "' exists already");
    registry().push_back(std::move(info));
}

std::string family_name(Family f) {
    switch (f) {
        case Family::ParticleParticle:
            return "particle_particle";
        case Family::ParticleWall:
            return "particle_wall";
        case Family::ExternalField:
            return "external_fields";
    }
    return "?";
}

std::string constraint_text(Constraint c) {
    switch (c) {
        case Constraint::Positive:
            return "> 0";
        case Constraint::NonNegative:
            return ">= 0";
        case Constraint::Fraction:
            return "in [0, 1]";
        case Constraint::Any:
            break;
    }
    return "any value";
}

bool satisfies(Constraint c, real v) {
    switch (c) {
        case Constraint::Positive:
            return v > 0;
        case Constraint::NonNegative:
            return v >= 0;
        case Constraint::Fraction:
            return v >= 0 && v <= 1;
        case Constraint::Any:
            break;
    }
    return v == v;  // any finite or infinite value, not NaN
}

real material_property(const Material& m, const std::string& name) {
    const auto it = m.properties.find(name);
    if (it == m.properties.end())
        throw std::logic_error("material '" + m.name + "' lacks property '" + name + "' (scene reader should check)");
    return it->second;
}

}  // namespace kiesel::models
