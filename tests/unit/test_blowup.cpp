// Blow-up detection and the checks of the initial state.
#include <gtest/gtest.h>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/sim/initial_checks.hpp"
#include "kiesel/sim/simulator.hpp"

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
    s.domain = {true, {-1, -1, -1}, {2.5e-3, 1, 1}};  // the second sphere is outside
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

}  // namespace
