// Several models at once, as a scene combines them: a wet, stirred bed with
// heat conduction between particles, a heated JKR floor, and external
// fields. Checks that the combination keeps Kiesel's guarantees on every
// backend: a restart continues bit for bit (springs, bridges and necks in
// aux, temperatures), the thread count does not change the bits, and the
// device engine on the host gives the CPU engine's bits.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

Scene mixed_scene(bool fields) {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    for (const char* name : {"a", "b"}) {
        Material m = material(name, name[0] == 'a' ? 5e7 : 1e8, 0.3, name[0] == 'a' ? 2500 : 4000);
        m.properties = {{"surface_energy", 0.05},
                        {"thermal_conductivity", name[0] == 'a' ? 1.0 : 20.0},
                        {"heat_capacity", name[0] == 'a' ? 800.0 : 450.0}};
        s.materials.push_back(m);
    }
    s.interactions.fallback = {0.5, 0.5, 0.05};
    s.detection.auto_skin = true;
    // Bridges of 1e-13 m^3 rupture at (1 + theta/2) V^(1/3) = 5.4e-5 m: contact radii reach 3e-5 m further.
    s.particle_particle = {{"hertz_mindlin_liquid", {{"bridge_volume", 1e-13}}}, {"heat_conduction", {}}};
    s.particle_wall = {{"jkr", {}}, {"heat_transfer", {{"wall_temperature", 400}}}};
    if (fields) s.external_fields = {{"viscous_drag", {{"medium_viscosity", 1.8e-5}, {"medium_density", 1.2}}}};
    std::mt19937_64 rng(7);
    auto u = [&] { return uniform01(rng); };
    const real d = 1.2e-3;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                ParticleInit p = sphere(0.45e-3 + 0.1e-3 * u(), {(i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d + 0.1e-3},
                                        {0.2 * (u() - 0.5), 0.2 * (u() - 0.5), -0.3 * u()}, (i + k) % 2);
                p.contact_radius = p.radius + 3e-5;
                p.temperature = 280 + 40 * u();
                s.particles.push_back(p);
            }
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {4 * d, 4 * d, 20 * d}, true), 0));
    WallSpec paddle = wall(geometry::make_plane({2 * d, 2 * d, 1.5 * d}, {1, 0, 0}, d, 2), 1);
    paddle.angular_velocity = {0, 0, 20};
    paddle.rotation_center = {2 * d, 2 * d, 0};
    s.walls.push_back(paddle);
    return s;
}

Frame run(const Scene& s, sim::SimulatorOptions o, int steps) {
    sim::Simulator sim(s, o);
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

// The scene must exercise what the tests claim: bridges, wall necks, heat flows.
TEST(ModelsMix, TheSceneFormsBridgesNecksAndExchangesHeat) {
    const Scene s = mixed_scene(true);
    const Frame f = run(s, options(1), 4000);
    ASSERT_EQ(f.temperature.size(), s.particles.size());
    std::size_t bridges = 0;
    for (const double a : f.history.pair_aux) bridges += a != 0 ? 1 : 0;
    std::size_t necks = 0;
    for (const double a : f.history.wall_aux) necks += a != 0 ? 1 : 0;
    EXPECT_GT(bridges, 20u);
    EXPECT_GT(necks, 5u);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        changed += f.temperature[i] != s.particles[i].temperature ? 1 : 0;
    EXPECT_GT(changed, s.particles.size() / 2);
    for (const double t : f.temperature) {
        EXPECT_GT(t, 279.0);  // between the coldest particle and the 400 K floor
        EXPECT_LT(t, 400.0);
    }
}

TEST(ModelsMix, RestartContinuesBitwise) {
    const Scene s = mixed_scene(true);
    const Frame reference = run(s, options(2), 4000);
    sim::Simulator first(s, options(2));
    for (int k = 0; k < 2345; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_FALSE(saved.history.pair_aux.empty());
    ASSERT_FALSE(saved.temperature.empty());
    sim::Simulator resumed(s, options(1), saved);
    while (resumed.step_count() < 4000) resumed.step();
    expect_same_frame(resumed.frame(), reference);
}

TEST(ModelsMix, ThreadCountDoesNotChangeTheBits) {
    const Scene s = mixed_scene(true);
    expect_same_frame(run(s, options(1), 3000), run(s, options(2), 3000));
}

TEST(ModelsMix, DeviceOnHostGivesTheCpuEnginesBits) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA: compared statistically elsewhere";
    const Scene s = mixed_scene(true);
    expect_same_frame(run(s, {2, sim::Backend::Cpu}, 3000), run(s, {2, sim::Backend::DeviceHost}, 3000));
}

}  // namespace
