#pragma once
// Every field of a Scene as text, one line per value, numbers in their shortest exact form (so two
// dumps are equal exactly when the fields are bit for bit equal): what the scene writer's
// round-trip tests compare. Left out: what describes where a scene came from, not the scene
// (source_file, source_text, libraries, warnings, generated; docs/scene.md "Saving scenes").
//
// The static_asserts below fail to compile when a struct gains a field: add the field here AND to
// the scene writer (src/kiesel/io/scene/scene_writer*.cpp), then update the size.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::test {

static_assert(sizeof(Scene) == 864, "Scene changed: dump and write the new field (tests/io/scene_dump.hpp)");
static_assert(sizeof(ParticleInit) == 144, "ParticleInit changed: dump and write the new field");
static_assert(sizeof(WallSpec) == 424, "WallSpec changed: dump and write the new field");
static_assert(sizeof(WallMotion) == 264, "WallMotion changed: dump and write the new field");
static_assert(sizeof(Material) == 104, "Material changed: dump and write the new field");
static_assert(sizeof(InflowSpec) == 344, "InflowSpec changed: dump and write the new field");
static_assert(sizeof(VolumeSpec) == 224, "VolumeSpec changed: dump and write the new field");
static_assert(sizeof(Domain) == 104, "Domain changed: dump and write the new field");
static_assert(sizeof(BondSpec) == 32, "BondSpec changed: dump and write the new field");
static_assert(sizeof(SizeDistribution) == 88, "SizeDistribution changed: dump and write the new field");

namespace dump_detail {

inline std::string n(double v) { return fmt::format("{}", v); }
inline std::string v3(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }
inline std::string mesh(const TriangleMesh& m) {
    std::string s = fmt::format("{} vertices:", m.vertices.size());
    for (const Vec3& v : m.vertices) s += " " + v3(v);
    s += fmt::format("; {} triangles:", m.triangles.size());
    for (const auto& t : m.triangles) s += fmt::format(" [{} {} {}]", t[0], t[1], t[2]);
    return s;
}
inline std::string rates(const MotionRates& r) {
    return "v " + v3(r.velocity) + " w " + v3(r.angular_velocity) + " c " + v3(r.rotation_center);
}
inline std::string correlation(const Correlation& c) {
    std::string s = fmt::format("pieces {} table {}:", c.pieces, c.table_points);
    for (int k = 0; k < c.pieces; ++k) {
        const CorrelationPiece& p = c.piece[k];
        s += fmt::format(" (law {} [{}, {}] c", static_cast<int>(p.law), p.t_min, p.t_max);
        for (double x : p.c) s += " " + n(x);
        s += ")";
    }
    for (int k = 0; k < c.table_points; ++k) s += fmt::format(" ({}, {})", c.table_t[k], c.table_v[k]);
    return s;
}
inline std::string volume(const VolumeSpec& v) {
    return fmt::format("{} shape {} min {} max {} base {} axis {} center {} r {} h {} mesh {}", v.name,
                       static_cast<int>(v.shape), v3(v.min), v3(v.max), v3(v.base), v3(v.axis), v3(v.center),
                       n(v.radius), n(v.height), mesh(v.mesh));
}
inline std::string models(const std::vector<ModelSpec>& ms) {
    std::string s;
    for (const ModelSpec& m : ms) {
        s += " " + m.name + "{";
        for (const auto& [k, v] : m.parameters) s += k + "=" + n(v) + " ";
        s += "}";
    }
    return s;
}

}  // namespace dump_detail

inline std::string dump_scene(const Scene& s) {
    using namespace dump_detail;
    std::string o;
    const auto line = [&](const std::string& key, const std::string& value) { o += key + ": " + value + "\n"; };
    line("simulation", fmt::format("dt {} end {} save {} seed {} T0 {} device {} orientations {} stop {} {}",
                                   s.time_step, s.end_time, s.save_interval, s.seed, s.initial_temperature, s.device,
                                   s.orientations, s.stop.broken_bonds, s.stop.broken_bond_fraction));
    line("gravity", v3(s.gravity));
    for (const Material& m : s.materials) {
        std::string p;
        for (const auto& [k, v] : m.properties) p += " " + k + "=" + n(v);
        line("material",
             fmt::format("{} rho {} E {} nu {}{}", m.name, m.density, m.youngs_modulus, m.poisson_ratio, p));
    }
    for (const auto& [name, laws] : s.material_laws)
        for (const auto& [key, law] : laws) line("law", name + "." + key + " " + correlation(law));
    const auto inter = [](const Interaction& x) {
        return fmt::format("e {} mu {} mur {}", x.restitution, x.sliding_friction, x.rolling_friction);
    };
    line("interactions.default", inter(s.interactions.fallback));
    for (const auto& [key, x] : s.interactions.pairs)
        line("interactions.pair", fmt::format("{} {} ", key.first, key.second) + inter(x));
    line("interactions.bonded_contact", s.bonded_contact ? "true" : "false");
    line("models.particle_particle", models(s.particle_particle));
    line("models.particle_wall", models(s.particle_wall));
    line("models.external_fields", models(s.external_fields));
    line("models.solid_bond", models(s.solid_bond));
    line("contact_detection", fmt::format("auto {} factor {}", s.detection.auto_skin, s.detection.skin_factor));
    const Domain& d = s.domain;
    line("domain", fmt::format("on {} min {} max {} periodic {}{}{} strain {} le {} {} {}", d.enabled, v3(d.min),
                               v3(d.max), d.periodic[0], d.periodic[1], d.periodic[2], v3(d.strain_rate), d.shear_axis,
                               d.gradient_axis, d.shear_rate));
    for (const VolumeSpec& v : s.volumes) line("volume", volume(v));
    for (const Mixture& m : s.mixtures) {
        std::string c;
        for (const MixtureComponent& x : m.components) {
            const SizeDistribution& z = x.size;
            c += fmt::format(" (mat {} f {} law {} d {} mean {} sd {} med {} sigma {} min {} max {} table", x.material,
                             x.fraction, static_cast<int>(z.law), z.diameter, z.mean, z.std_dev, z.median, z.sigma,
                             z.min_diameter, z.max_diameter);
            for (const auto& [a, b] : z.table) c += fmt::format(" {}:{}", a, b);
            c += ")";
        }
        line("mixture", fmt::format("{} basis {}{}", m.name, static_cast<int>(m.basis), c));
    }
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const ParticleInit& p = s.particles[i];
        line(fmt::format("particle {}", i),
             fmt::format("r {} cr {} mat {} x {} v {} w {} q [{}, {}, {}, {}] T {} t_in {}", p.radius, p.contact_radius,
                         p.material, v3(p.position), v3(p.velocity), v3(p.angular_velocity), p.orientation.w,
                         p.orientation.x, p.orientation.y, p.orientation.z, p.temperature, p.insert_time));
    }
    for (const WallSpec& w : s.walls) {
        const WallMotion& m = w.motion;
        std::string motion = fmt::format("kind {}", static_cast<int>(m.kind));
        for (const TimeInterval& in : m.intervals)
            motion += fmt::format(" [{}, {}] {}", in.start, in.end, rates(in.rates));
        motion += " force_axis " + v3(m.force_axis);
        for (const ForceInterval& in : m.force_intervals)
            motion += fmt::format(" ({} limit {} F {})", rates(in.rates), static_cast<int>(in.limit), in.force);
        const ServoMotion& sv = m.servo;
        motion += fmt::format(" servo axis {} stress {} gain {} vmax {} area {} target", v3(sv.axis), sv.stress,
                              sv.gain, sv.max_speed, sv.area);
        for (const auto& [t, v] : sv.target.points) motion += fmt::format(" {}:{}", t, v);
        const FreeMotion& f = m.free;
        motion += fmt::format(" free m {} tr {}{}{} rot {} axis {} I {} F {} v0 {} w0 {}", f.mass, f.translate[0],
                              f.translate[1], f.translate[2], f.rotate, v3(f.rotation_axis), f.moment_of_inertia,
                              v3(f.external_force), v3(f.initial_velocity), f.initial_angular_velocity);
        line("wall", fmt::format("{} mat {} v {} w {} c {} motion {} mesh {}", w.name, w.material, v3(w.velocity),
                                 v3(w.angular_velocity), v3(w.rotation_center), motion, mesh(w.mesh)));
    }
    for (const BondSpec& b : s.bonds)
        line("bond", fmt::format("{} {} d {} L0 {} mat {}", b.i, b.j, b.diameter, b.initial_length, b.material));
    for (const InflowSpec& in : s.inflows) {
        std::string steps, body;
        for (auto k : in.steps) steps += fmt::format(" {}", k);
        for (const Vec3& b : in.body) body += " " + v3(b);
        line("inflow",
             fmt::format("{} volume ({}) first {} seed {} tries {} first_bond {} bonds/unit {} steps{} body{}", in.name,
                         volume(in.volume), in.first, in.seed, in.max_tries, in.first_bond, in.bonds_per_unit, steps,
                         body));
    }
    line("collisions", fmt::format("pairs {} walls {} min_force {} min_speed {}", s.collisions.pairs,
                                   s.collisions.walls, s.collisions.min_normal_force, s.collisions.min_impact_speed));
    // The monitors by their content (the text's layout, file and first line say where they came from).
    if (!s.monitors.empty()) line("monitors", YAML::Dump(YAML::Load(s.monitors.yaml)["monitors"]));
    return o;
}

}  // namespace kiesel::test
