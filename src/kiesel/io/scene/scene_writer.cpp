// The scene writer (scene_writer.hpp): the document, its header comments and the sections that fit
// in a few lines; scene_writer_sections.cpp writes particles, walls, bonds and inflows. Every value
// the reader reads is written, defaults included where the Scene cannot tell a default from a
// value given (all model parameters, all coefficients), in the layout of docs/scene.md.
#include "kiesel/io/scene/scene_writer.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "kiesel/catalog/catalog.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/scene/scene_writer_detail.hpp"

namespace kiesel::io {
namespace writer_detail {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

void correlation_piece(YAML::Emitter& out, const CorrelationPiece& p) {
    switch (p.law) {
        case CorrelationLaw::kConstant:
            out << YAML::Key << "law" << YAML::Value << "constant";
            key_num(out, "value", p.c[0]);
            break;
        case CorrelationLaw::kLinear:
            out << YAML::Key << "law" << YAML::Value << "linear";
            key_num(out, "a", p.c[0]);
            key_num(out, "b", p.c[1]);
            break;
        case CorrelationLaw::kExponential:
            out << YAML::Key << "law" << YAML::Value << "exponential";
            key_num(out, "a", p.c[0]);
            key_num(out, "b", p.c[1]);
            key_num(out, "c", p.c[2]);
            break;
        case CorrelationLaw::kPowerLaw:
            out << YAML::Key << "law" << YAML::Value << "power_law";
            key_num(out, "a", p.c[0]);
            key_num(out, "b", p.c[1]);
            break;
        case CorrelationLaw::kPolynomial: {
            out << YAML::Key << "law" << YAML::Value << "polynomial";
            int n = CorrelationPiece::kMaxCoefficients;  // trailing zero coefficients left out (they read as 0)
            while (n > 1 && plain_zero(p.c[n - 1])) --n;
            out << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << YAML::BeginSeq;
            for (int k = 0; k < n; ++k) out << num(p.c[k]);
            out << YAML::EndSeq;
            break;
        }
    }
    // [0, inf) is the reader's default range; a range it reads has both ends finite.
    if (!(plain_zero(p.t_min) && p.t_max == std::numeric_limits<real>::infinity()))
        out << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(p.t_min) << num(p.t_max)
            << YAML::EndSeq;
}

void correlation(YAML::Emitter& out, const Correlation& c) {
    out << YAML::Flow << YAML::BeginMap;
    if (c.table_points > 0) {
        out << YAML::Key << "law" << YAML::Value << "table" << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
        for (int k = 0; k < c.table_points; ++k)
            out << YAML::BeginSeq << num(c.table_t[k]) << num(c.table_v[k]) << YAML::EndSeq;
        out << YAML::EndSeq;
    } else if (c.pieces == 1) {
        correlation_piece(out, c.piece[0]);
    } else {
        out << YAML::Key << "law" << YAML::Value << "piecewise" << YAML::Key << "pieces" << YAML::Value
            << YAML::BeginSeq;
        for (int k = 0; k < c.pieces; ++k) {
            out << YAML::BeginMap;
            correlation_piece(out, c.piece[k]);  // with its range, which a piece has (finite)
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::EndMap;
}

// A material value: its temperature law where it has one (the value is the law's at
// initial_temperature, which the reader computes again), else the number.
void material_value(YAML::Emitter& out, const char* key, double value, const MaterialLaws* laws) {
    out << YAML::Key << key << YAML::Value;
    if (laws)
        if (const auto it = laws->find(key); it != laws->end()) return correlation(out, it->second);
    out << num(value);
}

void interaction(YAML::Emitter& out, const Interaction& x) {
    key_num(out, "restitution", x.restitution);
    key_num(out, "sliding_friction", x.sliding_friction);
    key_num(out, "rolling_friction", x.rolling_friction);
}

void model_list(YAML::Emitter& out, const char* key, const std::vector<ModelSpec>& models, catalog::Family family) {
    out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const ModelSpec& m : models) {
        const catalog::ModelInfo* info = catalog::find_model(family, m.name);
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name;
        if (!m.parameters.empty()) {
            out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
            for (const auto& [name, value] : m.parameters) {
                out << YAML::Key << name << YAML::Value;
                // A choice is stored as its option's index: write the option's name, which the reader takes.
                const catalog::ParameterInfo* p = nullptr;
                if (info)
                    for (const auto& q : info->parameters)
                        if (q.name == name) p = &q;
                const auto k = static_cast<std::size_t>(value);
                if (p && !p->choices.empty() && value >= 0 && static_cast<double>(k) == value && k < p->choices.size())
                    out << p->choices[k];
                else
                    out << num(value);
            }
            out << YAML::EndMap;
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

}  // namespace

void axis(YAML::Emitter& out, const Vec3& a) {
    for (int i = 0; i < 3; ++i)
        for (const double sign : {1.0, -1.0}) {
            Vec3 e;
            e[i] = sign;
            if (a.x == e.x && a.y == e.y && a.z == e.z && !std::signbit(a[(i + 1) % 3]) &&
                !std::signbit(a[(i + 2) % 3])) {
                out << (sign > 0 ? std::string(kAxisNames[i]) : std::string("-") + kAxisNames[i]);
                return;
            }
        }
    vec(out, a);
}

void mesh(YAML::Emitter& out, const TriangleMesh& m) {
    out << YAML::BeginMap << YAML::Key << "vertices" << YAML::Value << YAML::BeginSeq;
    for (const Vec3& v : m.vertices) vec(out, v);
    out << YAML::EndSeq << YAML::Key << "triangles" << YAML::Value << YAML::BeginSeq;
    for (const auto& t : m.triangles) out << YAML::Flow << YAML::BeginSeq << t[0] << t[1] << t[2] << YAML::EndSeq;
    out << YAML::EndSeq << YAML::EndMap;
}

std::size_t first_reserved_particle(const Scene& s) {
    std::size_t first = s.particles.size();
    for (const InflowSpec& in : s.inflows) first = std::min(first, in.first);
    return first;
}

std::size_t first_reserved_bond(const Scene& s) {
    std::size_t first = s.bonds.size();
    for (const InflowSpec& in : s.inflows)
        if (in.bonds_per_unit > 0) first = std::min(first, in.first_bond);
    return first;
}

void write_simulation(YAML::Emitter& out, const Scene& s) {
    out << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap;
    key_num(out, "time_step", s.time_step);
    key_num(out, "end_time", s.end_time);
    key_num(out, "save_interval", s.save_interval);
    out << YAML::Key << "seed" << YAML::Value << fmt::format("{}", s.seed);
    key_num(out, "initial_temperature", s.initial_temperature);
    out << YAML::Key << "device" << YAML::Value << s.device;
    // Only when off: the scenes written before the key existed read back as written.
    if (!s.orientations) out << YAML::Key << "orientations" << YAML::Value << YAML::TrueFalseBool << false;
    if (s.stop.any()) {
        out << YAML::Key << "stop_when" << YAML::Value << YAML::BeginMap;
        if (s.stop.broken_bonds > 0)
            out << YAML::Key << "broken_bonds" << YAML::Value << fmt::format("{}", s.stop.broken_bonds);
        if (s.stop.broken_bond_fraction > 0) key_num(out, "broken_bond_fraction", s.stop.broken_bond_fraction);
        out << YAML::EndMap;
    }
    out << YAML::EndMap;
}

void write_gravity(YAML::Emitter& out, const Scene& s) { key_vec(out, "gravity", s.gravity); }

void write_materials(YAML::Emitter& out, const Scene& s) {
    out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
    for (const Material& m : s.materials) {
        const auto laws_it = s.material_laws.find(m.name);
        const MaterialLaws* laws = laws_it == s.material_laws.end() ? nullptr : &laws_it->second;
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name;
        material_value(out, "density", m.density, laws);
        material_value(out, "youngs_modulus", m.youngs_modulus, laws);
        material_value(out, "poisson_ratio", m.poisson_ratio, laws);
        if (!m.properties.empty()) {
            out << YAML::Key << "properties" << YAML::Value << YAML::BeginMap;
            for (const auto& [key, value] : m.properties) material_value(out, key.c_str(), value, laws);
            out << YAML::EndMap;
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

void write_interactions(YAML::Emitter& out, const Scene& s) {
    out << YAML::Key << "interactions" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "default" << YAML::Value << YAML::Flow << YAML::BeginMap;
    interaction(out, s.interactions.fallback);
    out << YAML::EndMap;
    if (!s.interactions.pairs.empty()) {
        out << YAML::Key << "pairs" << YAML::Value << YAML::BeginSeq;
        for (const auto& [key, x] : s.interactions.pairs) {
            out << YAML::Flow << YAML::BeginMap << YAML::Key << "materials" << YAML::Value << YAML::Flow
                << YAML::BeginSeq << s.materials.at(static_cast<std::size_t>(key.first)).name
                << s.materials.at(static_cast<std::size_t>(key.second)).name << YAML::EndSeq;
            interaction(out, x);
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
    }
    out << YAML::Key << "bonded_contact" << YAML::Value << YAML::TrueFalseBool << s.bonded_contact;
    out << YAML::EndMap;
}

void write_models(YAML::Emitter& out, const Scene& s) {
    // A family the scene file leaves out is the Scene's default, a model without parameters (the
    // engines take the catalogue's defaults); a family that is given gets every parameter from the
    // reader. So a family equal to the default is left out, which keeps it as it is, and any other
    // is written with every parameter.
    const Scene defaults;
    const auto same = [](const std::vector<ModelSpec>& a, const std::vector<ModelSpec>& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t k = 0; k < a.size(); ++k)
            if (a[k].name != b[k].name || a[k].parameters != b[k].parameters) return false;
        return true;
    };
    const bool pp = !same(s.particle_particle, defaults.particle_particle);
    const bool pw = !same(s.particle_wall, defaults.particle_wall);
    const bool ef = !s.external_fields.empty();
    const bool sb = !same(s.solid_bond, defaults.solid_bond);
    if (!pp && !pw && !ef && !sb) return;
    out << YAML::Key << "models" << YAML::Value << YAML::BeginMap;
    if (pp) model_list(out, "particle_particle", s.particle_particle, catalog::Family::ParticleParticle);
    if (pw) model_list(out, "particle_wall", s.particle_wall, catalog::Family::ParticleWall);
    if (ef) model_list(out, "external_fields", s.external_fields, catalog::Family::ExternalField);
    if (sb) model_list(out, "solid_bond", s.solid_bond, catalog::Family::SolidBond);
    out << YAML::EndMap;
}

void write_contact_detection(YAML::Emitter& out, const Scene& s) {
    out << YAML::Key << "contact_detection" << YAML::Value << YAML::BeginMap;
    if (s.detection.auto_skin) {
        out << YAML::Key << "skin" << YAML::Value << "auto";
        key_num(out, "skin_start", s.detection.skin_factor);
    } else {
        key_num(out, "skin", s.detection.skin_factor);
    }
    out << YAML::EndMap;
}

void write_collisions(YAML::Emitter& out, const Scene& s) {
    const CollisionRecording& c = s.collisions;
    if (!c.any()) return;  // as a scene without the section (or with enabled: false)
    out << YAML::Key << "collisions" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "contacts" << YAML::Value
        << (c.pairs && c.walls ? "all"
            : c.pairs          ? "particle-particle"
                               : "particle-wall");
    key_num(out, "min_normal_force", c.min_normal_force);
    key_num(out, "min_impact_speed", c.min_impact_speed);
    out << YAML::EndMap;
}

void write_domain(YAML::Emitter& out, const Scene& s) {
    const Domain& d = s.domain;
    if (!d.enabled) return;
    out << YAML::Key << "domain" << YAML::Value << YAML::BeginMap;
    key_vec(out, "min", d.min);
    key_vec(out, "max", d.max);
    if (d.any_periodic()) {
        out << YAML::Key << "periodic" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (int a = 0; a < 3; ++a)
            if (d.periodic[a]) out << kAxisNames[a];
        out << YAML::EndSeq;
    }
    if (!plain_zero(d.strain_rate)) key_vec(out, "strain_rate", d.strain_rate);
    if (d.lees_edwards()) {
        out << YAML::Key << "lees_edwards" << YAML::Value << YAML::Flow << YAML::BeginMap;
        key_num(out, "shear_rate", d.shear_rate);
        out << YAML::Key << "shear" << YAML::Value << kAxisNames[d.shear_axis];
        out << YAML::Key << "gradient" << YAML::Value << kAxisNames[d.gradient_axis];
        out << YAML::EndMap;
    }
    out << YAML::EndMap;
}

void write_volumes(YAML::Emitter& out, const Scene& s) {
    if (s.volumes.empty()) return;
    out << YAML::Key << "volumes" << YAML::Value << YAML::BeginSeq;
    for (const VolumeSpec& v : s.volumes) {
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << v.name;
        switch (v.shape) {
            case VolumeShape::box:
                out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap;
                key_vec(out, "min", v.min);
                key_vec(out, "max", v.max);
                out << YAML::EndMap;
                break;
            case VolumeShape::cylinder:
                out << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginMap;
                key_vec(out, "base", v.base);
                key_vec(out, "axis", v.axis);
                key_num(out, "radius", v.radius);
                key_num(out, "height", v.height);
                out << YAML::EndMap;
                break;
            case VolumeShape::sphere:
                out << YAML::Key << "sphere" << YAML::Value << YAML::Flow << YAML::BeginMap;
                key_vec(out, "center", v.center);
                key_num(out, "radius", v.radius);
                out << YAML::EndMap;
                break;
            case VolumeShape::mesh:
                out << YAML::Key << "mesh" << YAML::Value;
                mesh(out, v.mesh);
                break;
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

void write_mixtures(YAML::Emitter& out, const Scene& s) {
    if (s.mixtures.empty()) return;
    out << YAML::Key << "mixtures" << YAML::Value << YAML::BeginSeq;
    for (const Mixture& m : s.mixtures) {
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name;
        out << YAML::Key << "fractions" << YAML::Value << (m.basis == FractionBasis::mass ? "mass" : "number");
        out << YAML::Key << "components" << YAML::Value << YAML::BeginSeq;
        for (const MixtureComponent& c : m.components) {
            out << YAML::Flow << YAML::BeginMap;
            out << YAML::Key << "material" << YAML::Value << s.materials.at(static_cast<std::size_t>(c.material)).name;
            key_num(out, "fraction", c.fraction);
            const SizeDistribution& z = c.size;
            out << YAML::Key << "size" << YAML::Value << YAML::BeginMap;
            out << YAML::Key << "distribution" << YAML::Value << size_law_name(z.law);
            switch (z.law) {
                case SizeLaw::monodisperse:
                    key_num(out, "diameter", z.diameter);
                    break;
                case SizeLaw::normal:
                    key_num(out, "mean", z.mean);
                    key_num(out, "std_dev", z.std_dev);
                    break;
                case SizeLaw::lognormal:
                    key_num(out, "median", z.median);
                    key_num(out, "sigma", z.sigma);
                    break;
                case SizeLaw::table:
                    out << YAML::Key << "table" << YAML::Value << YAML::BeginSeq;
                    for (const auto& [d, f] : z.table) out << YAML::BeginSeq << num(d) << num(f) << YAML::EndSeq;
                    out << YAML::EndSeq;
                    break;
            }
            if (!plain_zero(z.min_diameter)) key_num(out, "min", z.min_diameter);
            if (z.max_diameter != std::numeric_limits<real>::infinity()) key_num(out, "max", z.max_diameter);
            out << YAML::EndMap << YAML::EndMap;
        }
        out << YAML::EndSeq << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

}  // namespace writer_detail

std::string leading_comments(const std::string& text) {
    std::string out;
    std::size_t kept = 0;  // length of `out` up to its last comment line
    for (std::size_t begin = 0; begin < text.size();) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        const std::string line = text.substr(begin, end - begin);
        const std::size_t k = line.find_first_not_of(" \t\r");
        if (k != std::string::npos && line[k] != '#') break;
        out += line + "\n";
        if (k != std::string::npos) kept = out.size();
        begin = end + 1;
    }
    out.resize(kept);
    return out;
}

std::string write_scene_yaml(const Scene& scene, const WriteOptions& options) {
    using namespace writer_detail;
    YAML::Emitter out;
    out.SetIndent(2);
    out << YAML::BeginMap;
    // The reader's order, which is also the order the sections depend on each other.
    write_simulation(out, scene);
    write_gravity(out, scene);
    write_materials(out, scene);
    write_interactions(out, scene);
    write_models(out, scene);
    write_contact_detection(out, scene);
    write_domain(out, scene);
    write_volumes(out, scene);
    write_mixtures(out, scene);
    write_particles(out, scene);
    write_walls(out, scene);
    write_bonds(out, scene);
    write_inflows(out, scene);
    write_monitors(out, scene);
    write_collisions(out, scene);
    out << YAML::EndMap;
    if (!out.good()) throw std::logic_error("scene writer: YAML emitter error: " + out.GetLastError());
    std::string text = leading_comments(options.original_text);
    for (const std::string& line : options.header) text += "# " + line + "\n";
    text += out.c_str();
    text += "\n";
    return text;
}

void save_scene(const Scene& scene, const std::string& path, const WriteOptions& options) {
    const std::string text = write_scene_yaml(scene, options);
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) throw InputError(path, 0, "", std::string("cannot write the scene file: ") + std::strerror(errno));
    file << text;
    file.close();
    if (!file) throw InputError(path, 0, "", "cannot write the scene file (disk full?)");
}

}  // namespace kiesel::io
