// Wall motion programs (core/wall_motion.hpp, sim/wall_set.hpp) on every engine: time intervals
// follow the prescribed path exactly, a servo holds its target on a settled bed, a free plate
// comes to rest on a bed at its weight, force intervals switch at their limit, and runs with
// force-driven walls resume bit for bit and give the CPU engine's bits on the device engine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "kiesel/geometry/shapes.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kR = 1e-3;      // particle radius, m
constexpr real kD = 2.0 * kR;  // lattice spacing
constexpr int kSide = 4;       // particles per side of the bed
constexpr real kWidth = kSide * kD;
constexpr real kBedTop = kSide * kD;  // top of the settled 4-layer bed (about)
constexpr real kG = 9.81;

// A 4 x 4 x 4 bed of 1 mm spheres in an open box, dropped from a lattice with small gaps, soft
// enough for a large step (Rayleigh time about 1.2e-4 s, dt = 1e-5 s).
Scene bed_scene(real end_time) {
    Scene s = base_scene(1e-5, end_time);
    s.gravity = {0, 0, -kG};
    s.materials.push_back(material("glass", 5e6, 0.3, 2500));
    s.interactions.fallback = {0.3, 0.5, 0.05};
    for (int k = 0; k < kSide; ++k)
        for (int j = 0; j < kSide; ++j)
            for (int i = 0; i < kSide; ++i)
                s.particles.push_back(
                    sphere(kR, {(i + 0.5) * kD, (j + 0.5) * kD, (k + 0.5) * kD + (k + 1) * 0.02e-3}, {}));
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {kWidth, kWidth, 3 * kWidth}, true), 0));
    return s;
}

// A square plate (normal -z) over the bed, slightly smaller than the box's inside.
WallSpec plate(real z) {
    WallSpec w = wall(geometry::make_plane({kWidth / 2, kWidth / 2, z}, {0, 0, -1}, kWidth - 0.2e-3, 2), 0);
    w.name = "plate";
    w.rotation_center = {kWidth / 2, kWidth / 2, z};
    return w;
}

// The load on a plate pushed along -z: the bed's push back, +z.
real load_of(const WallState& w) { return w.force.z; }

using kiesel::testing::same_bits;  // the arrays' test, beside this overload for a wall's state
bool same_bits(const WallState& a, const WallState& b) {
    return std::memcmp(&a.offset, &b.offset, sizeof(Vec3)) == 0 &&
           std::memcmp(&a.rotation, &b.rotation, sizeof(Quat)) == 0 &&
           std::memcmp(&a.velocity, &b.velocity, sizeof(Vec3)) == 0 &&
           std::memcmp(&a.angular_velocity, &b.angular_velocity, sizeof(Vec3)) == 0 &&
           std::memcmp(&a.force, &b.force, sizeof(Vec3)) == 0 && std::memcmp(&a.torque, &b.torque, sizeof(Vec3)) == 0 &&
           a.motion_interval == b.motion_interval &&
           std::memcmp(&a.motion_interval_start, &b.motion_interval_start, sizeof(double)) == 0;
}
void expect_same_frames(const Frame& a, const Frame& b) {
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    ASSERT_EQ(a.walls.size(), b.walls.size());
    for (std::size_t w = 0; w < a.walls.size(); ++w) EXPECT_TRUE(same_bits(a.walls[w], b.walls[w])) << "wall " << w;
}

// Servo plate: target 0 while the bed settles (no motion), then a step to `target` N.
constexpr real kTarget = 0.05;     // N, about 8 times the bed's weight
constexpr double kServoOn = 0.02;  // s, the bed has settled
WallSpec servo_plate() {
    WallSpec w = plate(kBedTop + 0.1e-3);
    w.motion.kind = WallMotion::Kind::Servo;
    ServoMotion& s = w.motion.servo;
    s.axis = {0, 0, -1};
    s.target.points = {{0, 0}, {kServoOn, 0}, {kServoOn, kTarget}};
    // Bed stiffness about 1.3e3 N/m (16 Hertz columns at this load): gain 0.08 m/(s N) gives a
    // time constant 1 / (k gain) of about 10 ms, ten of the bed's oscillation periods.
    s.gain = 0.08;
    s.max_speed = 0.02;
    return w;
}

// A paddle in the bed turning in two intervals (forth, then back), about its own centre.
WallSpec paddle() {
    WallSpec w = wall(geometry::make_plane({kWidth / 2, kWidth / 2, 1.5 * kD}, {1, 0, 0}, 1.5 * kD, 1), 0);
    w.name = "paddle";
    w.rotation_center = {kWidth / 2, kWidth / 2, 1.5 * kD};
    w.motion.kind = WallMotion::Kind::Intervals;
    w.motion.intervals = {{0.04, 0.05, {{}, {0, 0, 8}, w.rotation_center}},
                          {0.05, 0.065, {{}, {0, 0, -8}, w.rotation_center}}};
    return w;
}

TEST(WallMotion, TimeIntervalsReproduceThePrescribedPath) {
    // One sphere far away; the wall moves alone. Interval 1 translates, interval 2 (after a rest)
    // turns about a centre 1 m from the reference point, interval 3 does both about the centroid.
    Scene s = base_scene(1e-4, 0.05);
    s.materials.push_back(material("steel", 2e11, 0.3, 7800));
    s.particles.push_back(sphere(1e-3, {10, 10, 10}, {}));
    WallSpec w = wall(fan_plane(0.1, 0.0), 0);
    w.rotation_center = {0, 0, 0};
    const Vec3 v1{0.3, -0.2, 0.1}, w2{0, 0, 5}, c2{1, 0, 0}, v3{0, 0.1, 0}, w3{2, 0, 0};
    w.motion.kind = WallMotion::Kind::Intervals;
    w.motion.intervals = {{0.0, 0.01, {v1, {}, w.rotation_center}},
                          {0.015, 0.025, {{}, w2, c2}},
                          {0.03, 0.04, {v3, w3, w.rotation_center}}};
    s.walls.push_back(w);
    sim::Simulator sim(s, options(1));
    // The closed form, written out here independently of WallSet: the reference point p0 = 0.
    auto rot_z = [](real a, const Vec3& x) {
        return Vec3{std::cos(a) * x.x - std::sin(a) * x.y, std::sin(a) * x.x + std::cos(a) * x.y, x.z};
    };
    auto expected_offset = [&](double t) {
        const Vec3 o1 = v1 * std::min(t, 0.01);
        if (t <= 0.015) return o1;
        // The centre c2 is a point of the wall: at the start of interval 2 it has moved by o1.
        const real a2 = 5 * (std::min(t, 0.025) - 0.015);
        const Vec3 o2 = c2 + o1 + rot_z(a2, -c2);  // p0 + o1 turned about c2 + o1
        if (t <= 0.03) return o2;
        return o2 + v3 * (std::min(t, 0.04) - 0.03);  // about p0 itself: only the translation moves it
    };
    auto expected_angle_z = [](double t) { return t <= 0.015 ? 0.0 : 5 * (std::min(t, 0.025) - 0.015); };
    for (int k = 1; k <= 500; ++k) {
        sim.step();
        if (k % 25 != 0) continue;
        const Frame f = sim.frame();
        const WallState& st = f.walls[0];
        const Vec3 want = expected_offset(f.time);
        EXPECT_LE(norm(st.offset - want), 1e-14) << "t = " << f.time;
        // Rotation: about z by the angle of interval 2, then about x by that of interval 3.
        const real az = expected_angle_z(f.time);
        const real ax = f.time <= 0.03 ? 0.0 : 2 * (std::min(f.time, 0.04) - 0.03);
        const Vec3 e1 = rotate(st.rotation, {1, 0, 0}), e3 = rotate(st.rotation, {0, 0, 1});
        // R = Rx(ax) Rz(az): e1 -> Rx(ax)(cos az, sin az, 0), e3 -> Rx(ax)(0, 0, 1).
        const Vec3 want1{std::cos(az), std::sin(az) * std::cos(ax), std::sin(az) * std::sin(ax)};
        const Vec3 want3{0, -std::sin(ax), std::cos(ax)};
        EXPECT_LE(norm(e1 - want1), 1e-14) << "t = " << f.time;
        EXPECT_LE(norm(e3 - want3), 1e-14) << "t = " << f.time;
        // Velocity: the acting interval's, of the reference point; at rest between intervals.
        const bool in1 = f.time < 0.01, in2 = f.time >= 0.015 && f.time < 0.025, in3 = f.time >= 0.03 && f.time < 0.04;
        const Vec3 want_v = in1 ? v1 : in2 ? cross(w2, st.offset - (c2 + v1 * 0.01)) : in3 ? v3 : Vec3{};
        EXPECT_LE(norm(st.velocity - want_v), 1e-13) << "t = " << f.time;
        EXPECT_EQ(st.motion_interval, in1 ? 0u : in2 ? 1u : in3 ? 2u : kNoMotionInterval) << "t = " << f.time;
    }
}

TEST(WallMotion, ServoHoldsItsTargetOnASettledBedWithoutOvershoot) {
    Scene s = bed_scene(0.14);
    s.walls.push_back(servo_plate());
    sim::Simulator sim(s, options(2));
    real peak = 0;
    int held = 0;
    while (sim.time() < 0.14 - 1e-9) {
        sim.step();
        const Frame f = sim.frame();
        const real load = load_of(f.walls[1]);
        if (f.time < kServoOn) {
            EXPECT_EQ(f.walls[1].offset.z, 0.0) << "target 0 and no contact: the plate waits";
            continue;
        }
        peak = std::max(peak, load);
        if (f.time >= 0.10) {  // 7 time constants after the step
            EXPECT_NEAR(load, kTarget, 0.01 * kTarget) << "t = " << f.time;
            ++held;
        }
    }
    EXPECT_GT(held, 1000);
    EXPECT_LE(peak, 1.01 * kTarget) << "overshoot";
}

TEST(WallMotion, FreePlateComesToRestOnTheBedAtItsWeight) {
    Scene s = bed_scene(0.2);
    WallSpec w = plate(kBedTop + 0.3e-3);
    w.motion.kind = WallMotion::Kind::Free;
    // 0.4 g (0.0039 N, 60 % of the bed's weight): the contacts' damping acts with the particles'
    // mass, so a plate much heavier than them rings for long (damping ratio ~ sqrt(m / M)).
    w.motion.free.mass = 0.0004;
    w.motion.free.translate = {false, false, true};
    s.walls.push_back(w);
    sim::Simulator sim(s, options(2));
    sim.advance_to(0.16);
    // At rest: contact force = m g (momentum balance of a wall at rest) within 1 %, velocity below
    // 1e-5 m/s, over the last 40 ms (measured: 0.05 % and 1e-6 m/s).
    real min_f = 1e9, max_f = 0, max_v = 0;
    while (sim.time() < 0.2 - 1e-9) {
        sim.step();
        const WallState st = sim.frame().walls[1];
        min_f = std::min(min_f, st.force.z);
        max_f = std::max(max_f, st.force.z);
        max_v = std::max(max_v, norm(st.velocity));
        EXPECT_EQ(st.velocity.x, 0.0);
        EXPECT_EQ(st.velocity.y, 0.0);
    }
    const real weight = 0.0004 * kG;
    EXPECT_NEAR(min_f, weight, 0.01 * weight);
    EXPECT_NEAR(max_f, weight, 0.01 * weight);
    EXPECT_LT(max_v, 1e-5);
    EXPECT_LT(sim.frame().walls[1].offset.z, -0.2e-3) << "the plate fell onto the bed";
}

TEST(WallMotion, ForceIntervalsSwitchWhenTheForceCrossesTheLimit) {
    // A plate pressed down at 5 mm/s until the bed pushes back with 0.02 N, then lifted at 5 mm/s
    // until the force drops below 1e-4 N, then at rest.
    Scene s = bed_scene(0.12);
    WallSpec w = plate(kBedTop + 0.1e-3);
    w.motion.kind = WallMotion::Kind::ForceIntervals;
    w.motion.force_axis = {0, 0, 1};
    w.motion.force_intervals = {{{{0, 0, -0.005}, {}, w.rotation_center}, ForceInterval::Limit::Above, 0.02},
                                {{{0, 0, 0.005}, {}, w.rotation_center}, ForceInterval::Limit::Below, 1e-4}};
    s.walls.push_back(w);
    sim::Simulator sim(s, options(2));
    std::uint32_t interval = 0;
    real force_before = 0;
    int switches = 0;
    while (sim.time() < 0.12 - 1e-9) {
        sim.step();
        const WallState st = sim.frame().walls[1];
        if (st.motion_interval != interval) {
            ++switches;
            // The switch happens in the step whose force crossed the limit.
            if (interval == 0) {
                EXPECT_GT(st.force.z, 0.02);
            } else {
                EXPECT_LT(st.force.z, 1e-4);
            }
            EXPECT_LE(force_before, interval == 0 ? 0.02 : 1e9);
            interval = st.motion_interval;
        }
        force_before = st.force.z;
        const real want = interval == 0 ? -0.005 : interval == 1 ? 0.005 : 0;
        EXPECT_EQ(st.velocity.z, want) << "t = " << sim.time();
    }
    EXPECT_EQ(switches, 2);
    EXPECT_EQ(interval, kNoMotionInterval);
}

// Resumed mid-servo and mid-interval: the same bits as the run that never stopped.
TEST(WallMotion, ResumeMidServoAndMidIntervalIsBitwise) {
    Scene s = bed_scene(0.06);
    s.walls.push_back(servo_plate());
    s.walls.push_back(paddle());
    const int total = 6000, cut = 5500;  // t = 0.055 s: the servo pressing, the paddle in interval 1
    sim::Simulator whole(s, options(2));
    for (int k = 0; k < total; ++k) whole.step();
    sim::Simulator first(s, options(2));
    for (int k = 0; k < cut; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_EQ(saved.walls[2].motion_interval, 1u);
    ASSERT_GT(load_of(saved.walls[1]), 0.0) << "the servo must be pressing";
    sim::Simulator resumed(s, options(1), saved);
    for (int k = cut; k < total; ++k) resumed.step();
    expect_same_frames(whole.frame(), resumed.frame());
}

TEST(WallMotion, DeviceOnHostGivesTheCpuBitsWithForceDrivenWalls) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA";
    Scene servo = bed_scene(0.05);
    servo.walls.push_back(servo_plate());
    servo.walls.push_back(paddle());
    Scene free = bed_scene(0.05);
    WallSpec w = plate(kBedTop + 0.3e-3);
    w.motion.kind = WallMotion::Kind::Free;
    w.motion.free.mass = 0.0004;
    w.motion.free.translate = {false, false, true};
    w.motion.free.rotate = true;  // and turning about z under the bed's friction
    w.motion.free.rotation_axis = {0, 0, 1};
    w.motion.free.moment_of_inertia = 1e-8;
    w.motion.free.initial_angular_velocity = 2;
    free.walls.push_back(w);
    for (const Scene* s : {&servo, &free}) {
        sim::Simulator cpu(*s, {2, sim::Backend::Cpu});
        sim::Simulator dev(*s, {2, sim::Backend::DeviceHost});
        for (int k = 0; k < 4500; ++k) {
            cpu.step();
            dev.step();
        }
        expect_same_frames(cpu.frame(), dev.frame());
    }
}

}  // namespace
