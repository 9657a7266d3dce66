#include "kiesel/sim/wall_set.hpp"

#include <algorithm>

namespace kiesel::sim {

WallSet::WallSet(const std::vector<WallSpec>& walls) {
    for (std::size_t w = 0; w < walls.size(); ++w) {
        const WallSpec& spec = walls[w];
        Motion m;
        m.velocity = spec.velocity;
        m.angular_velocity = spec.angular_velocity;
        m.centre = m.centre_now = spec.rotation_center;
        m.material = spec.material;
        m.first_vertex = static_cast<std::uint32_t>(initial_vertices_.size());
        m.vertex_count = static_cast<std::uint32_t>(spec.mesh.vertices.size());
        m.moving = norm2(m.velocity) > 0 || norm2(m.angular_velocity) > 0;
        m.first_triangle = static_cast<std::uint32_t>(triangles_.size());
        m.triangle_count = static_cast<std::uint32_t>(spec.mesh.triangles.size());
        for (const Vec3& v : spec.mesh.vertices) {
            initial_vertices_.push_back(v);
            m.reach = std::max(m.reach, norm(v - m.centre));
        }
        for (const auto& t : spec.mesh.triangles) {
            triangles_.push_back({t[0] + m.first_vertex, t[1] + m.first_vertex, t[2] + m.first_vertex});
            triangle_wall_.push_back(static_cast<std::uint32_t>(w));
        }
        motion_.push_back(m);
        wall_material_.push_back(m.material);
        wall_velocity_.push_back(m.velocity);
        wall_angular_velocity_.push_back(m.angular_velocity);
        wall_centre_.push_back(m.centre);
    }
    vertices_ = initial_vertices_;
    normals_.resize(triangles_.size());
    plane_offsets_.resize(triangles_.size());
    update_planes(0, triangles_.size());
    states_.assign(motion_.size(), WallState{});
    move_to(0.0);
}

void WallSet::update_planes(std::size_t first_triangle, std::size_t end_triangle) {
    for (std::size_t t = first_triangle; t < end_triangle; ++t) {
        const auto& tri = triangles_[t];
        const Vec3 a = vertices_[tri[0]];
        const Vec3 n = cross(vertices_[tri[1]] - a, vertices_[tri[2]] - a);
        const real len = norm(n);
        normals_[t] = len > 0 ? n / len : Vec3{0, 0, 1};
        plane_offsets_[t] = dot(normals_[t], a);
    }
}

void WallSet::move_to(double time) {
    for (std::size_t w = 0; w < motion_.size(); ++w) {
        Motion& m = motion_[w];
        WallState& s = states_[w];
        s.velocity = m.velocity;
        s.angular_velocity = m.angular_velocity;
        if (!m.moving) continue;
        s.offset = m.velocity * time;
        s.rotation = from_rotation_vector(m.angular_velocity * time);
        m.centre_now = m.centre + s.offset;
        wall_centre_[w] = m.centre_now;
        for (std::uint32_t k = m.first_vertex; k < m.first_vertex + m.vertex_count; ++k)
            vertices_[k] = m.centre_now + rotate(s.rotation, initial_vertices_[k] - m.centre);
        update_planes(m.first_triangle, m.first_triangle + m.triangle_count);
    }
}

real WallSet::max_displacement(double t0, double t1) const {
    real d = 0;
    const real dt = static_cast<real>(t1 - t0);
    for (const Motion& m : motion_)
        if (m.moving) d = std::max(d, (norm(m.velocity) + norm(m.angular_velocity) * m.reach) * dt);
    return d;
}

std::vector<WallState> WallSet::states() const { return states_; }

void copy_reactions(const std::vector<WallState>& from, std::vector<WallState>& to) {
    for (std::size_t w = 0; w < to.size() && w < from.size(); ++w) {
        to[w].force = from[w].force;
        to[w].torque = from[w].torque;
    }
}

}  // namespace kiesel::sim
