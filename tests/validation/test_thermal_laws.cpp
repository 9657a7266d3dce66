// Thermal properties that follow the particles' temperatures (docs/scene.md#temperature-laws):
// a heat capacity linear in T conserves the enthalpy the contact moves, a conductivity law sets
// the exchange rate at the current temperatures, a bond's law is read at the mean of its ends,
// cpu = device-host and resume are bitwise, and a temperature outside a law's range ends the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "bond_cases.hpp"
#include "kiesel/core/error.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

// cp = a + b T on [lo, hi] K.
Correlation linear_law(real a, real b, real lo = 0, real hi = 1e4) {
    Correlation c;
    c.pieces = 1;
    c.piece[0].law = CorrelationLaw::kLinear;
    c.piece[0].c[0] = a;
    c.piece[0].c[1] = b;
    c.piece[0].t_min = lo;
    c.piece[0].t_max = hi;
    return c;
}

// Specific enthalpy of cp = a + b T from 0 K: a T + b T^2 / 2 (J/kg).
real enthalpy(real a, real b, real t) { return a * t + 0.5 * b * t * t; }

constexpr real kR = 1e-3, kRho = 2500, kE = 1e7, kNu = 0.3, kG = 9.81;

// The stack of the constant-property test (test_models_liquid_sintering_heat.cpp): a sphere on a
// wall, a second on top, both at their Hertz equilibrium overlaps, 400 K below and 300 K above,
// exchanging heat through their contact only (heat_conduction, no wall heat model). Materials
// "a" (bottom) and "b" (top) get the properties and laws the tests set.
struct Stack {
    Scene scene;
    real mass = 0, d_pair = 0;
};

Stack stack_scene() {
    Stack st;
    Scene& s = st.scene;
    s = base_scene(2e-5, 1.0);
    s.gravity = {0, 0, -kG};
    s.materials = {material("a", kE, kNu, kRho), material("b", kE, kNu, kRho)};
    s.interactions.fallback = {0.3, 0.5, 0.0};
    s.particle_particle = {{"hertz_mindlin", {}}, {"heat_conduction", {}}};
    st.mass = sphere_mass(kRho, kR);
    const real e_star = kE / (2 * (1 - kNu * kNu));
    auto overlap_for = [&](real load, real r_eff) {
        return std::pow(3 * load / (4 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
    };
    const real d_wall = overlap_for(2 * st.mass * kG, kR);
    st.d_pair = overlap_for(st.mass * kG, kR / 2);
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    s.particles.push_back(sphere(kR, {2e-3, 1e-3, kR - d_wall}, {}, 0));
    s.particles.push_back(sphere(kR, {2e-3, 1e-3, 3 * kR - d_wall - st.d_pair}, {}, 1));
    s.particles[0].temperature = 400;
    s.particles[1].temperature = 300;
    return st;
}

// Material `m` of the scene with a heat-capacity law, its property set as the scene reader sets it
// (the law at initial_temperature).
void give_heat_capacity_law(Scene& s, int m, const Correlation& c) {
    Material& mat = s.materials[static_cast<std::size_t>(m)];
    s.material_laws[mat.name]["heat_capacity"] = c;
    mat.properties["heat_capacity"] = evaluate(c, s.initial_temperature);
}

void give_conductivity_law(Scene& s, int m, const Correlation& c) {
    Material& mat = s.materials[static_cast<std::size_t>(m)];
    s.material_laws[mat.name]["thermal_conductivity"] = c;
    mat.properties["thermal_conductivity"] = evaluate(c, s.initial_temperature);
}

// cp_a = 10 + 0.05 T, cp_b = 20 + 0.05 T (J/(kg K); 30 and 35 at 400 K, 25 and 35 at 300 K: the
// heat capacities change by a fifth over the exchange), k = 10 and 40 W/(m K).
Stack enthalpy_scene() {
    Stack st = stack_scene();
    Scene& s = st.scene;
    s.materials[0].properties["thermal_conductivity"] = 10;
    s.materials[1].properties["thermal_conductivity"] = 40;
    give_heat_capacity_law(s, 0, linear_law(10, 0.05, 200, 500));
    give_heat_capacity_law(s, 1, linear_law(20, 0.05, 200, 500));
    return st;
}

real total_enthalpy(const Stack& st, const Frame& f) {
    return st.mass * (enthalpy(10, 0.05, f.temperature[0]) + enthalpy(20, 0.05, f.temperature[1]));
}

// The contact moves the heat Q dt out of one particle into the other, exactly antisymmetric; the
// step's midpoint rule m cp(T + dT/2) dT = Q dt is the exact enthalpy change of a linear cp, so
// H = sum m (a T + b T^2 / 2) stays to rounding. Evaluated at one temperature (what the run did
// before laws were followed: cp at initial_temperature, constant), the same run moves
// m cp0 dT and loses m b (T_0 - T_1) dT per step of the enthalpy: several per cent of what moved.
TEST(ThermalLawsPhysics, LinearHeatCapacityConservesTheEnthalpyTheContactMoves) {
    const Stack st = enthalpy_scene();
    const int steps = 6000;  // 0.12 s: the bottom particle cools by about 19 K
    sim::Simulator sim(st.scene, options(1));
    const Frame f0 = sim.frame();
    const real h0 = total_enthalpy(st, f0);
    real worst = 0;
    for (int k = 0; k < steps; ++k) {
        sim.step();
        const Frame f = sim.frame();
        worst = std::max(worst, std::fabs(total_enthalpy(st, f) - h0));
    }
    const Frame f = sim.frame();
    // What moved: the bottom particle's enthalpy change.
    const real moved = st.mass * std::fabs(enthalpy(10, 0.05, f.temperature[0]) - enthalpy(10, 0.05, 400));
    std::printf("thermal laws: enthalpy drift %.3g J of %.3g J moved (T %.4f K, %.4f K)\n", worst, moved,
                f.temperature[0], f.temperature[1]);
    EXPECT_GT(400 - f.temperature[0], 15) << "a real exchange has happened";
    EXPECT_LT(worst, 1e-9 * moved);
    EXPECT_LT(worst, 1e-9 * h0);

    // The same scene with the heat capacities held at initial_temperature (no laws): its
    // trajectory violates the enthalpy balance of the law by far more than the tolerance.
    Stack frozen = st;
    frozen.scene.material_laws.clear();
    sim::Simulator constant(frozen.scene, options(1));
    for (int k = 0; k < steps; ++k) constant.step();
    const real drift_constant = std::fabs(total_enthalpy(st, constant.frame()) - h0);
    std::printf("thermal laws: constant cp drift %.3g J\n", drift_constant);
    EXPECT_GT(drift_constant, 1e-3 * moved);
}

// The exchange rate with conductivity laws: k_a = -20 + 0.1 T (20 W/(m K) at 400 K, 10 at 300 K),
// k_b = 40 constant, cp constant 10 and 30. Each step moves dT_0 = dt Q / (m c_0) with
//   Q = 2 f k a (T_1 - T_0),  k = 2 k_a(T_0) k_b / (k_a(T_0) + k_b),  a = sqrt(R* d),
// at the temperatures and the overlap d at the start of the step (R* = R / 2, f = 1): the closed
// form checked step by step. With k_a at initial_temperature (293.15 K, 9.3 W/(m K)) the
// first step's rate would be 1.7 times lower.
TEST(ThermalLawsPhysics, ConductivityLawSetsTheExchangeRateAtTheCurrentTemperatures) {
    Stack st = stack_scene();
    Scene& s = st.scene;
    s.materials[0].properties["heat_capacity"] = 10;
    s.materials[1].properties["heat_capacity"] = 30;
    s.materials[1].properties["thermal_conductivity"] = 40;
    give_conductivity_law(s, 0, linear_law(-20, 0.1, 250, 450));
    sim::Simulator sim(s, options(1));
    real worst = 0, ratio_to_frozen = 0;
    for (int k = 0; k < 3000; ++k) {
        const Frame before = sim.frame();
        sim.step();
        const Frame after = sim.frame();
        const real t0 = before.temperature[0], t1 = before.temperature[1];
        const real d = 2 * kR - norm(before.position[1] - before.position[0]);
        const real ka = -20 + 0.1 * t0, kb = 40;
        const real q = 2 * (2 * ka * kb / (ka + kb)) * std::sqrt(kR / 2 * d) * (t1 - t0);
        const real expected = s.time_step * q / (st.mass * 10);
        if (k % 100 == 0) worst = std::max(worst, std::fabs((after.temperature[0] - t0) / expected - 1));
        if (k == 0) {
            const real kf = -20 + 0.1 * s.initial_temperature;
            ratio_to_frozen = (after.temperature[0] - t0) / (s.time_step * 2 * (2 * kf * kb / (kf + kb)) *
                                                             std::sqrt(kR / 2 * d) * (t1 - t0) / (st.mass * 10));
        }
    }
    std::printf("thermal laws: conductivity rate off the closed form by %.3g; first step %.4f x the frozen k's\n",
                worst, ratio_to_frozen);
    EXPECT_LT(worst, 1e-9);
    EXPECT_GT(ratio_to_frozen, 1.5);
}

// A solid bond's heat_conduction with a conductivity law reads it at the mean of its ends'
// temperatures: the pair of BondModels.HeatThroughABondRelaxesAtTheConductanceRate (R = 1 mm,
// unstrained bond at L0 = 2.2 mm, d = 1 mm, c 50 and 100 J/(kg K), 400 K and 300 K) with
// k = 0.125 T (43.75 W/(m K) at the 350 K mean, 50 at the hotter end). Each step moves
//   dT_1 = dt f k((T_1 + T_2) / 2) A (T_2 - T_1) / (L m c_1),  A = pi d^2 / 4, L = L0,
// checked step by step to 1e-9.
TEST(ThermalLawsPhysics, BondConductivityLawIsReadAtTheMeanTemperature) {
    constexpr real kRb = 1e-3, kRhob = 1000, kL0 = 2.2e-3, kD = 1e-3, kC1 = 50, kC2 = 100, kDt = 1e-6;
    const real mass = sphere_mass(kRhob, kRb);
    Scene s = base_scene(kDt, 1.0);
    Material a = material("light", 1e8, 0.3, kRhob), b = material("heavier", 1e8, 0.3, kRhob);
    a.properties["heat_capacity"] = kC1;
    b.properties["heat_capacity"] = kC2;
    Material bm = bond_material(1e8, 0.3, 1e12, 1e12);
    bm.properties["heat_capacity"] = 1;
    s.materials = {a, b, bm};
    give_conductivity_law(s, 2, linear_law(0, 0.125, 250, 450));
    s.particles.push_back(sphere(kRb, {-kL0 / 2, 0, 0}, {}, 0));
    s.particles.push_back(sphere(kRb, {kL0 / 2, 0, 0}, {}, 1));
    s.particles[0].temperature = 400;
    s.particles[1].temperature = 300;
    s.bonds.push_back(bond(0, 1, kD, kL0, 2));
    s.solid_bond = {bond_model("elastic", 0), {"heat_conduction", {{"scaling_factor", 1}}}};
    sim::Simulator sim(s, options(1));
    real worst = 0;
    for (int k = 0; k < 2000; ++k) {
        const Frame before = sim.frame();
        sim.step();
        const real t1 = before.temperature[0], t2 = before.temperature[1];
        const real expected = kDt * 0.125 * (0.5 * (t1 + t2)) * (M_PI * kD * kD / 4) * (t2 - t1) / (kL0 * mass * kC1);
        if (k % 100 == 0) worst = std::max(worst, std::fabs((sim.frame().temperature[0] - t1) / expected - 1));
    }
    std::printf("thermal laws: bond conductivity rate off the closed form by %.3g\n", worst);
    EXPECT_LT(worst, 1e-9);
}

// cpu (2 threads) and device-host (1 thread) give the same bits with both laws on; a run resumed
// from a frame ends with the uninterrupted run's bits (the laws keep no state of their own: the
// step evaluates them from the saved temperatures).
TEST(ThermalLawsPhysics, CpuEqualsDeviceHostAndResumeIsBitwise) {
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA";
    Stack st = enthalpy_scene();
    give_conductivity_law(st.scene, 0, linear_law(-20, 0.1, 250, 450));
    auto run = [&](sim::Backend b, int threads, int steps) {
        sim::Simulator sim(st.scene, sim::SimulatorOptions{threads, b});
        for (int k = 0; k < steps; ++k) sim.step();
        return sim.frame();
    };
    const Frame a = run(sim::Backend::Cpu, 2, 1500);
    const Frame b = run(sim::Backend::DeviceHost, 1, 1500);
    EXPECT_TRUE(same_bits(a.temperature, b.temperature));
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_NE(a.temperature[0], 400);

    sim::Simulator first(st.scene, options(1));
    for (int k = 0; k < 700; ++k) first.step();
    const Frame saved = first.frame();
    sim::Simulator resumed(st.scene, options(2), saved);
    while (resumed.step_count() < 1500) resumed.step();
    const Frame c = resumed.frame();
    const Frame whole = test_backend() == sim::Backend::Cpu ? a : b;
    EXPECT_TRUE(same_bits(c.temperature, whole.temperature));
    EXPECT_TRUE(same_bits(c.position, whole.position));
}

// A sphere on a wall at 400 K (heat_transfer) warms from 300 K; its heat capacity law covers only
// [250, 320] K: the step that takes it past 320 K ends the run, naming the particle, its
// temperature, the material, the property and the range.
TEST(ThermalLawsPhysics, LeavingTheLawsRangeEndsTheRunWithTheLaw) {
    const real cp = 1, h = 5e4;
    Scene s = base_scene(2e-5, 1.0);
    s.gravity = {0, 0, -kG};
    s.materials = {material("hot_glass", kE, kNu, kRho)};
    s.interactions.fallback = {0.3, 0.5, 0.0};
    s.particle_wall = {
        {"hertz_mindlin", {}},
        {"heat_transfer", {{"wall_temperature", 400}, {"heat_transfer_coefficient", h}, {"resistivity_factor", 1}}}};
    give_heat_capacity_law(s, 0, linear_law(cp, 0, 250, 320));
    const real m = sphere_mass(kRho, kR), e_star = kE / (2 * (1 - kNu * kNu));
    const real d = std::pow(3 * m * kG / (4 * e_star * std::sqrt(kR)), 2.0 / 3.0);
    s.walls.push_back(wall(fan_plane(0.01, 0.0), 0));
    s.particles.push_back(sphere(kR, {2e-3, 1e-3, kR - d}, {}));
    s.particles[0].temperature = 300;
    sim::Simulator sim(s, options(1));
    std::string what;
    try {
        for (int k = 0; k < 20000; ++k) sim.step();
    } catch (const SimulationError& e) {
        what = e.what();
    }
    ASSERT_FALSE(what.empty()) << "the run went on past 320 K";
    EXPECT_NE(what.find("temperature of particle 0 reached 320."), std::string::npos) << what;
    EXPECT_NE(what.find("the heat_capacity law of material 'hot_glass' (it is defined on [250, 320] K)"),
              std::string::npos)
        << what;
}

// A particle that starts outside a law's range cannot take a step: an input error before the run.
TEST(ThermalLawsPhysics, StartingOutsideTheLawsRangeIsAnInputError) {
    Stack st = enthalpy_scene();
    st.scene.particles[0].temperature = 600;  // the laws cover [200, 500] K
    try {
        sim::Simulator sim(st.scene, options(1));
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("particle 0 starts at 600 K, where the heat_capacity law of material 'a' (it is defined "
                            "on [200, 500] K) gives no value"),
                  std::string::npos)
            << what;
    }
}

}  // namespace
