// Particle-particle models of the catalogue (see catalog.hpp).
#include "kiesel/models/catalog.hpp"

namespace kiesel::models {

std::vector<ModelInfo> particle_particle_models() {
    std::vector<ModelInfo> list;
    {
        ModelInfo m;
        m.name = "hertz_mindlin";
        m.family = Family::ParticleParticle;
        m.role = Role::Contact;
        m.law = "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb cap, "
                "constant-torque rolling resistance";
        m.reference = "Hertz 1882; Mindlin 1949; Tsuji et al. 1992; Chung & Ooi 2011";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            p.kind = PairLaw::Kind::hertz_mindlin;
            p.hertz_mindlin = make_hertz_mindlin_params(in.a.youngs_modulus, in.a.poisson_ratio, in.b.youngs_modulus,
                                                        in.b.poisson_ratio, in.interaction.restitution,
                                                        in.interaction.sliding_friction,
                                                        in.interaction.rolling_friction);
        };
        list.push_back(std::move(m));
    }
    return list;
}

}  // namespace kiesel::models
