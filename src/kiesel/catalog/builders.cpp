#include "kiesel/catalog/builders.hpp"

#include <cmath>
#include <stdexcept>

#include "kiesel/core/constants.hpp"

namespace kiesel::catalog::builders {

models::HertzMindlin::Params hertz_mindlin_params(const PairInputs& in) {
    models::HertzMindlin::Params p = models::make_hertz_mindlin_params(
        in.a.youngs_modulus, in.a.poisson_ratio, in.b.youngs_modulus, in.b.poisson_ratio, in.interaction.restitution,
        in.interaction.sliding_friction, in.interaction.rolling_friction);
    if (!(in.interaction.restitution > 0)) p.beta = -1;
    set_friction_options(in, p);
    return p;
}

std::vector<ParameterInfo> with_friction_parameters(std::vector<ParameterInfo> out, bool tangential) {
    if (tangential)
        out.push_back({.name = "tangential_law",
                       .unit = "",
                       .description = "coulomb: Coulomb's law on the whole tangential force (spring + dashpot), "
                                      "non-tensile load; musen: MUSEN's (cap on the spring alone, dashpot added "
                                      "while sticking, load |F_n| with damping), to reproduce MUSEN results",
                       .choices = {"coulomb", "musen"}});
    out.push_back({.name = kRollingModelParameter,
                   .unit = "",
                   .description = "constant_torque: |M_r| = mu_r L R* against the relative spin, never reversing "
                                  "it within a step (Ai et al. 2011 model A); epsd: elastic-plastic spring-dashpot "
                                  "(Ai et al. 2011 model C), its spring moment kept as contact history",
                   .choices = {"constant_torque", kRollingSpringOption}});
    out.push_back({"rolling_damping_ratio", "", kDefaultRollingDamping,
                   "viscous damping ratio eta_r of the epsd rolling dashpot (unused by constant_torque)",
                   Constraint::NonNegative});
    return out;
}

std::string wall_note(Family f) { return f == Family::ParticleWall ? "; wall as a rigid body of its material" : ""; }

// As MUSEN combines it: w = sqrt(gamma_a gamma_b), which is each material's
// own value for a like pair and puts it where JKR has w (so the pull-off
// force of two like spheres is 1.5 pi gamma R*).
real work_of_adhesion(const PairInputs& in, bool positive) {
    const real ga = material_property(in.a, "surface_energy"), gb = material_property(in.b, "surface_energy");
    if (!(ga >= 0) || !(gb >= 0)) throw std::invalid_argument("surface_energy must be >= 0");
    const real w = std::sqrt(ga * gb);
    if (positive && !(w > 0)) throw std::invalid_argument("popov_jkr needs surface_energy > 0 on both materials");
    return w;
}

PropertyInfo adhesion_surface_energy() {
    return {"surface_energy", "J/m^2",
            "surface energy gamma, used as JKR's work of adhesion (pair: sqrt(gamma_a gamma_b))"};
}

// The mean of the two (equal materials: the material's own).
real sintering_surface_energy(const PairInputs& in) {
    return 0.5 * (material_property(in.a, "surface_energy") + material_property(in.b, "surface_energy"));
}

PropertyInfo sintering_surface_energy_property() {
    return {"surface_energy", "J/m^2", "surface energy gamma_s (pair: mean of the two)"};
}

ParameterInfo switch_parameter(const char* name, real default_value, const char* description) {
    return {name, "", default_value, std::string(description) + " (0 or 1)", Constraint::Fraction};
}

bool flag(const FieldInputs& in, const char* name) {
    const real v = value(in, name);
    if (v != 0 && v != 1) throw std::invalid_argument(std::string("parameter '") + name + "' must be 0 or 1");
    return v == 1;
}

double stokes_relaxation_time(real viscosity, bool rotational, real r, real mass) {
    const real translational = mass / (6 * kPi * viscosity * r);
    return rotational ? translational * 6.0 / 20.0 : translational;
}

ParameterInfo bond_breakage_parameter() {
    return {"breakage",
            "",
            1,
            "when the bond breaks: none; combined: sigma_n + sigma_b >= tensile_strength or tau_t + tau_o >= "
            "shear_strength (Potyondy & Cundall 2004); separate: each stress against its strength alone",
            Constraint::Any,
            {"none", "combined", "separate"}};
}

std::vector<PropertyInfo> bond_strength_properties() {
    return {{"tensile_strength", "Pa", "normal (tensile) strength of the bond"},
            {"shear_strength", "Pa", "tangential (shear) strength of the bond"}};
}

PropertyInfo bond_viscosity_property() { return {"viscosity", "Pa s", "dynamic viscosity of the bond material"}; }

models::ElasticBond::Params elastic_bond_params(const BondMaterialInputs& in) {
    models::ElasticBond::Params p;
    p.youngs_modulus = in.material.youngs_modulus;
    p.shear_modulus = in.material.youngs_modulus / (2 * (1 + in.material.poisson_ratio));
    p.normal_strength = material_property(in.material, "tensile_strength");
    p.tangential_strength = material_property(in.material, "shear_strength");
    p.breakage = static_cast<models::BondBreakage>(value(in, "breakage"));
    return p;
}

models::KelvinBond::Params kelvin_bond_params(const BondMaterialInputs& in) {
    models::KelvinBond::Params p;
    set_elastic_bond_params(in, p);
    p.viscosity = material_property(in.material, "viscosity");
    p.damping_cap = value(in, "damping_cap");
    return p;
}

}  // namespace kiesel::catalog::builders
