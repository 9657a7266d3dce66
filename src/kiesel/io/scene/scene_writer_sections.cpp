// The scene writer's sections of many items: particles, walls (meshes and motion programs), bonds
// and inflows. Particles and bonds of the scene are written one by one (a `list` block each),
// whatever blocks made them; the particles and bonds an inflow reserved are written with the
// inflow (its `insertions`), not in those lists.
#include <stdexcept>

#include "kiesel/io/scene/scene_writer_detail.hpp"

namespace kiesel::io::writer_detail {
namespace {

const std::string& material_name(const Scene& s, int m) { return s.materials.at(static_cast<std::size_t>(m)).name; }

bool identity(const Quat& q) { return q.w == 1 && plain_zero(q.x) && plain_zero(q.y) && plain_zero(q.z); }

void rates(YAML::Emitter& out, const MotionRates& r) {
    if (!plain_zero(r.velocity)) key_vec(out, "velocity", r.velocity);
    if (!plain_zero(r.angular_velocity)) key_vec(out, "angular_velocity", r.angular_velocity);
    key_vec(out, "rotation_center", r.rotation_center);
}

void time_table(YAML::Emitter& out, const TimeTable& t) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& [time, value] : t.points) out << YAML::BeginSeq << num(time) << num(value) << YAML::EndSeq;
    out << YAML::EndSeq;
}

void motion(YAML::Emitter& out, const WallMotion& m) {
    out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
    switch (m.kind) {
        case WallMotion::Kind::Constant:
            break;  // not reached: a constant motion is the wall's velocity and angular_velocity
        case WallMotion::Kind::Intervals:
            out << YAML::Key << "intervals" << YAML::Value << YAML::BeginSeq;
            for (const TimeInterval& in : m.intervals) {
                out << YAML::Flow << YAML::BeginMap;
                key_num(out, "start", in.start);
                if (in.end != std::numeric_limits<double>::infinity()) key_num(out, "end", in.end);
                rates(out, in.rates);
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
            break;
        case WallMotion::Kind::ForceIntervals:
            out << YAML::Key << "force_intervals" << YAML::Value << YAML::BeginMap << YAML::Key << "axis"
                << YAML::Value;
            axis(out, m.force_axis);
            out << YAML::Key << "intervals" << YAML::Value << YAML::BeginSeq;
            for (const ForceInterval& in : m.force_intervals) {
                out << YAML::Flow << YAML::BeginMap;
                rates(out, in.rates);
                if (in.limit != ForceInterval::Limit::None) {
                    out << YAML::Key << "until" << YAML::Value << YAML::BeginMap;
                    key_num(out, in.limit == ForceInterval::Limit::Above ? "force_above" : "force_below", in.force);
                    out << YAML::EndMap;
                }
                out << YAML::EndMap;
            }
            out << YAML::EndSeq << YAML::EndMap;
            break;
        case WallMotion::Kind::Servo: {
            const ServoMotion& s = m.servo;
            out << YAML::Key << "servo" << YAML::Value << YAML::BeginMap << YAML::Key << "axis" << YAML::Value;
            axis(out, s.axis);
            out << YAML::Key << (s.stress ? "target_stress" : "target_force") << YAML::Value;
            time_table(out, s.target);
            key_num(out, "gain", s.gain);
            key_num(out, "max_speed", s.max_speed);
            if (s.stress) key_num(out, "area", s.area);  // the projected area, as the reader computed it
            out << YAML::EndMap;
            break;
        }
        case WallMotion::Kind::Free: {
            const FreeMotion& f = m.free;
            out << YAML::Key << "free" << YAML::Value << YAML::BeginMap;
            key_num(out, "mass", f.mass);
            if (f.translate[0] || f.translate[1] || f.translate[2]) {
                out << YAML::Key << "translate" << YAML::Value << YAML::Flow << YAML::BeginSeq;
                for (int a = 0; a < 3; ++a)
                    if (f.translate[a]) out << std::string(1, static_cast<char>('x' + a));
                out << YAML::EndSeq;
            }
            if (f.rotate) {
                out << YAML::Key << "rotation_axis" << YAML::Value;
                axis(out, f.rotation_axis);
                key_num(out, "moment_of_inertia", f.moment_of_inertia);
                key_num(out, "angular_velocity", f.initial_angular_velocity);
            }
            key_vec(out, "external_force", f.external_force);
            key_vec(out, "velocity", f.initial_velocity);
            out << YAML::EndMap;
            break;
        }
    }
    out << YAML::EndMap;
}

}  // namespace

void write_particles(YAML::Emitter& out, const Scene& s) {
    // The inflows' reserved particles are the scene's last ones, one inflow after the other.
    const std::size_t n = first_reserved_particle(s);
    std::size_t reserved = 0;
    for (const InflowSpec& in : s.inflows) reserved += in.particle_count();
    if (n + reserved != s.particles.size())
        throw std::invalid_argument(fmt::format(
            "the scene has {} particles after the first one an inflow reserved ({}), but its inflows reserve {}: "
            "particles added after an inflow's cannot be written",
            s.particles.size() - n, n, reserved));
    if (n == 0) return;
    out << YAML::Key << "particles" << YAML::Value << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "list"
        << YAML::Value << YAML::BeginMap << YAML::Key << "items" << YAML::Value << YAML::BeginSeq;
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleInit& p = s.particles[i];
        if (!plain_zero(p.insert_time))
            throw std::invalid_argument(fmt::format("particle {} has an insert time but belongs to no inflow", i));
        out << YAML::Flow << YAML::BeginMap;
        key_vec(out, "position", p.position);
        if (!plain_zero(p.velocity)) key_vec(out, "velocity", p.velocity);
        if (!plain_zero(p.angular_velocity)) key_vec(out, "angular_velocity", p.angular_velocity);
        if (!identity(p.orientation))
            out << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginSeq << num(p.orientation.w)
                << num(p.orientation.x) << num(p.orientation.y) << num(p.orientation.z) << YAML::EndSeq;
        key_num(out, "radius", p.radius);
        if (p.contact_radius != p.radius) key_num(out, "contact_radius", p.contact_radius);
        out << YAML::Key << "material" << YAML::Value << material_name(s, p.material);
        if (p.temperature > 0) key_num(out, "temperature", p.temperature);  // 0: the scene's initial_temperature
        out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
}

void write_walls(YAML::Emitter& out, const Scene& s) {
    if (s.walls.empty()) return;
    out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
    for (const WallSpec& w : s.walls) {
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << w.name;
        out << YAML::Key << "material" << YAML::Value << material_name(s, w.material);
        if (w.motion.kind == WallMotion::Kind::Constant) {
            if (!plain_zero(w.velocity)) key_vec(out, "velocity", w.velocity);
            if (!plain_zero(w.angular_velocity)) key_vec(out, "angular_velocity", w.angular_velocity);
        } else if (!plain_zero(w.velocity) || !plain_zero(w.angular_velocity)) {
            throw std::invalid_argument("wall '" + w.name + "' has a motion program and a constant velocity");
        }
        key_vec(out, "rotation_center", w.rotation_center);
        if (w.motion.kind != WallMotion::Kind::Constant) motion(out, w.motion);
        out << YAML::Key << "mesh" << YAML::Value;
        mesh(out, w.mesh);
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

void write_bonds(YAML::Emitter& out, const Scene& s) {
    const std::size_t n = first_reserved_bond(s);
    std::size_t reserved = 0;
    for (const InflowSpec& in : s.inflows) reserved += in.count() * in.bonds_per_unit;
    if (n + reserved != s.bonds.size())
        throw std::invalid_argument(fmt::format(
            "the scene has {} bonds after the first one an inflow reserved ({}), but its inflows reserve {}: "
            "bonds added after an inflow's cannot be written",
            s.bonds.size() - n, n, reserved));
    if (n == 0) return;
    out << YAML::Key << "bonds" << YAML::Value << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "list" << YAML::Value
        << YAML::BeginMap << YAML::Key << "items" << YAML::Value << YAML::BeginSeq;
    for (std::size_t k = 0; k < n; ++k) {
        const BondSpec& b = s.bonds[k];
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "particles" << YAML::Value << YAML::Flow << YAML::BeginSeq
            << b.i << b.j << YAML::EndSeq;
        key_num(out, "diameter", b.diameter);
        key_num(out, "initial_length", b.initial_length);
        out << YAML::Key << "material" << YAML::Value << material_name(s, b.material) << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
}

void write_inflows(YAML::Emitter& out, const Scene& s) {
    if (s.inflows.empty()) return;
    out << YAML::Key << "inflow" << YAML::Value << YAML::BeginSeq;
    std::size_t next = first_reserved_particle(s);
    for (const InflowSpec& in : s.inflows) {
        // The reader reserves each inflow's slots after those before it.
        if (in.first != next)
            throw std::invalid_argument("inflow '" + in.name +
                                        "' does not reserve the particles after the last inflow's");
        next += in.particle_count();
        if (s.volume_index(in.volume.name) < 0)
            throw std::invalid_argument("inflow '" + in.name + "' goes into volume '" + in.volume.name +
                                        "', which the scene does not hold");
        const std::size_t unit = in.unit_size();
        out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << in.name;
        out << YAML::Key << "volume" << YAML::Value << in.volume.name;
        out << YAML::Key << "seed" << YAML::Value << fmt::format("{}", in.seed);
        out << YAML::Key << "max_tries" << YAML::Value << in.max_tries;
        out << YAML::Key << "insertions" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "steps" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const std::uint64_t k : in.steps) out << fmt::format("{}", k);
        out << YAML::EndSeq;
        if (!in.body.empty()) {
            out << YAML::Key << "body" << YAML::Value << YAML::BeginSeq;
            for (const Vec3& b : in.body) vec(out, b);
            out << YAML::EndSeq;
        }
        out << YAML::Key << "particles" << YAML::Value << YAML::BeginSeq;
        for (std::size_t k = 0; k < in.particle_count(); ++k) {
            const ParticleInit& p = s.particles[in.first + k];
            out << YAML::Flow << YAML::BeginMap;
            key_num(out, "radius", p.radius);
            if (p.contact_radius != p.radius) key_num(out, "contact_radius", p.contact_radius);
            out << YAML::Key << "material" << YAML::Value << material_name(s, p.material);
            if (!plain_zero(p.velocity)) key_vec(out, "velocity", p.velocity);
            if (!plain_zero(p.angular_velocity)) key_vec(out, "angular_velocity", p.angular_velocity);
            if (p.temperature > 0) key_num(out, "temperature", p.temperature);
            out << YAML::EndMap;
        }
        out << YAML::EndSeq;
        if (in.bonds_per_unit > 0) {
            // Every agglomerate of the inflow has the bonds of the first, shifted: written once.
            out << YAML::Key << "bonds" << YAML::Value << YAML::BeginSeq;
            for (std::size_t k = 0; k < in.bonds_per_unit; ++k) {
                const BondSpec& b = s.bonds.at(in.first_bond + k);
                const auto base = static_cast<int>(in.first);
                for (std::size_t u = 1; u < in.count(); ++u) {
                    const BondSpec& c = s.bonds.at(in.first_bond + u * in.bonds_per_unit + k);
                    const auto shift = static_cast<int>(u * unit);
                    if (c.i != b.i + shift || c.j != b.j + shift || c.diameter != b.diameter ||
                        c.initial_length != b.initial_length || c.material != b.material)
                        throw std::invalid_argument("inflow '" + in.name +
                                                    "': its agglomerates' bonds differ, the inflow cannot be written");
                }
                out << YAML::Flow << YAML::BeginMap << YAML::Key << "particles" << YAML::Value << YAML::Flow
                    << YAML::BeginSeq << b.i - base << b.j - base << YAML::EndSeq;
                key_num(out, "diameter", b.diameter);
                key_num(out, "initial_length", b.initial_length);
                out << YAML::Key << "material" << YAML::Value << material_name(s, b.material) << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }
        out << YAML::EndMap << YAML::EndMap;
    }
    out << YAML::EndSeq;
}

// The monitors as the scene gives them: the reader keeps the section as YAML for the run library's
// spec parser (Scene::MonitorsSection), so it is written back as read, its entries unchecked here.
void write_monitors(YAML::Emitter& out, const Scene& s) {
    if (s.monitors.empty()) return;
    const YAML::Node root = YAML::Load(s.monitors.yaml);
    out << YAML::Key << "monitors" << YAML::Value << root["monitors"];
}

}  // namespace kiesel::io::writer_detail
