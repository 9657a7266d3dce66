// The sole-model fast path (sole_contact_law.hpp): it claims exactly the
// tables where the composite law would add nothing to its model, and there
// it gives the composite's bits, history included.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "kiesel/models/sole_contact_law.hpp"

using namespace kiesel;
using models::PairLaw;
using models::SolePairHertzMindlin;
using models::SoleWallHertzMindlin;
using models::WallLaw;

namespace {

template <class Params>
Params hertz_mindlin_alone() {
    Params p;
    p.kind = decltype(p.kind)::hertz_mindlin;
    p.hertz_mindlin = models::make_hertz_mindlin_params(5e7, 0.3, 7e7, 0.25, 0.5, 0.4, 0.05);
    return p;
}

void expect_same_bits(const Vec3& a, const Vec3& b) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.x), std::bit_cast<std::uint64_t>(b.x));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.y), std::bit_cast<std::uint64_t>(b.y));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.z), std::bit_cast<std::uint64_t>(b.z));
}

TEST(SoleContactLaw, CoversHertzMindlinWithoutAdditiveModelsOnly) {
    EXPECT_TRUE(SolePairHertzMindlin::covers(hertz_mindlin_alone<PairLaw::Params>()));
    EXPECT_TRUE(SoleWallHertzMindlin::covers(hertz_mindlin_alone<WallLaw::Params>()));
    EXPECT_FALSE(SolePairHertzMindlin::covers(PairLaw::Params{}));  // no model

    PairLaw::Params jkr = hertz_mindlin_alone<PairLaw::Params>();
    jkr.kind = PairLaw::Kind::jkr;
    EXPECT_FALSE(SolePairHertzMindlin::covers(jkr));
    PairLaw::Params lubricated = hertz_mindlin_alone<PairLaw::Params>();
    lubricated.use_lubrication = true;
    EXPECT_FALSE(SolePairHertzMindlin::covers(lubricated));
    PairLaw::Params conducting = hertz_mindlin_alone<PairLaw::Params>();
    conducting.use_heat_conduction = true;
    EXPECT_FALSE(SolePairHertzMindlin::covers(conducting));
    PairLaw::Params plugin = hertz_mindlin_alone<PairLaw::Params>();
    plugin.use_additive_plugin = true;
    EXPECT_FALSE(SolePairHertzMindlin::covers(plugin));
    WallLaw::Params heated = hertz_mindlin_alone<WallLaw::Params>();
    heated.use_heat_transfer = true;
    EXPECT_FALSE(SoleWallHertzMindlin::covers(heated));
}

TEST(SoleContactLaw, SameBitsAsTheCompositeOverAStickSlipHistory) {
    const PairLaw::Params p = hertz_mindlin_alone<PairLaw::Params>();
    models::ContactState c;
    c.r_eff = 2.5e-4;
    c.m_eff = 6.5e-7;
    c.rel_angular_velocity = {0.3, -1.0, 2.0};
    models::PairHistory h_law, h_sole;
    for (int k = 0; k < 400; ++k) {  // approach, stick, slip (the spring's cap), separation
        const real s = 1e-3 * k;
        const Vec3 n{std::sin(s), 0.2, 1.0};
        c.normal = n * (1 / norm(n));
        c.overlap = 2e-6 * std::sin(0.01 * k);
        c.rel_velocity = {0.02 * std::cos(0.05 * k), 0.01, -0.05 * std::cos(0.01 * k)};
        const models::ContactForce a = PairLaw::evaluate(p, c, h_law, 1e-7);
        const models::ContactForce b = SolePairHertzMindlin::evaluate(p, c, h_sole, 1e-7);
        expect_same_bits(a.force, b.force);
        expect_same_bits(a.rolling_torque, b.rolling_torque);
        expect_same_bits(h_law.tangential, h_sole.tangential);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.heat), std::bit_cast<std::uint64_t>(b.heat));
    }
}

}  // namespace
