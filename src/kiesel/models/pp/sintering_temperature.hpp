#pragma once
#include <cmath>

#include "kiesel/models/pp/hertz_mindlin.hpp"
#include "kiesel/models/pp/sintering.hpp"

namespace kiesel::models {

// Sintering (see Sintering) with a temperature-dependent diffusion
// parameter, as MUSEN's ModelPPSinteringTemperature: at the pair's mean
// temperature T = (T_i + T_j) / 2,
//   Delta(T) = Omega delta_b D_0 exp(-Q / (R_gas T)) / (k_B T)
// (Arrhenius grain-boundary diffusivity D_b = D_0 exp(-Q/(R_gas T)), times
// the atomic volume over k_B T). The particles sinter while T >= T_min and
// the overlap is below d_max = max_overlap_ratio * 2 R*. Otherwise the neck
// is frozen: the contact is Hertz-Mindlin measured from the overlap d_s
// reached by sintering (kept in PairHistory::aux), so a sintered pair that
// cools rests at d_s instead of springing apart, and further compression
// meets the elastic response. The frozen neck carries no tension (it is not
// a bond model). A pair that was never sintered (d_s = 0) is plain
// Hertz-Mindlin.
struct SinteringTemperature {
    static constexpr const char* kName = "sintering_temperature";
    static constexpr real kBoltzmann = 1.380649e-23;   // J/K
    static constexpr real kGasConstant = 8.314462618;  // J/(mol K)

    struct Params {
        HertzMindlin::Params solid;         // the frozen (cold or finished) contact
        real surface_energy = 0;            // J/m^2, gamma_s
        real grain_boundary_diffusion = 0;  // m^3/s, delta_b D_0
        real atomic_volume = 0;             // m^3, Omega
        real activation_energy = 0;         // J/mol, Q
        real min_temperature = 0;           // K, T_min
        real max_overlap_ratio = 0;         // -, d_max / (2 R*)
        real viscous_parameter = 0;         // -, eta (tangential)
    };

    // aux: the overlap d_s reached by sintering (m); tangential: the frozen
    // contact's spring.
    using History = PairHistory;

    KIESEL_HDI static real diffusion(const Params& p, real temperature) {
        return p.atomic_volume * p.grain_boundary_diffusion * exp(-p.activation_energy / (kGasConstant * temperature)) /
               (kBoltzmann * temperature);
    }

    KIESEL_HDI static ContactForce evaluate(const Params& p, const ContactState& c, History& h, real dt) {
        if (c.overlap <= 0) {  // apart: no neck
            h = PairHistory{};
            return {};
        }
        const real t = 0.5 * (c.temperature_i + c.temperature_j);
        const real d_max = p.max_overlap_ratio * 2 * c.r_eff;
        if (t >= p.min_temperature && t > 0 && c.overlap < d_max) {
            h.tangential = Vec3{};
            h.aux = c.overlap;
            return Sintering::neck_force(p.surface_energy, diffusion(p, t), p.viscous_parameter, c);
        }
        ContactState frozen = c;
        frozen.overlap = c.overlap - h.aux;
        return HertzMindlin::evaluate(p.solid, frozen, h, dt);
    }
};

}  // namespace kiesel::models
