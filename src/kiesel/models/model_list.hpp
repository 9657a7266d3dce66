#pragma once
// Every built-in model, registered once. Each family has one list, one model
// per line, in the order `kiesel models` shows them:
//   CONTACT(Type, id)   a contact model (one acts per family and run),
//   ADDITIVE(Type, id)  an additive model (any number, added to it),
//   FIELD(Type, id)     an external field,
//   BOND(Type, id)      a solid-bond model (one acts per run).
// Type is the model's struct (its header under pp/, pw/, ef/ or sb/; a
// particle-wall entry names the particle-particle struct where one law
// serves both, with the wall as a rigid partner: R* = R, m* = m), and id is
// its scene name, Type::kName, as an identifier: the composite laws
// (contact_law.hpp, field_law.hpp) name their parameter members and kinds
// after it, and the catalogue (catalog/catalog.cpp) checks that the two agree.
//
// Adding a model: its header, one line here, its catalogue entry
// (catalog/<pp|pw|ef|sb>/<model>.cpp, named in catalog/CMakeLists.txt), its
// test and its docs/models.md section. A line without a catalogue entry
// fails to link.
#include "kiesel/models/ef/centrifugal_casting.hpp"
#include "kiesel/models/ef/heat_exchange.hpp"
#include "kiesel/models/ef/langevin.hpp"
#include "kiesel/models/ef/viscous_drag.hpp"
#include "kiesel/models/lb/capillary_viscous_bond.hpp"
#include "kiesel/models/pp/heat_conduction.hpp"
#include "kiesel/models/pp/hertz.hpp"
#include "kiesel/models/pp/hertz_mindlin.hpp"
#include "kiesel/models/pp/hertz_mindlin_liquid.hpp"
#include "kiesel/models/pp/hertz_mindlin_vdw.hpp"
#include "kiesel/models/pp/jkr.hpp"
#include "kiesel/models/pp/linear_spring_dashpot.hpp"
#include "kiesel/models/pp/lubrication.hpp"
#include "kiesel/models/pp/popov_jkr.hpp"
#include "kiesel/models/pp/simple_viscoelastic.hpp"
#include "kiesel/models/pp/sintering.hpp"
#include "kiesel/models/pp/sintering_temperature.hpp"
#include "kiesel/models/pw/heat_transfer.hpp"
#include "kiesel/models/sb/aerogel.hpp"
#include "kiesel/models/sb/creep.hpp"
#include "kiesel/models/sb/elastic.hpp"
#include "kiesel/models/sb/elastic_perfectly_plastic.hpp"
#include "kiesel/models/sb/heat_conduction.hpp"
#include "kiesel/models/sb/kelvin.hpp"
#include "kiesel/models/sb/linear_plastic.hpp"
#include "kiesel/models/sb/plastic_concrete.hpp"
#include "kiesel/models/sb/thermal.hpp"
#include "kiesel/models/sb/weakening.hpp"

// Kept out of clang-format, which would join the lines.
// clang-format off

// Between two particles. Contact models: `evaluate(params, state, history,
// dt)`, may keep the tangential spring and PairHistory::aux. Additive
// models are stateless: `evaluate(params, state, dt)`.
#define KIESEL_PP_MODELS(CONTACT, ADDITIVE)             \
    CONTACT(HertzMindlin, hertz_mindlin)                \
    CONTACT(Hertz, hertz)                               \
    CONTACT(LinearSpringDashpot, linear_spring_dashpot) \
    CONTACT(SimpleViscoElastic, simple_viscoelastic)    \
    CONTACT(Jkr, jkr)                                   \
    CONTACT(PopovJkr, popov_jkr)                        \
    CONTACT(HertzMindlinVdW, hertz_mindlin_vdw)         \
    CONTACT(HertzMindlinLiquid, hertz_mindlin_liquid)   \
    ADDITIVE(Lubrication, lubrication)                  \
    CONTACT(Sintering, sintering)                       \
    CONTACT(SinteringTemperature, sintering_temperature) \
    ADDITIVE(HeatConduction, heat_conduction)

// Between a particle and a wall, as above.
#define KIESEL_PW_MODELS(CONTACT, ADDITIVE)             \
    CONTACT(HertzMindlin, hertz_mindlin)                \
    CONTACT(LinearSpringDashpot, linear_spring_dashpot) \
    CONTACT(SimpleViscoElastic, simple_viscoelastic)    \
    CONTACT(Jkr, jkr)                                   \
    CONTACT(PopovJkr, popov_jkr)                        \
    CONTACT(HertzMindlinLiquid, hertz_mindlin_liquid)   \
    ADDITIVE(HeatTransfer, heat_transfer)

// External fields acting on every particle (gravity is the scene's global
// acceleration and is not listed): `evaluate(params, field_state, dt)`.
#define KIESEL_FIELD_MODELS(FIELD)                 \
    FIELD(ViscousDrag, viscous_drag)               \
    FIELD(CentrifugalCasting, centrifugal_casting) \
    FIELD(HeatExchange, heat_exchange)             \
    FIELD(Langevin, langevin)

// Solid bonds (sb/): one mechanical model acts on every bond of a run,
// `evaluate(params, bond_inputs, bond_state)` returning a BondForce; additive
// bond models (heat conduction through the bond) are stateless,
// `evaluate(params, bond_inputs)` returning the heat flow into i (W). The
// parameters are per bond material.
#define KIESEL_SB_MODELS(BOND, ADDITIVE)                          \
    BOND(ElasticBond, elastic)                                    \
    BOND(KelvinBond, kelvin)                                      \
    BOND(LinearPlasticBond, linear_plastic)                       \
    BOND(ElasticPerfectlyPlasticBond, elastic_perfectly_plastic)  \
    BOND(CreepBond, creep)                                        \
    BOND(WeakeningBond, weakening)                                \
    BOND(PlasticConcreteBond, plastic_concrete)                   \
    BOND(AerogelBond, aerogel)                                    \
    BOND(ThermalBond, thermal)                                    \
    BOND(CapillaryViscousBond, capillary_viscous)                 \
    ADDITIVE(BondHeatConduction, heat_conduction)

// The empty expansion, for the roles a use of a list skips.
#define KIESEL_X_SKIP(Type, id)

// clang-format on
