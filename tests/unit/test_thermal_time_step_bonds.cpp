// The thermal time step (sim/stability.hpp) of particles that exchange heat through solid bonds
// (models.solid_bond heat_conduction): the bond's conductance G = f k A / L0 is one more path of
// a bonded particle, tau = m c_p / G, and scene_warnings names it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/sim/scene_checks.hpp"
#include "kiesel/sim/stability.hpp"

using namespace kiesel;

namespace {

// Three spheres R = 1 mm, rho = 1000 kg/m^3 (m = 4.18879e-6 kg), c_p = 10 J/(kg K)
// (m c_p = 4.18879e-5 J/K), on the x axis 2.2 mm apart; bond 0 joins 0-1 (d = 1 mm, L0 = 2.2 mm),
// bond 1 joins 1-2 (d = 2 mm, L0 = 2.2 mm); particle 2 has no bond of its own besides bond 1.
// Bond material k = 50 W/(m K). No other heat model.
Scene bonded_chain(real scaling) {
    Scene s;
    s.time_step = 1e-6;
    s.end_time = 1;
    s.save_interval = 1;
    s.materials.push_back({"grain", 1000, 1e8, 0.3, {{"heat_capacity", 10.0}}});
    s.materials.push_back({"bond",
                           1000,
                           1e8,
                           0.3,
                           {{"thermal_conductivity", 50.0}, {"tensile_strength", 1e12}, {"shear_strength", 1e12}}});
    for (int k = 0; k < 4; ++k) {
        ParticleInit p;
        p.radius = p.contact_radius = 1e-3;
        p.position = {k * 2.2e-3, 0, 0};
        s.particles.push_back(p);
    }
    BondSpec a;
    a.i = 0;
    a.j = 1;
    a.diameter = 1e-3;
    a.initial_length = 2.2e-3;
    a.material = 1;
    BondSpec b = a;
    b.i = 1;
    b.j = 2;
    b.diameter = 2e-3;
    s.bonds = {a, b};
    s.solid_bond = {{"elastic", {}}, {"heat_conduction", {{"scaling_factor", scaling}}}};
    return s;
}

constexpr double kMassCp = 1000 * 4.0 / 3.0 * M_PI * 1e-9 * 10;  // J/K, 4.18879e-5

// G = f k A / L0: bond 0 (d = 1 mm) 50 * 7.853982e-7 / 2.2e-3 = 1.784996e-2 W/K, bond 1 (d = 2 mm)
// four times that, 7.139983e-2 W/K. Particle 0 has bond 0 only: tau = 4.18879e-5 / 1.784996e-2
// = 2.346665e-3 s; particles 1 and 2 have bond 1: tau = 5.866663e-4 s; particle 3 none (infinite).
// To 1e-12 relative (the same arithmetic).
TEST(ThermalTimeStepBonds, BondConductanceSetsTauOfEachBondedParticle) {
    const Scene s = bonded_chain(1);
    const double g0 = 50 * M_PI * 1e-6 / 4 / 2.2e-3, g1 = 4 * g0;
    const sim::ThermalTimeStep t0 = sim::thermal_time_step(s, 0);
    EXPECT_NEAR(t0.seconds, kMassCp / g0, 1e-12 * t0.seconds);
    EXPECT_EQ(t0.model, "heat_conduction (solid bond)");
    EXPECT_NE(t0.law.find("f k A / L0 of bond 0"), std::string::npos) << t0.law;
    for (std::size_t i : {1u, 2u}) {
        const sim::ThermalTimeStep t = sim::thermal_time_step(s, i);
        EXPECT_NEAR(t.seconds, kMassCp / g1, 1e-12 * t.seconds) << "particle " << i;
        EXPECT_NE(t.law.find("of bond 1"), std::string::npos) << t.law;
    }
    EXPECT_TRUE(std::isinf(sim::thermal_time_step(s, 3).seconds)) << "an unbonded particle exchanges no heat";
    EXPECT_EQ(sim::shortest_thermal_time_step_particle(s), 1u);
    // The scaling factor f multiplies G: f = 2 halves tau.
    EXPECT_NEAR(sim::thermal_time_step(bonded_chain(2), 0).seconds, kMassCp / (2 * g0), 1e-12 * t0.seconds);
}

TEST(ThermalTimeStepBonds, NoHeatConductionModelNoBondTau) {
    Scene s = bonded_chain(1);
    s.solid_bond = {{"elastic", {}}};
    EXPECT_TRUE(std::isinf(sim::thermal_time_step(s, 0).seconds));
}

// time_step 1e-3 s against the shortest tau 5.866663e-4 s (particle 1): warned, naming the bond
// model; 1e-6 s: no thermal warning.
TEST(ThermalTimeStepBonds, SceneWarningsNameTheBondConduction) {
    Scene s = bonded_chain(1);
    const auto thermal_warning = [](const Scene& scene) {
        for (const std::string& w : sim::scene_warnings(scene))
            if (w.find("thermal time step") != std::string::npos) return w;
        return std::string();
    };
    EXPECT_TRUE(thermal_warning(s).empty()) << thermal_warning(s);
    s.time_step = 1e-3;
    const std::string w = thermal_warning(s);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w.find("particle 1 "), std::string::npos) << w;
    EXPECT_NE(w.find("under heat_conduction (solid bond)"), std::string::npos) << w;
    EXPECT_NE(w.find("= 0.000587 s"), std::string::npos) << w;
}

}  // namespace
