#pragma once
// The composite external-field law: every field the scene names acts on
// every particle, and their forces, torques and heat flows add up. One
// Params for the run (fields do not depend on the material pair).
#include "kiesel/models/field_state.hpp"
#include "kiesel/models/model_list.hpp"

namespace kiesel::models {

#define KIESEL_X_OPTIONAL_MEMBER(Type, id) \
    bool use_##id = false;                 \
    Type::Params id;
#define KIESEL_X_FIELD_CALL(Type, id) \
    if (p.use_##id) r += Type::evaluate(p.id, s, dt);

struct FieldLaw {
    struct Params {
        bool any = false;  // at least one field is on (engines skip the call otherwise)
        KIESEL_FIELD_MODELS(KIESEL_X_OPTIONAL_MEMBER)
    };

    KIESEL_HDI static FieldResult evaluate(const Params& p, const FieldState& s, real dt) {
        FieldResult r;
        (void)p, (void)s, (void)dt;
        KIESEL_FIELD_MODELS(KIESEL_X_FIELD_CALL)
        return r;
    }
};

#undef KIESEL_X_OPTIONAL_MEMBER
#undef KIESEL_X_FIELD_CALL

}  // namespace kiesel::models
