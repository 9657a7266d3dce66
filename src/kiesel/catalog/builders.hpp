#pragma once
// What the catalogue files of the built-in models (catalog/<pp|pw|ef|sb>/*.cpp)
// and the plugin loader share: a model parameter by name, the Hertz-Mindlin
// parameters of a material pair (the elastic part of several contact
// models), and the helpers of the models that exist in groups (adhesive,
// sintering, drag fields).
#include <string>
#include <vector>

#include "kiesel/catalog/catalog.hpp"

namespace kiesel::catalog::builders {

inline real value(const PairInputs& in, const char* name) { return in.parameters.at(name); }
inline real value(const FieldInputs& in, const char* name) { return in.parameters.at(name); }
inline real value(const BondMaterialInputs& in, const char* name) { return in.parameters.at(name); }

// ---- solid bonds

// The breakage option of the mechanical bond models: none | combined | separate
// (models::BondBreakage, in that order), combined by default.
ParameterInfo bond_breakage_parameter();
// The bond strengths every mechanical bond model reads (tensile_strength,
// shear_strength, both > 0), and the material's bond viscosity.
std::vector<PropertyInfo> bond_strength_properties();
PropertyInfo bond_viscosity_property();
// The elastic bond's parameters from the bond material: E, G = E / (2 (1 + nu)),
// the strengths and the breakage option (the base of the other bond models).
models::ElasticBond::Params elastic_bond_params(const BondMaterialInputs& in);
// Those five values set in the Params of a law built on the elastic bond (same member names).
template <class P>
void set_elastic_bond_params(const BondMaterialInputs& in, P& p) {
    const models::ElasticBond::Params e = elastic_bond_params(in);
    p.youngs_modulus = e.youngs_modulus;
    p.shear_modulus = e.shear_modulus;
    p.normal_strength = e.normal_strength;
    p.tangential_strength = e.tangential_strength;
    p.breakage = e.breakage;
}
// The Kelvin bond's: the elastic ones, the material's viscosity and the damping_cap parameter
// (kelvin, and thermal, which is a Kelvin bond whose L0 follows the temperature).
models::KelvinBond::Params kelvin_bond_params(const BondMaterialInputs& in);

// Effective moduli, damping and friction of the pair (material a, partner b).
// Restitution 0 (not from a scene file: the reader wants e > 0) is taken as
// its limit, critical damping, instead of log(0).
models::HertzMindlin::Params hertz_mindlin_params(const PairInputs& in);

// Ai et al. (2011)'s viscous damping ratio of the EPSD rolling model.
inline constexpr real kDefaultRollingDamping = 0.3;

// The friction options of the models with a tangential spring and rolling
// resistance: tangential_law (coulomb | musen), rolling_model
// (constant_torque | epsd) and rolling_damping_ratio. Without `tangential`
// only the rolling ones (hertz, which has no dashpot to cap). Appended to
// a model's own parameters.
std::vector<ParameterInfo> with_friction_parameters(std::vector<ParameterInfo> own = {}, bool tangential = true);

// Sets those options of a model's parameters p from the scene's values;
// a model that does not declare them (its parameters lack the names) keeps
// the defaults.
template <class P>
void set_friction_options(const PairInputs& in, P& p) {
    const auto get = [&](const char* name, real fallback) {
        const auto it = in.parameters.find(name);
        return it == in.parameters.end() ? fallback : it->second;
    };
    if constexpr (requires { p.tangential_law; })
        p.tangential_law = static_cast<models::TangentialLaw>(get("tangential_law", 0));
    p.rolling_model = static_cast<models::RollingModel>(get(kRollingModelParameter, 0));
    p.rolling_damping = get("rolling_damping_ratio", kDefaultRollingDamping);
}

// Appended to the law of a particle-wall entry whose wall is a body of the
// wall's material.
std::string wall_note(Family f);

// Work of adhesion of the pair (jkr, popov_jkr) from the materials'
// surface_energy, and that property. With `positive`, w = 0 is an error.
real work_of_adhesion(const PairInputs& in, bool positive);
PropertyInfo adhesion_surface_energy();

// Surface energy of a material pair for the sintering driving force
// (sintering, sintering_temperature), and that property.
real sintering_surface_energy(const PairInputs& in);
PropertyInfo sintering_surface_energy_property();

// The 0/1 switches of the fields: declared with Constraint::Fraction, so
// that only 0 and 1 remain to check.
ParameterInfo switch_parameter(const char* name, real default_value, const char* description);
bool flag(const FieldInputs& in, const char* name);

// Said with the laws of the drag fields: the builder sees no masses, so it cannot check dt.
inline constexpr const char* kStabilityNote =
    "; exact for dt <= m/k (k = |F|/|v|), drag capped at m/dt beyond: keep dt << m/(6 pi mu R)";

// Time constant of Stokes drag, m / (6 pi mu R), or of the rotational drag,
// I / (8 pi mu R^3) = m / (20 pi mu R), when that is on: the explicit step
// resolves the drag only well below it (the drag is capped at m/dt beyond).
double stokes_relaxation_time(real viscosity, bool rotational, real r, real mass);

// Sets m.build_pair or m.build_wall, by m.family, to `build`: a generic
// lambda (const PairInputs&, auto& params) that serves both composite laws,
// which name their members alike (contact_law.hpp). For the plugin loader,
// whose models may be of either family.
template <class Build>
void set_family_builder(ModelInfo& m, Build build) {
    if (m.family == Family::ParticleWall)
        m.build_wall = build;
    else
        m.build_pair = build;
}

}  // namespace kiesel::catalog::builders
