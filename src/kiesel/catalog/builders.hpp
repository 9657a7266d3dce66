#pragma once
// What the catalogue's tables (catalog/*_models.cpp, the plugin loader)
// share: a model parameter by name, the Hertz-Mindlin parameters of a
// material pair (the elastic part of several contact models), and one
// builder for both families.
#include <string>

#include "kiesel/catalog/catalog.hpp"

namespace kiesel::models::builders {

inline real value(const PairInputs& in, const char* name) { return in.parameters.at(name); }
inline real value(const FieldInputs& in, const char* name) { return in.parameters.at(name); }

// Effective moduli, damping and friction of the pair (material a, partner b).
// Restitution 0 (not from a scene file: the reader wants e > 0) is taken as
// its limit, critical damping, instead of log(0).
inline HertzMindlin::Params hertz_mindlin_params(const PairInputs& in) {
    HertzMindlin::Params p = make_hertz_mindlin_params(
        in.a.youngs_modulus, in.a.poisson_ratio, in.b.youngs_modulus, in.b.poisson_ratio, in.interaction.restitution,
        in.interaction.sliding_friction, in.interaction.rolling_friction);
    if (!(in.interaction.restitution > 0)) p.beta = -1;
    return p;
}

// Appended to the law of a particle-wall entry whose wall is a body of the
// wall's material.
inline std::string wall_note(Family f) {
    return f == Family::ParticleWall ? "; wall as a rigid body of its material" : "";
}

// Sets m.build_pair or m.build_wall, by m.family, to `build`: a generic
// lambda (const PairInputs&, auto& params) that serves both composite laws,
// which name their models alike (contact_law.hpp), e.g.
//   p.kind = decltype(p.kind)::jkr; p.jkr = ...;
// It is compiled for both laws, so only for models that both have.
template <class Build>
void set_family_builder(ModelInfo& m, Build build) {
    if (m.family == Family::ParticleWall)
        m.build_wall = build;
    else
        m.build_pair = build;
}

}  // namespace kiesel::models::builders
