// Liquid bridges, lubrication, sintering and heat conduction models,
// particle-particle and particle-wall (see catalog.hpp).
#include <cmath>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::models {
namespace {

using builders::value;

// Surface energy of a material pair for the sintering driving force: the
// mean of the two (equal materials: the material's own).
real pair_surface_energy(const PairInputs& in) {
    return 0.5 * (material_property(in.a, "surface_energy") + material_property(in.b, "surface_energy"));
}

const PropertyInfo kSurfaceEnergy{"surface_energy", "J/m^2", "surface energy gamma_s (pair: mean of the two)"};
const PropertyInfo kConductivity{"thermal_conductivity", "W/(m K)",
                                 "thermal conductivity (pair: harmonic mean 2 k1 k2 / (k1 + k2))"};

std::vector<ParameterInfo> liquid_parameters() {
    return {
        {"bridge_volume", "m^3", 1e-12, "liquid volume V of one bridge", Constraint::Positive},
        {"surface_tension", "N/m", 0.072, "surface tension of the liquid (default: water)", Constraint::NonNegative},
        {"contact_angle", "deg", 20, "contact angle theta, in [0, 180]", Constraint::NonNegative},
        {"viscosity", "Pa s", 1e-3, "dynamic viscosity of the liquid (default: water)", Constraint::NonNegative},
        {"min_gap", "m", 1e-6, "smallest film thickness of the viscous terms (also while touching)",
         Constraint::Positive},
    };
}

HertzMindlinLiquid::Params liquid_params(const PairInputs& in) {
    HertzMindlinLiquid::Params p;
    p.solid = builders::hertz_mindlin_params(in);
    const real theta_deg = value(in, "contact_angle");
    if (theta_deg > 180) throw std::invalid_argument("contact_angle must be in [0, 180] degrees");
    const real theta = theta_deg * M_PI / 180;
    p.bridge_volume = value(in, "bridge_volume");
    p.surface_tension = value(in, "surface_tension");
    p.cos_contact_angle = std::cos(theta);
    p.rupture_distance = (1 + 0.5 * theta) * std::cbrt(p.bridge_volume);  // Lian et al. 1993
    p.viscosity = value(in, "viscosity");
    p.min_gap = value(in, "min_gap");
    return p;
}

const char* kLiquidLaw =
    "Hertz-Mindlin + pendular liquid bridge of volume V formed on contact: capillary "
    "F = 4 pi R* gamma cos(theta) (1 - s / sqrt(s^2 + V/(pi R*))), viscous 6 pi eta R*^2 v_n / h and "
    "6 pi eta R* (8/15 ln(R*/h) + 0.9588) v_t (h >= min_gap), rupture at s > (1 + theta/2) V^(1/3)";
const char* kLiquidReference =
    "Rabinovich et al. 2005; Lian, Thornton & Adams 1993; Goldman, Cox & Brenner 1967; MUSEN "
    "ModelPPHertzMindlinLiquid";

}  // namespace

std::vector<ModelInfo> liquid_sintering_heat_models() {
    std::vector<ModelInfo> list;
    for (const Family family : {Family::ParticleParticle, Family::ParticleWall}) {
        const bool pw = family == Family::ParticleWall;
        ModelInfo m;
        m.name = "hertz_mindlin_liquid";
        m.family = family;
        m.role = Role::Contact;
        m.law = std::string(kLiquidLaw) + (pw ? " (R* = R against the wall); needs contact_radius >= radius + "
                                                "rupture distance"
                                              : "; needs contact_radius >= radius + rupture distance / 2");
        m.parameters = liquid_parameters();
        m.uses_aux = true;
        m.reference = std::string(kLiquidReference) + (pw ? ", ModelPWHertzMindlinLiquid" : "");
        builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
            p.kind = decltype(p.kind)::hertz_mindlin_liquid;
            p.hertz_mindlin_liquid = liquid_params(in);
        });
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "lubrication";
        m.family = Family::ParticleParticle;
        m.role = Role::Additive;
        m.law =
            "lubrication F = -eta (X v_n n + Y v_t), Jeffrey-Onishi X11A ~ 6 pi R*^2/h + log term, "
            "Y11A ~ ln(1/xi), gap held at min_gap below it, zero beyond max_gap; needs contact_radius >= "
            "radius + max_gap / 2";
        m.parameters = {
            {"viscosity", "Pa s", 1e-3, "dynamic viscosity of the fluid (default: water)", Constraint::NonNegative},
            {"min_gap", "m", 1e-6, "inner cutoff: smaller gaps (and contacts) use this gap", Constraint::Positive},
            {"max_gap", "m", 1e-4, "outer cutoff: no force at larger gaps", Constraint::Positive},
        };
        m.reference = "Jeffrey & Onishi 1984; Cheal & Ness 2018; MUSEN ModelPPChealNess";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            p.use_lubrication = true;
            p.lubrication.viscosity = value(in, "viscosity");
            p.lubrication.min_gap = value(in, "min_gap");
            p.lubrication.max_gap = value(in, "max_gap");
            if (p.lubrication.max_gap < p.lubrication.min_gap)
                throw std::invalid_argument("max_gap must not be smaller than min_gap");
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "sintering";
        m.family = Family::ParticleParticle;
        m.role = Role::Contact;
        m.law =
            "Bouvard-McMeeking viscous sintering: F = -(9/4) pi R* gamma_s n - pi a^4/(8 Delta) v_n n "
            "- eta pi a^2 (2R*)^2/(8 Delta) v_t, a^2 = 4 R* d; stiff: dt < 2 m* 8 Delta / (pi a^4)";
        m.parameters = {
            {"diffusion", "m^5/(N s)", 1.28e-34, "grain-boundary diffusion parameter Delta = Omega delta_b D_b / (k T)",
             Constraint::Positive},
            {"viscous_parameter", "", 0.01, "tangential viscosity factor eta", Constraint::NonNegative},
        };
        m.material_properties = {kSurfaceEnergy};
        m.reference = "Bouvard & McMeeking 1996; MUSEN ModelPPSintering";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            p.kind = PairLaw::Kind::sintering;
            p.sintering.surface_energy = pair_surface_energy(in);
            p.sintering.diffusion = value(in, "diffusion");
            p.sintering.viscous_parameter = value(in, "viscous_parameter");
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "sintering_temperature";
        m.family = Family::ParticleParticle;
        m.role = Role::Contact;
        m.law =
            "sintering with Delta(T) = Omega delta_b D_0 exp(-Q/(R T)) / (k_B T) at the pair's mean "
            "temperature while T >= min_temperature and d < max_overlap_ratio 2 R*; otherwise Hertz-Mindlin "
            "from the sintered overlap";
        m.parameters = {
            {"grain_boundary_diffusion", "m^3/s", 1.3e-8,
             "grain-boundary thickness times diffusion prefactor delta_b D_0", Constraint::Positive},
            {"atomic_volume", "m^3", 8.47e-30, "atomic volume Omega", Constraint::Positive},
            {"activation_energy", "J/mol", 475000, "activation energy Q of grain-boundary diffusion",
             Constraint::NonNegative},
            {"min_temperature", "K", 1000, "no sintering below this temperature", Constraint::NonNegative},
            {"max_overlap_ratio", "", 0.2,
             "sintering stops at overlap max_overlap_ratio 2 R* (below the blow-up check's 25 % of the radius)",
             Constraint::Positive},
            {"viscous_parameter", "", 0.01, "tangential viscosity factor eta", Constraint::NonNegative},
        };
        m.material_properties = {kSurfaceEnergy};
        m.uses_temperature = true;
        m.uses_aux = true;
        m.reference = "Bouvard & McMeeking 1996; MUSEN ModelPPSinteringTemperature";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            p.kind = PairLaw::Kind::sintering_temperature;
            SinteringTemperature::Params& s = p.sintering_temperature;
            s.solid = builders::hertz_mindlin_params(in);
            s.surface_energy = pair_surface_energy(in);
            s.grain_boundary_diffusion = value(in, "grain_boundary_diffusion");
            s.atomic_volume = value(in, "atomic_volume");
            s.activation_energy = value(in, "activation_energy");
            s.min_temperature = value(in, "min_temperature");
            s.max_overlap_ratio = value(in, "max_overlap_ratio");
            s.viscous_parameter = value(in, "viscous_parameter");
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "heat_conduction";
        m.family = Family::ParticleParticle;
        m.role = Role::Additive;
        m.law =
            "heat flow through the contact Q = 2 f k a (T_j - T_i), a = sqrt(R* d), k the harmonic mean of the "
            "conductivities";
        m.parameters = {
            {"scaling_factor", "", 1, "factor f on the conductance (e.g. for a softened Young's modulus)",
             Constraint::NonNegative},
        };
        m.material_properties = {kConductivity};
        m.uses_temperature = true;
        m.exchanges_heat = true;
        m.reference = "Batchelor & O'Brien 1977; MUSEN ModelPPHeatConduction";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            const real ka = material_property(in.a, "thermal_conductivity");
            const real kb = material_property(in.b, "thermal_conductivity");
            p.use_heat_conduction = true;
            p.heat_conduction.conductivity = value(in, "scaling_factor") * (ka + kb > 0 ? 2 * ka * kb / (ka + kb) : 0);
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "heat_transfer";
        m.family = Family::ParticleWall;
        m.role = Role::Additive;
        m.law = "heat from a wall at a fixed temperature through the contact area: Q = f h pi R d (T_wall - T)";
        m.parameters = {
            {"wall_temperature", "K", 293.15, "temperature of the wall (a heat bath)", Constraint::Positive},
            {"heat_transfer_coefficient", "W/(m^2 K)", 50, "heat transfer coefficient h over the contact area",
             Constraint::NonNegative},
            {"resistivity_factor", "", 0.2, "factor f on h", Constraint::NonNegative},
        };
        m.uses_temperature = true;
        m.exchanges_heat = true;
        m.reference = "MUSEN ModelPWHeatTransfer";
        m.build_wall = [](const PairInputs& in, WallLaw::Params& p) {
            p.use_heat_transfer = true;
            p.heat_transfer.wall_temperature = value(in, "wall_temperature");
            p.heat_transfer.coefficient = value(in, "heat_transfer_coefficient") * value(in, "resistivity_factor");
        };
        list.push_back(std::move(m));
    }
    return list;
}

}  // namespace kiesel::models
