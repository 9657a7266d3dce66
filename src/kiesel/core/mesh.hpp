#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/core/vec3.hpp"

namespace kiesel {

// Indexed triangle mesh, data only (the Scene holds one per wall; the operations on it are in
// geometry/triangle_mesh.hpp). Vertices are welded (shared between triangles), so that triangles
// touching at an edge or vertex share its indices: the particle-wall uniqueness rule relies on
// that to recognise shared features.
struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    std::size_t size() const { return triangles.size(); }
};

}  // namespace kiesel
