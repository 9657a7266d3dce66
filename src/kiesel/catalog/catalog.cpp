#include "kiesel/catalog/catalog.hpp"

#include <mutex>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "kiesel/catalog/entry.hpp"

namespace kiesel::catalog {
namespace {

using models::FieldLaw;
using models::PairLaw;
using models::SolidBondLaw;
using models::WallLaw;

// An entry's ModelInfo with what the model list says of it.
ModelInfo placed(ModelInfo m, const char* name, Family family, Role role) {
    m.name = name;
    m.family = family;
    m.role = role;
    return m;
}

template <class Law>
auto& builder_of(ModelInfo& m) {
    if constexpr (std::is_same_v<Law, PairLaw>)
        return m.build_pair;
    else
        return m.build_wall;
}

// A contact model of Law's family: its builder selects it (kind) and sets its member.
template <class Law, class Model, auto kKind, auto kMember>
ModelInfo contact_model(Family family) {
    Entry<Model> e = entry(Tag<Model>{}, family);
    ModelInfo m = placed(std::move(e.info), Model::kName, family, Role::Contact);
    builder_of<Law>(m) = [params = e.params](const PairInputs& in, typename Law::Params& p) {
        p.kind = kKind;
        p.*kMember = params(in);
    };
    return m;
}

// An additive model of Law's family: its builder switches it on (kUse) and sets its member.
template <class Law, class Model, auto kUse, auto kMember>
ModelInfo additive_model(Family family) {
    Entry<Model> e = entry(Tag<Model>{}, family);
    ModelInfo m = placed(std::move(e.info), Model::kName, family, Role::Additive);
    builder_of<Law>(m) = [params = e.params](const PairInputs& in, typename Law::Params& p) {
        p.*kUse = true;
        p.*kMember = params(in);
    };
    return m;
}

// An external field: as an additive model, once per scene.
template <class Model, auto kUse, auto kMember>
ModelInfo field_model() {
    Entry<Model, FieldInputs> e = entry(Tag<Model>{});
    ModelInfo m = placed(std::move(e.info), Model::kName, Family::ExternalField, Role::Field);
    m.build_field = [params = e.params](const FieldInputs& in, FieldLaw::Params& p) {
        if (p.*kUse) throw std::invalid_argument(std::string("'") + Model::kName + "' is named twice");
        p.*kUse = true;
        p.*kMember = params(in);
    };
    return m;
}

// A solid-bond model: the mechanical one selects itself (kind), an additive one switches itself on.
template <class Model, auto kKind, auto kMember>
ModelInfo bond_model() {
    Entry<Model, BondMaterialInputs> e = entry(Tag<Model>{});
    ModelInfo m = placed(std::move(e.info), Model::kName, Family::SolidBond, Role::Contact);
    m.build_bond = [params = e.params](const BondMaterialInputs& in, models::SolidBondLaw::Params& p) {
        p.kind = kKind;
        p.*kMember = params(in);
    };
    return m;
}
template <class Model, auto kUse, auto kMember>
ModelInfo bond_additive_model() {
    Entry<Model, BondMaterialInputs> e = entry(Tag<Model>{});
    ModelInfo m = placed(std::move(e.info), Model::kName, Family::SolidBond, Role::Additive);
    m.build_bond = [params = e.params](const BondMaterialInputs& in, models::SolidBondLaw::Params& p) {
        p.*kUse = true;
        p.*kMember = params(in);
    };
    return m;
}

// The lists' ids are the models' scene names.
#define KIESEL_X_NAME_CHECK(Type, id) \
    static_assert(std::string_view(#id) == models::Type::kName, "model_list.hpp: " #id " is not " #Type "::kName");
KIESEL_PP_MODELS(KIESEL_X_NAME_CHECK, KIESEL_X_NAME_CHECK)
KIESEL_PW_MODELS(KIESEL_X_NAME_CHECK, KIESEL_X_NAME_CHECK)
KIESEL_FIELD_MODELS(KIESEL_X_NAME_CHECK)
KIESEL_SB_MODELS(KIESEL_X_NAME_CHECK, KIESEL_X_NAME_CHECK)
#undef KIESEL_X_NAME_CHECK

// clang-format off
#define KIESEL_X_PP_CONTACT(Type, id) \
    contact_model<PairLaw, models::Type, PairLaw::Kind::id, &PairLaw::Params::id>(Family::ParticleParticle),
#define KIESEL_X_PP_ADDITIVE(Type, id) \
    additive_model<PairLaw, models::Type, &PairLaw::Params::use_##id, &PairLaw::Params::id>(Family::ParticleParticle),
#define KIESEL_X_PW_CONTACT(Type, id) \
    contact_model<WallLaw, models::Type, WallLaw::Kind::id, &WallLaw::Params::id>(Family::ParticleWall),
#define KIESEL_X_PW_ADDITIVE(Type, id) \
    additive_model<WallLaw, models::Type, &WallLaw::Params::use_##id, &WallLaw::Params::id>(Family::ParticleWall),
#define KIESEL_X_FIELD(Type, id) \
    field_model<models::Type, &FieldLaw::Params::use_##id, &FieldLaw::Params::id>(),
#define KIESEL_X_SB(Type, id) \
    bond_model<models::Type, SolidBondLaw::Kind::id, &SolidBondLaw::Params::id>(),
#define KIESEL_X_SB_ADDITIVE(Type, id) \
    bond_additive_model<models::Type, &SolidBondLaw::Params::use_##id, &SolidBondLaw::Params::id>(),
// clang-format on

// Every model of the lists, in their order; then the plugins (register_model).
std::vector<ModelInfo>& registry() {
    // clang-format off
    static std::vector<ModelInfo> models{
        KIESEL_PP_MODELS(KIESEL_X_PP_CONTACT, KIESEL_X_PP_ADDITIVE)
        KIESEL_PW_MODELS(KIESEL_X_PW_CONTACT, KIESEL_X_PW_ADDITIVE)
        KIESEL_FIELD_MODELS(KIESEL_X_FIELD)
        KIESEL_SB_MODELS(KIESEL_X_SB, KIESEL_X_SB_ADDITIVE)
    };
    // clang-format on
    return models;
}

#undef KIESEL_X_PP_CONTACT
#undef KIESEL_X_PP_ADDITIVE
#undef KIESEL_X_PW_CONTACT
#undef KIESEL_X_PW_ADDITIVE
#undef KIESEL_X_FIELD
#undef KIESEL_X_SB
#undef KIESEL_X_SB_ADDITIVE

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

Needs needs(const Scene& scene) {
    Needs n;
    const auto note = [&n](Family family, const std::vector<ModelSpec>& specs) {
        for (const ModelSpec& spec : specs)
            if (const ModelInfo* m = find_model(family, spec.name)) {
                n.temperatures = n.temperatures || m->uses_temperature || m->exchanges_heat;
                n.aux = n.aux || m->uses_aux;
                n.rolling = n.rolling || keeps_rolling_history(*m, spec);
            }
    };
    note(Family::ParticleParticle, scene.particle_particle);
    note(Family::ParticleWall, scene.particle_wall);
    note(Family::ExternalField, scene.external_fields);
    if (!scene.bonds.empty()) note(Family::SolidBond, scene.solid_bond);
    return n;
}

bool keeps_rolling_history(const ModelInfo& info, const ModelSpec& spec) {
    for (const ParameterInfo& p : info.parameters) {
        if (p.name != kRollingModelParameter) continue;
        const int spring = choice_index(p, kRollingSpringOption);
        const auto it = spec.parameters.find(p.name);
        const real value = it == spec.parameters.end() ? p.default_value : it->second;
        return spring >= 0 && value == spring;
    }
    return false;
}

std::string family_name(Family f) {
    switch (f) {
        case Family::ParticleParticle:
            return "particle_particle";
        case Family::ParticleWall:
            return "particle_wall";
        case Family::ExternalField:
            return "external_fields";
        case Family::SolidBond:
            return "solid_bond";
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

int choice_index(const ParameterInfo& p, std::string_view option) {
    for (std::size_t k = 0; k < p.choices.size(); ++k)
        if (p.choices[k] == option) return static_cast<int>(k);
    return -1;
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

}  // namespace kiesel::catalog
