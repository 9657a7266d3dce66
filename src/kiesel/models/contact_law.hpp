#pragma once
// The composite contact laws the engines evaluate per contact: the run's one
// contact model (chosen by a switch that is the same for every contact, so
// it costs a predictable branch) plus its additive models. Written once for
// the CPU loops and the CUDA kernels; plugin models (plugin_call.hpp) are
// called on the host only, and the device engine refuses scenes that use them.
#include <cstdint>

#include "kiesel/models/model_list.hpp"
#include "kiesel/models/plugin_call.hpp"

namespace kiesel::models {

// The plugin parts of a composite law, out of the macro below because a
// macro cannot hold the #if: on a device they leave the force alone.
KIESEL_HDI void plugin_contact(const PluginModel& m, const ContactState& c, PairHistory& h, real dt, ContactForce& f) {
#if !defined(__CUDA_ARCH__)
    f = call_plugin(m, c, h, dt);
#endif
}

KIESEL_HDI void add_plugin(bool on, const PluginModel& m, const ContactState& c, real dt, ContactForce& f) {
#if !defined(__CUDA_ARCH__)
    if (on) {
        PairHistory scratch;  // additive models keep no history
        f += call_plugin(m, c, scratch, dt);
    }
#endif
}

#define KIESEL_X_ENUM(Type, id) id,
#define KIESEL_X_MEMBER(Type, id) Type::Params id;
#define KIESEL_X_OPTIONAL_MEMBER(Type, id) \
    bool use_##id = false;                 \
    Type::Params id;
#define KIESEL_X_CONTACT_CASE(Type, id)     \
    case Kind::id:                          \
        f = Type::evaluate(p.id, c, h, dt); \
        break;
#define KIESEL_X_ADDITIVE_CALL(Type, id) \
    if (p.use_##id) f += Type::evaluate(p.id, c, dt);
#define KIESEL_X_ADDITIVE_OFF(Type, id) &&!p.use_##id

// Stamps out the composite law `Name` of a family from its model list
// (model_list.hpp): its contact models, of which `kind` picks one, and its
// additive models, each added where its `use_<id>` is set; a plugin may take
// either role. The particle-particle and particle-wall laws differ in nothing
// else.
#define KIESEL_COMPOSITE_LAW(Name, LIST)                                                                       \
    struct Name {                                                                                              \
        enum class Kind : std::uint8_t { none, LIST(KIESEL_X_ENUM, KIESEL_X_SKIP) plugin };                    \
                                                                                                               \
        struct Params {                                                                                        \
            Kind kind = Kind::none;                                                                            \
            LIST(KIESEL_X_MEMBER, KIESEL_X_SKIP)                                                               \
            LIST(KIESEL_X_SKIP, KIESEL_X_OPTIONAL_MEMBER)                                                      \
            PluginModel plugin; /* when kind == plugin */                                                      \
            bool use_additive_plugin = false;                                                                  \
            PluginModel additive_plugin;                                                                       \
        };                                                                                                     \
        using History = PairHistory;                                                                           \
                                                                                                               \
        /* No additive model (built in or plugin) is on: the contact model's force is the law's. */            \
        KIESEL_HDI static bool contact_only(const Params& p) {                                                 \
            return !p.use_additive_plugin LIST(KIESEL_X_SKIP, KIESEL_X_ADDITIVE_OFF);                          \
        }                                                                                                      \
                                                                                                               \
        KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) { \
            ContactForce f;                                                                                    \
            switch (p.kind) {                                                                                  \
                LIST(KIESEL_X_CONTACT_CASE, KIESEL_X_SKIP)                                                     \
                case Kind::plugin:                                                                             \
                    plugin_contact(p.plugin, c, h, dt, f);                                                     \
                    break;                                                                                     \
                case Kind::none:                                                                               \
                    break;                                                                                     \
            }                                                                                                  \
            LIST(KIESEL_X_SKIP, KIESEL_X_ADDITIVE_CALL)                                                        \
            add_plugin(p.use_additive_plugin, p.additive_plugin, c, dt, f);                                    \
            return f;                                                                                          \
        }                                                                                                      \
    }

// Particle-particle law; one Params per ordered material pair.
KIESEL_COMPOSITE_LAW(PairLaw, KIESEL_PP_MODELS);

// Particle-wall law; one Params per (particle material, wall material).
KIESEL_COMPOSITE_LAW(WallLaw, KIESEL_PW_MODELS);

#undef KIESEL_COMPOSITE_LAW
#undef KIESEL_X_ENUM
#undef KIESEL_X_MEMBER
#undef KIESEL_X_OPTIONAL_MEMBER
#undef KIESEL_X_CONTACT_CASE
#undef KIESEL_X_ADDITIVE_CALL
#undef KIESEL_X_ADDITIVE_OFF

}  // namespace kiesel::models
