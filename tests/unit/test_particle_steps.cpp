// contact::end_particle_steps, the CPU engine's step of a block of particles, against
// contact::end_particle_step, one particle at a time, which both engines share: the same states
// to the bit, the same maxima where the block takes them, and `false` (the caller then assesses
// each particle) wherever a particle's state is not finite, too fast or outside the domain.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "kiesel/contact/particle_step.hpp"
#include "support/same_bits.hpp"

using namespace kiesel;
using kiesel::testing::same_bits;

namespace {

constexpr int kB = 8;

struct Bed {
    std::vector<Vec3> x, v, w, f, t, x_build;
    std::vector<Quat> q;
    std::vector<real> radius, crad, mass, inv_mass, inv_inertia;
    std::vector<std::int32_t> material;
    std::vector<std::uint8_t> active;
    contact::ParticleArrays arrays() {
        return {.position = x.data(),
                .velocity = v.data(),
                .angular_velocity = w.data(),
                .orientation = q.data(),
                .force = f.data(),
                .torque = t.data(),
                .radius = radius.data(),
                .contact_radius = crad.data(),
                .mass = mass.data(),
                .inv_mass = inv_mass.data(),
                .inv_inertia = inv_inertia.data(),
                .material = material.data(),
                .active = active.data(),
                .temperature = nullptr,
                .inv_heat_capacity = nullptr,
                .position_at_build = x_build.data(),
                .thermal_law = nullptr};
    }
};

Bed random_bed(std::mt19937_64& rng) {
    std::uniform_real_distribution<real> u(-1, 1);
    const auto vec = [&](real s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
    Bed b;
    for (int l = 0; l < kB; ++l) {
        b.x.push_back(vec(1e-2));
        b.x_build.push_back(b.x.back() + vec(1e-5));
        b.v.push_back(vec(0.5));
        b.w.push_back(l == 3 ? Vec3{} : vec(300));  // one still: rotate_orientation's early return
        b.f.push_back({});
        b.t.push_back({});
        Quat q{u(rng), u(rng), u(rng), u(rng)};
        const real n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
        b.q.push_back({q.w / n, q.x / n, q.y / n, q.z / n});
        const real r = 0.5e-3 * (1 + 0.2 * u(rng));
        b.radius.push_back(r);
        b.crad.push_back(r);
        b.mass.push_back(2500 * 4.18879 * r * r * r);
        b.inv_mass.push_back(1 / b.mass.back());
        b.inv_inertia.push_back(1 / (0.4 * b.mass.back() * r * r));
        b.material.push_back(0);
        b.active.push_back(1);
    }
    return b;
}

struct Case {
    const char* name;
    bool expect_block;  // whether end_particle_steps takes the maxima itself
    void (*change)(Bed&, Vec3 (&f)[kB], contact::StepConstants&);
};

TEST(ParticleSteps, ABlockGivesTheBitsAndOutcomesOfOneParticleAtATime) {
    const std::vector<Case> cases = {
        {"plain", true, [](Bed&, Vec3(&)[kB], contact::StepConstants&) {}},
        {"no rotation", true, [](Bed&, Vec3(&)[kB], contact::StepConstants& c) { c.rotate = false; }},
        {"no displacement", true, [](Bed&, Vec3(&)[kB], contact::StepConstants& c) { c.displacement = false; }},
        {"in the domain", true,
         [](Bed&, Vec3(&)[kB], contact::StepConstants& c) {
             c.bounded = true;
             c.domain_min = {-1, -1, -1};
             c.domain_max = {1, 1, 1};
         }},
        {"one leaves the domain", false,
         [](Bed& b, Vec3(&)[kB], contact::StepConstants& c) {
             c.bounded = true;
             c.domain_min = {-1, -1, -1};
             c.domain_max = {1, 1, 1};
             b.x[5].z = 1 - 1e-9;
             b.v[5].z = 10;
         }},
        {"NaN force", false,
         [](Bed&, Vec3(&f)[kB], contact::StepConstants&) { f[2].y = std::numeric_limits<real>::quiet_NaN(); }},
        {"infinite force", false,
         [](Bed&, Vec3(&f)[kB], contact::StepConstants&) { f[7].x = std::numeric_limits<real>::infinity(); }},
        {"too fast", false,
         [](Bed& b, Vec3(&)[kB], contact::StepConstants&) {
             b.v[1] = {300, 0, 0};
         }},
    };
    std::mt19937_64 rng(3);
    for (const Case& k : cases) {
        SCOPED_TRACE(k.name);
        Bed a = random_bed(rng);
        Vec3 f[kB], t[kB];
        std::uniform_real_distribution<real> u(-1, 1);
        for (int l = 0; l < kB; ++l) {
            f[l] = {1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
            t[l] = {1e-7 * u(rng), 1e-7 * u(rng), 1e-7 * u(rng)};
        }
        contact::StepConstants c{.gravity = {0.3, -0.2, -9.81},
                                 .dt = 1e-6,
                                 .kick_dt = 1e-6,
                                 .time = 0,
                                 .step = 7,
                                 .bounded = false,
                                 .domain_min = {},
                                 .domain_max = {},
                                 .displacement = true,
                                 .travel2_floor = (0.05e-3 * 0.4) * (0.05e-3 * 0.4)};
        k.change(a, f, c);
        Bed b = a;
        // One particle at a time.
        real disp2 = 0, speed2 = 0;
        bool any_rare = false;
        std::vector<contact::ParticleStepOutcome> one;
        for (int l = 0; l < kB; ++l) {
            const contact::ParticleStepOutcome o = contact::end_particle_step(
                a.arrays(), static_cast<std::size_t>(l), f[l], t[l], 0, 0, false, contact::NoFields{}, c);
            one.push_back(o);
            any_rare = any_rare || o.non_finite || o.too_fast || o.left_domain;
            if (!o.non_finite) {
                disp2 = std::max(disp2, o.disp2);
                speed2 = std::max(speed2, o.speed2);
            }
        }
        // The block.
        real bd2 = 0.5e-30, bs2 = 0.25e-30;  // the maxima it was given survive where larger
        const bool taken = contact::end_particle_steps<kB>(b.arrays(), 0, f, t, c, bd2, bs2);
        EXPECT_EQ(taken, k.expect_block);
        EXPECT_EQ(taken, !any_rare);
        if (taken) {
            EXPECT_EQ(bd2, std::max(disp2, 0.5e-30));
            EXPECT_EQ(bs2, std::max(speed2, 0.25e-30));
        } else {
            EXPECT_EQ(bd2, 0.5e-30) << "left as it was";
            for (int l = 0; l < kB; ++l) {
                const contact::ParticleStepOutcome o = contact::assess_particle_step(
                    b.arrays(), static_cast<std::size_t>(l), b.x[l], b.v[l], 0, false, false, c);
                EXPECT_EQ(o.non_finite, one[l].non_finite) << l;
                EXPECT_EQ(o.too_fast, one[l].too_fast) << l;
                EXPECT_EQ(o.left_domain, one[l].left_domain) << l;
                EXPECT_EQ(o.disp2, one[l].disp2) << l;
                EXPECT_EQ(o.speed2, one[l].speed2) << l;
            }
        }
        EXPECT_TRUE(same_bits(a.x, b.x));
        EXPECT_TRUE(same_bits(a.v, b.v));
        EXPECT_TRUE(same_bits(a.w, b.w));
        EXPECT_TRUE(same_bits(a.q, b.q));
        EXPECT_TRUE(same_bits(a.f, b.f));
        EXPECT_TRUE(same_bits(a.t, b.t));
        EXPECT_EQ(a.active, b.active);
    }
}

}  // namespace
