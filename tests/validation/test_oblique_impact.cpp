// Oblique impacts in gross sliding against rigid-body theory (issue 12).
//
// A solid sphere (I = 0.4 m R^2) meets a plane wall, or two equal spheres
// meet, with normal approach speed v_n and a contact point that slides
// throughout. The tangential force is then mu_s times the friction load at
// every instant and, for the Coulomb law, the load is the elastic normal
// force, whose impulse is the whole normal impulse (the normal dashpot
// integrates to zero over the contact). So, with J = m Delta v of a sphere
// split along the contact normal n of each step,
//   |J_t| = mu J_n,   J_t along minus the initial slip of the contact point,
//   J_n = m* (1 + e) v_n                     (m* = m wall, m/2 pair),
// and the spin changes by the torque of J_t about the centre,
//   I Delta w = arm (d x J_t)   =>   Delta w R = (5/2) d x Delta v_t,
// d the unit vector from the centre to the contact point. The arm is
// R - delta for a wall and R - delta/2 for a pair (docs/models.md "Lever
// arms of the contact torque"), delta/R < 1e-3 here, so R in the closed form
// is right to 0.1 %, inside the 1 % tolerance; TorqueLever checks the arm
// itself. For the pair the total angular momentum about the origin,
// sum m x_i x v_i + I w_i, is conserved: the two arms end at one point,
// and leap-frog keeps it to rounding (a frame pairs x(t) with v(t - dt/2);
// the next one's differs by dt times the moments of the forces at x(t) plus
// the torques, which cancel between the two), to 1e-9 relative at every step.
//
// The contact slides throughout when the slip exceeds its change over the
// impact, (1/m* + R^2/I_eff) J_t = 3.5 mu (1 + e) v_n for the wall and the
// pair alike: the slip is set to twice that.
//
// MUSEN's law (tangential_law: musen) adds the dashpot after the cap and
// caps with the damped normal force: MusenLawExceedsMuTimesNormalImpulse
// shows the excess the issue found (15 % here at e = 0.5, mu = 0.4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// Glass-like spheres, 1 mm: delta_max / R ~ 8e-4 at v_n = 0.3 m/s.
constexpr real kR = 1e-3, kRho = 2500, kYoung = 7e10, kNu = 0.3, kVn = 0.3;

enum class Target { Wall, Pair };

struct ImpactCase {
    Target target;
    real e, mu;
    bool spin;
    real law = 0;  // tangential_law: 0 coulomb, 1 musen
};

std::string case_name(const ImpactCase& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s_e%02d_mu%02d%s", c.target == Target::Wall ? "wall" : "pair",
                  static_cast<int>(std::lround(c.e * 10)), static_cast<int>(std::lround(c.mu * 10)),
                  c.spin ? "_spin" : "");
    return buf;
}

// What one impact gives, for sphere 0.
struct ImpactResult {
    real j_n = 0;      // kg m/s, normal impulse, sum of (F . n_k) dt
    Vec3 j_t;          // kg m/s, tangential impulse, sum of the tangential parts of F dt
    Vec3 j_n_vec;      // kg m/s, sum of (F . n_k) n_k dt: along the mean normal
    Vec3 impulse;      // kg m/s, sum of F dt
    Vec3 momentum;     // kg m/s, m Delta v (= impulse: leap-frog kicks by F dt / m)
    Vec3 dw;           // rad/s, Delta w
    Vec3 d_cross_jt;   // sum of d_k x F_t dt: the closed form's d x J_t per step
    Vec3 slip0;        // m/s, initial tangential slip of the contact point
    real slip_change;  // m/s, 3.5 mu (1 + e) v_n: the slip's change over the impact
    real max_overlap = 0;
    real l_drift = 0;  // pair: largest |L - L_0| / |L_0| over the steps
    int steps = 0;     // steps in contact
    real mass = 0;
    real v_t = 0;           // m/s, tangential relative speed of the centres
    real contact_time = 0;  // s, Hertz's
};

Vec3 unit(const Vec3& v) { return v * (1 / norm(v)); }

Vec3 angular_momentum(const Frame& f, real m, real inertia) {
    Vec3 l;
    for (std::size_t i = 0; i < f.position.size(); ++i)
        l += m * cross(f.position[i], f.velocity[i]) + inertia * f.angular_velocity[i];
    return l;
}

ImpactResult run_impact(const ImpactCase& c) {
    const real m = sphere_mass(kRho, kR), inertia = 0.4 * m * kR * kR;
    // Same material for the wall: E* = E / (2 (1 - nu^2)) for both targets.
    const real e_star = kYoung / (2 * (1 - kNu * kNu));
    const bool wall_case = c.target == Target::Wall;
    const real m_star = wall_case ? m : m / 2, r_star = wall_case ? kR : kR / 2;
    const HertzImpact h = hertz_impact(e_star, r_star, m_star, kVn);
    Scene sc = base_scene(h.contact_time / 200, 1.0);
    sc.materials.push_back(material("glass", kYoung, kNu, kRho));
    sc.interactions.fallback = {c.e, c.mu, 0.0};
    sc.particle_particle = {{"hertz_mindlin", {{"tangential_law", c.law}}}};
    sc.particle_wall = sc.particle_particle;

    ImpactResult r;
    r.mass = m;
    r.slip_change = 3.5 * c.mu * (1 + c.e) * kVn;
    const real v_t = 2 * r.slip_change;  // the slip when there is no spin
    r.v_t = v_t;
    r.contact_time = h.contact_time;
    const real gap = 2e-8;
    if (wall_case) {
        // On the facet x > |y| of the fan, far from its diagonals.
        ParticleInit p = sphere(kR, {5e-3, 1e-3, kR + gap}, {v_t, 0, -kVn});
        // Slip v_t - R w x n = v_t (-1, 1) / sqrt 2 with spin: |slip| = v_t,
        // reversed in x, so friction pushes the sphere forward.
        if (c.spin) p.velocity.x = v_t / std::sqrt(2.0), p.angular_velocity = Vec3{1, 2, 0} * (p.velocity.x / kR);
        sc.particles.push_back(p);
        sc.walls.push_back(wall(fan_plane(0.02, 0.0), 0));
        const Vec3 n{0, 0, 1};
        r.slip0 = p.velocity - kR * cross(p.angular_velocity, n);
        r.slip0 -= dot(r.slip0, n) * n;
    } else {
        // Centre of mass at rest at the origin; normal along x.
        ParticleInit a = sphere(kR, {-kR - gap / 2, 0, 0}, {kVn / 2, v_t / 2, 0});
        ParticleInit b = sphere(kR, {kR + gap / 2, 0, 0}, {-kVn / 2, -v_t / 2, 0});
        if (c.spin) {
            // Both spin, both with a twist along n (no torque acts on it):
            // slip v_t (0, -1, 1) / sqrt 2 with the centres' v_t / sqrt 2.
            a.velocity.y = v_t / std::sqrt(8.0), b.velocity.y = -a.velocity.y;
            const real s = v_t / std::sqrt(2.0) / kR;
            a.angular_velocity = Vec3{0.5, 0, -1} * s;
            b.angular_velocity = Vec3{-0.3, -1, -1} * s;
        }
        sc.particles = {a, b};
        const Vec3 n{-1, 0, 0};  // from b towards a
        r.slip0 = a.velocity - b.velocity - kR * cross(a.angular_velocity + b.angular_velocity, n);
        r.slip0 -= dot(r.slip0, n) * n;
    }

    sim::Simulator sim(sc, options(1));
    const real dt = sim.time_step();
    Frame prev = sim.frame();
    const Frame first = prev;
    const Vec3 l0 = angular_momentum(first, m, inertia);
    bool started = false;
    for (int k = 0; k < 100000; ++k) {
        sim.step();
        const Frame f = sim.frame();
        if (!wall_case) r.l_drift = std::max(r.l_drift, norm(angular_momentum(f, m, inertia) - l0) / norm(l0));
        // The force of this step acted at the positions of the previous frame.
        const Vec3 force = f.force[0];
        if (norm(force) > 0) {
            started = true;
            ++r.steps;
            const Vec3 n = wall_case ? Vec3{0, 0, 1} : unit(prev.position[0] - prev.position[1]);
            const real overlap =
                wall_case ? kR - prev.position[0].z : 2 * kR - norm(prev.position[0] - prev.position[1]);
            r.max_overlap = std::max(r.max_overlap, overlap);
            const real f_n = dot(force, n);
            const Vec3 f_t = force - f_n * n;
            r.j_n += f_n * dt;
            r.j_n_vec += f_n * dt * n;
            r.impulse += force * dt;
            r.j_t += f_t * dt;
            r.d_cross_jt += cross(-1.0 * n, f_t) * dt;
        } else if (started) {
            // Past the contact: the velocities are the free ones after it.
            r.momentum = m * (f.velocity[0] - first.velocity[0]);
            r.dw = f.angular_velocity[0] - first.angular_velocity[0];
            return r;
        }
        prev = f;
    }
    ADD_FAILURE() << "the contact did not end";
    return r;
}

class ObliqueImpact : public ::testing::TestWithParam<ImpactCase> {};

TEST_P(ObliqueImpact, TangentialImpulseIsMuTimesNormalImpulse) {
    const ImpactCase c = GetParam();
    const ImpactResult r = run_impact(c);
    const real m_star = c.target == Target::Wall ? r.mass : r.mass / 2;
    const real ratio = norm(r.j_t) / (c.mu * r.j_n);
    const Vec3 spin_closed_form = 2.5 / (r.mass * kR) * r.d_cross_jt;  // Delta w = (5/2) d x Delta v_t / R
    // For the record: m Delta v split along one normal, the mean one.
    const Vec3 n_mean = unit(r.j_n_vec);
    const real ratio_fixed = norm(r.momentum - dot(r.momentum, n_mean) * n_mean) / (c.mu * dot(r.momentum, n_mean));
    std::printf(
        "%-18s steps %3d  delta/R %.2e  J_n/(m*(1+e)v_n) %.5f  |J_t|/(mu J_n) %.5f (one normal %.5f)  "
        "|Dw - 5/2 d x Dv_t / R|/|Dw| %.2e  L drift %.1e\n",
        case_name(c).c_str(), r.steps, r.max_overlap / kR, r.j_n / (m_star * (1 + c.e) * kVn), ratio, ratio_fixed,
        norm(r.dw - spin_closed_form) / norm(r.dw), r.l_drift);
    // Gross sliding throughout: the slip is twice its change over the impact.
    ASSERT_GE(norm(r.slip0), 1.99 * r.slip_change);
    // The force of the frames is what changed the velocity: sum F dt = m Delta v.
    EXPECT_LE(norm(r.impulse - r.momentum), 1e-9 * norm(r.momentum));
    // Normal impulse from the restitution coefficient, 1 %. Two spheres
    // turn about each other by phi = v_t t_c / (2 R) (up to 8e-3 rad here)
    // while in contact, which turns up to v_t phi of the tangential relative
    // velocity into the normal one: for the pair, 1 % + v_t phi / v_n.
    const real turn = c.target == Target::Pair ? r.v_t / kVn * r.v_t * r.contact_time / (2 * kR) : 0;
    EXPECT_NEAR(r.j_n, m_star * (1 + c.e) * kVn, (0.01 + turn) * m_star * (1 + c.e) * kVn);
    // |J_t| = mu J_n to 1 %, against the initial slip (direction to 1e-2 rad).
    EXPECT_NEAR(ratio, 1.0, 0.01);
    EXPECT_LE(norm(unit(r.j_t) + unit(r.slip0)), 0.01);
    // Delta w R = (5/2) d x Delta v_t to 1 % (the arm is R (1 - 1e-3)).
    EXPECT_LE(norm(r.dw - spin_closed_form), 0.01 * norm(spin_closed_form));
    if (c.target == Target::Pair) {
        EXPECT_LE(r.l_drift, 1e-9);
    }
}

std::vector<ImpactCase> cases(std::initializer_list<real> restitutions) {
    std::vector<ImpactCase> out;
    for (const Target t : {Target::Wall, Target::Pair})
        for (const bool spin : {false, true})
            for (const real e : restitutions)
                for (const real mu : {0.1, 0.3, 0.5}) out.push_back({t, e, mu, spin});
    return out;
}

// Every restitution, damped or not. With damping the ratio |J_t| / (mu J_n)
// is 0.993 (e = 0.2) and 0.996 (e = 0.5) at dt = t_c / 200 (0.9991, 0.9996
// at t_c / 1600: the rest is the time step). Where the cap acts the spring
// is set so that spring plus dashpot give the cap (as LAMMPS), but it must
// not turn against the slip: at contact onset the Tsuji dashpot
// ~ delta^(1/4) alone far exceeds the cap ~ delta^(3/2), LAMMPS' rule then
// reverses the spring and the force falls below the cap while the contact
// slides: 0.951 and 0.987, which these cases catch.
INSTANTIATE_TEST_SUITE_P(GrossSliding, ObliqueImpact, ::testing::ValuesIn(cases({0.2, 0.5, 1.0})),
                         [](const auto& info) { return case_name(info.param); });

// MUSEN's law at the case, e = 0.5 and mu = 0.4: the tangential
// impulse exceeds mu times the normal impulse by far more than 1 % (the
// issue measured about 17 %; here 14.7 % on the wall, 15.1 % for the pair),
// with and without spin. The Coulomb law's figure is printed alongside.
TEST(ObliqueImpact, MusenLawExceedsMuTimesNormalImpulse) {
    for (const Target t : {Target::Wall, Target::Pair})
        for (const bool spin : {false, true}) {
            const ImpactCase musen{t, 0.5, 0.4, spin, 1};
            const ImpactCase coulomb{t, 0.5, 0.4, spin, 0};
            SCOPED_TRACE(case_name(musen));
            const ImpactResult rm = run_impact(musen), rc = run_impact(coulomb);
            const real ratio_m = norm(rm.j_t) / (0.4 * rm.j_n), ratio_c = norm(rc.j_t) / (0.4 * rc.j_n);
            std::printf("%-18s |J_t|/(mu J_n): musen %.4f  coulomb %.4f\n", case_name(musen).c_str(), ratio_m, ratio_c);
            EXPECT_GT(ratio_m, 1.05);
        }
}

}  // namespace
