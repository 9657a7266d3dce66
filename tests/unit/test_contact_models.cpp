// Hertz-Mindlin law at chosen states against hand computation, Newton's
// third law of the pair evaluation, no force out of contact, and the
// catalogue's builder of its parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/models/pp/hertz_mindlin.hpp"
#include "kiesel/sim/law_tables.hpp"

using namespace kiesel;
using models::HertzMindlin;

namespace {

TEST(HertzMindlinParams, EffectiveModuliAndDamping) {
    const auto p = models::make_hertz_mindlin_params(5e7, 0.3, 5e7, 0.3, 0.5, 0.5, 0.1);
    EXPECT_NEAR(p.e_star, 5e7 / (2 * (1 - 0.09)), 1e-6);  // 2.747e7 Pa (B1.md)
    const real g = 5e7 / 2.6;
    EXPECT_NEAR(p.g_star, g / (2 * 1.7), 1e-6);  // 5.656e6 Pa
    EXPECT_NEAR(p.beta, std::log(0.5) / std::sqrt(M_PI * M_PI + std::log(0.5) * std::log(0.5)), 1e-15);
    EXPECT_EQ(models::make_hertz_mindlin_params(1e9, 0.2, 1e9, 0.2, 1.0, 0, 0).beta, 0.0);
}

TEST(HertzMindlin, NormalForceIsHertzPlusTsujiDamping) {
    const auto p = models::make_hertz_mindlin_params(1e8, 0.25, 2e8, 0.3, 0.7, 0.4, 0.0);
    models::ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = 2e-6;
    c.rel_velocity = {0, 0, -0.3};
    c.r_eff = 5e-4;
    c.m_eff = 1e-6;
    HertzMindlin::History h;
    const auto f = HertzMindlin::evaluate(p, c, h, 1e-7);
    const real sn = 2 * p.e_star * std::sqrt(c.r_eff * c.overlap);
    const real elastic = 4.0 / 3.0 * p.e_star * std::sqrt(c.r_eff) * std::pow(c.overlap, 1.5);
    const real damping = 2 * std::sqrt(5.0 / 6.0) * p.beta * (-0.3) * std::sqrt(sn * c.m_eff);
    EXPECT_NEAR(f.normal_force, elastic + damping, 1e-12 * elastic);
    EXPECT_GT(damping, 0) << "damping must resist approach";
    EXPECT_NEAR(f.force.z, f.normal_force, 1e-15);
    EXPECT_EQ(f.force.x, 0.0);
    EXPECT_EQ(h.tangential, Vec3{});
}

TEST(HertzMindlin, TangentialSpringThenCoulombCap) {
    const auto p = models::make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 1.0, 0.3, 0.0);
    models::ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = 1e-6;
    c.rel_velocity = {0.01, 0, 0};
    c.r_eff = 1e-3;
    c.m_eff = 1e-6;
    HertzMindlin::History h;
    const real dt = 1e-7;
    auto f = HertzMindlin::evaluate(p, c, h, dt);
    const real st = 8 * p.g_star * std::sqrt(c.r_eff * c.overlap);
    EXPECT_NEAR(h.tangential.x, 0.01 * dt, 1e-20);
    EXPECT_NEAR(f.force.x, -st * 0.01 * dt, 1e-12 * st * 0.01 * dt);  // e = 1: no damping
    // Keep sliding: the force saturates at mu |Fn| and the spring follows it.
    for (int k = 0; k < 100000; ++k) f = HertzMindlin::evaluate(p, c, h, dt);
    EXPECT_NEAR(f.force.x, -0.3 * f.normal_force, 1e-12 * f.normal_force);
    EXPECT_NEAR(h.tangential.x, 0.3 * f.normal_force / st, 1e-12);
}

TEST(HertzMindlin, HistoryIsRotatedIntoTheTangentPlaneKeepingItsLength) {
    const auto p = models::make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 1.0, 10.0, 0.0);
    models::ContactState c;
    const real a = 0.1;
    c.normal = {std::sin(a), 0, std::cos(a)};  // the contact turned by 0.1 rad about y
    c.overlap = 1e-6;
    c.r_eff = 1e-3;
    c.m_eff = 1e-6;
    HertzMindlin::History h{{1e-7, 0, 0}, 0, {}};
    HertzMindlin::evaluate(p, c, h, 1e-7);
    EXPECT_NEAR(norm(h.tangential), 1e-7, 1e-20);
    EXPECT_NEAR(dot(h.tangential, c.normal), 0.0, 1e-22);
}

TEST(HertzMindlin, RollingResistanceOpposesRelativeRotation) {
    const auto p = models::make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 1.0, 0.5, 0.05);
    models::ContactState c;
    c.normal = {0, 0, 1};
    c.overlap = 1e-6;
    c.r_eff = 1e-3;
    c.m_eff = 1e-6;
    c.rel_angular_velocity = {0, 3, 0};
    HertzMindlin::History h;
    const auto f = HertzMindlin::evaluate(p, c, h, 1e-7);
    EXPECT_NEAR(f.rolling_torque.y, -0.05 * f.normal_force * 1e-3, 1e-15);
    EXPECT_EQ(f.rolling_torque.x, 0.0);
}

TEST(PairEvaluation, NewtonsThirdLawAndNoForceOutOfRange) {
    const auto p = models::make_hertz_mindlin_params(1e8, 0.25, 1e8, 0.25, 0.6, 0.5, 0.02);
    HertzMindlin::History h;
    contact::PairContactResult r;
    const Vec3 xi{0, 0, 0}, xj{1.5e-3, 0.2e-3, -0.1e-3};
    const Vec3 vi{0.1, 0, 0}, vj{-0.1, 0.05, 0}, wi{0, 10, 3}, wj{5, 0, 0};
    const contact::PairBodies b{xi, xj, vi, vj, wi, wj, 1e-3, 0.6e-3, 4e-6, 1e-6, 0, 0};
    ASSERT_TRUE(contact::evaluate_pair<HertzMindlin>(p, h, b, 1.6e-3, 1e-7, r));
    // Linear momentum: j gets -F by construction. Angular momentum about the
    // origin is conserved up to the rolling couple: r_i x F_i + r_j x F_j + T_i + T_j
    // has no contribution from the contact force itself.
    const Vec3 l = cross(xi, r.force_i) + cross(xj, -r.force_i) + r.torque_i + r.torque_j;
    EXPECT_LT(norm(l), 1e-12 * norm(r.force_i) * 1e-3);
    const real gap = 1e-9;
    contact::PairBodies apart = b;
    apart.xj = {1.6e-3 + gap, 0, 0};
    EXPECT_FALSE(contact::evaluate_pair<HertzMindlin>(p, h, apart, 1.6e-3, 1e-7, r));
}

// The catalogue's hertz_mindlin entries (both families, one builder): the
// parameters of make_hertz_mindlin_params with particle material a and
// partner b, and critical damping in the limit e -> 0 rather than log(0).
TEST(HertzMindlinCatalog, BothFamiliesBuildTheSameParameters) {
    const Material a{"a", 2500, 1e8, 0.25, {}}, b{"b", 7800, 2e8, 0.3, {}};
    const std::map<std::string, real> none;
    const auto* pp = catalog::find_model(catalog::Family::ParticleParticle, "hertz_mindlin");
    const auto* pw = catalog::find_model(catalog::Family::ParticleWall, "hertz_mindlin");
    ASSERT_TRUE(pp && pw);
    const Interaction in{0.5, 0.3, 0.01};
    models::PairLaw::Params p;
    models::WallLaw::Params w;
    pp->build_pair({a, b, in, none}, p);
    pw->build_wall({a, b, in, none}, w);
    EXPECT_EQ(p.kind, models::PairLaw::Kind::hertz_mindlin);
    EXPECT_EQ(w.kind, models::WallLaw::Kind::hertz_mindlin);
    const auto expected = models::make_hertz_mindlin_params(1e8, 0.25, 2e8, 0.3, 0.5, 0.3, 0.01);
    for (const HertzMindlin::Params& got : {p.hertz_mindlin, w.hertz_mindlin}) {
        EXPECT_EQ(got.e_star, expected.e_star);
        EXPECT_EQ(got.g_star, expected.g_star);
        EXPECT_EQ(got.beta, expected.beta);
        EXPECT_EQ(got.mu_s, 0.3);
        EXPECT_EQ(got.mu_r, 0.01);
    }
    const Interaction plastic{0, 0.3, 0.01};
    pp->build_pair({a, b, plastic, none}, p);
    pw->build_wall({a, b, plastic, none}, w);
    EXPECT_EQ(p.hertz_mindlin.beta, -1.0);
    EXPECT_EQ(w.hertz_mindlin.beta, -1.0);
}

// Every built-in model has its catalogue entry (a law, a reference) and the
// builder of its family, which the lists of model_list.hpp give it.
TEST(Catalog, EveryBuiltInModelHasItsEntryAndBuilder) {
    int built_in = 0;
    for (const catalog::ModelInfo& m : catalog::model_catalog()) {
        if (!m.device) continue;  // a plugin's
        ++built_in;
        EXPECT_FALSE(m.law.empty()) << m.name;
        EXPECT_FALSE(m.reference.empty()) << m.name;
        EXPECT_EQ(bool(m.build_pair), m.family == catalog::Family::ParticleParticle) << m.name;
        EXPECT_EQ(bool(m.build_wall), m.family == catalog::Family::ParticleWall) << m.name;
        EXPECT_EQ(bool(m.build_field), m.family == catalog::Family::ExternalField) << m.name;
        EXPECT_EQ(bool(m.build_bond), m.family == catalog::Family::SolidBond) << m.name;
        EXPECT_EQ(m.role == catalog::Role::Field, m.family == catalog::Family::ExternalField) << m.name;
    }
    // 23 contact and field models, 2 solid-bond models (elastic, kelvin), 4 plastic ones
    // (linear_plastic, elastic_perfectly_plastic, creep, weakening) and 4 more (plastic_concrete,
    // aerogel, thermal, heat_conduction), and the liquid bond capillary_viscous.
    EXPECT_EQ(built_in, 34);
}

// catalog::needs reads the flags of the scene's models.
TEST(Catalog, NeedsFollowTheModelsFlags) {
    Scene s;
    EXPECT_FALSE(catalog::needs(s).temperatures);
    EXPECT_FALSE(catalog::needs(s).aux);
    s.particle_particle = {{"jkr", {}}};
    EXPECT_FALSE(catalog::needs(s).temperatures);
    EXPECT_TRUE(catalog::needs(s).aux);
    s.particle_particle = {{"hertz_mindlin", {}}, {"heat_conduction", {}}};
    EXPECT_TRUE(catalog::needs(s).temperatures);
    EXPECT_FALSE(catalog::needs(s).aux);
    s.particle_particle = {{"hertz_mindlin", {}}};
    s.external_fields = {{"heat_exchange", {}}};
    EXPECT_TRUE(catalog::needs(s).temperatures);
}

// The rolling spring is kept (and saved) exactly where a contact model's rolling_model is epsd
// (index 1): a rule on the shared parameter, so every model that has it follows, in both families;
// the engines' law tables say the same as catalog::needs.
TEST(Catalog, RollingHistoryKeptExactlyWhereAModelChoosesEpsd) {
    int with_parameter = 0;
    for (const catalog::ModelInfo& m : catalog::model_catalog()) {
        if (m.family == catalog::Family::ExternalField || m.family == catalog::Family::SolidBond) continue;
        const auto p = std::find_if(m.parameters.begin(), m.parameters.end(),
                                    [](const catalog::ParameterInfo& q) { return q.name == "rolling_model"; });
        const bool has = p != m.parameters.end();
        with_parameter += has ? 1 : 0;
        if (has) {
            EXPECT_EQ(catalog::choice_index(*p, "epsd"), 1) << m.name;
        }
        EXPECT_FALSE(catalog::keeps_rolling_history(m, {m.name, {}})) << m.name;  // the default: constant_torque
        EXPECT_FALSE(catalog::keeps_rolling_history(m, {m.name, {{"rolling_model", 0}}})) << m.name;
        EXPECT_EQ(catalog::keeps_rolling_history(m, {m.name, {{"rolling_model", 1}}}), has) << m.name;
    }
    // hertz, hertz_mindlin, linear_spring_dashpot, jkr, popov_jkr, hertz_mindlin_vdw,
    // hertz_mindlin_liquid: 7 particle-particle, and their particle-wall twins.
    EXPECT_GE(with_parameter, 7);

    Scene s;
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    s.particle_particle = {{"hertz_mindlin", {}}};
    s.particle_wall = {{"hertz_mindlin", {{"rolling_model", 0}}}};
    EXPECT_FALSE(catalog::needs(s).rolling);
    EXPECT_FALSE(sim::make_law_tables(s).rolling);
    s.particle_wall = {{"hertz_mindlin", {{"rolling_model", 1}}}};  // one family is enough
    EXPECT_TRUE(catalog::needs(s).rolling);
    EXPECT_TRUE(sim::make_law_tables(s).rolling);
    EXPECT_FALSE(sim::make_law_tables(s).aux);
    s.particle_wall = {{"hertz_mindlin", {}}};
    s.particle_particle = {{"jkr", {{"rolling_model", 1}}}};
    s.materials[0].properties["surface_energy"] = 0.05;
    EXPECT_TRUE(catalog::needs(s).rolling);
    EXPECT_TRUE(catalog::needs(s).aux);
    EXPECT_TRUE(sim::make_law_tables(s).rolling);
}

}  // namespace
