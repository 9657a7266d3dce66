#pragma once
// Every built-in model, registered once: each list entry X(Type, id) names
// the model's struct (its header under pp/, pw/, ef/) and the identifier
// that the composite laws (contact_law.hpp, field_law.hpp) use for its
// parameter member. The scene name, parameters and documentation of each
// model live in the catalogue (catalog/), keyed by the same id.
//
// Adding a model: write its header, add one line here and its catalogue
// entry, test it (tests/unit/test_models_*.cpp) and document it (docs/models.md).
#include "kiesel/models/pp/hertz_mindlin.hpp"
// elastic and adhesive group
#include "kiesel/models/pp/hertz.hpp"
#include "kiesel/models/pp/hertz_mindlin_vdw.hpp"
#include "kiesel/models/pp/jkr.hpp"
#include "kiesel/models/pp/linear_spring_dashpot.hpp"
#include "kiesel/models/pp/popov_jkr.hpp"
#include "kiesel/models/pp/simple_viscoelastic.hpp"
#include "kiesel/models/pw/jkr.hpp"
#include "kiesel/models/pw/linear_spring_dashpot.hpp"
#include "kiesel/models/pw/popov_jkr.hpp"
#include "kiesel/models/pw/simple_viscoelastic.hpp"
// liquid, sintering and heat group
#include "kiesel/models/pp/heat_conduction.hpp"
#include "kiesel/models/pp/hertz_mindlin_liquid.hpp"
#include "kiesel/models/pp/lubrication.hpp"
#include "kiesel/models/pp/sintering.hpp"
#include "kiesel/models/pp/sintering_temperature.hpp"
#include "kiesel/models/pw/heat_transfer.hpp"
#include "kiesel/models/pw/hertz_mindlin_liquid.hpp"
// external fields
#include "kiesel/models/ef/centrifugal_casting.hpp"
#include "kiesel/models/ef/heat_exchange.hpp"
#include "kiesel/models/ef/langevin.hpp"
#include "kiesel/models/ef/viscous_drag.hpp"

// One flat list per family, one model per line: X(Type, scene_name). Adding a
// model is its header above, one line here, its catalogue entry, its test and
// its docs/models.md section. Kept out of clang-format, which would join the
// lines.
// clang-format off

// Contact mechanics between two particles: exactly one acts per run.
// `evaluate(params, state, history, dt)`; may keep the tangential spring
// and PairHistory::aux.
#define KIESEL_PP_CONTACT_MODELS(X)                \
    X(HertzMindlin, hertz_mindlin)                 \
    X(Hertz, hertz)                                \
    X(LinearSpringDashpot, linear_spring_dashpot)  \
    X(SimpleViscoElastic, simple_viscoelastic)     \
    X(Jkr, jkr)                                    \
    X(PopovJkr, popov_jkr)                         \
    X(HertzMindlinVdW, hertz_mindlin_vdw)          \
    X(HertzMindlinLiquid, hertz_mindlin_liquid)    \
    X(Sintering, sintering)                        \
    X(SinteringTemperature, sintering_temperature)

// Added to the contact model: any number (heat conduction, lubrication, ...).
// Stateless: `evaluate(params, state, dt)`.
#define KIESEL_PP_ADDITIVE_MODELS(X)   \
    X(Lubrication, lubrication)        \
    X(HeatConduction, heat_conduction)

// Particle-wall contact mechanics (the wall as a rigid partner) and additions.
#define KIESEL_PW_CONTACT_MODELS(X)                   \
    X(HertzMindlin, hertz_mindlin)                    \
    X(WallLinearSpringDashpot, linear_spring_dashpot) \
    X(WallSimpleViscoElastic, simple_viscoelastic)    \
    X(WallJkr, jkr)                                   \
    X(WallPopovJkr, popov_jkr)                        \
    X(WallHertzMindlinLiquid, hertz_mindlin_liquid)

#define KIESEL_PW_ADDITIVE_MODELS(X) \
    X(HeatTransfer, heat_transfer)

// External fields acting on every particle (gravity is the scene's global
// acceleration and is not listed): `evaluate(params, field_state, dt)`.
#define KIESEL_FIELD_MODELS(X)                 \
    X(ViscousDrag, viscous_drag)               \
    X(CentrifugalCasting, centrifugal_casting) \
    X(HeatExchange, heat_exchange)             \
    X(Langevin, langevin)

// clang-format on
