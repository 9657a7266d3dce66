/* Kiesel's plugin interface: a user contact model in a shared library,
 * loaded at run time (scene key `plugins:` or KIESEL_PLUGIN_PATH).
 *
 * Plain C so that a plugin built with another compiler, or another version
 * of the C++ standard library, still loads: only doubles, ints and function
 * pointers cross the boundary. A plugin exports one function,
 *
 *     const kiesel_plugin* kiesel_plugin_entry(void);
 *
 * returning a static description of its models. See plugins/template/ for a
 * complete, buildable example and docs/models.md ("Writing a model") for the
 * rules. Plugins run in the CPU engine only. */
#ifndef KIESEL_MODELS_PLUGIN_API_H
#define KIESEL_MODELS_PLUGIN_API_H

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped whenever a struct below changes layout; Kiesel refuses a plugin of another version. */
#define KIESEL_PLUGIN_API_VERSION 1
/* Most doubles a model may keep per material pair (its prepared parameters). */
#define KIESEL_PLUGIN_MAX_PARAMS 32

/* Same meaning and units as kiesel::models::ContactState (contact_state.hpp). */
typedef struct kiesel_contact_state {
    double normal[3];                    /* unit vector from the partner to particle i */
    double overlap;                      /* m, R_i + R_j - distance; < 0 while apart */
    double rel_velocity[3];              /* m/s, i's contact point relative to the partner's */
    double rel_angular_velocity[3];      /* rad/s */
    double r_eff;                        /* m */
    double m_eff;                        /* kg */
    double radius_i, radius_j;           /* m; radius_j = 0 for a wall */
    double temperature_i, temperature_j; /* K; 0 when the run has no temperatures */
} kiesel_contact_state;

typedef struct kiesel_contact_history {
    double tangential[3]; /* m, the tangential spring; zero when a contact starts */
    double aux;           /* free for the model; zero when a contact starts */
} kiesel_contact_history;

typedef struct kiesel_contact_force {
    double force[3];          /* N, on particle i (the partner gets the opposite) */
    double rolling_torque[3]; /* N m, on particle i, besides the torque of `force` about its centre */
    double normal_force;      /* N, signed normal component, for analysis */
    double heat;              /* W, into particle i */
} kiesel_contact_force;

/* Properties of the two materials of a pair (for a wall, b is the wall's). */
typedef struct kiesel_pair_materials {
    double density_a, youngs_modulus_a, poisson_ratio_a;
    double density_b, youngs_modulus_b, poisson_ratio_b;
    double restitution, sliding_friction, rolling_friction;
} kiesel_pair_materials;

typedef struct kiesel_parameter_info {
    const char* name;
    const char* unit; /* SI, "" for dimensionless */
    double default_value;
    const char* description;
} kiesel_parameter_info;

enum kiesel_family { KIESEL_PARTICLE_PARTICLE = 0, KIESEL_PARTICLE_WALL = 1 };
enum kiesel_role { KIESEL_CONTACT_MODEL = 0, KIESEL_ADDITIVE_MODEL = 1 };

typedef struct kiesel_model {
    const char* name; /* as the scene names it; must not clash with a built-in model */
    int family;       /* enum kiesel_family */
    int role;         /* enum kiesel_role: the one contact model, or added to it */
    const char* law;  /* one line, for `kiesel models` */
    int parameter_count;
    const kiesel_parameter_info* parameters;
    /* Once per material pair before the run: turn the scene's parameter values
     * (in the order of `parameters`) and the materials into up to
     * KIESEL_PLUGIN_MAX_PARAMS prepared doubles. Return 0, or nonzero and a
     * message in `error` (at most 255 chars) to reject the input. */
    int (*prepare)(const kiesel_pair_materials* materials, const double* parameter_values, double* prepared,
                   char* error);
    /* Per contact and step, from any thread at once: must not touch global state. */
    void (*evaluate)(const double* prepared, const kiesel_contact_state* state, kiesel_contact_history* history,
                     double dt, kiesel_contact_force* out);
} kiesel_model;

typedef struct kiesel_plugin {
    int api_version; /* KIESEL_PLUGIN_API_VERSION */
    int model_count;
    const kiesel_model* models;
} kiesel_plugin;

typedef const kiesel_plugin* (*kiesel_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif
#endif
