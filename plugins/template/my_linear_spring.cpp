// An example Kiesel contact model plugin: a linear normal spring with a
// viscous dashpot and no tangential force,
//   F = (k delta - c v_n) n   while delta > 0,
// for particle-particle contacts. Copy it to write your own model; the rules
// are in docs/models.md ("Writing a model as a plugin").
//
// What crosses the boundary is plain C (kiesel/models/plugin_api.h); inside,
// you may use Kiesel's host/device math headers as here.
#include <cstdio>

#include "kiesel/core/vec3.hpp"
#include "kiesel/models/plugin_api.h"

namespace {

using kiesel::Vec3;

// Parameter order: the scene's values arrive in this order in prepare().
const kiesel_parameter_info kParameters[] = {
    {"stiffness", "N/m", 1e5, "normal spring constant k"},
    {"damping", "N s/m", 0.0, "normal dashpot coefficient c"},
};

// Once per material pair: check the values and keep what evaluate needs.
int prepare(const kiesel_pair_materials* /*materials*/, const double* values, double* prepared, char* error) {
    if (!(values[0] > 0)) {
        std::snprintf(error, 256, "stiffness must be > 0, got %g", values[0]);
        return 1;
    }
    if (values[1] < 0) {
        std::snprintf(error, 256, "damping must be >= 0, got %g", values[1]);
        return 1;
    }
    prepared[0] = values[0];
    prepared[1] = values[1];
    return 0;
}

// Per contact and step, from many threads at once: pure function of its inputs.
void evaluate(const double* prepared, const kiesel_contact_state* c, kiesel_contact_history* /*history*/, double /*dt*/,
              kiesel_contact_force* out) {
    if (c->overlap <= 0) return;  // out is zeroed by Kiesel
    const Vec3 n{c->normal[0], c->normal[1], c->normal[2]};
    const Vec3 v{c->rel_velocity[0], c->rel_velocity[1], c->rel_velocity[2]};
    const double f_n = prepared[0] * c->overlap - prepared[1] * dot(v, n);
    const Vec3 f = f_n * n;
    out->force[0] = f.x;
    out->force[1] = f.y;
    out->force[2] = f.z;
    out->normal_force = f_n;
}

const kiesel_model kModels[] = {{
    "my_linear_spring",
    KIESEL_PARTICLE_PARTICLE,
    KIESEL_CONTACT_MODEL,
    "F = (k delta - c v_n) n while delta > 0 (example plugin)",
    2,
    kParameters,
    prepare,
    evaluate,
}};

const kiesel_plugin kPlugin = {KIESEL_PLUGIN_API_VERSION, 1, kModels};

}  // namespace

extern "C" __attribute__((visibility("default"))) const kiesel_plugin* kiesel_plugin_entry(void) { return &kPlugin; }
