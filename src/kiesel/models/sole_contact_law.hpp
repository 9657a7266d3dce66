#pragma once
// A composite law (contact_law.hpp) narrowed to one of its contact models,
// for runs in which every material pair uses that model and nothing else.
// The composite's switch over all models is too large for the compiler to
// inline into the engines' contact loops; a call per contact costs B1
// (Hertz-Mindlin alone) 2 % more instructions. An engine for which `covers`
// holds on every entry of a table picks this law once per pass, and the
// model's own evaluate is inlined as it was before the framework. Same
// arithmetic as the composite for such tables (it would add nothing), so
// same bits.
#include <algorithm>
#include <vector>

#include "kiesel/models/contact_law.hpp"

namespace kiesel::models {

template <class Law, class Model, typename Law::Kind kKind, typename Model::Params Law::Params::*kMember>
struct SoleContactLaw {
    using Kind = typename Law::Kind;
    using Params = typename Law::Params;
    using History = typename Law::History;

    // True where this law gives the composite's result for p.
    KIESEL_HDI static bool covers(const Params& p) { return p.kind == kKind && Law::contact_only(p); }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        return Model::evaluate(p.*kMember, c, h, dt);
    }
};

// True where Sole gives the composite's result for every entry of a law table
// (host side: the engines choose their passes with it once).
template <class Sole, class Params>
bool covers_all(const std::vector<Params>& table) {
    return std::all_of(table.begin(), table.end(), [](const Params& p) { return Sole::covers(p); });
}

// The default contact model of both families, the one worth a fast path.
using SolePairHertzMindlin =
    SoleContactLaw<PairLaw, HertzMindlin, PairLaw::Kind::hertz_mindlin, &PairLaw::Params::hertz_mindlin>;
using SoleWallHertzMindlin =
    SoleContactLaw<WallLaw, HertzMindlin, WallLaw::Kind::hertz_mindlin, &WallLaw::Params::hertz_mindlin>;

}  // namespace kiesel::models
