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

#define KIESEL_X_ENUM(Type, id) id,
#define KIESEL_X_MEMBER(Type, id) Type::Params id;
#define KIESEL_X_OPTIONAL_MEMBER(Type, id) \
    bool use_##id = false;                 \
    Type::Params id;
#define KIESEL_X_CONTACT_CASE(Type, id) \
    case Kind::id:                      \
        f = Type::evaluate(p.id, c, h, dt); \
        break;
#define KIESEL_X_ADDITIVE_CALL(Type, id) \
    if (p.use_##id) f += Type::evaluate(p.id, c, dt);
#define KIESEL_X_ADDITIVE_OFF(Type, id) && !p.use_##id

// Particle-particle law; one Params per ordered material pair.
struct PairLaw {
    enum class Kind : std::uint8_t { none, KIESEL_PP_CONTACT_MODELS(KIESEL_X_ENUM) plugin };

    struct Params {
        Kind kind = Kind::none;
        KIESEL_PP_CONTACT_MODELS(KIESEL_X_MEMBER)
        KIESEL_PP_ADDITIVE_MODELS(KIESEL_X_OPTIONAL_MEMBER)
        PluginModel plugin;           // when kind == plugin
        bool use_additive_plugin = false;
        PluginModel additive_plugin;  // an additive plugin model
    };
    using History = PairHistory;

    // No additive model (built in or plugin) is on: the contact model's force is the law's.
    KIESEL_HDI static bool contact_only(const Params& p) {
        return !p.use_additive_plugin KIESEL_PP_ADDITIVE_MODELS(KIESEL_X_ADDITIVE_OFF);
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        ContactForce f;
        switch (p.kind) {
            KIESEL_PP_CONTACT_MODELS(KIESEL_X_CONTACT_CASE)
            case Kind::plugin:
#if !defined(__CUDA_ARCH__)
                f = call_plugin(p.plugin, c, h, dt);
#endif
                break;
            case Kind::none:
                break;
        }
        KIESEL_PP_ADDITIVE_MODELS(KIESEL_X_ADDITIVE_CALL)
#if !defined(__CUDA_ARCH__)
        if (p.use_additive_plugin) {
            PairHistory scratch;
            f += call_plugin(p.additive_plugin, c, scratch, dt);
        }
#endif
        return f;
    }
};

// Particle-wall law; one Params per (particle material, wall material).
struct WallLaw {
    enum class Kind : std::uint8_t { none, KIESEL_PW_CONTACT_MODELS(KIESEL_X_ENUM) plugin };

    struct Params {
        Kind kind = Kind::none;
        KIESEL_PW_CONTACT_MODELS(KIESEL_X_MEMBER)
        KIESEL_PW_ADDITIVE_MODELS(KIESEL_X_OPTIONAL_MEMBER)
        PluginModel plugin;
        bool use_additive_plugin = false;
        PluginModel additive_plugin;
    };
    using History = PairHistory;

    // No additive model (built in or plugin) is on: the contact model's force is the law's.
    KIESEL_HDI static bool contact_only(const Params& p) {
        return !p.use_additive_plugin KIESEL_PW_ADDITIVE_MODELS(KIESEL_X_ADDITIVE_OFF);
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        ContactForce f;
        switch (p.kind) {
            KIESEL_PW_CONTACT_MODELS(KIESEL_X_CONTACT_CASE)
            case Kind::plugin:
#if !defined(__CUDA_ARCH__)
                f = call_plugin(p.plugin, c, h, dt);
#endif
                break;
            case Kind::none:
                break;
        }
        KIESEL_PW_ADDITIVE_MODELS(KIESEL_X_ADDITIVE_CALL)
#if !defined(__CUDA_ARCH__)
        if (p.use_additive_plugin) {
            PairHistory scratch;
            f += call_plugin(p.additive_plugin, c, scratch, dt);
        }
#endif
        return f;
    }
};

#undef KIESEL_X_ENUM
#undef KIESEL_X_MEMBER
#undef KIESEL_X_OPTIONAL_MEMBER
#undef KIESEL_X_CONTACT_CASE
#undef KIESEL_X_ADDITIVE_CALL
#undef KIESEL_X_ADDITIVE_OFF

}  // namespace kiesel::models
