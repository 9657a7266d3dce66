// Sphere on an inclined plane: rolls without slipping iff tan(theta) <= 3.5 mu,
// then a = 5/7 g sin(theta); otherwise a = g (sin - mu cos) and the angular
// acceleration is 2.5 mu g cos(theta) / R (REFERENCE_CASES.md, tolerance 1 %).
#include <gtest/gtest.h>

#include <cmath>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kG = 9.81, kR = 1e-3, kRho = 2500;

struct InclineResult {
    real accel, angular_accel;
};

// Tilted: the plane is rotated by theta about y (downhill = +x), gravity
// vertical. Otherwise the plane is flat and gravity is tilted instead.
InclineResult run_incline(real theta_deg, real mu, bool tilt_plane) {
    const real th = theta_deg * M_PI / 180;
    const real c = std::cos(th), s = std::sin(th);
    auto tilt = [&](const Vec3& v) { return tilt_plane ? Vec3{v.x * c + v.z * s, v.y, -v.x * s + v.z * c} : v; };
    Scene sc = base_scene(2e-6, 1.0);
    sc.materials.push_back(material("m", 1e8, 0.3, kRho));
    sc.interactions.fallback = {0.5, mu, 0.0};
    geometry::TriangleMesh plane = fan_plane(0.05, 0.0);
    for (Vec3& v : plane.vertices) v = tilt(v);
    sc.walls.push_back(wall(plane, 0));
    sc.gravity = tilt_plane ? Vec3{0, 0, -kG} : Vec3{kG * s, 0, -kG * c};
    // Starts just above the plane, left of the fan's centre vertex: it rolls
    // over the diagonal edges near the centre onto another triangle.
    sc.particles.push_back(sphere(kR, tilt(Vec3{-1e-3, 2e-4, kR * 0.9999}), {}));
    const Vec3 downhill = tilt_plane ? Vec3{c, 0, -s} : Vec3{1, 0, 0};

    sim::Simulator sim(sc, options(1));
    sim.advance_to(0.01);  // initial settling into the static overlap
    const Frame f1 = sim.frame();
    sim.advance_to(0.04);  // ~1000 contact periods
    const Frame f2 = sim.frame();
    const real dt = f2.time - f1.time;
    EXPECT_GT(f2.contacts_pw, 0u);
    return {dot(f2.velocity[0] - f1.velocity[0], downhill) / dt,
            (f2.angular_velocity[0].y - f1.angular_velocity[0].y) / dt};
}

struct InclineCase {
    real theta, mu, accel;
    bool rolls;
};

class Incline : public ::testing::TestWithParam<std::tuple<InclineCase, bool>> {};

TEST_P(Incline, AccelerationMatchesRigidBodyTheory) {
    const auto [c, tilt_plane] = GetParam();
    const InclineResult r = run_incline(c.theta, c.mu, tilt_plane);
    EXPECT_NEAR(r.accel, c.accel, 0.01 * c.accel);
    const real th = c.theta * M_PI / 180;
    const real expected_alpha = c.rolls ? c.accel / kR : 2.5 * c.mu * kG * std::cos(th) / kR;
    EXPECT_NEAR(r.angular_accel, expected_alpha, 0.01 * expected_alpha);
}

INSTANTIATE_TEST_SUITE_P(Cases, Incline,
                         ::testing::Combine(::testing::Values(InclineCase{20, 0.5, 2.3966, true},
                                                              InclineCase{30, 0.3, 3.5036, true},
                                                              InclineCase{30, 0.1, 4.0554, false}),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             const InclineCase c = std::get<0>(info.param);
                             return "theta" + std::to_string(static_cast<int>(c.theta)) + "_mu" +
                                    std::to_string(static_cast<int>(c.mu * 10)) +
                                    (std::get<1>(info.param) ? "_tilted_plane" : "_tilted_gravity");
                         });

}  // namespace
