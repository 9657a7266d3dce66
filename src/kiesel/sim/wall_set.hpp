#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// All walls of a scene as one triangle soup with global vertex indices
// (triangles of different walls never share a vertex), moved rigidly in
// closed form from t = 0 so that positions do not drift with time.
class WallSet {
public:
    explicit WallSet(const std::vector<WallSpec>& walls);

    void move_to(double time);  // updates world vertices and wall states

    std::size_t wall_count() const { return motion_.size(); }
    std::size_t triangle_count() const { return triangles_.size(); }
    const std::vector<Vec3>& vertices() const { return vertices_; }
    const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }
    std::uint32_t wall_of(std::uint32_t triangle) const { return triangle_wall_[triangle]; }
    // Unit normal (right-hand rule) and the plane offset n.x of each triangle
    // now: a one-dot-product test rejects most candidates before the exact
    // closest-point search.
    const std::vector<Vec3>& normals() const { return normals_; }
    const std::vector<real>& plane_offsets() const { return plane_offsets_; }
    int material(std::size_t wall) const { return motion_[wall].material; }

    // Velocity of the wall's material point at p (world), now.
    Vec3 velocity_at(std::size_t wall, const Vec3& p) const {
        const Motion& m = motion_[wall];
        return m.velocity + cross(m.angular_velocity, p - m.centre_now);
    }
    Vec3 rotation_centre(std::size_t wall) const { return motion_[wall].centre_now; }
    const Vec3& angular_velocity(std::size_t wall) const { return motion_[wall].angular_velocity; }

    // Raw view for the contact routine (valid until the next move_to).
    contact::WallGeometryView view() const {
        return {vertices_.data(),      triangles_.data(),     normals_.data(),       plane_offsets_.data(),
                triangle_wall_.data(), wall_material_.data(), wall_velocity_.data(), wall_angular_velocity_.data(),
                wall_centre_.data()};
    }

    // Upper bound of how far any wall point moved between two times.
    real max_displacement(double t0, double t1) const;

    // Wall states for a frame; forces set by the simulator.
    std::vector<WallState> states() const;
    std::vector<WallState>& mutable_states() { return states_; }

private:
    struct Motion {
        Vec3 velocity, angular_velocity, centre, centre_now;
        real reach = 0;  // largest distance of a vertex from the rotation centre
        std::uint32_t first_vertex = 0, vertex_count = 0;
        std::uint32_t first_triangle = 0, triangle_count = 0;
        int material = 0;
        bool moving = false;
    };
    std::vector<Vec3> initial_vertices_, vertices_;
    std::vector<std::array<std::uint32_t, 3>> triangles_;
    std::vector<std::uint32_t> triangle_wall_;
    std::vector<Vec3> normals_;
    // Per wall, as arrays for the view.
    std::vector<std::int32_t> wall_material_;
    std::vector<Vec3> wall_velocity_, wall_angular_velocity_, wall_centre_;
    std::vector<real> plane_offsets_;
    void update_planes(std::size_t first_triangle, std::size_t end_triangle);
    std::vector<Motion> motion_;
    std::vector<WallState> states_;
};

// Forces and torques of `from`'s walls into `to` (a resumed run's state before its first
// step: the saved frame's reactions), wall by wall.
void copy_reactions(const std::vector<WallState>& from, std::vector<WallState>& to);

}  // namespace kiesel::sim
