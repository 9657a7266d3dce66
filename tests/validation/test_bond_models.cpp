// The solid-bond models beyond elastic and kelvin through the engines (issue 14 item 8, second
// half), on the backend KIESEL_TEST_BACKEND names, against closed forms: the
// elastic-perfectly-plastic and the linear plastic bond driven through a loading/unloading loop,
// the creep bond relaxing at constant strain (Norton, m = 2), the thermal bond's rest length at
// a fixed temperature, and heat conduction through a bond between two particles.
//
// Prescribed motion: particles of huge density (bond_cases.hpp) moving apart at a constant
// speed u; the loop turns by continuing the run from its last frame (the restart constructor,
// which carries the bond state bit for bit) with the velocities reversed.
//
// Which strain a step sees (test_bonds.cpp, the pulled bond): the bond pass of a step reads the
// positions the previous frame shows, so step k (1-based) of a run that starts at strain e0 and
// moves by de per step sees e0 + (k - 1) de, and its last frame holds e0 + N de. A run continued
// from that frame sees e0 + N de in its first step: the strain at the turn is N de.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "bond_cases.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// ---- The loop: two heavy spheres on the x axis, pulled apart and pushed back -------------------
//
// Spheres R = 1 mm at -D/2 and +D/2, D = L0 = 2.2 mm (strain 0), a bond d = 1 mm
// (A = pi d^2 / 4 = 7.853982e-7 m^2), E = 1e8 Pa, nu = 0.3; dt = 1e-6 s. The spheres move at
// -+u/2 so that the strain changes by de = u dt / L0 per step. Along the axis the bond's force on
// i (at -x) is sigma A along +x (tension pulls i towards j): bond_force[0].x = sigma A.
// The bond's loads (< 0.1 N on 4.2e9 kg for < 1 ms) change u by 2e-12 relative and the
// positions by 1e-17 m (strain 5e-15): the strains are the hand ones to 1e-9 of eps_y.
constexpr real kLoopR = 1e-3, kLoopL0 = 2.2e-3, kLoopDiameter = 1e-3, kLoopE = 1e8, kLoopDt = 1e-6;
const real kLoopArea = M_PI * kLoopDiameter * kLoopDiameter / 4;

Scene loop_scene(const ModelSpec& model, const Material& bond_mat, real step_strain) {
    const real u = step_strain * kLoopL0 / kLoopDt;
    Scene s = base_scene(kLoopDt, 1.0);
    s.materials.push_back(material("heavy", 1e8, 0.3, kHuge));
    s.materials.push_back(bond_mat);
    s.particles.push_back(sphere(kLoopR, {-kLoopL0 / 2, 0, 0}, {-u / 2, 0, 0}));
    s.particles.push_back(sphere(kLoopR, {kLoopL0 / 2, 0, 0}, {u / 2, 0, 0}));
    s.bonds.push_back(bond(0, 1, kLoopDiameter, kLoopL0, 1));
    s.solid_bond = {model};
    return s;
}

// What one step of the loop shows: the strain it saw (from the positions before it), the
// bond's force on i along x and its plastic strain and model state after it.
struct LoopStep {
    real strain, force, plastic_strain, model_state;
};

// Runs `steps` steps from `start` (the scene's initial state when null), with the velocities
// reversed when `reverse`; returns the steps and leaves the last frame in `last`.
std::vector<LoopStep> run_leg(const Scene& s, const Frame* start, bool reverse, int steps, Frame& last) {
    Frame from;
    std::unique_ptr<sim::Simulator> sim;
    if (start) {
        from = *start;
        if (reverse)
            for (Vec3& v : from.velocity) v = -1.0 * v;
        sim = std::make_unique<sim::Simulator>(s, options(1), from);
    } else {
        sim = std::make_unique<sim::Simulator>(s, options(1));
        from = sim->frame();
    }
    std::vector<LoopStep> out;
    Frame prev = from;
    for (int k = 0; k < steps; ++k) {
        sim->step();
        Frame f = sim->frame();
        EXPECT_EQ(f.bond_state[0].broken, 0);
        EXPECT_EQ(f.bond_force[0].y, 0.0);
        EXPECT_EQ(f.bond_force[0].z, 0.0);
        const real strain = (norm(prev.position[1] - prev.position[0]) - kLoopL0) / kLoopL0;
        out.push_back({strain, f.bond_force[0].x, f.bond_state[0].normal_plastic_strain, f.bond_state[0].model_state});
        prev = std::move(f);
    }
    last = prev;
    return out;
}

// ---- 1. elastic_perfectly_plastic ----------------------------------------------------------------
//
// Y = 5e4 Pa (eps_y = Y/E = 5e-4, Y A = 3.926991e-2 N), compression_yield_ratio c = 2, steps of
// de = eps_y / 100.5 (none lands on a yield strain).
//   Pull, N1 = 301 steps, step k sees eps = (k - 1) de: elastic, F = E A eps, up to k = 101
//   (100 de < eps_y < 101 de); from k = 102 on the trial stress passes Y: F = Y A, eps_p = eps - eps_y.
//   Push back, 400 steps, step j sees eps = (302 - j) de. j = 1 is the turn, eps_max = 301 de:
//   F = Y A and eps_p = 301 de - eps_y = 200.5 de = 9.975124e-4 (by hand, 1e-9 relative: the turn's
//   strain is exact, not a step's resolution). Then elastic unloading with slope E,
//   F = A (Y - E (eps_max - eps)) = A (Y - E (j - 1) de), down to -c Y, reached where
//   (j - 1) de > (1 + c) eps_y = 301.5 de: j = 303 (eps = -de) on, F = -c Y A and
//   eps_p = eps + c eps_y; at the end (eps = -98 de) eps_p = -98 de + 201 de = 103 de.
// Forces to 1e-9 of Y A, plastic strains to 1e-9 of eps_y (the round-off of the positions is
// 5e-15 in strain).
TEST(BondModels, ElasticPerfectlyPlasticBondYieldsHoldsAndUnloadsWithSlopeE) {
    constexpr real kY = 5e4, kC = 2;
    const real eps_y = kY / kLoopE, de = eps_y / 100.5;
    const real ya = kY * kLoopArea;
    Material m = bond_material(kLoopE, 0.3, 1e12, 1e12);
    m.properties["yield_strength"] = kY;
    const Scene s = loop_scene({"elastic_perfectly_plastic", {{"compression_yield_ratio", kC}}}, m, de);

    Frame turn, end;
    const std::vector<LoopStep> pull = run_leg(s, nullptr, false, 301, turn);
    int elastic = 0, plastic = 0;
    for (int k = 1; k <= 301; ++k) {
        const LoopStep& st = pull[k - 1];
        const real eps = (k - 1) * de;
        ASSERT_NEAR(st.strain, eps, 1e-9 * eps_y) << "pull step " << k;
        if (k <= 101) {
            EXPECT_NEAR(st.force, kLoopE * kLoopArea * st.strain, 1e-9 * ya) << "pull step " << k;
            EXPECT_EQ(st.plastic_strain, 0.0) << "pull step " << k;
            ++elastic;
        } else {
            EXPECT_NEAR(st.force, ya, 1e-9 * ya) << "pull step " << k;
            EXPECT_NEAR(st.plastic_strain, eps - eps_y, 1e-9 * eps_y) << "pull step " << k;
            ++plastic;
        }
    }
    EXPECT_EQ(elastic, 101);
    EXPECT_EQ(plastic, 200);

    const std::vector<LoopStep> push = run_leg(s, &turn, true, 400, end);
    const real eps_max = 301 * de;
    const real eps_p_turn = eps_max - eps_y;  // 200.5 de = 9.975124e-4
    EXPECT_NEAR(push[0].strain, eps_max, 1e-9 * eps_y);
    EXPECT_NEAR(push[0].force, ya, 1e-9 * ya);
    EXPECT_NEAR(push[0].plastic_strain / eps_p_turn, 1.0, 1e-9) << "the plastic strain at the turn";
    std::printf("elastic_perfectly_plastic: eps_p at the turn %.12e, by hand %.12e (%.2e)\n", push[0].plastic_strain,
                eps_p_turn, push[0].plastic_strain / eps_p_turn - 1);
    int unloading = 0, compressive = 0;
    for (int j = 2; j <= 400; ++j) {
        const LoopStep& st = push[j - 1];
        const real eps = (302 - j) * de;
        ASSERT_NEAR(st.strain, eps, 1e-9 * eps_y) << "push step " << j;
        if (j <= 302) {
            EXPECT_NEAR(st.force, kLoopArea * (kY - kLoopE * (j - 1) * de), 1e-9 * ya) << "push step " << j;
            // The slope: each step back takes E A de off the force.
            EXPECT_NEAR(push[j - 2].force - st.force, kLoopE * kLoopArea * de, 1e-9 * ya) << "push step " << j;
            EXPECT_NEAR(st.plastic_strain, eps_p_turn, 1e-9 * eps_y) << "push step " << j;
            ++unloading;
        } else {
            EXPECT_NEAR(st.force, -kC * ya, 1e-9 * ya) << "push step " << j;
            EXPECT_NEAR(st.plastic_strain, eps + kC * eps_y, 1e-9 * eps_y) << "push step " << j;
            ++compressive;
        }
    }
    EXPECT_EQ(unloading, 301);
    EXPECT_EQ(compressive, 98);
    EXPECT_NEAR(push.back().plastic_strain, 103 * de, 1e-9 * eps_y);
    std::printf("elastic_perfectly_plastic: final eps_p %.12e, by hand 103 de = %.12e; F %.9e N, -c Y A = %.9e N\n",
                push.back().plastic_strain, 103 * de, push.back().force, -kC * ya);
}

// ---- 2. linear_plastic -------------------------------------------------------------------------
//
// loading_ratio r = 1/4 (K_l = E/4; hardening H = K_l E / (E - K_l) = E/3), breakage none. The law
// (docs/models.md, models/sb/linear_plastic.hpp) is 1D plasticity with linear isotropic hardening
// from sigma_y = 0, whose return is exact for any step: along a monotone leg the state depends on
// the leg's end strain only. Steps of de = 1e-6, eps_max = 400 de = 4e-4:
//   Pull 400 steps (first loading): sigma = r E eps, eps_p = (1 - r) eps, sigma_y = r E eps; at the
//     turn (step 1 of the push, eps = eps_max) eps_p = 0.75 eps_max = 3e-4, sigma_y = 0.25 E eps_max
//     = 1e4 Pa.
//   Push back 400 steps to eps = 0 (the last step sees 1 de, the frame holds 0): elastic with slope E
//     while E (eps - eps_p) >= -sigma_y, i.e. down to eps = eps_p - 0.25 eps_max = 0.5 eps_max (step
//     201); then reversed yield with hardening: for eps < 0.5 eps_max, with x = 0.5 eps_max - eps,
//     sigma = -(0.25 E eps_max + r E x), eps_p = 0.75 eps_max - (1 - r) x. At eps = 0 (step 1 of the
//     reload): eps_p = 0.375 eps_max = 1.5e-4, sigma_y = 0.375 E eps_max = 1.5e4 Pa, sigma = -sigma_y.
//   Reload 400 steps (step k sees (k - 1) de): elastic up to eps = eps_p + sigma_y/E = 0.75 eps_max
//     (step 301), then hardening: with x = eps - 0.75 eps_max, sigma = 0.375 E eps_max + r E x,
//     eps_p = 0.375 eps_max + (1 - r) x; the last step (eps = 399 de) ends at eps_p = 2.2425e-4,
//     sigma = 1.7475e4 Pa.
// Every step of the three legs: forces to 1e-9 of E A eps_max, plastic strains to 1e-9 of eps_max,
// the yield stress (model_state) to 1e-9 of E eps_max.
TEST(BondModels, LinearPlasticBondLoopFollowsItsHardeningLaw) {
    constexpr real kR = 0.25, kDe = 1e-6;
    constexpr int kN = 400;
    const real eps_max = kN * kDe;
    const real scale = kLoopE * eps_max * kLoopArea;  // N, E A eps_max = 31.4 mN
    const Scene s = loop_scene({"linear_plastic", {{"loading_ratio", kR}, {"breakage", 0}}},
                               bond_material(kLoopE, 0.3, 1e12, 1e12), kDe);
    // The law by hand, leg by leg: (strain seen) -> (sigma A, eps_p, sigma_y).
    struct Hand {
        real force, plastic_strain, yield_stress;
    };
    const auto first_loading = [&](real eps) {
        return Hand{kR * kLoopE * eps * kLoopArea, (1 - kR) * eps, kR * kLoopE * eps};
    };
    const auto unloading = [&](real eps) {
        const real ep = 0.75 * eps_max, sy = 0.25 * kLoopE * eps_max;
        if (eps >= 0.5 * eps_max) return Hand{kLoopE * (eps - ep) * kLoopArea, ep, sy};
        const real x = 0.5 * eps_max - eps;
        return Hand{-(sy + kR * kLoopE * x) * kLoopArea, ep - (1 - kR) * x, sy + kR * kLoopE * x};
    };
    const auto reloading = [&](real eps) {
        const real ep = 0.375 * eps_max, sy = 0.375 * kLoopE * eps_max;
        if (eps <= 0.75 * eps_max) return Hand{kLoopE * (eps - ep) * kLoopArea, ep, sy};
        const real x = eps - 0.75 * eps_max;
        return Hand{(sy + kR * kLoopE * x) * kLoopArea, ep + (1 - kR) * x, sy + kR * kLoopE * x};
    };
    const auto check = [&](const std::vector<LoopStep>& leg, auto strain_of, auto hand, const char* name) {
        for (std::size_t k = 0; k < leg.size(); ++k) {
            const real eps = strain_of(static_cast<int>(k) + 1);
            ASSERT_NEAR(leg[k].strain, eps, 1e-9 * eps_max) << name << " step " << k + 1;
            const Hand h = hand(eps);
            EXPECT_NEAR(leg[k].force, h.force, 1e-9 * scale) << name << " step " << k + 1;
            EXPECT_NEAR(leg[k].plastic_strain, h.plastic_strain, 1e-9 * eps_max) << name << " step " << k + 1;
            EXPECT_NEAR(leg[k].model_state, h.yield_stress, 1e-9 * kLoopE * eps_max) << name << " step " << k + 1;
        }
    };
    Frame a, b, c;
    const std::vector<LoopStep> pull = run_leg(s, nullptr, false, kN, a);
    check(
        pull, [&](int k) { return (k - 1) * kDe; }, first_loading, "pull");
    const std::vector<LoopStep> push = run_leg(s, &a, true, kN, b);
    check(
        push, [&](int j) { return (kN + 1 - j) * kDe; }, unloading, "push");
    const std::vector<LoopStep> reload = run_leg(s, &b, true, kN, c);
    check(
        reload, [&](int k) { return (k - 1) * kDe; }, reloading, "reload");
    // The turning points, by hand (see above).
    EXPECT_NEAR(push[0].plastic_strain / (0.75 * eps_max), 1.0, 1e-9);
    EXPECT_NEAR(reload[0].plastic_strain / (0.375 * eps_max), 1.0, 1e-9);
    EXPECT_NEAR(reload[0].force / (-0.375 * scale), 1.0, 1e-9);
    EXPECT_NEAR(reload.back().plastic_strain / 2.2425e-4, 1.0, 1e-9);
    EXPECT_NEAR(reload.back().force / kLoopArea / 1.7475e4, 1.0, 1e-9);
    std::printf(
        "linear_plastic: eps_p at the turns %.12e (by hand %.12e), %.12e (by hand %.12e); "
        "sigma at eps = 0 %.9e Pa (by hand %.9e Pa)\n",
        push[0].plastic_strain, 0.75 * eps_max, reload[0].plastic_strain, 0.375 * eps_max, reload[0].force / kLoopArea,
        -0.375 * kLoopE * eps_max);
}

// ---- 3. creep ----------------------------------------------------------------------------------
//
// Two heavy spheres at rest, D = L0 (1 + eps0), eps0 = 1e-3, a creep bond d = 1 mm, E = 1e8 Pa,
// Y = 1e9 Pa (never reached), m = 2, A = 1e-11 1/(s Pa^2). The bond starts at sigma0 = E eps0
// = 1e5 Pa and, at fixed strain, relaxes as d sigma/dt = -E A sigma^2 (docs/models.md):
//   1/sigma = 1/sigma0 + E A t,   sigma(t) = sigma0 / (1 + E A sigma0 t),  E A sigma0 = 100 1/s,
// to sigma0/2 at t = 10 ms and sigma0/3 at 20 ms. Each step relaxes once (explicit), so after
// step k the stress is that of t = k dt; dt = 5e-6 s (E A sigma0 dt = 5e-4): an outside run of
// the same explicit recursion is 1.7e-4 below the closed form at sigma0/2 and 1.8e-4 at sigma0/3.
// Tolerance 1e-3 relative. The plastic strain takes up the relaxed part: eps_p = eps0 - sigma/E.
// The spheres (4.2e9 kg) move by 4e-15 m under the bond's < 0.08 N in 20 ms: the strain stays eps0
// to 2e-12 (1e-6 relative checked; a stress change of 6e-9 relative).
TEST(BondModels, CreepBondRelaxesAsNortonsClosedForm) {
    constexpr real kEps0 = 1e-3, kA = 1e-11, kM = 2, kDt = 5e-6, kY = 1e9;
    constexpr int kSteps = 4000;  // 20 ms
    const real d = kLoopL0 * (1 + kEps0);
    const real sigma0 = kLoopE * kEps0;
    Material m = bond_material(kLoopE, 0.3, 1e12, 1e12);
    m.properties["yield_strength"] = kY;
    Scene s = base_scene(kDt, 1.0);
    s.materials.push_back(material("heavy", 1e8, 0.3, kHuge));
    s.materials.push_back(m);
    s.particles.push_back(sphere(kLoopR, {-d / 2, 0, 0}, {}));
    s.particles.push_back(sphere(kLoopR, {d / 2, 0, 0}, {}));
    s.bonds.push_back(bond(0, 1, kLoopDiameter, kLoopL0, 1));
    s.solid_bond = {{"creep", {{"creep_coefficient", kA}, {"creep_exponent", kM}, {"breakage", 0}}}};

    sim::Simulator sim(s, options(1));
    int checked = 0;
    for (int k = 1; k <= kSteps; ++k) {
        sim.step();
        if (k % 500 != 0) continue;
        const Frame f = sim.frame();
        const real t = k * kDt;
        const real expected = sigma0 / (1 + kLoopE * kA * sigma0 * t);
        const real sigma = f.bond_force[0].x / kLoopArea;
        std::printf("creep: t = %.4f s sigma %.6f Pa, closed form %.6f Pa (%.2e)\n", t, sigma, expected,
                    sigma / expected - 1);
        EXPECT_NEAR(sigma / expected, 1.0, 1e-3) << "t = " << t;
        EXPECT_NEAR(f.bond_strain[0], kEps0, 1e-6 * kEps0);
        EXPECT_NEAR(f.bond_state[0].normal_plastic_strain, f.bond_strain[0] - sigma / kLoopE, 1e-9 * kEps0);
        ++checked;
    }
    EXPECT_EQ(checked, 8);
    // The end is well into the relaxation: sigma0/3 by the closed form.
    EXPECT_NEAR(sim.frame().bond_force[0].x / kLoopArea / (sigma0 / 3), 1.0, 1e-3);
}

// ---- 4. thermal --------------------------------------------------------------------------------
//
// Two free spheres R = 1 mm, rho = 1000 kg/m^3 (m* = m/2 = 2.094e-6 kg) at the bond's L0 = 2.2 mm,
// at rest, held at fixed temperatures T_i = T_ref + 80 K, T_j = T_ref + 120 K (per particle; no
// model exchanges heat, so they stay), T_ref = 293.15 K. A thermal bond d = 2 mm, E = 1e8 Pa,
// alpha = 1e-5 1/K: its rest length at the bond's temperature, the mean T_ref + 100 K, is
//   L0(T) = L0 (1 + alpha (T - T_ref)) = 2.2 mm (1 + 1e-3) = 2.2022 mm,
// so the bond pushes the pair apart to that centre distance. Its Kelvin dashpot with
// eta = 2 zeta sqrt(E L0 m*/A), zeta = 1 (critical), damps the stretching mode
// (w_n = sqrt(E A / L0 / m*) = 2.61e5 rad/s): the initial offset 2.2e-6 m decays as
// (1 + w_n t) exp(-w_n t) = 2e-10 after 3000 steps of 3e-8 s (w_n t = 23.5; dt = 0.004 of the
// bond's tau = 2/w_n). Checked: the centre distance within 1e-6 relative of L0(T) (the
// expansion itself is 1e-3: a run that ignored the temperature would be off by 1e-3), the
// bond's reported (mechanical) strain ~ 0, the temperatures unchanged.
TEST(BondModels, ThermalBondSettlesAtTheExpandedRestLength) {
    constexpr real kR = 1e-3, kRho = 1000, kD = 2e-3, kL0 = 2.2e-3, kE = 1e8, kAlpha = 1e-5, kZeta = 1;
    constexpr real kTref = 293.15, kTi = kTref + 80, kTj = kTref + 120, kDt = 3e-8;
    const real m_star = sphere_mass(kRho, kR) / 2;
    const real area = M_PI * kD * kD / 4;
    const real eta = 2 * kZeta * std::sqrt(kE * kL0 * m_star / area);
    const real expected = kL0 * (1 + kAlpha * (0.5 * (kTi + kTj) - kTref));  // 2.2022e-3 m

    Scene s = base_scene(kDt, 1.0);
    s.materials.push_back(material("grain", 1e8, 0.3, kRho));
    Material m = bond_material(kE, 0.3, 1e12, 1e12, eta);
    m.properties["thermal_expansion"] = kAlpha;
    s.materials.push_back(m);
    s.particles.push_back(sphere(kR, {-kL0 / 2, 0, 0}, {}));
    s.particles.push_back(sphere(kR, {kL0 / 2, 0, 0}, {}));
    s.particles[0].temperature = kTi;
    s.particles[1].temperature = kTj;
    s.bonds.push_back(bond(0, 1, kD, kL0, 1));
    s.solid_bond = {{"thermal", {{"breakage", 0}, {"reference_temperature", kTref}}}};

    sim::Simulator sim(s, options(1));
    for (int k = 0; k < 3000; ++k) sim.step();
    const Frame f = sim.frame();
    ASSERT_EQ(f.temperature.size(), 2u) << "the thermal bond makes the run carry temperatures";
    EXPECT_EQ(f.temperature[0], kTi);
    EXPECT_EQ(f.temperature[1], kTj);
    const real distance = norm(f.position[1] - f.position[0]);
    std::printf("thermal: centre distance %.12e m, L0 (1 + alpha dT) = %.12e m (%.2e), L0 = %.12e m\n", distance,
                expected, distance / expected - 1, kL0);
    EXPECT_NEAR(distance / expected, 1.0, 1e-6);
    EXPECT_NEAR(f.bond_strain[0], 0.0, 1e-6);
    EXPECT_LT(std::fabs(f.bond_force[0].x), 1e-6 * kE * area * kAlpha * 100) << "at rest at L0(T)";
    EXPECT_EQ(f.bond_state[0].broken, 0);
}

// ---- 5. heat conduction through a bond -----------------------------------------------------------
//
// Two spheres R = 1 mm, rho = 1000 kg/m^3 (m = 4.18879e-6 kg), heat capacities c1 = 50 and
// c2 = 100 J/(kg K), at rest at an unstrained elastic bond's L0 = 2.2 mm (no force, no motion,
// no contact: the gap is 0.2 mm), T1 = 400 K, T2 = 300 K, solid_bond: [elastic, heat_conduction]
// with k = 50 W/(m K), d = 1 mm, f = 1. With L the current centre distance (= L0 here,
// docs/models.md) the bond's conductance is H = f k A / L = 1.785e-2 W/K and the difference
// relaxes as
//   dT1 - dT2 = (T1 - T2) exp(-lambda t),  lambda = H (1/(m c1) + 1/(m c2)) = 127.85 1/s.
// The explicit update gives (1 - lambda dt)^k, a measured rate -ln(1 - lambda dt)/dt =
// lambda (1 + lambda dt/2 + ...): with dt = 1e-6 s, 6.4e-5 above lambda. Measured from the
// difference after 8000 steps (lambda t = 1.02). Tolerance 1e-3 relative. The energy
// m c1 T1 + m c2 T2 is kept to round-off (1e-12 relative).
TEST(BondModels, HeatThroughABondRelaxesAtTheConductanceRate) {
    constexpr real kR = 1e-3, kRho = 1000, kL0 = 2.2e-3, kD = 1e-3, kK = 50, kC1 = 50, kC2 = 100;
    constexpr real kT1 = 400, kT2 = 300, kDt = 1e-6;
    constexpr int kSteps = 8000;
    const real mass = sphere_mass(kRho, kR);
    const real h = kK * (M_PI * kD * kD / 4) / kL0;
    const real lambda = h * (1 / (mass * kC1) + 1 / (mass * kC2));  // 127.85 1/s

    Scene s = base_scene(kDt, 1.0);
    Material a = material("light", 1e8, 0.3, kRho), b = material("heavier", 1e8, 0.3, kRho);
    a.properties["heat_capacity"] = kC1;
    b.properties["heat_capacity"] = kC2;
    Material bm = bond_material(1e8, 0.3, 1e12, 1e12);
    bm.properties["thermal_conductivity"] = kK;
    // Unused (the bond holds no heat), but the engines' check (sim/law_tables.cpp) asks every
    // material of a heat-exchanging run for heat_capacity, not only the particles' (docs/scene.md).
    bm.properties["heat_capacity"] = 1;
    s.materials = {a, b, bm};
    s.particles.push_back(sphere(kR, {-kL0 / 2, 0, 0}, {}, 0));
    s.particles.push_back(sphere(kR, {kL0 / 2, 0, 0}, {}, 1));
    s.particles[0].temperature = kT1;
    s.particles[1].temperature = kT2;
    s.bonds.push_back(bond(0, 1, kD, kL0, 2));
    s.solid_bond = {bond_model("elastic", 0), {"heat_conduction", {{"scaling_factor", 1}}}};

    sim::Simulator sim(s, options(1));
    for (int k = 0; k < kSteps; ++k) sim.step();
    const Frame f = sim.frame();
    ASSERT_EQ(f.temperature.size(), 2u);
    const real diff = f.temperature[0] - f.temperature[1];
    const real rate = -std::log(diff / (kT1 - kT2)) / (kSteps * kDt);
    std::printf("bond heat conduction: rate %.8f 1/s, H (1/(m c1) + 1/(m c2)) = %.8f 1/s (%.2e); T %.6f K, %.6f K\n",
                rate, lambda, rate / lambda - 1, f.temperature[0], f.temperature[1]);
    EXPECT_NEAR(rate / lambda, 1.0, 1e-3);
    const real energy0 = mass * (kC1 * kT1 + kC2 * kT2);
    EXPECT_NEAR(mass * (kC1 * f.temperature[0] + kC2 * f.temperature[1]) / energy0, 1.0, 1e-12);
    EXPECT_EQ(norm(f.bond_force[0]), 0.0) << "the bond stays unstrained";
    EXPECT_EQ(f.contacts_pp, 0u);
}

}  // namespace
