// Particle-wall models of the catalogue (see catalog.hpp). Material a is the
// particle's, b the wall's.
#include "kiesel/models/catalog.hpp"

namespace kiesel::models {

std::vector<ModelInfo> particle_wall_models() {
    std::vector<ModelInfo> list;
    {
        ModelInfo m;
        m.name = "hertz_mindlin";
        m.family = Family::ParticleWall;
        m.role = Role::Contact;
        m.law = "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb cap, "
                "constant-torque rolling resistance; wall as a rigid body of its material";
        m.reference = "Hertz 1882; Mindlin 1949; Tsuji et al. 1992; Chung & Ooi 2011";
        m.build_wall = [](const PairInputs& in, WallLaw::Params& p) {
            p.kind = WallLaw::Kind::hertz_mindlin;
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
