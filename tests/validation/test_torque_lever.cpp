// The lever arm of the contact torque (issue 12 item 4, docs/models.md
// "Lever arms of the contact torque"): a contact force F acts at the contact
// point, at arm R - delta from a sphere's centre on a wall and R - delta/2 on
// each of two spheres, and turns the sphere by tau = arm (d x F), d the unit
// vector from the centre to the contact point.
//
// A spinning sphere hits a wall (or another sphere) in gross sliding with
// e = 1, so the tangential force is mu_s times the Hertz force
// F = (4/3) E* sqrt(R*) delta^(3/2) at every step. Then
//   I |Delta w| = integral arm |F_t| dt = (R - kappa delta_max) |J_t|,
//   kappa = <delta>_F / delta_max = integral delta^(5/2) dt / (delta_max integral delta^(3/2) dt)
//         = B(7/5, 1/2) / B(1, 1/2) = 0.8176
// for the undamped Hertz impact (dt = d delta / v, v^2 = v_n^2 (1 - (delta/delta_max)^(5/2))),
// and kappa delta_max / 2 for a pair. So the closed form of rigid-body theory,
// |Delta w| R = (5/2) |Delta v_t|, holds to kappa delta_max / R ~ 7e-4,
// and R - I |Delta w| / |J_t| tells the arm: 0 for arm R, kappa delta_max for
// R - delta, kappa delta_max / 2 for R - delta/2 (checked to 1 % of it). Each
// step's torque is also checked against arm (d x F) from that step's
// positions, to 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kR = 1e-3, kRho = 2500, kYoung = 7e10, kNu = 0.3, kVn = 0.3;

// B(7/5, 1/2) / B(1, 1/2) = Gamma(7/5) Gamma(1/2) / (2 Gamma(19/10)).
real kappa() { return std::tgamma(1.4) * std::tgamma(0.5) / (2 * std::tgamma(1.9)); }

struct LeverResult {
    real max_overlap = 0;     // m, largest delta of the steps in contact
    real torque_error = 0;    // largest |tau - arm (d x F)| / |tau| over the steps
    real torque_error_r = 0;  // the same with arm R: what a lever R would give
    real sum_torque = 0;      // N m s, sum of |tau| dt
    real sum_ft = 0;          // N s, sum of |F_t| dt
    Vec3 j_t;                 // N s, tangential impulse on sphere 0 (the wall's normal is fixed)
    Vec3 dw;                  // rad/s, Delta w of sphere 0
    real mass = 0;
};

// Sphere 0 against the wall (pair = false) or against sphere 1, e = 1.
LeverResult run(const std::vector<ParticleInit>& particles, bool pair, real mu) {
    const real m = sphere_mass(kRho, kR);
    const real e_star = kYoung / (2 * (1 - kNu * kNu));
    const HertzImpact h = hertz_impact(e_star, pair ? kR / 2 : kR, pair ? m / 2 : m, kVn);
    Scene sc = base_scene(h.contact_time / 200, 1.0);
    sc.materials.push_back(material("glass", kYoung, kNu, kRho));
    sc.interactions.fallback = {1.0, mu, 0.0};
    sc.particles = particles;
    if (!pair) sc.walls.push_back(wall(fan_plane(0.02, 0.0), 0));

    LeverResult r;
    r.mass = m;
    sim::Simulator sim(sc, options(1));
    const real dt = sim.time_step();
    Frame prev = sim.frame();
    const Frame first = prev;
    bool started = false;
    for (int k = 0; k < 100000; ++k) {
        sim.step();
        const Frame f = sim.frame();
        const Vec3 force = f.force[0], torque = f.torque[0];
        if (norm(force) > 0) {
            started = true;
            // This step's force acted at the previous frame's positions.
            const Vec3 gap = pair ? prev.position[0] - prev.position[1] : Vec3{0, 0, prev.position[0].z};
            const Vec3 n = gap * (1 / norm(gap));  // from the partner towards sphere 0
            const real overlap = pair ? 2 * kR - norm(gap) : kR - norm(gap);
            const real arm = pair ? kR - overlap / 2 : kR - overlap;
            const Vec3 f_t = force - dot(force, n) * n;
            r.max_overlap = std::max(r.max_overlap, overlap);
            r.torque_error = std::max(r.torque_error, norm(torque - arm * cross(-1.0 * n, force)) / norm(torque));
            r.torque_error_r = std::max(r.torque_error_r, norm(torque - kR * cross(-1.0 * n, force)) / norm(torque));
            r.sum_torque += norm(torque) * dt;
            r.sum_ft += norm(f_t) * dt;
            r.j_t += f_t * dt;
        } else if (started) {
            r.dw = f.angular_velocity[0] - first.angular_velocity[0];
            return r;
        }
        prev = f;
    }
    ADD_FAILURE() << "the contact did not end";
    return r;
}

// Slip 4.2 v_n, twice its change 3.5 mu (1 + e) v_n over the impact at mu = 0.3.
constexpr real kMu = 0.3, kSlip = 2 * 3.5 * kMu * 2 * kVn;

void check_wall(const LeverResult& r, const char* what) {
    const real inertia = 0.4 * r.mass * kR * kR;
    const real m = r.mass, e_star = kYoung / (2 * (1 - kNu * kNu));
    const real delta_max = hertz_impact(e_star, kR, m, kVn).delta_max;
    const real lever = inertia * norm(r.dw) / norm(r.j_t);
    const real closed_form = norm(r.dw) * kR / (2.5 * norm(r.j_t) / m);  // Delta w R / ((5/2) Delta v_t)
    std::printf(
        "%-16s delta_max/R %.3e (closed form %.3e)  (R - I|Dw|/|J_t|)/(kappa delta_max) %.4f  "
        "Dw R/(5/2 Dv_t) - 1 %.3e  torque vs arm R-delta %.1e (vs arm R %.1e)\n",
        what, r.max_overlap / kR, delta_max / kR, (kR - lever) / (kappa() * delta_max), closed_form - 1, r.torque_error,
        r.torque_error_r);
    EXPECT_NEAR(r.max_overlap, delta_max, 5e-3 * delta_max);  // Hertz (Chung & Ooi test 2 checks it too)
    EXPECT_LE(r.torque_error, 1e-9);
    // The integrated arm is R - kappa delta_max (1 % of the difference).
    EXPECT_NEAR(kR - lever, kappa() * delta_max, 0.01 * kappa() * delta_max);
    // Rigid-body theory's Delta w R = (5/2) Delta v_t within the delta/R error: short by kappa delta_max / R.
    EXPECT_LT(closed_form, 1.0);
    EXPECT_GT(closed_form, 1.0 - delta_max / kR);
}

TEST(TorqueLever, SpinningSphereOnWallWithoutTranslation) {
    // w_y R = 4.2 v_n: the contact point slides along -x and friction pushes the sphere along +x.
    ParticleInit p = sphere(kR, {5e-3, 1e-3, kR + 2e-8}, {0, 0, -kVn});
    p.angular_velocity = {0, kSlip / kR, 0};
    const LeverResult r = run({p}, false, kMu);
    check_wall(r, "wall spin");
    EXPECT_GT(r.j_t.x, 0);
}

TEST(TorqueLever, SpinningSphereOnWallWithTranslation) {
    // Moving along +x at 2 v_n with topspin: slip v_t - R w_y = -4.2 v_n, along y a sidespin adds 1.5 v_n.
    ParticleInit p = sphere(kR, {5e-3, 1e-3, kR + 2e-8}, {2 * kVn, 0, -kVn});
    p.angular_velocity = Vec3{-1.5 * kVn, 2 * kVn + kSlip, 0} * (1 / kR);
    const LeverResult r = run({p}, false, kMu);
    check_wall(r, "wall spin+move");
    EXPECT_GT(r.j_t.x, 0);
}

TEST(TorqueLever, TwoSpinningSpheres) {
    // Head-on along x, both spinning about z: the contact slides at 2 * 3.5 mu (1 + e) v_n = 1.4 v_n
    // with mu = 0.1, small, so that the pair barely turns about each other. The arm is checked per
    // step and, summed, as sum |tau| dt / sum |F_t| dt (magnitudes: the normal turns a little).
    const real mu = 0.1, slip = 2 * 3.5 * mu * 2 * kVn;
    ParticleInit a = sphere(kR, {-kR - 1e-8, 0, 0}, {kVn / 2, 0, 0});
    ParticleInit b = sphere(kR, {kR + 1e-8, 0, 0}, {-kVn / 2, 0, 0});
    a.angular_velocity = {0, 0, 0.6 * slip / kR};
    b.angular_velocity = {0, 0, 0.4 * slip / kR};
    const LeverResult r = run({a, b}, true, mu);
    const real lever = r.sum_torque / r.sum_ft;
    std::printf(
        "pair spin        delta_max/R %.3e  (R - sum|tau|/sum|F_t|)/(kappa delta_max/2) %.4f  "
        "torque vs arm R-delta/2 %.1e (vs arm R %.1e)\n",
        r.max_overlap / kR, (kR - lever) / (kappa() * r.max_overlap / 2), r.torque_error, r.torque_error_r);
    EXPECT_LE(r.torque_error, 1e-9);
    EXPECT_NEAR(kR - lever, kappa() * r.max_overlap / 2, 0.01 * kappa() * r.max_overlap / 2);
}

}  // namespace
