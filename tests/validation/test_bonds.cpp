// Solid bonds through the engines (issue 14 item 8), on every backend, against
// closed forms: the bonded cantilever of ../shared/validation/REFERENCE_CASES.md,
// a bond pulled apart at constant speed (F = E A strain, breakage at the tensile
// strength), a bond twisted to its shear strength, the decay of a Kelvin bond's
// oscillation, the same bits from every engine, thread count and skin, and no
// contact force between bonded particles unless interactions.bonded_contact.
//
// Kiesel has no way to hold a particle or to push one particle with a given force, so:
//   - a particle whose motion is prescribed has a huge density (kHuge = 1e18 kg/m^3,
//     bond_cases.hpp): the bond's forces and moments change its velocity and spin by less than
//     1e-10 relative;
//   - the cantilever is the reference's clamp by symmetry (see CantileverTipDeflection),
//     its point loads are the net weights of particles in a neutrally buoyant medium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bond_cases.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// ---- 1. The cantilever of REFERENCE_CASES.md ------------------------------------------------
//
// 21 spheres R = 1 mm in a line, bonds r_b = 1 mm (d = 2 mm), L0 = 2 mm, E_b = 1e8 Pa,
// nu_b = 0.3 (G = E/2.6), rho = 1000 kg/m^3, particle 0 clamped, F = 1e-3 N at the tip.
//
// The clamp, by symmetry: a free chain of 41 spheres, x_k = (k - 20) L0, loaded by F
// (-z) at both ends and 2F (+z) at the middle sphere 20. The load is self-balanced, so the
// chain does not move as a whole; by the mirror symmetry about x = 0 sphere 20 does not
// turn, so each half is the reference's cantilever clamped at sphere 20, and the tip
// deflection is w = z_20 - z_tip (the same discrete chain, position and turn of the clamp
// subtracted).
//
// The point loads: gravity g = 1000 m/s^2 (-z) and the viscous_drag field's buoyancy in a
// medium of rho_f = 1000 kg/m^3. A sphere of density rho then feels (rho - rho_f) V g:
// nothing for the chain's spheres (neutrally buoyant), -F for the two tips with
// rho_tip = rho_f + F/(V g) = 1238.73 kg/m^3, +2F for the middle with
// rho_mid = rho_f - 2 F/(V g) = 522.54 kg/m^3 (V = 4/3 pi R^3). The field's linear (Stokes)
// and rotational drag, zero at rest, damps the chain to its static equilibrium.
//
// Discrete closed form (each bond carries the shear F and, at its middle x_k + L0/2, the
// bending moment M_k = F (L - x_k - L0/2); it turns its spheres apart by M_k L0/(E I) and
// shears by F L0/(G A)): with n = 20 bonds, I = pi r_b^4/4, A = pi r_b^2,
//   w = F L0^3/(E I) sum_{j=0}^{n-1} (j + 1/2)^2 + n F L0/(G A)
//     = F L0^3/(E I) (n^3/3 - n/12) + n F L0/(G A)
//     = 2.714546e-4 + 3.310e-7 = 2.717857e-4 m,
// the reference's 2.7179e-4 (Euler-Bernoulli F L^3/(3 E I) = 2.7162e-4 m). Tolerance 1 %
// (the reference's). The chain settles to 0.99995 of it (the tip turns by 0.01 rad:
// geometric nonlinearity of order 1e-4); the engines give 0.99994 after the 20 ms run.
//
// Time step: dt = 2e-6 s, 0.33 tau of the stiffest bond mode (sim::bond_time_step: the
// stretching of a bond at the light middle sphere, tau = 2/omega = 6.05e-6 s), above the
// 0.1 tau at which `kiesel run` warns; the leap-frog is stable up to dt = 4e-6 s here and the
// static deflection does not depend on dt. Drag medium_viscosity 0.25 Pa s is about critical for the
// slowest mode: within 1e-3 of the static deflection after 14 ms; 20 ms are run.
TEST(Bonds, CantileverTipDeflection) {
    constexpr int kN = 41, kMid = 20, kBonds = kN - 1, kHalf = 20;
    constexpr real kR = 1e-3, kRb = 1e-3, kL0 = 2e-3, kE = 1e8, kNu = 0.3, kRho = 1000;
    constexpr real kF = 1e-3, kG = 1000;
    const real volume = 4.0 / 3.0 * M_PI * kR * kR * kR;
    const real d_rho = kF / (volume * kG);

    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -kG};
    s.materials.push_back(material("beam", kE, kNu, kRho));
    s.materials.push_back(material("tip", kE, kNu, kRho + d_rho));
    s.materials.push_back(material("middle", kE, kNu, kRho - 2 * d_rho));
    s.materials.push_back(bond_material(kE, kNu, 1e12, 1e12));
    for (int k = 0; k < kN; ++k) {
        const int mat = (k == 0 || k == kN - 1) ? 1 : k == kMid ? 2 : 0;
        s.particles.push_back(sphere(kR, {(k - kMid) * kL0, 0, 0}, {}, mat));
    }
    for (int k = 0; k < kBonds; ++k) s.bonds.push_back(bond(k, k + 1, 2 * kRb, kL0, 3));
    s.solid_bond = {bond_model("elastic", 0)};
    s.external_fields = {{"viscous_drag",
                          {{"medium_density", kRho},
                           {"medium_viscosity", 0.25},
                           {"stokes_only", 1},
                           {"rotational_drag", 1},
                           {"include_buoyancy", 1}}}};

    sim::Simulator sim(s, options(1));
    for (int k = 0; k < 10000; ++k) sim.step();
    const Frame f = sim.frame();

    const real e_i = kE * M_PI * std::pow(kRb, 4) / 4;                                // N m^2
    const real g_a = kE / (2 * (1 + kNu)) * M_PI * kRb * kRb;                         // N
    const real sum = kHalf * kHalf * kHalf / 3.0 - kHalf / 12.0;                      // sum (j + 1/2)^2 = 2665
    const real expected = kF * kL0 * kL0 * kL0 / e_i * sum + kHalf * kF * kL0 / g_a;  // 2.717857e-4 m
    const real w_left = f.position[kMid].z - f.position[0].z;
    const real w_right = f.position[kMid].z - f.position[kN - 1].z;
    const real w = 0.5 * (w_left + w_right);
    std::printf("cantilever: tip deflection %.6e m, discrete closed form %.6e m (ratio %.6f), Euler-Bernoulli %.6e m\n",
                w, expected, w / expected, kF * std::pow(kHalf * kL0, 3) / (3 * e_i));
    EXPECT_NEAR(w, 2.7179e-4, 1e-4 * 2.7179e-4) << "the closed form itself (REFERENCE_CASES.md)";
    EXPECT_NEAR(w / expected, 1.0, 0.01);
    // The symmetry the clamp relies on: both halves alike, the middle sphere not turned
    // (its angle is below 1e-6 of the tip's F L^2/(2 E I) = 0.0102 rad: its spin is ~0).
    EXPECT_NEAR(w_left, w_right, 1e-6 * w);
    EXPECT_LT(norm(f.angular_velocity[kMid]), 1e-6);
    // At rest: every speed below 1e-5 m/s (the outside simulation: 9e-8 m/s after 20 ms).
    for (int k = 0; k < kN; ++k) EXPECT_LT(norm(f.velocity[k]), 1e-5) << "sphere " << k;
    // The load went through the clamp: the bond at the middle carries the tip's F.
    ASSERT_EQ(f.bond_force.size(), std::size_t(kBonds));
    EXPECT_NEAR(norm(f.bond_force[kMid]), kF, 0.01 * kF);
    EXPECT_EQ(f.broken_bond_count(), 0u);
}

// ---- 2. A bond pulled apart at constant speed --------------------------------------------------
//
// Two spheres R = 1 mm of huge density (their velocities stay +-u/2 along x), centre
// distance D = 2.2 mm, an elastic bond d = 1 mm, E = 1e8 Pa, nu = 0.3,
// sigma_max = 1e6 Pa (strain at break eps_b = sigma_max / E = 0.01), combined breakage.
// A bond step sees the positions the previous frame shows (leap-frog: forces at x(t),
// then v and x), so step s (1-based) sees L_s = D + (s - 1) u dt and
//   F_s = E A (L_s - L0)/L0 along the axis, pulling the spheres together;
// the bond breaks in the first step s* with E eps_s >= sigma_max (sigma_b = tau = 0: pure
// tension; no bending or shear appears with every velocity along the axis).
struct Pull {
    real initial_strain;  // -, eps_1 = D / L0 - 1
    real step_strain;     // -, u dt / L0
};

constexpr real kPullR = 1e-3, kPullD = 2.2e-3, kPullDiameter = 1e-3, kPullE = 1e8, kPullSigma = 1e6;
constexpr real kPullDt = 1e-6;

Scene pull_scene(const Pull& p) {
    const real l0 = kPullD / (1 + p.initial_strain);
    const real u = p.step_strain * l0 / kPullDt;
    Scene s = base_scene(kPullDt, 1.0);
    s.materials.push_back(material("heavy", 1e8, 0.3, kHuge));
    s.materials.push_back(bond_material(kPullE, 0.3, kPullSigma, 1e12));
    s.particles.push_back(sphere(kPullR, {-kPullD / 2, 0, 0}, {-u / 2, 0, 0}));
    s.particles.push_back(sphere(kPullR, {kPullD / 2, 0, 0}, {u / 2, 0, 0}));
    s.bonds.push_back(bond(0, 1, kPullDiameter, l0, 1));
    s.solid_bond = {bond_model("elastic", 1)};
    return s;
}

// The step s* of break by hand: the first s with eps_1 + (s - 1) step_strain >= eps_b.
std::uint64_t break_step(const Pull& p) {
    const real eps_b = kPullSigma / kPullE;
    return 1 + static_cast<std::uint64_t>(std::ceil((eps_b - p.initial_strain) / p.step_strain));
}

// From strain 0 to eps_b in 1000.5 steps of strain 1e-5 / 1.0005: s* = 1 + 1001 = 1002.
// The force is checked against E A strain, the strain measured from the positions, at
// several strains up to break (1e-6 relative, the brief's; the law is exact to round-off).
TEST(Bonds, PulledBondForceIsEAStrainUntilItBreaksAtTheTensileStrength) {
    const Pull p{0.0, (kPullSigma / kPullE) / 1000.5};
    const Scene s = pull_scene(p);
    const real l0 = s.bonds[0].initial_length;
    const real area = M_PI * kPullDiameter * kPullDiameter / 4;
    const std::uint64_t s_break = break_step(p);
    ASSERT_EQ(s_break, 1002u);

    sim::Simulator sim(s, options(1));
    Frame prev = sim.frame();
    int checked = 0;
    for (std::uint64_t step = 1; step <= s_break + 10; ++step) {
        sim.step();
        const Frame f = sim.frame();
        ASSERT_EQ(f.bond_state.size(), 1u);
        const real length = norm(prev.position[1] - prev.position[0]);
        const real strain = (length - l0) / l0;
        if (step < s_break) {
            ASSERT_EQ(f.bond_state[0].broken, 0) << "broke early, in step " << step << " at strain " << strain;
            if (step == 2 || step % 200 == 0 || step == s_break - 1) {
                // On i = 0 (at -x): E A strain towards j, along +x.
                const real expected = kPullE * area * strain;
                EXPECT_NEAR(f.bond_force[0].x, expected, 1e-6 * expected) << "step " << step;
                EXPECT_NEAR(norm(f.bond_force[0]), expected, 1e-6 * expected) << "step " << step;
                EXPECT_NEAR(f.bond_strain[0], strain, 1e-9 * strain) << "step " << step;
                ++checked;
            }
        } else {
            ASSERT_EQ(f.bond_state[0].broken, 1) << "not broken in step " << step << " at strain " << strain;
            if (step == s_break) {
                EXPECT_GE(kPullE * strain, kPullSigma);
                EXPECT_LT(kPullE * (strain - p.step_strain), kPullSigma);
            }
            EXPECT_EQ(norm(f.bond_force[0]), 0.0) << "a broken bond acts no more";
        }
        prev = f;
    }
    EXPECT_EQ(checked, 7);
    // The prescribed motion held: the bond's impulse, at most sigma_max A t = 7.9e-4 N s on a
    // mass of 4.2e9 kg, changed the velocities by 1e-11 relative.
    const real u = p.step_strain * l0 / kPullDt;
    EXPECT_NEAR(prev.velocity[1].x, u / 2, 1e-10 * u);
}

// Starting 5e-4 eps_b below break (the bond's L0 = D / (1 + eps_1) is shorter than the
// centre distance) in steps of 5e-4 eps_b / 2500.5 = 2.0e-7 eps_b: s* = 1 + 2501 = 2502, and
// the strain of the breaking step is eps_b + 1.0e-7 eps_b, within 1e-6 relative of
// sigma_max / E (the brief's tolerance); the step before stays below it.
TEST(Bonds, PulledBondBreaksAtTheStrainOfTheTensileStrength) {
    const real eps_b = kPullSigma / kPullE;
    const Pull p{eps_b * (1 - 5e-4), eps_b * 5e-4 / 2500.5};
    const Scene s = pull_scene(p);
    const real l0 = s.bonds[0].initial_length;
    const std::uint64_t s_break = break_step(p);
    ASSERT_EQ(s_break, 2502u);

    sim::Simulator sim(s, options(1));
    Frame prev = sim.frame();
    real strain_at_break = 0;
    std::uint64_t broke_in = 0;
    for (std::uint64_t step = 1; step <= s_break + 5 && broke_in == 0; ++step) {
        sim.step();
        const Frame f = sim.frame();
        if (f.bond_state[0].broken) {
            broke_in = step;
            strain_at_break = (norm(prev.position[1] - prev.position[0]) - l0) / l0;
        }
        prev = f;
    }
    std::printf("pulled bond: broke in step %llu (by hand %llu) at strain %.10e, sigma_max/E = %.10e\n",
                static_cast<unsigned long long>(broke_in), static_cast<unsigned long long>(s_break), strain_at_break,
                eps_b);
    EXPECT_EQ(broke_in, s_break);
    EXPECT_NEAR(strain_at_break / eps_b, 1.0, 1e-6);
    EXPECT_GE(strain_at_break, eps_b);
}

// ---- 3. A bond twisted to its shear strength -----------------------------------------------
//
// Two spheres of huge inertia at the bond's length L0 = D = 2.2 mm on the x axis, spinning
// at +w and -w about it; an elastic bond d = 1 mm, E = 1e8 Pa, nu = 0.3 (G = E/2.6),
// tau_max = 1e6 Pa, sigma_max large. The bond axis n = (x_0 - x_1)/L = -x, the torsion rate
// ((w_0 - w_1).n) n = 2w x, so each step adds (G J / L0) 2 w dt to |M_o| (no spin of the
// bond: w_0 + w_1 = 0; no shear: v_rel = 0), and after s steps
//   |M_o| = s G J 2 w dt / L0,   tau_o = |M_o| d / (4 I) = |M_o| d / (2 J) = s G d w dt / L0.
// The bond breaks in the first step with tau_o >= tau_max (tau_t = 0, sigma = 0, so both
// criteria agree): with w = tau_max L0 / (1200.5 G d dt) = 47.65 rad/s, s* = 1201.
TEST(Bonds, TwistedBondBreaksAtTheShearStrength) {
    constexpr real kR = 1e-3, kD = 2.2e-3, kDiameter = 1e-3, kE = 1e8, kNu = 0.3, kTau = 1e6, kDt = 1e-6;
    constexpr std::uint64_t kBreak = 1201;
    const real g = kE / (2 * (1 + kNu));
    const real j = M_PI * std::pow(kDiameter, 4) / 32;
    const real w = kTau * kD / ((kBreak - 0.5) * g * kDiameter * kDt);
    const real dm = g * j * 2 * w * kDt / kD;  // N m per step
    for (int breakage : {1, 2}) {
        SCOPED_TRACE(breakage == 1 ? "combined breakage" : "separate breakage");
        Scene s = base_scene(kDt, 1.0);
        s.materials.push_back(material("heavy", 1e8, 0.3, kHuge));
        s.materials.push_back(bond_material(kE, kNu, 1e12, kTau));
        s.particles.push_back(sphere(kR, {-kD / 2, 0, 0}, {}));
        s.particles.push_back(sphere(kR, {kD / 2, 0, 0}, {}));
        s.particles[0].angular_velocity = {w, 0, 0};
        s.particles[1].angular_velocity = {-w, 0, 0};
        s.bonds.push_back(bond(0, 1, kDiameter, kD, 1));
        s.solid_bond = {bond_model("elastic", breakage)};

        sim::Simulator sim(s, options(1));
        std::uint64_t broke_in = 0;
        for (std::uint64_t step = 1; step <= kBreak + 5; ++step) {
            sim.step();
            const Frame f = sim.frame();
            const BondState& b = f.bond_state[0];
            if (b.broken) {
                if (broke_in == 0) broke_in = step;
                continue;
            }
            if (step == 1 || step == 600 || step == kBreak - 1) {
                // On i = 0: -s dm along x, against its spin.
                EXPECT_NEAR(b.torsion_moment.x, -real(step) * dm, 1e-9 * step * dm) << "step " << step;
                EXPECT_EQ(norm(b.bending_moment), 0.0);
                EXPECT_EQ(norm(b.tangential_displacement), 0.0);
                const real tau = norm(b.torsion_moment) * kDiameter / (2 * j);
                EXPECT_LT(tau, kTau);
            }
        }
        EXPECT_EQ(broke_in, kBreak);
        // The prescribed spin held: the moment, at most 2e-4 N m for 1.2 ms on I = 1.7e3 kg m^2.
        EXPECT_NEAR(sim.frame().angular_velocity[0].x, w, 1e-10 * w);
    }
}

// ---- 4. Kelvin damping -----------------------------------------------------------------------
//
// Two free spheres R = 1 mm, rho = 1000 kg/m^3 (m = 4.18879e-6 kg, m* = m/2), a kelvin bond
// d = 2 mm, L0 = 2.2 mm, E = 1e8 Pa, released at rest stretched by 1e-3. Along the axis
// (models/sb/kelvin.hpp) k = E A / L0, c = eta A / L0, m* x'' = -k x - c x', so with
// eta = 2 zeta sqrt(E L0 m* / A) (zeta = 0.05, eta = 38.3 Pa s) the stretch decays as
// exp(-zeta w_n t) cos(w_d t), w_n = sqrt(k / m*) = 2.612e5 rad/s, w_d = w_n sqrt(1 - zeta^2),
// and successive maxima one period T = 2 pi / w_d = 2.409e-5 s apart have the logarithmic
// decrement
//   delta = zeta w_n T = 2 pi zeta / sqrt(1 - zeta^2) = 0.3145527.
// dt = 5e-8 s = T / 482: the leap-frog's half-step velocity in the dashpot shifts delta by
// about 6e-4 (an outside simulation of the same law: 1.6e-4 at T/1000, 1.4e-3 at T/100).
// Maxima by a parabola through the three samples around each. Tolerance 1 %.
TEST(Bonds, KelvinBondOscillationDecaysAtTheClosedFormRate) {
    constexpr real kR = 1e-3, kRho = 1000, kD = 2e-3, kL0 = 2.2e-3, kE = 1e8, kZeta = 0.05, kStretch = 1e-3;
    constexpr real kDt = 5e-8;
    const real m_star = sphere_mass(kRho, kR) / 2;
    const real area = M_PI * kD * kD / 4;
    const real eta = 2 * kZeta * std::sqrt(kE * kL0 * m_star / area);
    const real w_n = std::sqrt(kE * area / kL0 / m_star);
    const real period = 2 * M_PI / (w_n * std::sqrt(1 - kZeta * kZeta));
    const real delta = 2 * M_PI * kZeta / std::sqrt(1 - kZeta * kZeta);

    Scene s = base_scene(kDt, 1.0);
    s.materials.push_back(material("grain", 1e8, 0.3, kRho));
    s.materials.push_back(bond_material(kE, 0.3, 1e12, 1e12, eta));
    const real dist = kL0 * (1 + kStretch);
    s.particles.push_back(sphere(kR, {-dist / 2, 0, 0}, {}));
    s.particles.push_back(sphere(kR, {dist / 2, 0, 0}, {}));
    s.bonds.push_back(bond(0, 1, kD, kL0, 1));
    s.solid_bond = {bond_model("kelvin", 0)};

    sim::Simulator sim(s, options(1));
    std::vector<real> stretch;  // m, L - L0 after each step
    const auto steps = static_cast<std::uint64_t>(4.6 * period / kDt);
    for (std::uint64_t k = 0; k < steps; ++k) {
        sim.step();
        const Frame f = sim.frame();
        stretch.push_back(norm(f.position[1] - f.position[0]) - kL0);
    }
    std::vector<real> peaks;
    for (std::size_t i = 1; i + 1 < stretch.size(); ++i) {
        const real a = stretch[i - 1], b = stretch[i], c = stretch[i + 1];
        if (b > a && b >= c && b > 0) {
            const real offset = 0.5 * (a - c) / (a - 2 * b + c);
            peaks.push_back(b - 0.25 * (a - c) * offset);
        }
    }
    ASSERT_GE(peaks.size(), 4u) << "four maxima after the release";
    for (std::size_t i = 0; i + 1 < peaks.size(); ++i) {
        const real measured = std::log(peaks[i] / peaks[i + 1]);
        std::printf("kelvin: log decrement %zu: %.7f, closed form %.7f (%.2e)\n", i, measured, delta,
                    measured / delta - 1);
        EXPECT_NEAR(measured / delta, 1.0, 0.01) << "peaks " << i << ", " << i + 1;
    }
    // The first maximum comes one damped period after the release, its size exp(-delta).
    EXPECT_NEAR(peaks[0] / (kStretch * kL0), std::exp(-delta), 0.01 * std::exp(-delta));
}

// ---- 5. Engines, threads and skins agree; bonded pairs and contacts ---------------------
//
// An 8 x 8 x 8 block of R = 0.5 mm spheres at spacing 1.02 mm (jittered by 5 um), bonded to
// its axis neighbours by the scene's generator (gap 0.02 +- 0.017 mm within max_distance
// 0.05 mm; face diagonals have a gap of 0.44 mm): 3 * 7 * 64 = 1344 bonds of d = 0.5 mm.
// It hits a floor at 5 m/s, sliding at 0.5 m/s (its velocities jittered by 5 mm/s), so that
// contacts open and close and bonds break: 25 by step 1000, 148 by step 2000.
// 512 spheres: two threads are really used (sim::effective_threads: 1 + n / 512).
const char* kBlockScene = R"(
simulation: {time_step: 5.0e-8, end_time: 1.0, save_interval: 1.0, seed: 3}
gravity: [0, 0, -9.81]
materials:
  - {name: grain, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  - {name: cement, density: 2000, youngs_modulus: 1.0e8, poisson_ratio: 0.25,
     properties: {tensile_strength: 5.0e5, shear_strength: 2.5e5}}
interactions:
  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.02}
models:
  solid_bond: elastic
contact_detection: {skin: 0.2}
particles:
  - lattice: {material: grain, radius: 0.5e-3, origin: [0, 0, 0.52e-3], spacing: 1.02e-3,
              count: [8, 8, 8], jitter: 5.0e-6, velocity: [0.5, 0, -5.0], velocity_jitter: 0.005}
bonds:
  - generate: {material: cement, min_distance: 0, max_distance: 0.05e-3, diameter_fraction: 0.5}
walls:
  - {material: grain, plane: {center: [4.0e-3, 4.0e-3, 0], normal: [0, 0, 1], size: 0.05}}
)";

Scene block_scene(bool auto_skin, real skin_factor) {
    Scene s = io::parse_scene(kBlockScene, "bonded_block.yaml", "");
    s.detection.auto_skin = auto_skin;
    s.detection.skin_factor = skin_factor;
    return s;
}

constexpr std::uint64_t kBlockSteps = 2000;  // 100 us: the block lands after 4 us

Frame block_run(sim::Backend backend, int threads, bool auto_skin, real skin_factor) {
    sim::Simulator sim(block_scene(auto_skin, skin_factor), {threads, backend});
    EXPECT_EQ(sim.threads(), threads);
    for (std::uint64_t k = 0; k < kBlockSteps; ++k) sim.step();
    return sim.frame();
}

// The reference is the CPU engine on one thread; the backend under test runs it on one and
// two threads and with other skins (on the CPU backend the device engine on the host is
// checked as well, as in test_backends.cpp). CUDA promises the same physics, not the same
// bits (docs/scene.md): skipped there.
TEST(Bonds, EnginesThreadsAndSkinsGiveTheSameBits) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA gives the same physics, not the same bits";
    const Scene s = block_scene(false, 0.2);
    ASSERT_EQ(s.particles.size(), 512u);
    ASSERT_EQ(s.bonds.size(), 1344u);
    const Frame ref = block_run(sim::Backend::Cpu, 1, false, 0.2);
    const std::size_t broken = ref.broken_bond_count();
    std::printf("bonded block: %zu of %zu bonds broken, %llu pair and %llu wall contacts\n", broken,
                ref.bond_state.size(), static_cast<unsigned long long>(ref.contacts_pp),
                static_cast<unsigned long long>(ref.contacts_pw));
    EXPECT_GT(broken, 0u) << "the impact must break bonds to test their state";
    EXPECT_LT(broken, ref.bond_state.size() / 2) << "and leave most intact";
    EXPECT_GT(ref.contacts_pp, 0u) << "pairs whose bond broke touch";
    EXPECT_GT(ref.contacts_pw, 0u);
    const sim::Backend b = test_backend();
    if (b == sim::Backend::Cpu) {
        SCOPED_TRACE("device-host, 1 thread");
        expect_same_frame(ref, block_run(sim::Backend::DeviceHost, 1, false, 0.2));
    } else {
        SCOPED_TRACE("1 thread");
        expect_same_frame(ref, block_run(b, 1, false, 0.2));
    }
    {
        SCOPED_TRACE("2 threads");
        expect_same_frame(ref, block_run(b, 2, false, 0.2));
    }
    {
        SCOPED_TRACE("small skin");
        expect_same_frame(ref, block_run(b, 1, false, 0.03));
    }
    {
        SCOPED_TRACE("large skin");
        expect_same_frame(ref, block_run(b, 1, false, 1.0));
    }
    {
        SCOPED_TRACE("auto skin");
        expect_same_frame(ref, block_run(b, 1, true, 0.2));
    }
}

// Three spheres R = 1 mm on the x axis, each pressed 1 % of R into the next
// (centre distance 2R - delta), at rest, no gravity; 0-1 bonded at its centre distance (an
// unstrained bond: no force), 1-2 not. In the first step the Hertz force
//   F = (4/3) E* sqrt(R*) delta^(3/2),  E* = E / (2 (1 - nu^2)),  R* = R/2
// (the normal velocity is zero, so no damping) acts on 2, from 1; on 0 it acts only with
// interactions.bonded_contact, else 0 feels nothing at all.
TEST(Bonds, BondedPairsTakeNoContactForceUnlessBondedContact) {
    constexpr real kR = 1e-3, kE = 5e7, kNu = 0.3, kDelta = 0.01 * kR;
    const real e_star = kE / (2 * (1 - kNu * kNu));
    const real hertz = 4.0 / 3.0 * e_star * std::sqrt(kR / 2) * std::pow(kDelta, 1.5);
    for (bool bonded_contact : {false, true}) {
        SCOPED_TRACE(bonded_contact ? "bonded_contact: true" : "bonded_contact: false");
        Scene s = base_scene(1e-7, 1.0);
        s.materials.push_back(material("grain", kE, kNu, 2500));
        s.materials.push_back(bond_material(1e8, 0.3, 1e12, 1e12));
        s.interactions.fallback = {0.5, 0.5, 0.0};
        const real gap = 2 * kR - kDelta;
        for (int k = 0; k < 3; ++k) s.particles.push_back(sphere(kR, {k * gap, 0, 0}, {}));
        s.bonds.push_back(bond(0, 1, kR, gap, 1));
        s.bonded_contact = bonded_contact;
        sim::Simulator sim(s, options(1));
        sim.step();
        const Frame f = sim.frame();
        EXPECT_EQ(norm(f.bond_force[0]), 0.0) << "the bond is unstrained";
        EXPECT_NEAR(f.force[2].x, hertz, 1e-9 * hertz) << "an unbonded pair always touches";
        if (bonded_contact)
            EXPECT_NEAR(f.force[0].x, -hertz, 1e-9 * hertz);
        else
            EXPECT_EQ(norm(f.force[0]), 0.0);
    }
}

}  // namespace
