// External-field models of the catalogue (see catalog.hpp).
#include <cmath>
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::models {
namespace {

using builders::value;

// A 0/1 switch (declared with Constraint::Fraction, so only 0 and 1 remain to check).
bool flag(const FieldInputs& in, const char* name) {
    const real v = value(in, name);
    if (v != 0 && v != 1) throw std::invalid_argument(std::string("parameter '") + name + "' must be 0 or 1");
    return v == 1;
}

void claim(bool& used, const char* name) {
    if (used) throw std::invalid_argument(std::string("'") + name + "' is named twice");
    used = true;
}

ParameterInfo switch_parameter(const char* name, real default_value, const char* description) {
    return {name, "", default_value, std::string(description) + " (0 or 1)", Constraint::Fraction};
}

// Said with the laws of the drag fields: the builder sees no masses, so it cannot check dt.
const char* kStabilityNote =
    "; exact for dt <= m/k (k = |F|/|v|), drag capped at m/dt beyond: keep dt << m/(6 pi mu R)";

// Time constant of Stokes drag, m / (6 pi mu R), or of the rotational drag,
// I / (8 pi mu R^3) = m / (20 pi mu R), when that is on: the explicit step
// resolves the drag only well below it (the drag is capped at m/dt beyond).
double stokes_relaxation_time(real viscosity, bool rotational, real r, real mass) {
    const real translational = mass / (6 * M_PI * viscosity * r);
    return rotational ? translational * 6.0 / 20.0 : translational;
}

}  // namespace

std::vector<ModelInfo> field_models() {
    std::vector<ModelInfo> list;
    {
        ModelInfo m;
        m.name = "viscous_drag";
        m.family = Family::ExternalField;
        m.role = Role::Field;
        m.law =
            "drag of a resting medium F = -1/2 rho_f C_d(Re) pi R^2 |v| v, C_d Schiller-Naumann/Newton; "
            "optional Stokes rotational drag -8 pi mu R^3 w and buoyancy -rho_f V g";
        m.parameters = {
            {"medium_density", "kg/m^3", 1.204, "density of the medium (default: air at 20 C)",
             Constraint::NonNegative},
            {"medium_viscosity", "Pa s", 1.81e-5, "dynamic viscosity of the medium (default: air at 20 C)",
             Constraint::Positive},
            switch_parameter("stokes_only", 0, "1: C_d = 24/Re at every Re (linear drag)"),
            switch_parameter("rotational_drag", 1, "1: Stokes rotational drag torque"),
            switch_parameter("include_buoyancy", 1, "1: buoyancy -rho_f V g with the scene's gravity g"),
        };
        m.law += kStabilityNote;
        m.reference = "Schiller & Naumann 1933; Clift, Grace & Weber 1978; MUSEN ModelEFViscousField";
        m.build_field = [](const FieldInputs& in, FieldLaw::Params& p) {
            claim(p.use_viscous_drag, "viscous_drag");
            ViscousDrag::Params& d = p.viscous_drag;
            d.density = value(in, "medium_density");
            d.viscosity = value(in, "medium_viscosity");
            d.stokes_only = flag(in, "stokes_only");
            d.rotational = flag(in, "rotational_drag");
            d.buoyancy = flag(in, "include_buoyancy") ? in.gravity * -d.density : Vec3{};
        };
        m.time_step_limit = [](const FieldInputs& in, real r, real mass) {
            return stokes_relaxation_time(value(in, "medium_viscosity"), flag(in, "rotational_drag"), r, mass);
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "centrifugal_casting";
        m.family = Family::ExternalField;
        m.role = Role::Field;
        m.law =
            "particle in a liquid rotating rigidly about an axis: pressure-gradient (buoyant centripetal) force "
            "plus drag towards the liquid's velocity Omega x r (lab frame), or centrifugal, Coriolis and drag "
            "(rotating frame)";
        m.parameters = {
            {"axis_point_x", "m", 0, "a point on the rotation axis", Constraint::Any},
            {"axis_point_y", "m", 0, "a point on the rotation axis", Constraint::Any},
            {"axis_point_z", "m", 0, "a point on the rotation axis", Constraint::Any},
            {"axis_x", "", 0, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
            {"axis_y", "", 1, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
            {"axis_z", "", 0, "direction of the rotation axis (normalised; right-handed)", Constraint::Any},
            {"angular_velocity", "rad/s", 1, "angular velocity of the liquid about the axis", Constraint::Any},
            {"liquid_density", "kg/m^3", 1000, "density of the liquid", Constraint::NonNegative},
            {"liquid_viscosity", "Pa s", 1.8e-3, "dynamic viscosity of the liquid", Constraint::Positive},
            switch_parameter("stokes_only", 0, "1: C_d = 24/Re at every Re (linear drag, as MUSEN)"),
            switch_parameter("rotational_drag", 1, "1: Stokes rotational drag towards the liquid's rotation"),
            switch_parameter("rotating_frame", 0,
                             "0: the simulation frame is the lab (walls rotate); 1: it rotates with the liquid"),
        };
        m.law += kStabilityNote;
        m.reference =
            "Stokes 1851; MUSEN ModelEFCentrifugalCasting (its lab-frame force counts the centrifugal "
            "term twice; corrected here)";
        m.build_field = [](const FieldInputs& in, FieldLaw::Params& p) {
            claim(p.use_centrifugal_casting, "centrifugal_casting");
            CentrifugalCasting::Params& c = p.centrifugal_casting;
            c.axis_point = {value(in, "axis_point_x"), value(in, "axis_point_y"), value(in, "axis_point_z")};
            const Vec3 axis{value(in, "axis_x"), value(in, "axis_y"), value(in, "axis_z")};
            const real len = norm(axis);
            if (!(len > 0) || !std::isfinite(len))
                throw std::invalid_argument("the axis direction (axis_x, axis_y, axis_z) must be a nonzero vector");
            c.axis = axis / len;
            c.omega = value(in, "angular_velocity");
            c.density = value(in, "liquid_density");
            c.viscosity = value(in, "liquid_viscosity");
            c.stokes_only = flag(in, "stokes_only");
            c.rotational = flag(in, "rotational_drag");
            c.rotating_frame = flag(in, "rotating_frame");
        };
        m.time_step_limit = [](const FieldInputs& in, real r, real mass) {
            return stokes_relaxation_time(value(in, "liquid_viscosity"), flag(in, "rotational_drag"), r, mass);
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "heat_exchange";
        m.family = Family::ExternalField;
        m.role = Role::Field;
        m.law =
            "convection and radiation to an environment: Q = h A (T_env - T) + eps sigma A (T_env^4 - T^4), "
            "A = 4 pi R^2, T_env ramping linearly from T_start at t_start to T_end at t_end";
        m.parameters = {
            {"heat_transfer_coefficient", "W/(m^2 K)", 5, "convective heat transfer coefficient h",
             Constraint::NonNegative},
            {"emissivity", "", 0.8, "surface emissivity eps (0: convection only)", Constraint::Fraction},
            {"temperature_start", "K", 293.15, "environment temperature until time_start", Constraint::Positive},
            {"temperature_end", "K", 293.15, "environment temperature from time_end on", Constraint::Positive},
            {"time_start", "s", 0, "start of the linear ramp", Constraint::NonNegative},
            {"time_end", "s", 0, "end of the linear ramp (>= time_start; equal: a step)", Constraint::NonNegative},
        };
        m.uses_temperature = true;
        m.exchanges_heat = true;
        m.reference =
            "Incropera & DeWitt, Fundamentals of Heat and Mass Transfer; MUSEN ModelEFHeatTransfer "
            "(which uses the cross-section pi R^2 and sigma in CGS units; corrected here)";
        m.build_field = [](const FieldInputs& in, FieldLaw::Params& p) {
            claim(p.use_heat_exchange, "heat_exchange");
            HeatExchange::Params& h = p.heat_exchange;
            h.h = value(in, "heat_transfer_coefficient");
            h.emissivity = value(in, "emissivity");
            h.t_start_env = value(in, "temperature_start");
            h.t_end_env = value(in, "temperature_end");
            h.time_start = value(in, "time_start");
            h.time_end = value(in, "time_end");
            if (h.time_end < h.time_start) throw std::invalid_argument("time_end must not be before time_start");
        };
        list.push_back(std::move(m));
    }
    {
        ModelInfo m;
        m.name = "langevin";
        m.family = Family::ExternalField;
        m.role = Role::Field;
        m.law =
            "Brownian motion in a liquid: F = [-gamma v + sqrt(2 gamma k_B T/dt) xi]/(1 + gamma dt/(2m)), "
            "gamma = 6 pi mu R, xi counter-based normal numbers of (seed, particle id, step)";
        m.parameters = {
            {"liquid_viscosity", "Pa s", 1.0e-3, "dynamic viscosity of the liquid (default: water at 20 C)",
             Constraint::Positive},
            {"temperature", "K", 293.15,
             "temperature of the liquid, used when the run carries no particle temperatures", Constraint::Positive},
            switch_parameter("rotational", 0, "1: rotational Brownian motion too (gamma_r = 8 pi mu R^3)"),
        };
        m.reference =
            "Langevin 1908; trapezoidal discretisation exact for the free particle; Philox4x32-10 "
            "(Salmon et al., SC'11); compare MUSEN ModelEFLiquidDiffusion (Depta et al., J. Chem. Inf. "
            "Model. 59 (2019) 386)";
        m.build_field = [](const FieldInputs& in, FieldLaw::Params& p) {
            claim(p.use_langevin, "langevin");
            Langevin::Params& l = p.langevin;
            l.viscosity = value(in, "liquid_viscosity");
            l.temperature = value(in, "temperature");
            l.rotational = flag(in, "rotational");
            l.seed = in.seed;
        };
        list.push_back(std::move(m));
    }
    return list;
}

}  // namespace kiesel::models
