#pragma once
// The host-side bridge from the engines' contact loop to a plugin model's C
// function (plugin_api.h): copies the contact into the C structs and back.
#include "kiesel/models/contact_state.hpp"
#include "kiesel/models/plugin_api.h"

namespace kiesel::models {

// A plugin model bound to one material pair.
struct PluginModel {
    void (*evaluate)(const double*, const kiesel_contact_state*, kiesel_contact_history*, double,
                     kiesel_contact_force*) = nullptr;
    double prepared[KIESEL_PLUGIN_MAX_PARAMS] = {};
};

inline ContactForce call_plugin(const PluginModel& m, const ContactState& c, PairHistory& h, real dt) {
    kiesel_contact_state s{{c.normal.x, c.normal.y, c.normal.z},
                           c.overlap,
                           {c.rel_velocity.x, c.rel_velocity.y, c.rel_velocity.z},
                           {c.rel_angular_velocity.x, c.rel_angular_velocity.y, c.rel_angular_velocity.z},
                           c.r_eff,
                           c.m_eff,
                           c.radius_i,
                           c.radius_j,
                           c.temperature_i,
                           c.temperature_j};
    kiesel_contact_history ch{{h.tangential.x, h.tangential.y, h.tangential.z}, h.aux};
    kiesel_contact_force out{};
    m.evaluate(m.prepared, &s, &ch, dt, &out);
    h.tangential = {ch.tangential[0], ch.tangential[1], ch.tangential[2]};
    h.aux = ch.aux;
    ContactForce f;
    f.force = {out.force[0], out.force[1], out.force[2]};
    f.rolling_torque = {out.rolling_torque[0], out.rolling_torque[1], out.rolling_torque[2]};
    f.normal_force = out.normal_force;
    f.heat = out.heat;
    return f;
}

}  // namespace kiesel::models
