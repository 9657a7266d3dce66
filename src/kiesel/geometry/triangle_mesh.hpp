#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/core/vec3.hpp"

namespace kiesel::geometry {

// Indexed triangle mesh. Vertices are welded (shared between triangles), so
// that triangles touching at an edge or vertex share its indices: the
// particle-wall uniqueness rule relies on that to recognise shared features.
struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    std::size_t size() const { return triangles.size(); }
};

// Merges vertices with bit-identical coordinates and drops degenerate
// (zero-area) triangles. STL files repeat every vertex per facet.
TriangleMesh weld(const std::vector<std::array<Vec3, 3>>& soup);

// Rigid transform helpers used by scene generators and moving walls.
void translate(TriangleMesh& mesh, const Vec3& offset);

}  // namespace kiesel::geometry
