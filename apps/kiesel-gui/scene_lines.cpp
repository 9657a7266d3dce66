#include "scene_lines.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "kiesel/sim/box_motion.hpp"
#include "view_data.hpp"

namespace kiesel::gui {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDashes = 12;  // per periodic edge: long enough to read as dashed at any zoom

void segment(std::vector<float>& out, const Vec3& p, const Vec3& q) {
    out.insert(out.end(), {float(p.x), float(p.y), float(p.z), float(q.x), float(q.y), float(q.z)});
}

// A circle about `c` in the plane spanned by the unit vectors u, w.
void circle(std::vector<float>& out, const Vec3& c, const Vec3& u, const Vec3& w, double r, int segments) {
    for (int k = 0; k < segments; ++k) {
        const double a0 = 2 * kPi * k / segments, a1 = 2 * kPi * (k + 1) / segments;
        segment(out, c + r * (std::cos(a0) * u + std::sin(a0) * w), c + r * (std::cos(a1) * u + std::sin(a1) * w));
    }
}

}  // namespace

DomainLines domain_lines(const Domain& domain, double time) {
    const PeriodicBox box = sim::box_at(domain, time);
    DomainLines out;
    out.lo = box.lo;
    out.hi = box.lo + box.length;
    auto corner = [&](int k) {
        return Vec3{k & 1 ? out.hi.x : out.lo.x, k & 2 ? out.hi.y : out.lo.y, k & 4 ? out.hi.z : out.lo.z};
    };
    for (int a = 0; a < 8; ++a)
        for (int axis = 0; axis < 3; ++axis) {
            const int bit = 1 << axis;
            if (a & bit) continue;  // each edge once: from its corner with that coordinate low
            const Vec3 p = corner(a), q = corner(a | bit);
            // The edge along `axis` bounds one face normal to each of the two other axes.
            const bool periodic = domain.periodic[(axis + 1) % 3] || domain.periodic[(axis + 2) % 3];
            if (!periodic) {
                segment(out.solid, p, q);
                continue;
            }
            for (int d = 0; d < kDashes; ++d) {
                // Dash d covers [2d, 2d + 1] of 2 kDashes - 1 equal parts: both ends are dashes.
                const double s0 = double(2 * d) / (2 * kDashes - 1), s1 = double(2 * d + 1) / (2 * kDashes - 1);
                segment(out.periodic, p + s0 * (q - p), p + s1 * (q - p));
            }
        }
    return out;
}

std::vector<float> volume_lines(const VolumeSpec& v, int segments) {
    std::vector<float> out;
    switch (v.shape) {
        case VolumeShape::box:
            out = box_lines(v.min, v.max);
            break;
        case VolumeShape::cylinder: {
            const Vec3 a = v.axis / std::sqrt(dot(v.axis, v.axis));
            // Any unit vector normal to the axis, then the third of the right-handed set.
            const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
            Vec3 u = cross(a, helper);
            u = u / std::sqrt(dot(u, u));
            const Vec3 w = cross(a, u);
            const Vec3 top = v.base + v.height * a;
            circle(out, v.base, u, w, v.radius, segments);
            circle(out, top, u, w, v.radius, segments);
            for (const Vec3& side : {u, w, -u, -w}) segment(out, v.base + v.radius * side, top + v.radius * side);
            break;
        }
        case VolumeShape::sphere:
            circle(out, v.center, {1, 0, 0}, {0, 1, 0}, v.radius, segments);
            circle(out, v.center, {0, 1, 0}, {0, 0, 1}, v.radius, segments);
            circle(out, v.center, {0, 0, 1}, {1, 0, 0}, v.radius, segments);
            break;
        case VolumeShape::mesh: {
            std::set<std::pair<unsigned, unsigned>> edges;  // a closed mesh shares each edge between two triangles
            for (const auto& t : v.mesh.triangles)
                for (int k = 0; k < 3; ++k) {
                    const unsigned i = t[k], j = t[(k + 1) % 3];
                    if (edges.insert({std::min(i, j), std::max(i, j)}).second)
                        segment(out, v.mesh.vertices[i], v.mesh.vertices[j]);
                }
            break;
        }
    }
    return out;
}

std::vector<float> all_volume_lines(const std::vector<VolumeSpec>& volumes) {
    std::vector<float> out;
    for (const VolumeSpec& v : volumes) {
        const std::vector<float> lines = volume_lines(v);
        out.insert(out.end(), lines.begin(), lines.end());
    }
    return out;
}

}  // namespace kiesel::gui
