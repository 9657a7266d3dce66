#pragma once
// Small scene builders and probes shared by the validation tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "backend.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/geometry/triangle_mesh.hpp"
#include "kiesel/sim/simulator.hpp"
#include "support/same_bits.hpp"

namespace kiesel::testing {

inline Material material(const std::string& name, real e, real nu, real rho) {
    Material m;
    m.name = name;
    m.youngs_modulus = e;
    m.poisson_ratio = nu;
    m.density = rho;
    return m;
}

inline ParticleInit sphere(real r, const Vec3& x, const Vec3& v, int mat = 0) {
    ParticleInit p;
    p.radius = p.contact_radius = r;
    p.position = x;
    p.velocity = v;
    p.material = mat;
    return p;
}

inline Scene base_scene(real dt, real end_time) {
    Scene s;
    s.time_step = dt;
    s.end_time = end_time;
    s.save_interval = end_time;
    s.gravity = {0, 0, 0};
    s.detection.auto_skin = false;
    s.detection.skin_factor = 0.2;
    return s;
}

// The falling beds' common start: dt = 2 us, gravity -z, one material "a" (E 5e7 Pa, nu 0.3,
// 2500 kg/m^3) under e = 0.5, mu = 0.5 and no rolling friction.
inline Scene settling_scene() {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.5, 0.0};
    return s;
}

// Uniform in [0, 1) from the top 53 bits of one draw: how the test beds jitter their particles.
inline real uniform01(std::mt19937_64& rng) { return static_cast<real>(rng() >> 11) * 0x1.0p-53; }

// A square plane z = z0 of half-width L, built as a fan of 4 triangles
// around the centre vertex (0, 0): the diagonals are edges and the centre is
// a vertex shared by 4 triangles, so impacts can hit a facet, an edge or a
// vertex. Normals +z.
inline geometry::TriangleMesh fan_plane(real half_width, real z0) {
    const real l = half_width;
    geometry::TriangleMesh m;
    m.vertices = {{0, 0, z0}, {l, -l, z0}, {l, l, z0}, {-l, l, z0}, {-l, -l, z0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
    return m;
}

inline WallSpec wall(const geometry::TriangleMesh& mesh, int mat) {
    WallSpec w;
    w.name = "wall";
    w.material = mat;
    w.mesh = mesh;
    return w;
}

// Hertz quantities of Chung & Ooi / REFERENCE_CASES.md for a normal impact.
struct HertzImpact {
    real delta_max, force_max, contact_time;
};
inline HertzImpact hertz_impact(real e_star, real r_star, real m_star, real v) {
    HertzImpact h;
    h.delta_max = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
    h.force_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(h.delta_max, 1.5);
    h.contact_time = 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
    return h;
}

inline real sphere_mass(real rho, real r) { return rho * 4.0 / 3.0 * M_PI * r * r * r; }

// Every member of two frames has the same bits, the contact history and the bonds included: what
// "the same results" means for threads, skins, memory orders, engines and resumed runs. Only the
// skin tuner's factor is left out (results do not depend on the skin, and engines may tune it
// apart). `what` names the comparison in a failure's message.
inline void expect_same_frame(const Frame& a, const Frame& b, const std::string& what = "") {
    EXPECT_EQ(a.step, b.step) << what;
    EXPECT_TRUE(same_bits(a.time, b.time)) << what;
    EXPECT_TRUE(same_bits(a.position, b.position)) << what << ": position";
    EXPECT_TRUE(same_bits(a.velocity, b.velocity)) << what << ": velocity";
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity)) << what << ": angular velocity";
    EXPECT_TRUE(same_bits(a.orientation, b.orientation)) << what << ": orientation";
    EXPECT_TRUE(same_bits(a.force, b.force)) << what << ": force";
    EXPECT_TRUE(same_bits(a.torque, b.torque)) << what << ": torque";
    EXPECT_EQ(a.active, b.active) << what << ": active";
    EXPECT_TRUE(same_bits(a.temperature, b.temperature)) << what << ": temperature";
    EXPECT_TRUE(same_bits(a.displacement, b.displacement)) << what << ": displacement";
    EXPECT_EQ(a.contacts_pp, b.contacts_pp) << what;
    EXPECT_EQ(a.contacts_pw, b.contacts_pw) << what;
    // Members one by one: WallState and BondState have padding.
    ASSERT_EQ(a.walls.size(), b.walls.size()) << what;
    for (std::size_t w = 0; w < a.walls.size(); ++w) {
        const WallState &x = a.walls[w], &y = b.walls[w];
        EXPECT_TRUE(same_bits(x.offset, y.offset) && same_bits(x.rotation, y.rotation) &&
                    same_bits(x.velocity, y.velocity) && same_bits(x.angular_velocity, y.angular_velocity) &&
                    same_bits(x.force, y.force) && same_bits(x.torque, y.torque) &&
                    x.motion_interval == y.motion_interval &&
                    same_bits(x.motion_interval_start, y.motion_interval_start))
            << what << ": wall " << w;
    }
    const ContactHistory &h = a.history, &g = b.history;
    EXPECT_EQ(h.valid, g.valid) << what;
    EXPECT_EQ(h.pair_ids, g.pair_ids) << what << ": contact pairs";
    EXPECT_TRUE(same_bits(h.pair_tangential, g.pair_tangential)) << what << ": pair springs";
    EXPECT_TRUE(same_bits(h.pair_aux, g.pair_aux)) << what << ": pair model state";
    EXPECT_TRUE(same_bits(h.pair_rolling, g.pair_rolling)) << what << ": pair rolling springs";
    EXPECT_EQ(h.wall_ids, g.wall_ids) << what << ": wall contacts";
    EXPECT_TRUE(same_bits(h.wall_tangential, g.wall_tangential)) << what << ": wall springs";
    EXPECT_TRUE(same_bits(h.wall_aux, g.wall_aux)) << what << ": wall model state";
    EXPECT_TRUE(same_bits(h.wall_rolling, g.wall_rolling)) << what << ": wall rolling springs";
    EXPECT_TRUE(same_bits(a.bond_force, b.bond_force)) << what << ": bond force";
    EXPECT_TRUE(same_bits(a.bond_strain, b.bond_strain)) << what << ": bond strain";
    ASSERT_EQ(a.bond_state.size(), b.bond_state.size()) << what;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.bond_state.size(); ++i) {
        const BondState &x = a.bond_state[i], &y = b.bond_state[i];
        differ += !(same_bits(x.tangential_displacement, y.tangential_displacement) &&
                    same_bits(x.torsion_moment, y.torsion_moment) && same_bits(x.bending_moment, y.bending_moment) &&
                    same_bits(x.axis, y.axis) && same_bits(x.tangential_plastic, y.tangential_plastic) &&
                    same_bits(x.normal_plastic_strain, y.normal_plastic_strain) &&
                    same_bits(x.model_state, y.model_state) && x.broken == y.broken);
    }
    EXPECT_EQ(differ, 0u) << what << ": bonds whose state differs";
}

}  // namespace kiesel::testing
