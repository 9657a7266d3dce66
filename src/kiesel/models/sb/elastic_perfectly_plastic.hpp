#pragma once
#include <cstdint>

#include "kiesel/models/sb/bond_force.hpp"
#include "kiesel/models/sb/bond_inputs.hpp"
#include "kiesel/models/sb/bond_plasticity.hpp"
#include "kiesel/models/sb/bond_state.hpp"
#include "kiesel/models/sb/elastic.hpp"

namespace kiesel::models {

// The elastic-perfectly-plastic solid bond (MUSEN's
// ModelSBElasticPerfectlyPlastic): the elastic bond (elastic.hpp) whose
// normal stress is held between the compressive and the tensile yield
// strength, and (optionally) whose shear stress is held at the yield
// strength, by plastic parts that stay (bond_plasticity.hpp):
//   sigma = E (eps - eps_p) within [-c Y, Y]   (c: compression_yield_ratio)
//   tau   = G |xi - xi_p| / L0 <= Y             (tangential_yield on)
// Y is the bond material's yield strength. Moments stay elastic. The bond
// breaks by its total strain: eps > eps_t or eps < -eps_c (each 0: off);
// a bond that breaks exerts nothing from that step on.
//
// Where this differs from MUSEN, which looks wrong:
//   - MUSEN checks the shear stress against Y but caps it at the yield
//     strength of the normal direction's current sign, c Y where the bond is
//     compressed: with c > 1 a shear stress just past Y is raised to c Y
//     (the shear force jumps up as it yields), with c < 1 it drops from Y to
//     c Y. Here shear yields at Y, checked and capped alike.
//   - MUSEN's tensile fracture strain cannot be switched off (0 breaks every
//     stretched bond); here 0 is off in tension as in compression.
struct ElasticPerfectlyPlasticBond {
    static constexpr const char* kName = "elastic_perfectly_plastic";

    struct Params {
        real youngs_modulus = 0;               // Pa, E of the bond material
        real shear_modulus = 0;                // Pa, G = E / (2 (1 + nu))
        real yield_strength = 0;               // Pa, Y: tensile yield stress, and the shear one
        real compression_yield_ratio = 1;      // -, c: compressive yield stress c Y
        real fracture_strain_tension = 0.1;    // -, eps_t (0: off)
        real fracture_strain_compression = 0;  // -, eps_c (0: off)
        std::uint8_t tangential_yield = 1;     // 1: shear yields at Y
    };

    using State = BondState;

    // The elastic bond's update, then the yield in both directions: what the
    // creep bond (creep.hpp) builds on.
    struct Load {
        real strain = 0;  // -, total (L - L0) / L0
        real sigma = 0;   // Pa, normal stress after yield, tension > 0
        Vec3 xi_e;        // m, elastic tangential displacement after yield
    };

    KIESEL_HDI static Load load(const Params& p, const BondInputs& in, State& s) {
        const BondGeometry& g = in.geometry;
        const ElasticBondLoad l = elastic_bond_load(p.youngs_modulus, p.shear_modulus, g, in.kinematics, s, in.dt);
        Load r;
        r.strain = l.strain;
        r.sigma = perfectly_plastic_normal(p.youngs_modulus, l.strain, p.yield_strength,
                                           p.compression_yield_ratio * p.yield_strength, s);
        r.xi_e = p.tangential_yield
                     ? perfectly_plastic_tangential(p.shear_modulus, g.initial_length, p.yield_strength, s)
                     : elastic_tangential(s);
        return r;
    }

    KIESEL_HDI static BondForce evaluate(const Params& p, const BondInputs& in, State& s) {
        if (s.broken) return {};
        const Load l = load(p, in, s);
        const bool breaks = breaks_by_strain(l.strain, p.fracture_strain_tension, p.fracture_strain_compression);
        return plastic_bond_force(p.shear_modulus, in.geometry, in.kinematics, s, l.strain, l.sigma, l.xi_e, breaks);
    }
};

}  // namespace kiesel::models
