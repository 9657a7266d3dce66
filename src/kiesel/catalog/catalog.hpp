#pragma once
// The catalogue of models a scene may name: names, roles, parameters (units,
// defaults, constraints), the material properties each needs, and how each
// turns scene values into the POD parameters of the composite laws. Used by
// the scene reader (unknown names or parameters are errors listing the valid
// ones), the engines (law_tables), `kiesel models` and the docs. The physics
// lives in the model headers; this is host code only.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/models/bond_law.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"

namespace kiesel::catalog {

enum class Family { ParticleParticle, ParticleWall, ExternalField, SolidBond };

// Contact: the one contact-mechanics model of its family (at most one per
// run; for solid bonds the one mechanical bond model). Additive: added to it.
// Field: an external field.
enum class Role { Contact, Additive, Field };

enum class Constraint { Any, Positive, NonNegative, Fraction };  // Fraction: in [0, 1]

struct ParameterInfo {
    std::string name;
    std::string unit;  // SI; "" for dimensionless
    real default_value = 0;
    std::string description;
    Constraint constraint = Constraint::Any;
    // A choice among named options (e.g. rolling_model: constant_torque | epsd):
    // a scene names one, and the model sees its index here as the value (the
    // default is an index too). Empty for a number.
    std::vector<std::string> choices{};
};

// A named material property (`materials[].properties`) that a model needs.
struct PropertyInfo {
    std::string name;
    std::string unit;
    std::string description;
};

// What a builder sees for one material pair: particle material a, partner
// material b (a particle's or the wall's), their interaction, and the
// model's parameter values (every one present: the reader applies defaults).
struct PairInputs {
    const Material& a;
    const Material& b;
    const Interaction& interaction;
    const std::map<std::string, real>& parameters;
};

// What a solid-bond builder sees for one bond material: the material (its
// youngs_modulus, poisson_ratio and bond properties) and the model's
// parameter values (every one present).
struct BondMaterialInputs {
    const Material& material;
    const std::map<std::string, real>& parameters;
};

struct FieldInputs {
    const std::map<std::string, real>& parameters;
    std::uint64_t seed;  // the scene's seed, for random fields
    Vec3 gravity;        // m/s^2, the scene's (for buoyancy)
};

struct ModelInfo {
    std::string name{};
    Family family = Family::ParticleParticle;
    Role role = Role::Contact;
    std::string law{};  // one line
    std::vector<ParameterInfo> parameters{};
    std::vector<PropertyInfo> material_properties{};
    bool uses_temperature = false;    // reads particle temperatures
    bool exchanges_heat = false;      // changes them: materials need `heat_capacity`
    bool uses_aux = false;            // keeps PairHistory::aux (saved for restarts)
    bool device = true;               // runs in the device engine (false for plugins)
    bool bonded_pairs_touch = false;  // solid_bond models: bonded pairs keep their contact force (liquid bonds)
    std::string reference{};          // for `kiesel models` and docs
    std::function<void(const PairInputs&, models::PairLaw::Params&)> build_pair{};
    std::function<void(const PairInputs&, models::WallLaw::Params&)> build_wall{};
    std::function<void(const FieldInputs&, models::FieldLaw::Params&)> build_field{};
    std::function<void(const BondMaterialInputs&, models::SolidBondLaw::Params&)> build_bond{};
    // Largest time step (s) at which an explicit step resolves this field for a
    // particle of the given radius (m) and mass (kg), e.g. a drag relaxation
    // time; empty or +inf: no limit. The scene checks warn when it is exceeded.
    std::function<double(const FieldInputs&, real radius, real mass)> time_step_limit{};
};

// Built-in models (in the order of models/model_list.hpp), then the plugins
// registered so far.
const std::vector<ModelInfo>& model_catalog();
const ModelInfo* find_model(Family family, std::string_view name);
// Adds a model (a plugin's); throws std::runtime_error on a name clash.
void register_model(ModelInfo info);

// What a scene's models need the particles to carry, from the catalogue's
// flags (uses_temperature, exchanges_heat, uses_aux) and the rolling model
// chosen (keeps_rolling_history): the same as the engines' law tables say,
// without building them (for the results writer's datasets). Names the
// catalogue does not know are skipped (the scene reader rejects them).
struct Needs {
    bool temperatures = false;  // a model reads or changes particle temperatures
    bool aux = false;           // a contact model keeps PairHistory::aux (saved for restarts)
    bool rolling = false;       // a contact model keeps PairHistory::rolling (saved for restarts)
};
Needs needs(const Scene& scene);

// The choice parameter of the rolling resistance and its option with a rolling
// spring (catalog/builders.hpp `with_friction_parameters`).
inline constexpr const char* kRollingModelParameter = "rolling_model";
inline constexpr const char* kRollingSpringOption = "epsd";

// Whether a model named by `spec` keeps PairHistory::rolling: it has the
// choice parameter `rolling_model` and the scene chose `epsd` (or that is its
// default). A rule on the parameter, not a per-model flag: every model with the
// shared friction parameters follows it.
bool keeps_rolling_history(const ModelInfo& info, const ModelSpec& spec);

std::string family_name(Family f);          // "particle_particle", "particle_wall", "external_fields", "solid_bond"
std::string constraint_text(Constraint c);  // "> 0", ...
// The index of `option` among a choice parameter's options; -1 if it is not one.
int choice_index(const ParameterInfo& p, std::string_view option);
bool satisfies(Constraint c, real value);

// The value of a material property a model declared in material_properties
// (the scene reader has checked that it is there).
real material_property(const Material& m, const std::string& name);

}  // namespace kiesel::catalog
