#pragma once
// The members of every model's Params, by name, for the reference files (tests/reference/): one
// `visit(v, params)` per Params type, calling `v(name, member)` for each member and
// `v.nested(name, member)` for a member that is itself a Params. The reader and the writer of
// test_reference.cpp are the two visitors. A model without its visit() here does not compile into
// the reference test: adding a model = its visit() and its reference file.
//
// Only the model headers are used (through the registry model_list.hpp), never the catalogue:
// the parameters are the POD values the models receive.
#include "kiesel/models/model_list.hpp"

namespace kiesel::reference {

namespace m = kiesel::models;

// --- particle-particle and particle-wall contact models ------------------------------------

template <class V>
void visit(V& v, m::HertzMindlin::Params& p) {
    v("e_star", p.e_star);
    v("g_star", p.g_star);
    v("beta", p.beta);
    v("mu_s", p.mu_s);
    v("mu_r", p.mu_r);
}

template <class V>
void visit(V& v, m::Hertz::Params& p) {
    v("e_star", p.e_star);
    v("g_star", p.g_star);
    v("mu_s", p.mu_s);
    v("mu_r", p.mu_r);
}

template <class V>
void visit(V& v, m::LinearSpringDashpot::Params& p) {
    v("k_n", p.k_n);
    v("k_t", p.k_t);
    v("zeta", p.zeta);
    v("mu_s", p.mu_s);
    v("mu_r", p.mu_r);
}

template <class V>
void visit(V& v, m::SimpleViscoElastic::Params& p) {
    v("k_n", p.k_n);
    v("c_n", p.c_n);
}

template <class V>
void visit(V& v, m::Jkr::Params& p) {
    v("e_star", p.e_star);
    v("g_star", p.g_star);
    v("beta", p.beta);
    v("mu_s", p.mu_s);
    v("mu_r", p.mu_r);
    v("w", p.w);
}

template <class V>
void visit(V& v, m::PopovJkr::Params& p) {
    v("e_star", p.e_star);
    v("g_star", p.g_star);
    v("beta", p.beta);
    v("mu_s", p.mu_s);
    v("mu_r", p.mu_r);
    v("w", p.w);
}

template <class V>
void visit(V& v, m::HertzMindlinVdW::Params& p) {
    v.nested("mechanical", p.mechanical);
    v("hamaker", p.hamaker);
    v("h_min", p.h_min);
}

template <class V>
void visit(V& v, m::HertzMindlinLiquid::Params& p) {
    v.nested("solid", p.solid);
    v("bridge_volume", p.bridge_volume);
    v("surface_tension", p.surface_tension);
    v("cos_contact_angle", p.cos_contact_angle);
    v("rupture_distance", p.rupture_distance);
    v("viscosity", p.viscosity);
    v("min_gap", p.min_gap);
}

template <class V>
void visit(V& v, m::Sintering::Params& p) {
    v("surface_energy", p.surface_energy);
    v("diffusion", p.diffusion);
    v("viscous_parameter", p.viscous_parameter);
}

template <class V>
void visit(V& v, m::SinteringTemperature::Params& p) {
    v.nested("solid", p.solid);
    v("surface_energy", p.surface_energy);
    v("grain_boundary_diffusion", p.grain_boundary_diffusion);
    v("atomic_volume", p.atomic_volume);
    v("activation_energy", p.activation_energy);
    v("min_temperature", p.min_temperature);
    v("max_overlap_ratio", p.max_overlap_ratio);
    v("viscous_parameter", p.viscous_parameter);
}

// --- additive models ------------------------------------------------------------------------

template <class V>
void visit(V& v, m::Lubrication::Params& p) {
    v("viscosity", p.viscosity);
    v("min_gap", p.min_gap);
    v("max_gap", p.max_gap);
}

template <class V>
void visit(V& v, m::HeatConduction::Params& p) {
    v("conductivity", p.conductivity);
}

template <class V>
void visit(V& v, m::HeatTransfer::Params& p) {
    v("wall_temperature", p.wall_temperature);
    v("coefficient", p.coefficient);
}

// --- external fields ------------------------------------------------------------------------

template <class V>
void visit(V& v, m::ViscousDrag::Params& p) {
    v("density", p.density);
    v("viscosity", p.viscosity);
    v("stokes_only", p.stokes_only);
    v("rotational", p.rotational);
    v("buoyancy", p.buoyancy);
}

template <class V>
void visit(V& v, m::CentrifugalCasting::Params& p) {
    v("axis_point", p.axis_point);
    v("axis", p.axis);
    v("omega", p.omega);
    v("density", p.density);
    v("viscosity", p.viscosity);
    v("stokes_only", p.stokes_only);
    v("rotational", p.rotational);
    v("rotating_frame", p.rotating_frame);
}

template <class V>
void visit(V& v, m::HeatExchange::Params& p) {
    v("h", p.h);
    v("emissivity", p.emissivity);
    v("t_start_env", p.t_start_env);
    v("t_end_env", p.t_end_env);
    v("time_start", p.time_start);
    v("time_end", p.time_end);
}

template <class V>
void visit(V& v, m::Langevin::Params& p) {
    v("viscosity", p.viscosity);
    v("temperature", p.temperature);
    v("rotational", p.rotational);
    v("seed", p.seed);
}

// --- the states a model is evaluated at -----------------------------------------------------

template <class V>
void visit(V& v, m::ContactState& c) {
    v("normal", c.normal);
    v("overlap", c.overlap);
    v("rel_velocity", c.rel_velocity);
    v("rel_angular_velocity", c.rel_angular_velocity);
    v("r_eff", c.r_eff);
    v("m_eff", c.m_eff);
    v("radius_i", c.radius_i);
    v("radius_j", c.radius_j);
    v("temperature_i", c.temperature_i);
    v("temperature_j", c.temperature_j);
}

template <class V>
void visit(V& v, m::PairHistory& h) {
    v("tangential", h.tangential);
    v("aux", h.aux);
}

template <class V>
void visit(V& v, m::FieldState& s) {
    v("position", s.position);
    v("velocity", s.velocity);
    v("angular_velocity", s.angular_velocity);
    v("radius", s.radius);
    v("mass", s.mass);
    v("temperature", s.temperature);
    v("time", s.time);
    v("step", s.step);
    v("id", s.id);
}

// --- what a model returns ------------------------------------------------------------------

template <class V>
void visit(V& v, m::ContactForce& f) {
    v("force", f.force);
    v("rolling_torque", f.rolling_torque);
    v("normal_force", f.normal_force);
    v("heat", f.heat);
}

template <class V>
void visit(V& v, m::FieldResult& r) {
    v("force", r.force);
    v("torque", r.torque);
    v("heat", r.heat);
}

}  // namespace kiesel::reference
