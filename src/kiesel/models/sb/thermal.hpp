#pragma once
#include <cmath>

#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_geometry.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_kinematics.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/kelvin.hpp"

namespace kiesel::models {

// The thermal solid bond (MUSEN's ModelSBThermal): the Kelvin bond
// (kelvin.hpp) whose rest length follows the bond's temperature, the mean
// T = (T_i + T_j) / 2 of its two particles, with the bond material's linear
// thermal expansion coefficient alpha:
//   L0(T) = L0 (1 + alpha (T - T_ref)),
// L0 being the scene's initial length, at the reference temperature T_ref.
// The elastic parts, the dashpots and the breakage stresses are kelvin's with
// L0(T) for L0; the strain is the mechanical one, (L - L0(T)) / L0(T). The
// normal dashpot acts on the mechanical strain rate, v_n - dL0/dt n, so that
// a bond free to expand feels no drag; dL0/dt is the change of L0(T) over
// the step, from the last step's L0(T) kept in BondState::model_state
// (m; 0 before the first evaluation, which then takes no rate). The
// diameter does not change (as MUSEN).
//
// Where this differs from MUSEN, whose formula looks wrong:
//   - MUSEN's rest length is L0 (1 + dT alpha t), with dT a model parameter
//     (THERM_DIFF, 800 K) and t the simulation time: it grows with time
//     whatever the particles' temperatures, without bound. Here it follows
//     the bond's temperature.
//   - MUSEN's dashpots are its Kelvin bond's (|strain|-weighted, not in N,
//     kelvin.hpp); here they are Kelvin-Voigt's, eta A / L0 times the rate.
//   - MUSEN uses L0(t) for the normal spring only and the scene's L0 for the
//     shear spring and the moments; here all use L0(T) (an O(alpha dT)
//     difference in those stiffnesses).
//   - MUSEN checks breakage on forces that include the normal damping; here,
//     as kelvin, on the elastic parts.
struct ThermalBond {
    static constexpr const char* kName = "thermal";

    struct Params {
        KelvinBond::Params kelvin;            // E, G, strengths, viscosity, damping cap, breakage
        real thermal_expansion = 0;           // 1/K, alpha of the bond material
        real reference_temperature = 293.15;  // K, T_ref: the temperature at which the bond's length is L0
    };

    using State = BondState;

    // L0(T) of a bond with the scene's initial length l0 at the mean
    // temperature of its particles.
    KIESEL_HDI static real rest_length(const Params& p, real l0, real temperature_i, real temperature_j) {
        const real t = real(0.5) * (temperature_i + temperature_j);
        return l0 * (1 + p.thermal_expansion * (t - p.reference_temperature));
    }

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        BondInputs hot = in;
        const real l0 = rest_length(p, in.geometry.initial_length, in.temperature_i, in.temperature_j);
        hot.geometry.initial_length = l0;
        if (s.model_state > 0 && in.dt > 0) {
            const real rate = (l0 - s.model_state) / in.dt;  // m/s, dL0/dt
            hot.kinematics.normal_velocity -= rate * in.kinematics.axis;
        }
        s.model_state = l0;
        return KelvinBond::evaluate(p.kelvin, hot, s);
    }
};

}  // namespace kiesel::models
