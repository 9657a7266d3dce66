#pragma once
// The composite solid-bond law the engines evaluate per bond: the run's one
// mechanical bond model (chosen by a switch that is the same for every bond,
// a predictable branch) plus its additive models (heat through the bond).
// Written once for the CPU loop and the CUDA kernel, as contact_law.hpp.
#include <cstdint>

#include "kiesel/models/model_list.hpp"
#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"

namespace kiesel::models {

#define KIESEL_X_ENUM(Type, id) id,
#define KIESEL_X_MEMBER(Type, id) Type::Params id;
#define KIESEL_X_OPTIONAL_MEMBER(Type, id) \
    bool use_##id = false;                 \
    Type::Params id;
#define KIESEL_X_BOND_CASE(Type, id)     \
    case Kind::id:                       \
        f = Type::evaluate(p.id, in, s); \
        break;
#define KIESEL_X_ADDITIVE_CALL(Type, id) \
    if (p.use_##id) f.heat += Type::evaluate(p.id, in);

struct SolidBondLaw {
    enum class Kind : std::uint8_t { none, KIESEL_SB_MODELS(KIESEL_X_ENUM, KIESEL_X_SKIP) };

    // One per bond material.
    struct Params {
        Kind kind = Kind::none;
        KIESEL_SB_MODELS(KIESEL_X_MEMBER, KIESEL_X_SKIP)
        KIESEL_SB_MODELS(KIESEL_X_SKIP, KIESEL_X_OPTIONAL_MEMBER)
    };
    using State = BondState;

    // A broken bond exerts nothing and conducts nothing; the step in which it
    // breaks neither (the mechanical model says so with `broke`).
    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        BondForce f;
        if (s.broken) return f;
        switch (p.kind) {
            KIESEL_SB_MODELS(KIESEL_X_BOND_CASE, KIESEL_X_SKIP)
            case Kind::none:
                break;
        }
        if (s.broken) return f;
        KIESEL_SB_MODELS(KIESEL_X_SKIP, KIESEL_X_ADDITIVE_CALL)
        return f;
    }
};

#undef KIESEL_X_ENUM
#undef KIESEL_X_MEMBER
#undef KIESEL_X_OPTIONAL_MEMBER
#undef KIESEL_X_BOND_CASE
#undef KIESEL_X_ADDITIVE_CALL

}  // namespace kiesel::models
