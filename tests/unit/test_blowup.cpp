// Blow-up detection and the checks of the initial state.
#include <gtest/gtest.h>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/sim/initial_checks.hpp"
#include "kiesel/sim/scene_checks.hpp"
#include "kiesel/sim/simulator.hpp"
#include "kiesel/sim/stability.hpp"

#include <regex>

using namespace kiesel;

namespace {

Scene two_spheres(real gap, real dt) {
    Scene s;
    s.time_step = dt;
    s.end_time = 1;
    s.save_interval = 1;
    s.gravity = {};
    s.materials.push_back({"m", 2500, 5e7, 0.3, {}});
    for (int k = 0; k < 2; ++k) {
        ParticleInit p;
        p.radius = p.contact_radius = 1e-3;
        p.position = {k * (2e-3 + gap), 0, 0};
        s.particles.push_back(p);
    }
    return s;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(InitialChecks, SmallOverlapWarnsDeepOverlapIsAnError) {
    EXPECT_TRUE(sim::check_initial_state(two_spheres(1e-6, 1e-6)).warnings.empty());
    const auto warn = sim::check_initial_state(two_spheres(-0.1e-3, 1e-6));  // 10 %
    ASSERT_EQ(warn.warnings.size(), 1u);
    EXPECT_TRUE(warn.errors.empty());
    EXPECT_TRUE(contains(warn.warnings[0], "particles 0 and 1")) << warn.warnings[0];
    EXPECT_TRUE(contains(warn.warnings[0], "10 %")) << warn.warnings[0];
    const auto err = sim::check_initial_state(two_spheres(-0.4e-3, 1e-6));  // 40 %
    ASSERT_EQ(err.errors.size(), 1u);
    EXPECT_TRUE(contains(err.errors[0], "40 %")) << err.errors[0];
}

TEST(InitialChecks, ParticlesInWallsAndOutsideTheDomain) {
    Scene s = two_spheres(1e-3, 1e-6);
    WallSpec w;
    w.name = "floor";
    w.mesh = geometry::make_plane({0, 0, 0.5e-3}, {0, 0, 1}, 0.1, 1);  // cuts both spheres by 50 %
    s.walls.push_back(w);
    s.domain.enabled = true;  // the second sphere is outside
    s.domain.min = {-1, -1, -1};
    s.domain.max = {2.5e-3, 1, 1};
    const auto c = sim::check_initial_state(s);
    ASSERT_EQ(c.errors.size(), 1u);
    EXPECT_TRUE(contains(c.errors[0], "'floor'")) << c.errors[0];
    EXPECT_TRUE(contains(c.errors[0], "50 %")) << c.errors[0];
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_TRUE(contains(c.warnings[0], "outside the simulation domain")) << c.warnings[0];
}

TEST(BlowUp, TooLargeTimeStepStopsWithParticleTimeAndCause) {
    // Head-on at 5 m/s with dt = 1e-4 s, far above 0.2 T_R (~2e-5 s for these spheres).
    Scene s = two_spheres(0.1e-3, 1e-4);
    s.particles[0].velocity = {5, 0, 0};
    s.particles[1].velocity = {-5, 0, 0};
    for (const sim::Backend b : {sim::Backend::Cpu, sim::Backend::DeviceHost}) {
        sim::Simulator sim(s, {1, b});
        try {
            for (int k = 0; k < 100; ++k) sim.step();
            FAIL() << "expected a blow-up";
        } catch (const SimulationError& e) {
            const std::string m = e.what();
            EXPECT_TRUE(contains(m, "particle 0")) << m;
            EXPECT_TRUE(contains(m, "t = ")) << m;
            EXPECT_TRUE(contains(m, "Rayleigh time")) << m;
            EXPECT_TRUE(contains(m, "use time_step <=")) << m;
        }
    }
}

// One glass bead resting 1 % deep on a floor held at 400 K by heat_transfer (h = 1e5 W/(m^2 K),
// f = 0.2), with heat capacity `cp`. Its thermal time step at the blow-up overlap is
//   tau = m c_p / (f h pi R^2 0.25),  m = 2500 * 4/3 pi (1e-3)^3 = 1.047e-5 kg,
// with f h pi R^2 0.25 = 2e4 * 7.854e-7 = 1.571e-2 W/K: 6.67e-13 s for c_p = 1e-9 J/(kg K) (the
// reproduction of D4) and 0.533 s for glass's 800.
Scene heated_bead(real cp) {
    Scene s;
    s.time_step = 1e-5;
    s.end_time = 1;
    s.save_interval = 1;
    s.materials.push_back({"glass", 2500, 1e7, 0.25, {{"thermal_conductivity", 1.0}, {"heat_capacity", cp}}});
    s.materials.push_back({"steel", 7800, 2e8, 0.29, {{"thermal_conductivity", 45.0}, {"heat_capacity", 0.46}}});
    s.particle_particle = {{"hertz_mindlin", {}}, {"heat_conduction", {}}};
    s.particle_wall = {{"hertz_mindlin", {}},
                       {"heat_transfer", {{"wall_temperature", 400}, {"heat_transfer_coefficient", 1e5}}}};
    ParticleInit p;
    p.radius = p.contact_radius = 1e-3;
    p.position = {0, 0, 0.99e-3};
    s.particles.push_back(p);
    WallSpec w;
    w.name = "floor";
    w.material = 1;
    w.mesh = geometry::make_plane({0, 0, 0}, {0, 0, 1}, 0.02, 1);
    s.walls.push_back(w);
    return s;
}

TEST(BlowUp, ThermalBlowUpNamesParticleTimeTemperatureAndCauseAtTheSameStepInBothEngines) {
    const Scene s = heated_bead(1e-9);
    std::string messages[2];
    int k = 0;
    for (const sim::Backend b : {sim::Backend::Cpu, sim::Backend::DeviceHost}) {
        sim::Simulator sim(s, {1, b});
        try {
            for (int step = 0; step < 200; ++step) sim.step();
            ADD_FAILURE() << "expected a thermal blow-up";
        } catch (const SimulationError& e) {
            messages[k] = e.what();
            const std::string& m = messages[k];
            EXPECT_TRUE(contains(m, "temperature of particle 0 is ")) << m;
            EXPECT_TRUE(contains(m, " K at t = ")) << m;
            EXPECT_TRUE(contains(m, "not finite or below 0 K")) << m;
            EXPECT_TRUE(contains(m, "the thermal time step of particle 0 under heat_transfer is")) << m;
            EXPECT_TRUE(contains(m, "m c_p / (h A) = ")) << m;
            EXPECT_TRUE(contains(m, "raise heat_capacity of material 'glass'")) << m;
            // tau = 6.67e-13 s (above), printed to 3 digits.
            EXPECT_TRUE(contains(m, "= 6.67e-13 s")) << m;
        }
        ++k;
    }
    // The same step, particle and temperature in both engines: the messages are equal.
    EXPECT_EQ(messages[0], messages[1]);
    // Within a few steps: the update factor dt/tau = 1.5e7 flips the sign in the second step.
    const std::smatch step = [&] {
        std::smatch m;
        std::regex_search(messages[0], m, std::regex(R"(\(step (\d+)\))"));
        return m;
    }();
    ASSERT_EQ(step.size(), 2u) << messages[0];
    EXPECT_LE(std::stoi(step[1]), 5) << messages[0];
}

TEST(BlowUp, SoundHeatCapacityRunsWithoutBlowUpOrWarning) {
    const Scene s = heated_bead(800);
    for (const std::string& w : sim::scene_warnings(s)) EXPECT_FALSE(contains(w, "thermal time step")) << w;
    sim::Simulator sim(s, {1, sim::Backend::Cpu});
    for (int step = 0; step < 100; ++step) sim.step();
    const Frame f = sim.frame();
    ASSERT_EQ(f.temperature.size(), 1u);
    // Warming towards 400 K, slowly: 100 steps are 1e-3 s against tau >= 0.533 s.
    EXPECT_GT(f.temperature[0], 293.15);
    EXPECT_LT(f.temperature[0], 300);
}

TEST(SceneWarnings, ThermalTimeStepFarBelowTheTimeStepIsNamed) {
    const std::vector<std::string> w = sim::scene_warnings(heated_bead(1e-9));
    std::string thermal;
    for (const std::string& x : w)
        if (contains(x, "thermal time step")) thermal = x;
    ASSERT_FALSE(thermal.empty()) << "no thermal warning among " << w.size();
    EXPECT_TRUE(contains(thermal, "particle 0 (material 'glass'")) << thermal;
    // tau = 6.667e-13 s (heated_bead); time_step / tau = 1e-5 / 6.667e-13 = 1.5e7; the heat capacity that
    // makes tau = time_step is 1e-9 * 1.5e7 = 0.015 J/(kg K); the step printed rounded down.
    EXPECT_TRUE(contains(thermal, "= 6.67e-13 s")) << thermal;
    EXPECT_TRUE(contains(thermal, "1.5e+07 times shorter")) << thermal;
    EXPECT_TRUE(contains(thermal, "at least 0.015 J/(kg K)")) << thermal;
    EXPECT_TRUE(contains(thermal, "time_step <= 6.66e-13 s")) << thermal;
}

TEST(SceneWarnings, ThermalTimeStepOfConductionAndOfTheHeatExchangeField) {
    // Conduction only (no wall): k = 1 W/(m K) (glass with glass), a = R sqrt(0.125) = 3.54e-4 m,
    // tau = m c_p / (2 k a) = 1.047e-5 * 1e-9 / (2 * 3.54e-4) = 1.48e-11 s.
    Scene s = heated_bead(1e-9);
    s.particle_wall = {{"hertz_mindlin", {}}};
    const sim::ThermalTimeStep c = sim::thermal_time_step(s, 0);
    EXPECT_EQ(c.model, "heat_conduction");
    EXPECT_NEAR(c.seconds, 1.0472e-14 / (2 * 1e-3 * std::sqrt(0.125)), 1e-3 * c.seconds);
    // heat_exchange with h = 10, no radiation: tau = m c_p / (h 4 pi R^2) = 1.047e-14 / 1.257e-4 = 8.33e-11 s.
    s.particle_particle = {{"hertz_mindlin", {}}};
    s.external_fields = {{"heat_exchange", {{"heat_transfer_coefficient", 10}, {"emissivity", 0}}}};
    const sim::ThermalTimeStep f = sim::thermal_time_step(s, 0);
    EXPECT_EQ(f.model, "heat_exchange");
    EXPECT_NEAR(f.seconds, 1.0472e-14 / (10 * 4 * 3.14159265 * 1e-6), 1e-3 * f.seconds);
    // No heat model: no thermal time step, no warning.
    s.external_fields.clear();
    EXPECT_TRUE(std::isinf(sim::thermal_time_step(s, 0).seconds));
}

// D11: with a radius of 1e-300 m, T_R = 6.05e-302 s and time_step / T_R ~ 1.65e296: the percentage
// is printed with three significant digits, not as 300 digits or an overflowed integer.
TEST(SceneWarnings, HugeTimeStepRatiosPrintInScientificNotation) {
    Scene s = two_spheres(1e-3, 1e-5);
    for (ParticleInit& p : s.particles) p.radius = p.contact_radius = 1e-300;
    const std::vector<std::string> w = sim::scene_warnings(s);
    ASSERT_FALSE(w.empty());
    EXPECT_TRUE(std::regex_search(w[0], std::regex(R"(is \d\.\d\de\+\d{3} % of the Rayleigh time)"))) << w[0];
    EXPECT_LT(w[0].size(), 300u) << w[0];
    try {
        sim::report_blow_up(s, sim::BlowUp::Overlap, 0, 1, 0.3, 1e-5, 1);
    } catch (const SimulationError& e) {
        const std::string m = e.what();
        EXPECT_FALSE(contains(m, "-9223372036854775808")) << m;
        EXPECT_TRUE(std::regex_search(m, std::regex(R"(is \d\.\d\de\+\d{3} % of the Rayleigh time)"))) << m;
        EXPECT_TRUE(contains(m, "by 30 % of the smaller radius")) << m;
    }
}

}  // namespace
