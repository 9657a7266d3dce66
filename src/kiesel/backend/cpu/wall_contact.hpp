#pragma once
#include <array>
#include <cstdint>

#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::backend {

// One candidate contact of a particle with a wall triangle.
struct WallTouch {
    std::uint32_t slot;      // index in the particle's wall list
    std::uint32_t triangle;  // global triangle id
    Vec3 point;              // closest point on the triangle
    real distance;           // from the particle centre to `point`
    geometry::Feature feature;
    std::uint32_t feature_vertices[2];  // global vertex ids of the edge / vertex (second unused for a vertex)
    bool kept;
};

// Fills `t` if the particle (centre p, radius r) overlaps triangle `tri`.
KIESEL_HDI bool touch_triangle(const Vec3& p, real r, const Vec3* vertices, const std::array<std::uint32_t, 3>& tri,
                               WallTouch& t) {
    const geometry::ClosestPoint cp =
        geometry::closest_point_on_triangle(p, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    const real d2 = norm2(p - cp.point);
    if (d2 >= r * r) return false;
    t.point = cp.point;
    t.distance = sqrt(d2);
    t.feature = cp.feature;
    if (cp.feature == geometry::Feature::Edge) {
        t.feature_vertices[0] = tri[cp.index];
        t.feature_vertices[1] = tri[(cp.index + 1) % 3];
    } else {
        t.feature_vertices[0] = t.feature_vertices[1] = tri[cp.index];
    }
    return true;
}

KIESEL_HDI bool triangle_has_vertex(const std::array<std::uint32_t, 3>& tri, std::uint32_t v) {
    return tri[0] == v || tri[1] == v || tri[2] == v;
}

// Uniqueness rule: a sphere touching a flat or convex part of a mesh feels
// one contact. Face contacts always count. An edge or vertex contact is a
// true contact only if it is a local minimum of the distance over the
// surface: it is dropped when a triangle sharing a vertex with that feature
// reaches closer, and when the same point is seen from several triangles,
// only a face or else the lowest triangle id keeps it. Distinct points at
// equal distance (a concave corner) remain distinct contacts.
KIESEL_HDI void apply_uniqueness_rule(WallTouch* touches, int count, const std::array<std::uint32_t, 3>* triangles,
                                      real tolerance) {
    for (int a = 0; a < count; ++a) {
        WallTouch& t = touches[a];
        t.kept = true;
        if (t.feature == geometry::Feature::Face) continue;
        for (int b = 0; b < count && t.kept; ++b) {
            if (b == a) continue;
            const WallTouch& o = touches[b];
            const auto& tri = triangles[o.triangle];
            if (!triangle_has_vertex(tri, t.feature_vertices[0]) && !triangle_has_vertex(tri, t.feature_vertices[1]))
                continue;
            if (o.distance < t.distance - tolerance) {
                t.kept = false;
            } else if (norm2(o.point - t.point) <= tolerance * tolerance &&
                       (o.feature == geometry::Feature::Face || o.triangle < t.triangle)) {
                t.kept = false;  // the same point seen from another triangle
            }
        }
    }
}

// Contact state of a particle with a wall point. The arm runs from the
// centre to the wall surface.
KIESEL_HDI models::ContactState wall_contact_state(const WallTouch& t, const Vec3& p, const Vec3& v, const Vec3& w,
                                                  real r, real m, const Vec3& wall_velocity,
                                                  const Vec3& wall_angular_velocity, const Vec3& face_normal) {
    models::ContactState c;
    c.normal = t.distance > 1e-12 * r ? (p - t.point) * (1 / t.distance) : face_normal;
    c.overlap = r - t.distance;
    c.rel_velocity = v - t.distance * cross(w, c.normal) - wall_velocity;
    c.rel_angular_velocity = w - wall_angular_velocity;
    c.r_eff = r;
    c.m_eff = m;
    return c;
}

}  // namespace kiesel::backend
