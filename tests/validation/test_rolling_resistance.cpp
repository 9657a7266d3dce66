// Rolling resistance that stops (issue 12 item 3), both rolling models of
// hertz_mindlin (rolling_model: constant_torque, epsd), a sphere of R = 1 mm
// on a flat plane wall (docs/models.md "Friction: Coulomb's law and rolling
// resistance").
//
// Rolling without slipping, the resistance M = mu_r F R* (R* = R on a wall,
// F = m g cos(theta) at rest on the plane) against the spin, friction F_t at
// the contact and gravity's part m g sin(theta) along the plane:
//   m a = m g sin(theta) + F_t,  I alpha = -R F_t - M,  a = R alpha
//   =>  a = (5/7) g (sin(theta) - mu_r cos(theta))            (I = 0.4 m R^2)
// (a) on the level a sphere rolling at v_0 decelerates at (5/7) mu_r g and
//     stops after 7 v_0^2 / (10 mu_r g), at t = 7 v_0 / (5 mu_r g);
// (b) on an incline below the rolling-friction angle, tan(theta) < mu_r,
//     it stays at rest;
// (c) above it, it rolls down at the acceleration above.
// Tolerances 1 % (the arm R - delta and the tangential spring's stretch
// change a and s by < 1e-3). At rest the sphere must not creep: the old
// constant torque (without the no-reversal limit) flipped the spin every
// step and crept at about 2.5 g sin(theta) dt; with it put back here the
// tests below measure 3.6e-6 m/s and 1.7e-7 m in 50 ms at theta = 4 deg
// (dt = 2e-6 s) and 2.3e-8 m in 20 ms after the stop on the level, and
// fail; the bounds are 1000 times smaller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kG = 9.81, kR = 1e-3, kRho = 2500, kYoung = 1e8, kNu = 0.3;
constexpr real kMuR = 0.1, kMuS = 0.5;  // rolls without slipping: tan(theta) < 3.5 mu_s
constexpr real kDt = 2e-6;              // s; the contact's normal period is 5.8e-4 s

enum Model { kConstantTorque = 0, kEpsd = 1 };

const char* model_name(int model) { return model == kEpsd ? "epsd" : "constant_torque"; }

// Gravity tilted by theta about y (downhill = +x); the sphere starts at its
// static overlap with speed v0 along x, rolling (w_y = v0 / R).
Scene rolling_scene(int model, real theta_deg, real v0) {
    const real th = theta_deg * M_PI / 180;
    Scene sc = base_scene(kDt, 1.0);
    sc.materials.push_back(material("m", kYoung, kNu, kRho));
    sc.interactions.fallback = {0.5, kMuS, kMuR};
    sc.particle_wall = {{"hertz_mindlin", {{"rolling_model", model}}}};
    sc.walls.push_back(wall(fan_plane(0.05, 0.0), 0));
    sc.gravity = {kG * std::sin(th), 0, -kG * std::cos(th)};
    // Hertz: m g cos(theta) = (4/3) E* sqrt(R) delta^(3/2), E* = E / (2 (1 - nu^2)).
    const real m = sphere_mass(kRho, kR), e_star = kYoung / (2 * (1 - kNu * kNu));
    const real delta = std::pow(3 * m * kG * std::cos(th) / (4 * e_star * std::sqrt(kR)), 2.0 / 3.0);
    // Left of the fan's centre vertex, away from its diagonals.
    ParticleInit p = sphere(kR, {-2e-3, 2e-4, kR - delta}, {v0, 0, 0});
    p.angular_velocity = {0, v0 / kR, 0};
    sc.particles.push_back(p);
    return sc;
}

// Largest speed and the net displacement over [t0, t1], sampled every 10
// steps (a creep is steady, and a spin flipping every step shows in w).
struct Rest {
    real max_speed = 0, max_spin = 0, displacement = 0;
};

Rest watch_rest(sim::Simulator& sim, double t0, double t1) {
    sim.advance_to(t0);
    const Vec3 x0 = sim.frame().position[0];
    Rest r;
    while (sim.time() < t1 - 0.5 * kDt) {
        for (int k = 0; k < 10; ++k) sim.step();
        const Frame f = sim.frame();
        r.max_speed = std::max(r.max_speed, norm(f.velocity[0]));
        r.max_spin = std::max(r.max_spin, norm(f.angular_velocity[0]));
    }
    r.displacement = norm(sim.frame().position[0] - x0);
    return r;
}

class RollingResistance : public ::testing::TestWithParam<int> {};

// (a) Rolling at v0 = 0.02 m/s: stops after 7 v^2 / (10 mu_r g) = 0.285 mm.
// The closed form is checked from t = 0 and from t1 = 2 ms. From a standing
// start the EPSD spring builds up over its first ~20 us; the cap holds for
// spring plus dashpot (rolling_resistance.hpp), so the torque never exceeds
// M_max meanwhile. (With Ai et al.'s cap on the spring alone the dashpot
// C_r w brakes up to 24 M_max at w = 20 rad/s and the sphere stops 2.8 %
// short: this test caught that.)
TEST_P(RollingResistance, StopsAfterTheClosedFormDistanceAndStaysStopped) {
    const int model = GetParam();
    const real v0 = 0.02, decel = 5.0 / 7.0 * kMuR * kG;
    sim::Simulator sim(rolling_scene(model, 0, v0), options(1));
    const Vec3 x0 = sim.frame().position[0];
    sim.advance_to(2e-3);
    const Frame f1 = sim.frame();
    const real v1 = f1.velocity[0].x;
    // Quickly to 95 % of the closed-form stopping time, then step by step.
    sim.advance_to(f1.time + 0.95 * v1 / decel);
    Frame stop = sim.frame();
    while (stop.velocity[0].x > 0 && sim.time() < 0.1) {
        sim.step();
        stop = sim.frame();
    }
    const real s1 = 7 * v1 * v1 / (10 * kMuR * kG), s0 = 7 * v0 * v0 / (10 * kMuR * kG);
    // After the stop the springs hand back what they held: the tangential
    // spring (constant_torque; e-fold time 0.5 ms) or the rolling spring too,
    // which rolls the sphere back by R M_max / k_r = 0.37 um (epsd; damping
    // ratio 0.3, e-fold time ~3 ms, 20 ms after the stop it still moves at
    // 2e-8 m/s). Once that has died out (10 ms, 40 ms) it must stay put.
    const double settle = model == kEpsd ? 0.04 : 0.01;
    const Rest rest = watch_rest(sim, stop.time + settle, stop.time + settle + 0.02);
    std::printf(
        "%-16s from t1: dist/closed %.5f time/closed %.5f; from 0: dist/closed %.5f time/closed %.5f; "
        "rest over 20 ms: |v| < %.2e m/s, |w| < %.2e rad/s, |dx| %.2e m\n",
        model_name(model), (stop.position[0].x - f1.position[0].x) / s1, (stop.time - f1.time) / (v1 / decel),
        (stop.position[0].x - x0.x) / s0, stop.time / (v0 / decel), rest.max_speed, rest.max_spin, rest.displacement);
    EXPECT_NEAR(stop.position[0].x - f1.position[0].x, s1, 0.01 * s1);
    EXPECT_NEAR(stop.time - f1.time, v1 / decel, 0.01 * v1 / decel + kDt);
    EXPECT_NEAR(stop.position[0].x - x0.x, s0, 0.01 * s0);
    EXPECT_NEAR(stop.time, v0 / decel, 0.01 * v0 / decel);
    EXPECT_LT(rest.max_speed, 1e-9);
    EXPECT_LT(rest.displacement, 1e-11);
}

// (b) At rest on an incline of 4 deg (tan = 0.070 < mu_r = 0.1), gravity
// tilted: after settling (40 ms: the EPSD spring winds up by
// R m g sin(theta) R / k_r = 0.26 um and rings down as above) the sphere
// moves less than 1e-10 m in 50 ms (the old creep: 1.7e-7 m).
TEST_P(RollingResistance, StaysAtRestBelowTheRollingFrictionAngle) {
    const int model = GetParam();
    sim::Simulator sim(rolling_scene(model, 4, 0), options(1));
    const Vec3 x0 = sim.frame().position[0];
    const Rest rest = watch_rest(sim, 0.04, 0.09);
    std::printf("%-16s 4 deg: settled by %.2e m; over 50 ms |v| < %.2e m/s, |w| < %.2e rad/s, |dx| %.2e m\n",
                model_name(model), norm(sim.frame().position[0] - x0), rest.max_speed, rest.max_spin,
                rest.displacement);
    EXPECT_LT(rest.displacement, 1e-10);
    EXPECT_LT(rest.max_speed, 1e-9);
}

// (c) Above the angle, 8 deg (tan = 0.141): rolls down at
// a = (5/7) g (sin - mu_r cos) = 0.2813 m/s^2, measured from 10 to 40 ms.
TEST_P(RollingResistance, RollsAboveTheRollingFrictionAngle) {
    const int model = GetParam();
    const real th = 8 * M_PI / 180, a = 5.0 / 7.0 * kG * (std::sin(th) - kMuR * std::cos(th));
    sim::Simulator sim(rolling_scene(model, 8, 0), options(1));
    sim.advance_to(0.01);
    const Frame f1 = sim.frame();
    sim.advance_to(0.04);
    const Frame f2 = sim.frame();
    const real accel = (f2.velocity[0].x - f1.velocity[0].x) / (f2.time - f1.time);
    const real alpha = (f2.angular_velocity[0].y - f1.angular_velocity[0].y) / (f2.time - f1.time);
    std::printf("%-16s 8 deg: a/closed %.5f, alpha R/closed %.5f\n", model_name(model), accel / a, alpha * kR / a);
    EXPECT_NEAR(accel, a, 0.01 * a);
    EXPECT_NEAR(alpha * kR, a, 0.01 * a);  // rolling, not slipping
}

INSTANTIATE_TEST_SUITE_P(Models, RollingResistance, ::testing::Values(kConstantTorque, kEpsd),
                         [](const auto& info) { return std::string(model_name(info.param)); });

}  // namespace
