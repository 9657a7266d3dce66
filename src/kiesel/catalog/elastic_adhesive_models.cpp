// Elastic and adhesive contact models (Hertz, linear spring-dashpot, simple
// viscoelastic, JKR, Popov-JKR, Hertz-Mindlin + van der Waals), particle-particle
// and particle-wall (see catalog.hpp). Material a is the particle's, b the
// partner's (the wall's for particle-wall contacts).
#include <cmath>
#include <stdexcept>
#include <string>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::models {
namespace {

using builders::hertz_mindlin_params;
using builders::value;

// Work of adhesion of the pair from the materials' surface_energy, as MUSEN
// combines it: w = sqrt(gamma_a gamma_b), which is each material's own value
// for a like pair and puts it where JKR has w (so the pull-off force of two
// like spheres is 1.5 pi gamma R*).
real work_of_adhesion(const PairInputs& in, bool positive) {
    const real ga = material_property(in.a, "surface_energy"), gb = material_property(in.b, "surface_energy");
    if (!(ga >= 0) || !(gb >= 0)) throw std::invalid_argument("surface_energy must be >= 0");
    const real w = std::sqrt(ga * gb);
    if (positive && !(w > 0)) throw std::invalid_argument("popov_jkr needs surface_energy > 0 on both materials");
    return w;
}

const PropertyInfo kSurfaceEnergy{"surface_energy", "J/m^2",
                                  "surface energy gamma, used as JKR's work of adhesion (pair: sqrt(gamma_a gamma_b))"};

LinearSpringDashpot::Params lsd_params(const PairInputs& in) {
    LinearSpringDashpot::Params p;
    p.k_n = value(in, "normal_stiffness");
    p.k_t = value(in, "tangential_stiffness_ratio") * p.k_n;
    p.zeta = in.interaction.restitution > 0 ? linear_damping_ratio(in.interaction.restitution) : 1;
    p.mu_s = in.interaction.sliding_friction;
    p.mu_r = in.interaction.rolling_friction;
    return p;
}

std::vector<ParameterInfo> lsd_parameters() {
    return {
        {"normal_stiffness", "N/m", 1e5, "normal spring constant k_n", Constraint::Positive},
        {"tangential_stiffness_ratio", "", 2.0 / 7.0,
         "k_t / k_n (2/7: tangential and normal periods equal for solid spheres)", Constraint::NonNegative},
    };
}

SimpleViscoElastic::Params sve_params(const PairInputs& in) {
    return {value(in, "normal_force_coefficient"), value(in, "normal_damping_coefficient")};
}

std::vector<ParameterInfo> sve_parameters() {
    return {
        {"normal_force_coefficient", "N/m", 1e5, "normal spring constant k_n", Constraint::Positive},
        {"normal_damping_coefficient", "N s/m", 0, "normal dashpot coefficient c_n", Constraint::NonNegative},
    };
}

Jkr::Params jkr_params(const PairInputs& in) {
    const HertzMindlin::Params hm = hertz_mindlin_params(in);
    return {hm.e_star, hm.g_star, hm.beta, hm.mu_s, hm.mu_r, work_of_adhesion(in, false)};
}

PopovJkr::Params popov_params(const PairInputs& in) {
    const HertzMindlin::Params hm = hertz_mindlin_params(in);
    return {hm.e_star, hm.g_star, hm.beta, hm.mu_s, hm.mu_r, work_of_adhesion(in, true)};
}

const char* kLsdLaw =
    "linear spring k_n + dashpot with the damping ratio of e (rebound exactly e, force not clipped), "
    "tangential spring k_t with Coulomb cap, constant-torque rolling resistance";
const char* kLsdReference = "Cundall & Strack 1979; Schaefer, Dippel & Wolf 1996 (k_t = 2/7 k_n)";
const char* kSveLaw = "normal only: F_n = k_n d - c_n v_n (constant coefficients); no tangential force";
const char* kSveReference = "MUSEN ModelPPSimpleViscoElastic / ModelPWSimpleViscoElastic";
const char* kJkrLaw =
    "JKR: F = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3), d = a^2/R* - sqrt(2 pi w a / E*); neck formed on touching "
    "holds down to d_c = -3 a_c^2 / R*; pull-off 1.5 pi w R*; Tsuji damping and Mindlin spring on a; needs "
    "contact_radius - radius >= |d_c| summed over both bodies (a wall adds nothing)";
const char* kJkrReference = "Johnson, Kendall & Roberts 1971; Thornton & Yin 1991; MUSEN ModelPPJKR / ModelPWJKR";
const char* kPopovLaw =
    "Popov's JKR approximation F = F_A (-1 + 0.12 (d/d_A + 1)^(5/3)), F_A = 1.5 pi w R*, "
    "d_A = (3 pi^2 w^2 R* / (64 E*^2))^(1/3); neck formed on touching breaks at d < -d_A; Tsuji damping and "
    "Mindlin spring on sqrt(R* (d + d_A)); needs contact_radius - radius >= d_A summed over both bodies (a wall adds "
    "nothing)";
const char* kPopovReference = "Popov & Hess 2015 (MDR); MUSEN ModelPPPopovJKR / ModelPWPopovJKR";

}  // namespace

std::vector<ModelInfo> elastic_adhesive_models() {
    std::vector<ModelInfo> list;
    {
        ModelInfo m;
        m.name = "hertz";
        m.family = Family::ParticleParticle;
        m.role = Role::Contact;
        m.law =
            "Hertz normal force without damping, incremental Mindlin tangential force (8 G* a) with Coulomb cap, "
            "constant-torque rolling resistance";
        m.reference = "Hertz 1882; Mindlin 1949; MUSEN ModelPPHertz";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            const HertzMindlin::Params hm = hertz_mindlin_params(in);
            p.kind = PairLaw::Kind::hertz;
            p.hertz = {hm.e_star, hm.g_star, hm.mu_s, hm.mu_r};
        };
        list.push_back(std::move(m));
    }
    for (const Family family : {Family::ParticleParticle, Family::ParticleWall}) {
        const std::string wall_note = builders::wall_note(family);
        {
            ModelInfo m;
            m.name = "linear_spring_dashpot";
            m.family = family;
            m.role = Role::Contact;
            m.law = kLsdLaw + wall_note;
            m.parameters = lsd_parameters();
            m.reference = kLsdReference;
            builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
                p.kind = decltype(p.kind)::linear_spring_dashpot;
                p.linear_spring_dashpot = lsd_params(in);
            });
            list.push_back(std::move(m));
        }
        {
            ModelInfo m;
            m.name = "simple_viscoelastic";
            m.family = family;
            m.role = Role::Contact;
            m.law = kSveLaw + wall_note;
            m.parameters = sve_parameters();
            m.reference = kSveReference;
            builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
                p.kind = decltype(p.kind)::simple_viscoelastic;
                p.simple_viscoelastic = sve_params(in);
            });
            list.push_back(std::move(m));
        }
        {
            ModelInfo m;
            m.name = "jkr";
            m.family = family;
            m.role = Role::Contact;
            m.law = kJkrLaw + wall_note;
            m.material_properties = {kSurfaceEnergy};
            m.uses_aux = true;
            m.reference = kJkrReference;
            builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
                p.kind = decltype(p.kind)::jkr;
                p.jkr = jkr_params(in);
            });
            list.push_back(std::move(m));
        }
        {
            ModelInfo m;
            m.name = "popov_jkr";
            m.family = family;
            m.role = Role::Contact;
            m.law = kPopovLaw + wall_note;
            m.material_properties = {kSurfaceEnergy};
            m.uses_aux = true;
            m.reference = kPopovReference;
            builders::set_family_builder(m, [](const PairInputs& in, auto& p) {
                p.kind = decltype(p.kind)::popov_jkr;
                p.popov_jkr = popov_params(in);
            });
            list.push_back(std::move(m));
        }
    }
    {
        ModelInfo m;
        m.name = "hertz_mindlin_vdw";
        m.family = Family::ParticleParticle;
        m.role = Role::Contact;
        m.law =
            "hertz_mindlin + van der Waals attraction A R* / (6 h^2), h = max(gap, minimal_distance), "
            "within the contact range (set contact_radius for its reach)";
        m.parameters = {
            {"hamaker_constant", "J", 1e-19, "Hamaker constant A", Constraint::NonNegative},
            {"minimal_distance", "m", 4e-10, "h_min: the force is A R* / (6 h_min^2) at smaller gaps and in contact",
             Constraint::Positive},
        };
        m.reference = "Hamaker 1937; Derjaguin 1934; Israelachvili 2011; MUSEN ModelPPHertzMindlinVdW";
        m.build_pair = [](const PairInputs& in, PairLaw::Params& p) {
            p.kind = PairLaw::Kind::hertz_mindlin_vdw;
            p.hertz_mindlin_vdw = {hertz_mindlin_params(in), value(in, "hamaker_constant"),
                                   value(in, "minimal_distance")};
        };
        list.push_back(std::move(m));
    }
    return list;
}

}  // namespace kiesel::models
