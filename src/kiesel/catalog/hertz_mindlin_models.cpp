// Hertz-Mindlin, the default contact model, particle-particle and
// particle-wall (see catalog.hpp). Material a is the particle's, b the
// partner's (the wall's for particle-wall contacts).
#include <string>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::models {

std::vector<ModelInfo> hertz_mindlin_models() {
    std::vector<ModelInfo> list;
    for (const Family family : {Family::ParticleParticle, Family::ParticleWall}) {
        ModelInfo m;
        m.name = "hertz_mindlin";
        m.family = family;
        m.role = Role::Contact;
        m.law =
            "Hertz normal + Tsuji damping (exact restitution), Mindlin no-slip tangential with Coulomb cap, "
            "constant-torque rolling resistance" +
            builders::wall_note(family);
        m.reference = "Hertz 1882; Mindlin 1949; Tsuji et al. 1992; Chung & Ooi 2011";
        builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
            p.kind = decltype(p.kind)::hertz_mindlin;
            p.hertz_mindlin = builders::hertz_mindlin_params(in);
        });
        list.push_back(std::move(m));
    }
    return list;
}

}  // namespace kiesel::models
