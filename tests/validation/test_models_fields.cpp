// External fields through the Simulator, on every backend, against closed
// forms: terminal velocities of spheres falling through a liquid or gas
// (Stokes, Schiller-Naumann, Newton), rotational Stokes decay, the radial
// Stokes drift in a rotating liquid (lab and rotating frame), convective,
// radiative and ramped heating or cooling of a particle, and Brownian
// motion (equipartition, diffusion coefficient, bitwise reproducibility
// over threads, engines and restarts).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <map>
#include <string>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kBoltzmann = 1.380649e-23;
constexpr real kSigma = 5.670374419e-8;

// One particle of radius r, density rho, with the given fields.
Scene single(real dt, real r, real rho, const Vec3& x, const Vec3& v, std::vector<ModelSpec> fields) {
    Scene s = base_scene(dt, 1e3);
    s.materials.push_back(material("p", 1e8, 0.3, rho));
    s.particles.push_back(sphere(r, x, v));
    s.external_fields = std::move(fields);
    return s;
}

void run_steps(sim::Simulator& sim, std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) sim.step();
}

// ---- viscous_drag ------------------------------------------------------------

// Glass (2500 kg/m^3), R = 50 um, in oil (900 kg/m^3, 0.1 Pa s) with
// buoyancy: v_t = (m - rho_f V) g / (6 pi mu R) = 2 R^2 (rho_p - rho_f) g / (9 mu)
// = 8.720e-5 m/s, Re = 7.8e-5 (Schiller-Naumann adds 0.02 %). m/(6 pi mu R) =
// 1.39e-5 s; dt = 1e-6 s, 300 steps = 21 relaxation times.
TEST(ModelsViscousDrag, StokesTerminalVelocityWithAndWithoutBuoyancy) {
    const real r = 50e-6, rho_p = 2500, rho_f = 900, mu = 0.1, g = 9.81;
    {
        Scene s =
            single(1e-6, r, rho_p, {}, {},
                   {{"viscous_drag", {{"medium_density", rho_f}, {"medium_viscosity", mu}, {"include_buoyancy", 1}}}});
        s.gravity = {0, 0, -g};
        sim::Simulator sim(s, options(1));
        run_steps(sim, 300);
        const real v_t = 2 * r * r * (rho_p - rho_f) * g / (9 * mu);
        const real v = -sim.frame().velocity[0].z;
        EXPECT_NEAR(v / v_t, 1.0, 5e-3) << "v = " << v << ", v_t = " << v_t;
        EXPECT_NEAR(v / v_t, 1.0, 5e-4) << "beyond the Schiller-Naumann correction of 2.3e-4";
    }
    {
        // Stokes only, no buoyancy: v_t = m g/(6 pi mu R) = 2 R^2 rho_p g/(9 mu) = 1.3625e-4 m/s.
        // The explicit update's fixed point is the exact terminal velocity.
        Scene s = single(
            1e-6, r, rho_p, {}, {},
            {{"viscous_drag",
              {{"medium_density", rho_f}, {"medium_viscosity", mu}, {"stokes_only", 1}, {"include_buoyancy", 0}}}});
        s.gravity = {0, 0, -g};
        sim::Simulator sim(s, options(1));
        run_steps(sim, 300);
        const real m = sphere_mass(rho_p, r);
        const real v_t = m * g / (6 * M_PI * mu * r);
        EXPECT_NEAR(-sim.frame().velocity[0].z / v_t, 1.0, 1e-6);
    }
}

// The drag law of the test, written independently of sphere_drag.hpp.
real drag_coefficient(real re) {
    const real cd_sn = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
    return cd_sn > 0.44 ? cd_sn : 0.44;
}

// Terminal velocity from the implicit equation W = 1/2 rho_f C_d(Re) pi R^2 v^2 (bisection).
real terminal_velocity(real weight, real r, real rho_f, real mu) {
    real lo = 0, hi = 100;
    for (int k = 0; k < 200; ++k) {
        const real v = 0.5 * (lo + hi);
        const real re = 2 * r * rho_f * v / mu;
        (0.5 * rho_f * drag_coefficient(re) * M_PI * r * r * v * v < weight ? lo : hi) = v;
    }
    return 0.5 * (lo + hi);
}

TEST(ModelsViscousDrag, TerminalVelocityAtHigherReynolds) {
    struct Case {
        const char* what;
        real r, rho_p, rho_f, mu, dt;
        std::uint64_t steps;
        real expected_re_min, expected_re_max;
    } const cases[] = {
        // Glass in water: Re = 146 (Schiller-Naumann), m/k = 0.025 s; 0.3 s.
        {"R = 0.5 mm glass in water", 0.5e-3, 2500, 1000, 1e-3, 1e-4, 3000, 100, 200},
        // Glass in water: Re = 6700 (Newton's C_d = 0.44); v_t/g' = 0.11 s; 1.5 s.
        {"R = 5 mm glass in water", 5e-3, 2500, 1000, 1e-3, 1e-3, 1500, 3000, 10000},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        Scene s = single(
            c.dt, c.r, c.rho_p, {}, {},
            {{"viscous_drag", {{"medium_density", c.rho_f}, {"medium_viscosity", c.mu}, {"include_buoyancy", 1}}}});
        s.gravity = {0, 0, -9.81};
        sim::Simulator sim(s, options(1));
        run_steps(sim, c.steps);
        const real volume = 4.0 / 3.0 * M_PI * c.r * c.r * c.r;
        const real v_t = terminal_velocity((c.rho_p - c.rho_f) * volume * 9.81, c.r, c.rho_f, c.mu);
        const real re = 2 * c.r * c.rho_f * v_t / c.mu;
        EXPECT_GT(re, c.expected_re_min);
        EXPECT_LT(re, c.expected_re_max);
        const real v = -sim.frame().velocity[0].z;
        EXPECT_NEAR(v / v_t, 1.0, 1e-3) << "v = " << v << ", v_t = " << v_t << ", Re = " << re;
    }
}

// Rotational Stokes drag: w(t) = w0 exp(-t/tau_r), tau_r = I/(8 pi mu R^3) =
// m/(20 pi mu R) = 4.17e-6 s for the glass bead in oil; dt = 1e-8 s
// (dt/tau_r = 2.4e-3), 417 steps = one tau_r; the explicit decay
// (1 - dt/tau_r)^n differs from the exponential by n (dt/tau_r)^2/2 = 1.2e-3.
TEST(ModelsViscousDrag, RotationalDragDecaysTheSpin) {
    const real r = 50e-6, rho_p = 2500, mu = 0.1;
    Scene s = single(1e-8, r, rho_p, {}, {}, {{"viscous_drag", {{"medium_viscosity", mu}}}});
    s.particles[0].angular_velocity = {0, 0, 100};
    sim::Simulator sim(s, options(1));
    const real tau = sphere_mass(rho_p, r) / (20 * M_PI * mu * r);
    const auto n = static_cast<std::uint64_t>(std::llround(tau / 1e-8));
    run_steps(sim, n);
    // The half-step angular velocity: w at time (n - 1/2) dt.
    const real expected = 100 * std::exp(-(n - 0.5) * 1e-8 / tau);
    EXPECT_NEAR(sim.frame().angular_velocity[0].z / expected, 1.0, 2e-3);
}

// Beyond the explicit limit (dt = 3.6 m/(6 pi mu R), where v += dt F/m with
// the plain drag would multiply v by -2.6 per step and blow up) the drag is
// capped at m/dt: the run stays bounded, and the particle falls at g dt
// (3.6 times its terminal velocity, as docs/models.md says), its spin
// stopped in one step.
TEST(ModelsViscousDrag, UnresolvedRelaxationStaysBounded) {
    const real r = 50e-6, rho_p = 2500, mu = 0.1, dt = 5e-5;
    Scene s = single(dt, r, rho_p, {}, {},
                     {{"viscous_drag", {{"medium_viscosity", mu}, {"stokes_only", 1}, {"include_buoyancy", 0}}}});
    s.gravity = {0, 0, -9.81};
    s.particles[0].angular_velocity = {0, 0, 100};
    const real m = sphere_mass(rho_p, r);
    ASSERT_GT(6 * M_PI * mu * r * dt / m, 2.0) << "the case must lie beyond the plain explicit limit";
    sim::Simulator sim(s, options(1));
    run_steps(sim, 200);
    const Frame f = sim.frame();
    EXPECT_NEAR(f.velocity[0].z / (-9.81 * dt), 1.0, 1e-12);
    EXPECT_EQ(f.angular_velocity[0].z, 0.0);
}

// ---- centrifugal_casting ----------------------------------------------------------

// A glass bead (R = 50 um, 2500 kg/m^3) in water (1000 kg/m^3, 1e-3 Pa s)
// rotating at 10 rad/s about the z axis, starting at r = 5 cm with the
// liquid. Stokes drift v_r = (rho_p - rho_f) V omega^2 r / (6 pi mu R) =
// k r, k = 0.0833 1/s; relaxation m/(6 pi mu R) = 1.39e-3 s. Measured over
// t = 0.02 .. 0.12 s (r grows 0.8 %), dt = 1e-5 s.
struct DriftResult {
    real k_measured, v_r, r_mid;
};

DriftResult centrifugal_drift(bool rotating_frame) {
    const real r = 50e-6, rho_p = 2500, rho_f = 1000, mu = 1e-3, omega = 10, r0 = 0.05;
    const Vec3 v0 = rotating_frame ? Vec3{} : Vec3{0, omega * r0, 0};
    Scene s = single(1e-5, r, rho_p, {r0, 0, 0}, v0,
                     {{"centrifugal_casting",
                       {{"axis_x", 0},
                        {"axis_y", 0},
                        {"axis_z", 1},
                        {"angular_velocity", omega},
                        {"liquid_density", rho_f},
                        {"liquid_viscosity", mu},
                        {"stokes_only", 1},
                        {"rotating_frame", rotating_frame ? 1.0 : 0.0}}}});
    if (!rotating_frame) s.particles[0].angular_velocity = {0, 0, omega};
    sim::Simulator sim(s, options(1));
    const auto radius = [&] {
        const Vec3 x = sim.frame().position[0];
        return std::hypot(x.x, x.y);
    };
    run_steps(sim, 2000);
    const real r1 = radius();
    run_steps(sim, 10000);
    const real r2 = radius();
    return {std::log(r2 / r1) / 0.1, (r2 - r1) / 0.1, 0.5 * (r1 + r2)};
}

// The exact growth rate of the linear equations of motion in the rotating
// frame, m z'' = c z - (gamma + 2 i m omega) z' (z = x + i y): the root of
// m s^2 + (gamma + 2 i m omega) s - c = 0 with positive real part.
real exact_growth_rate(real m, real gamma, real c, real omega) {
    const std::complex<real> b(gamma, 2 * m * omega);
    const std::complex<real> s = (-b + std::sqrt(b * b + 4 * m * c)) / (2 * m);
    return s.real();
}

TEST(ModelsCentrifugalCasting, RadialStokesDriftInBothFrames) {
    const real r = 50e-6, rho_p = 2500, rho_f = 1000, mu = 1e-3, omega = 10;
    const real volume = 4.0 / 3.0 * M_PI * r * r * r, m = rho_p * volume, gamma = 6 * M_PI * mu * r;
    const real k = (rho_p - rho_f) * volume * omega * omega / gamma;  // 0.0833 1/s
    const real k_exact = exact_growth_rate(m, gamma, (m - rho_f * volume) * omega * omega, omega);
    EXPECT_NEAR(k_exact / k, 1.0, 1e-3) << "the Stokes drift is the overdamped limit";
    for (const bool rotating : {false, true}) {
        SCOPED_TRACE(rotating ? "rotating frame" : "lab frame");
        const DriftResult d = centrifugal_drift(rotating);
        // The drift velocity at the mean radius against the closed form, within 1 %.
        EXPECT_NEAR(d.v_r / (k * d.r_mid), 1.0, 1e-2) << "v_r = " << d.v_r << " m/s at r = " << d.r_mid;
        EXPECT_NEAR(d.k_measured / k_exact, 1.0, 2e-3) << "k = " << d.k_measured << " 1/s, exact " << k_exact;
    }
}

// ---- heat_exchange -------------------------------------------------------------

// R = 0.1 mm, 2500 kg/m^3, c = 800 J/(kg K): m c = 8.378e-6 J/K, A = 1.2566e-7 m^2.
Scene thermal(real dt, real t0, std::map<std::string, real> parameters) {
    Scene s = single(dt, 1e-4, 2500, {}, {}, {{"heat_exchange", std::move(parameters)}});
    s.materials[0].properties["heat_capacity"] = 800;
    s.particles[0].temperature = t0;
    return s;
}

constexpr real kHeatMc = 2500 * 4.0 / 3.0 * M_PI * 1e-12 * 800;  // J/K
constexpr real kHeatArea = 4 * M_PI * 1e-8;                      // m^2

TEST(ModelsHeatExchange, ConvectiveCoolingIsExponential) {
    // h = 100: rate k = h A/(m c) = 1.5 1/s; dt = 1e-3 s (k dt = 1.5e-3).
    const real h = 100, te = 300, t0 = 400;
    sim::Simulator sim(
        thermal(
            1e-3, t0,
            {{"heat_transfer_coefficient", h}, {"emissivity", 0}, {"temperature_start", te}, {"temperature_end", te}}),
        options(1));
    const real k = h * kHeatArea / kHeatMc;
    EXPECT_NEAR(k, 1.5, 1e-12);
    for (const std::uint64_t n : {333u, 667u, 1333u}) {
        run_steps(sim, n - sim.step_count());
        const Frame f = sim.frame();
        ASSERT_EQ(f.temperature.size(), 1u);
        const real expected = (t0 - te) * std::exp(-k * f.time);
        EXPECT_NEAR((f.temperature[0] - te) / expected, 1.0, 5e-3) << "t = " << f.time;
    }
}

// dT/dt = -b (T^4 - T_e^4), b = eps sigma A/(m c), solved in closed form:
// F(T) = ln((T - T_e)/(T + T_e))/(4 T_e^3) - atan(T/T_e)/(2 T_e^3) has
// F' = 1/(T^4 - T_e^4), so F(T(t)) = F(T0) - b t; T(t) by bisection.
real radiative_temperature(real t0, real te, real b, real t) {
    const auto f = [te](real T) {
        return std::log((T - te) / (T + te)) / (4 * te * te * te) - std::atan(T / te) / (2 * te * te * te);
    };
    const real target = f(t0) - b * t;
    real lo = te * (1 + 1e-12), hi = t0;  // f increases with T
    for (int k = 0; k < 200; ++k) {
        const real mid = 0.5 * (lo + hi);
        (f(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(ModelsHeatExchange, RadiativeCoolingMatchesTheClosedForm) {
    // eps = 0.9, 1500 K into 300 K: b = 7.65e-10 1/(K^3 s); the initial rate
    // 4 b T^3 = 10.3 1/s, dt = 1e-4 s.
    const real eps = 0.9, te = 300, t0 = 1500;
    sim::Simulator sim(thermal(1e-4, t0,
                               {{"heat_transfer_coefficient", 0},
                                {"emissivity", eps},
                                {"temperature_start", te},
                                {"temperature_end", te}}),
                       options(1));
    const real b = eps * kSigma * kHeatArea / kHeatMc;
    for (const std::uint64_t n : {500u, 2000u, 5000u}) {
        run_steps(sim, n - sim.step_count());
        const Frame f = sim.frame();
        const real expected = radiative_temperature(t0, te, b, f.time);
        EXPECT_NEAR((f.temperature[0] - te) / (expected - te), 1.0, 5e-3)
            << "t = " << f.time << ": T = " << f.temperature[0] << ", closed form " << expected;
    }
    EXPECT_LT(sim.frame().temperature[0], 900) << "the particle must have cooled substantially";
}

TEST(ModelsHeatExchange, LinearRampOfTheEnvironment) {
    // Convection (k = 1.5 1/s) in an environment ramping 300 -> 600 K over
    // t = 0.2 .. 1.2 s (beta = 300 K/s), from T = 300 K:
    //   t < 0.2:        T = 300
    //   0.2 <= t <= 1.2: T = T_env(t) - beta/k (1 - exp(-k (t - 0.2)))
    //   t > 1.2:        T = 600 + (T(1.2) - 600) exp(-k (t - 1.2))
    const real h = 100, k = h * kHeatArea / kHeatMc, beta = 300;
    sim::Simulator sim(thermal(1e-3, 300,
                               {{"heat_transfer_coefficient", h},
                                {"emissivity", 0},
                                {"temperature_start", 300},
                                {"temperature_end", 600},
                                {"time_start", 0.2},
                                {"time_end", 1.2}}),
                       options(1));
    const auto analytic = [&](real t) {
        if (t < 0.2) return 300.0;
        const real tr = std::min(t, 1.2) - 0.2;
        const real during = 300 + beta * tr - beta / k * (1 - std::exp(-k * tr));
        return t <= 1.2 ? during : 600 + (during - 600) * std::exp(-k * (t - 1.2));
    };
    for (const std::uint64_t n : {100u, 700u, 1200u, 2500u}) {
        run_steps(sim, n - sim.step_count());
        const Frame f = sim.frame();
        const real expected = analytic(f.time);
        if (f.time < 0.2) {
            EXPECT_EQ(f.temperature[0], 300.0);
        } else {
            EXPECT_NEAR((f.temperature[0] - 300) / (expected - 300), 1.0, 5e-3)
                << "t = " << f.time << ": T = " << f.temperature[0] << ", analytic " << expected;
        }
    }
}

// ---- langevin -----------------------------------------------------------------

// n^3 beads of R = 1 um, 1000 kg/m^3, 20 um apart (never in contact), in
// water at 300 K: m/gamma = 2.22e-7 s, D = k_B T/gamma = 2.197e-13 m^2/s.
constexpr real kBrownR = 1e-6, kBrownRho = 1000, kBrownMu = 1e-3, kBrownT = 300;

Scene brownian(int nx, int ny, int nz, real a, bool rotational, std::uint64_t seed = 2024) {
    const real m = sphere_mass(kBrownRho, kBrownR), gamma = 6 * M_PI * kBrownMu * kBrownR;
    Scene s = base_scene(a * m / gamma, 1e3);
    s.materials.push_back(material("bead", 1e7, 0.3, kBrownRho));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) s.particles.push_back(sphere(kBrownR, {20e-6 * i, 20e-6 * j, 20e-6 * k}, {}));
    s.external_fields = {
        {"langevin",
         {{"liquid_viscosity", kBrownMu}, {"temperature", kBrownT}, {"rotational", rotational ? 1.0 : 0.0}}}};
    s.seed = seed;
    return s;
}

// <1/2 m v^2> per component = 1/2 k_B T within 3 %, 1000 particles x 3
// components x 20 frames (statistical error ~0.6 %); at gamma dt/m = 0.5 and
// 3 (beyond the plain explicit form's stability limit of 2). With rotation
// at 0.5 (gamma_r dt/I = 1.67): <1/2 I w^2> per component = 1/2 k_B T too.
TEST(ModelsLangevin, Equipartition) {
    const real m = sphere_mass(kBrownRho, kBrownR), inertia = 0.4 * m * kBrownR * kBrownR;
    for (const real a : {0.5, 3.0}) {
        SCOPED_TRACE("gamma dt/m = " + std::to_string(a));
        const bool rotational = a < 1;
        sim::Simulator sim(brownian(10, 10, 10, a, rotational), options(2));
        const std::uint64_t every = a < 1 ? 4 : 1;  // frames 2 m/gamma apart (correlation 0.13), or 1 step (-0.2)
        run_steps(sim, 10 * every);
        double kin = 0, rot = 0;
        int samples = 0;
        for (int frame = 0; frame < 20; ++frame) {
            run_steps(sim, every);
            const Frame f = sim.frame();
            ASSERT_EQ(f.contacts_pp, 0u);
            for (std::size_t i = 0; i < f.velocity.size(); ++i) {
                kin += 0.5 * m * norm2(f.velocity[i]);
                rot += 0.5 * inertia * norm2(f.angular_velocity[i]);
                samples += 3;
            }
        }
        const real half_kt = 0.5 * kBoltzmann * kBrownT;
        EXPECT_NEAR(kin / samples / half_kt, 1.0, 0.03) << "<1/2 m v_c^2> / (1/2 k_B T)";
        if (rotational) {
            EXPECT_NEAR(rot / samples / half_kt, 1.0, 0.03) << "<1/2 I w_c^2> / (1/2 k_B T)";
        }
    }
}

// Mean-square displacement per component over 5 windows of 100 m/gamma
// each (after 20 m/gamma of thermalisation from rest), 1000 particles,
// gamma dt/m = 1: a least-squares slope over lags 20..100 m/gamma must be
// 2 D within 5 % (statistical error ~1 %);
// and MSD at 100 m/gamma must match the discrete process's expectation
// 2 D n dt - 2 dt^2 (k_B T/m) rho (1 - rho^n)/(1 - rho)^2, rho = (1 - a/2)/(1 + a/2).
TEST(ModelsLangevin, MeanSquareDisplacementGivesStokesEinsteinDiffusion) {
    const real a = 1, m = sphere_mass(kBrownRho, kBrownR), gamma = 6 * M_PI * kBrownMu * kBrownR;
    const real dt = a * m / gamma, d = kBoltzmann * kBrownT / gamma;
    sim::Simulator sim(brownian(10, 10, 10, a, false), options(2));
    run_steps(sim, 20);  // 20 m/gamma
    const int windows = 5, lags = 5;
    const std::uint64_t lag_steps = 20;  // 20 m/gamma
    double msd[lags] = {};
    std::size_t n_particles = 0;
    for (int w = 0; w < windows; ++w) {
        const std::vector<Vec3> origin = sim.frame().position;
        n_particles = origin.size();
        for (int l = 0; l < lags; ++l) {
            run_steps(sim, lag_steps);
            const std::vector<Vec3> x = sim.frame().position;
            for (std::size_t i = 0; i < x.size(); ++i) msd[l] += norm2(x[i] - origin[i]);
        }
    }
    const double norm_count = 3.0 * windows * static_cast<double>(n_particles);  // per component
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int l = 0; l < lags; ++l) {
        msd[l] /= norm_count;
        const double t = (l + 1) * lag_steps * dt;
        sx += t;
        sy += msd[l];
        sxx += t * t;
        sxy += t * msd[l];
    }
    const double slope = (lags * sxy - sx * sy) / (lags * sxx - sx * sx);
    EXPECT_NEAR(slope / (2 * d), 1.0, 0.05) << "D measured " << slope / 2 << ", Stokes-Einstein " << d;
    const double rho = (1 - a / 2) / (1 + a / 2);
    const double n = lags * lag_steps;
    const double ballistic =
        2 * dt * dt * (kBoltzmann * kBrownT / m) * rho * (1 - std::pow(rho, n)) / ((1 - rho) * (1 - rho));
    const double expected = 2 * d * n * dt - ballistic;
    EXPECT_NEAR(msd[lags - 1] / expected, 1.0, 0.05);
}

void expect_same_state(const Frame& a, const Frame& b) {
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.velocity, b.velocity));
    EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity));
    EXPECT_TRUE(same_bits(a.orientation, b.orientation));
}

// 1100 beads (2 threads take 512 or more each), 100 steps with rotation:
// the same bits for 1 and 2 threads, for the CPU engine and the device
// engine on the host, and for a run restarted at step 50.
TEST(ModelsLangevin, BitwiseReproducibleOverThreadsEnginesAndRestart) {
    const Scene s = brownian(11, 10, 10, 0.5, true);
    const auto run = [&](sim::Backend b, int threads) {
        sim::Simulator sim(s, {threads, b});
        EXPECT_EQ(sim.threads(), threads);
        run_steps(sim, 100);
        return sim.frame();
    };
    const sim::Backend here = test_backend();
    const Frame ref = run(here, 1);
    ASSERT_GT(norm(ref.velocity[0]), 0.0);
    ASSERT_NE(ref.velocity[0].x, ref.velocity[1].x) << "particles must draw different numbers";
    {
        SCOPED_TRACE("2 threads");
        expect_same_state(ref, run(here, 2));
    }
    if (here != sim::Backend::Cuda) {
        SCOPED_TRACE("the other host engine");
        expect_same_state(ref, run(here == sim::Backend::Cpu ? sim::Backend::DeviceHost : sim::Backend::Cpu, 2));
    }
    {
        SCOPED_TRACE("restart at step 50");
        sim::Simulator first(s, {2, here});
        run_steps(first, 50);
        const Frame saved = first.frame();
        sim::Simulator resumed(s, {1, here}, saved);
        run_steps(resumed, 50);
        expect_same_state(ref, resumed.frame());
    }
    {
        // Another seed: another motion.
        Scene other = s;
        other.seed = 2025;
        sim::Simulator sim(other, {1, here});
        run_steps(sim, 100);
        EXPECT_NE(sim.frame().velocity[0].x, ref.velocity[0].x);
    }
}

}  // namespace
