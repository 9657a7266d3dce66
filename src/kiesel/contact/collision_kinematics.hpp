#pragma once
// The relative motion of a contact for the collision records (sim/collision_tracker.hpp): the
// contact normal and the relative velocity of the contact points, by the expressions the force
// routines use (pair_contact.hpp's evaluate_pair, wall_contact.hpp's wall_contact_state), here
// for a state after a step. Shared by both engines' sample_contacts, so their samples are equal.
#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/hd.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/geometry/triangle_distance.hpp"

namespace kiesel::contact {

struct ContactKinematics {
    Vec3 normal;        // unit, from j (or the wall point) to i
    Vec3 rel_velocity;  // m/s, i's contact point relative to j's (or the wall's)
};

// Particles i and j (xj, vj already at the image nearest to i), physical radii ri, rj.
KIESEL_HDI ContactKinematics pair_kinematics(const Vec3& xi, const Vec3& xj, const Vec3& vi, const Vec3& vj,
                                             const Vec3& wi, const Vec3& wj, real ri, real rj) {
    const Vec3 d = xi - xj;
    const real dist = sqrt(norm2(d));
    ContactKinematics k;
    k.normal = dist > 0 ? d * (1 / dist) : Vec3{0, 0, 1};
    const real overlap = ri + rj - dist;
    const real arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
    k.rel_velocity = vi - vj - cross(arm_i * wi + arm_j * wj, k.normal);
    return k;
}

// Particle (centre x, velocity v, spin w, radius r) and triangle `tri` of the walls `g`.
KIESEL_HDI ContactKinematics wall_kinematics(const Vec3& x, const Vec3& v, const Vec3& w, real r,
                                             const WallGeometryView& g, std::uint32_t tri) {
    const auto& t = g.triangles[tri];
    const Vec3 cp = geometry::closest_point_on_triangle(x, g.vertices[t[0]], g.vertices[t[1]], g.vertices[t[2]]).point;
    const real dist = sqrt(norm2(x - cp));
    const std::uint32_t wall = g.triangle_wall[tri];
    ContactKinematics k;
    k.normal = dist > 1e-12 * r ? (x - cp) * (1 / dist) : g.normals[tri];
    const Vec3 wall_v = g.wall_velocity[wall] + cross(g.wall_angular_velocity[wall], cp - g.wall_centre[wall]);
    k.rel_velocity = v - dist * cross(w, k.normal) - wall_v;
    return k;
}

}  // namespace kiesel::contact
