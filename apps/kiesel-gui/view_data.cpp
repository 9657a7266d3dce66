#include "view_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kiesel/core/quat.hpp"

namespace kiesel::gui {

namespace {

double length(const Vec3& v) { return std::sqrt(dot(v, v)); }

std::uint32_t pack_rgba(const Rgb& c) {
    // Byte order r, g, b, a in memory on every platform this builds for (little endian).
    return std::uint32_t(c.r) | std::uint32_t(c.g) << 8 | std::uint32_t(c.b) << 16 | 0xff000000u;
}

std::string vec_text(const Vec3& v) {
    std::string s = "(";
    s += format_value(v.x);
    s += ", ";
    s += format_value(v.y);
    s += ", ";
    s += format_value(v.z);
    s += ")";
    return s;
}

// Ray-sphere: the nearer hit distance, or a negative number for none.
double hit_sphere(const Ray& ray, const Vec3& c, double r) {
    const Vec3 oc = ray.origin - c;
    const double b = dot(oc, ray.direction);
    const double disc = b * b - (dot(oc, oc) - r * r);
    if (disc < 0) return -1;
    const double s = std::sqrt(disc);
    const double t = -b - s;
    return t >= 0 ? t : -b + s;  // from inside: the far side
}

// Moller-Trumbore ray-triangle; a negative number for none.
double hit_triangle(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 p = cross(ray.direction, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-30) return -1;
    const Vec3 s = ray.origin - a;
    const double u = dot(s, p) / det;
    if (u < 0 || u > 1) return -1;
    const Vec3 q = cross(s, e1);
    const double v = dot(ray.direction, q) / det;
    if (v < 0 || u + v > 1) return -1;
    return dot(e2, q) / det;
}

}  // namespace

const std::vector<QuantityInfo>& quantities() {
    static const std::vector<QuantityInfo> list = {
        {Quantity::Material, "material", ""},
        {Quantity::Radius, "radius", "m"},
        {Quantity::Speed, "speed", "m/s"},
        {Quantity::VelocityX, "velocity x", "m/s"},
        {Quantity::VelocityY, "velocity y", "m/s"},
        {Quantity::VelocityZ, "velocity z", "m/s"},
        {Quantity::AngularSpeed, "angular speed", "rad/s"},
        {Quantity::Force, "force", "N"},
        {Quantity::ForceX, "force x", "N"},
        {Quantity::ForceY, "force y", "N"},
        {Quantity::ForceZ, "force z", "N"},
        {Quantity::Temperature, "temperature", "K"},
        {Quantity::PositionX, "position x", "m"},
        {Quantity::PositionY, "position y", "m"},
        {Quantity::PositionZ, "position z", "m"},
        {Quantity::Id, "id", ""},
    };
    return list;
}

const QuantityInfo& info(Quantity q) {
    for (const QuantityInfo& i : quantities())
        if (i.quantity == q) return i;
    return quantities().front();
}

std::vector<double> particle_values(Quantity q, const Frame& frame, const StaticParticles& particles) {
    const std::size_t n = frame.position.size();
    std::vector<double> v(n, std::numeric_limits<double>::quiet_NaN());
    auto each = [&](const std::vector<Vec3>& a, auto f) {
        if (a.size() == n)
            for (std::size_t i = 0; i < n; ++i) v[i] = f(a[i]);
    };
    switch (q) {
        case Quantity::Material:
            for (std::size_t i = 0; i < n && i < particles.material.size(); ++i) v[i] = particles.material[i];
            break;
        case Quantity::Radius:
            for (std::size_t i = 0; i < n && i < particles.radius.size(); ++i) v[i] = particles.radius[i];
            break;
        case Quantity::Speed:
            each(frame.velocity, length);
            break;
        case Quantity::VelocityX:
            each(frame.velocity, [](const Vec3& a) { return a.x; });
            break;
        case Quantity::VelocityY:
            each(frame.velocity, [](const Vec3& a) { return a.y; });
            break;
        case Quantity::VelocityZ:
            each(frame.velocity, [](const Vec3& a) { return a.z; });
            break;
        case Quantity::AngularSpeed:
            each(frame.angular_velocity, length);
            break;
        case Quantity::Force:
            each(frame.force, length);
            break;
        case Quantity::ForceX:
            each(frame.force, [](const Vec3& a) { return a.x; });
            break;
        case Quantity::ForceY:
            each(frame.force, [](const Vec3& a) { return a.y; });
            break;
        case Quantity::ForceZ:
            each(frame.force, [](const Vec3& a) { return a.z; });
            break;
        case Quantity::Temperature:
            if (frame.temperature.size() == n) std::copy(frame.temperature.begin(), frame.temperature.end(), v.begin());
            break;
        case Quantity::PositionX:
            each(frame.position, [](const Vec3& a) { return a.x; });
            break;
        case Quantity::PositionY:
            each(frame.position, [](const Vec3& a) { return a.y; });
            break;
        case Quantity::PositionZ:
            each(frame.position, [](const Vec3& a) { return a.z; });
            break;
        case Quantity::Id:
            for (std::size_t i = 0; i < n; ++i) v[i] = double(i);
            break;
    }
    return v;
}

Instances pack_instances(const Frame& frame, const StaticParticles& particles, const std::vector<double>& values,
                         const ColorMap& colors, const CutPlane& cut) {
    Instances out;
    const std::size_t n = std::min(frame.position.size(), particles.radius.size());
    out.center_radius.reserve(4 * n);
    out.rgba.reserve(n);
    out.ids.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i < frame.active.size() && !frame.active[i]) continue;
        const Vec3& p = frame.position[i];
        if (!cut.keeps(p)) continue;
        out.center_radius.insert(out.center_radius.end(),
                                 {float(p.x), float(p.y), float(p.z), float(particles.radius[i])});
        out.rgba.push_back(pack_rgba(colors.color(i < values.size() ? values[i] : std::nan(""))));
        out.ids.push_back(std::uint32_t(i));
    }
    return out;
}

Vec3 wall_point(const WallSpec& wall, const WallState& state, const Vec3& initial) {
    return rotate(state.rotation, initial - wall.rotation_center) + wall.rotation_center + state.offset;
}

WallMesh pack_walls(const std::vector<WallSpec>& walls, const std::vector<WallState>& states) {
    WallMesh out;
    out.first_vertex.push_back(0);
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const WallSpec& wall = walls[w];
        const WallState state = w < states.size() ? states[w] : WallState{};
        for (const auto& t : wall.mesh.triangles) {
            Vec3 p[3];
            for (int k = 0; k < 3; ++k) p[k] = wall_point(wall, state, wall.mesh.vertices[t[k]]);
            Vec3 nrm = cross(p[1] - p[0], p[2] - p[0]);
            const double len = length(nrm);
            nrm = len > 0 ? nrm / len : Vec3{0, 0, 1};
            for (const Vec3& v : p)
                out.vertices.insert(out.vertices.end(),
                                    {float(v.x), float(v.y), float(v.z), float(nrm.x), float(nrm.y), float(nrm.z)});
        }
        out.first_vertex.push_back(out.vertices.size() / 6);
    }
    return out;
}

std::vector<double> wall_force_magnitudes(const Frame& frame, std::size_t walls) {
    std::vector<double> out(walls, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t w = 0; w < walls && w < frame.walls.size(); ++w) out[w] = length(frame.walls[w].force);
    return out;
}

Range magnitude_range(const std::vector<double>& magnitudes) {
    double high = 0;
    for (double m : magnitudes)
        if (std::isfinite(m)) high = std::max(high, m);
    return high > 0 ? Range{0, high} : Range{0, 1};
}

Instances thin_instances(const Instances& in, std::size_t budget) {
    if (in.size() <= budget) return in;
    // Keep an id where its hash (splitmix64's finaliser: every bit of the id mixes into all of
    // the hash's) falls below budget / size of the 64-bit range.
    const double keep = double(budget) / double(in.size());
    const auto limit = std::uint64_t(keep * 18446744073709551615.0);
    Instances out;
    out.center_radius.reserve(4 * budget + 64);
    out.rgba.reserve(budget + 16);
    out.ids.reserve(budget + 16);
    for (std::size_t k = 0; k < in.size(); ++k) {
        std::uint64_t h = in.ids[k] + 0x9e3779b97f4a7c15ull;
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
        h ^= h >> 31;
        if (h >= limit) continue;
        const auto from = in.center_radius.begin() + std::ptrdiff_t(4 * k);
        out.center_radius.insert(out.center_radius.end(), from, from + 4);
        out.rgba.push_back(in.rgba[k]);
        out.ids.push_back(in.ids[k]);
    }
    return out;
}

std::vector<float> bond_lines(const std::vector<BondSpec>& bonds, const Frame& frame) {
    std::vector<float> out;
    const std::size_t n = frame.position.size();
    for (std::size_t b = 0; b < bonds.size(); ++b) {
        const auto i = std::size_t(bonds[b].i), j = std::size_t(bonds[b].j);
        if (i >= n || j >= n) continue;
        if (b < frame.bond_state.size() && frame.bond_state[b].broken) continue;
        if (i < frame.active.size() && (!frame.active[i] || !frame.active[j])) continue;
        const Vec3 &p = frame.position[i], &q = frame.position[j];
        out.insert(out.end(), {float(p.x), float(p.y), float(p.z), float(q.x), float(q.y), float(q.z)});
    }
    return out;
}

std::vector<float> box_lines(const Vec3& lo, const Vec3& hi) {
    std::vector<float> out;
    auto corner = [&](int k) { return Vec3{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z}; };
    for (int a = 0; a < 8; ++a)
        for (int bit : {1, 2, 4}) {
            if (a & bit) continue;  // each edge once: from the corner with that coordinate low
            const Vec3 p = corner(a), q = corner(a | bit);
            out.insert(out.end(), {float(p.x), float(p.y), float(p.z), float(q.x), float(q.y), float(q.z)});
        }
    return out;
}

void frame_bounds(const Frame& frame, const StaticParticles& particles, const WallMesh& walls, Vec3& lo, Vec3& hi) {
    const double inf = std::numeric_limits<double>::infinity();
    lo = {inf, inf, inf};
    hi = {-inf, -inf, -inf};
    auto grow = [&](const Vec3& p, double r) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k] - r);
            hi[k] = std::max(hi[k], p[k] + r);
        }
    };
    for (std::size_t i = 0; i < frame.position.size() && i < particles.radius.size(); ++i)
        if (i >= frame.active.size() || frame.active[i]) grow(frame.position[i], particles.radius[i]);
    for (std::size_t v = 0; v + 5 < walls.vertices.size(); v += 6)
        grow({walls.vertices[v], walls.vertices[v + 1], walls.vertices[v + 2]}, 0);
    if (!(lo.x <= hi.x)) lo = {0, 0, 0}, hi = {1, 1, 1};
}

std::optional<Pick> pick(const Ray& ray, const Instances& instances, const WallMesh& walls, const CutPlane& cut) {
    std::optional<Pick> best;
    for (std::size_t k = 0; k < instances.size(); ++k) {
        const float* c = &instances.center_radius[4 * k];
        const double t = hit_sphere(ray, {c[0], c[1], c[2]}, c[3]);
        if (t >= 0 && (!best || t < best->distance)) best = Pick{Pick::Kind::Particle, instances.ids[k], t};
    }
    for (std::size_t w = 0; w + 1 < walls.first_vertex.size(); ++w)
        for (std::size_t v = walls.first_vertex[w]; v < walls.first_vertex[w + 1]; v += 3) {
            const float* a = &walls.vertices[6 * v];
            const float* b = a + 6;
            const float* c = a + 12;
            const double t = hit_triangle(ray, {a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]});
            if (t < 0 || (best && t >= best->distance)) continue;
            if (!cut.keeps(ray.origin + t * ray.direction)) continue;  // the part the plane cuts away is not drawn
            best = Pick{Pick::Kind::Wall, w, t};
        }
    return best;
}

std::string describe_particle(std::size_t id, const Frame& frame, const StaticParticles& particles,
                              const std::vector<std::string>& material_names) {
    std::string s = "particle " + std::to_string(id) + "\n";
    if (id < particles.material.size()) {
        const int m = particles.material[id];
        s += "material: " + (m >= 0 && std::size_t(m) < material_names.size() ? material_names[m] : std::to_string(m)) +
             "\n";
    }
    if (id < particles.radius.size()) s += "radius: " + format_value(particles.radius[id]) + " m\n";
    if (id < frame.position.size()) s += "position: " + vec_text(frame.position[id]) + " m\n";
    if (id < frame.velocity.size())
        s += "velocity: " + vec_text(frame.velocity[id]) + " m/s (|v| " + format_value(length(frame.velocity[id])) +
             ")\n";
    if (id < frame.angular_velocity.size())
        s += "angular velocity: " + vec_text(frame.angular_velocity[id]) + " rad/s\n";
    if (id < frame.force.size())
        s += "force: " + vec_text(frame.force[id]) + " N (|F| " + format_value(length(frame.force[id])) + ")\n";
    if (id < frame.temperature.size()) s += "temperature: " + format_value(frame.temperature[id]) + " K\n";
    return s;
}

std::string describe_wall(std::size_t w, const std::vector<WallSpec>& walls, const Frame& frame) {
    std::string s = "wall " + std::to_string(w);
    if (w < walls.size() && !walls[w].name.empty()) s += " '" + walls[w].name + "'";
    s += "\n";
    if (w < walls.size()) s += "triangles: " + std::to_string(walls[w].mesh.size()) + "\n";
    if (w < frame.walls.size()) {
        const WallState& st = frame.walls[w];
        s += "offset: " + vec_text(st.offset) + " m\n";
        s += "velocity: " + vec_text(st.velocity) + " m/s\n";
        s += "force: " + vec_text(st.force) + " N (|F| " + format_value(length(st.force)) + ")\n";
        s += "torque: " + vec_text(st.torque) + " N m\n";
    }
    return s;
}

}  // namespace kiesel::gui
