#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/core/mesh.hpp"
#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::geometry {

// The mesh itself is core data (core/mesh.hpp), so that the Scene needs no geometry code.
using kiesel::TriangleMesh;

// Merges vertices with bit-identical coordinates (-0 and +0 count as equal)
// and drops degenerate (zero-area or repeated-vertex) triangles. STL files
// repeat every vertex per facet. Vertices keep their first-seen order, so the
// result depends only on the input.
TriangleMesh weld(const std::vector<std::array<Vec3, 3>>& soup);

// Rigid transform helpers used by scene generators and moving walls.
void translate(TriangleMesh& mesh, const Vec3& offset);

// Rotates every vertex by the unit quaternion `rotation` about the point `center`.
void rotate(TriangleMesh& mesh, const Quat& rotation, const Vec3& center = {});

// Multiplies every coordinate by `factor` (unit conversion, e.g. 1e-3 for mm).
void scale(TriangleMesh& mesh, real factor);

// Unit normal of triangle t by the right-hand rule on its vertex order
// (zero vector for a degenerate triangle).
Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t);

real triangle_area(const TriangleMesh& mesh, std::size_t t);
real surface_area(const TriangleMesh& mesh);

struct Aabb {
    Vec3 min, max;
};

// Bounds of the vertices; min > max (+inf / -inf) for an empty mesh.
Aabb bounding_box(const TriangleMesh& mesh);

}  // namespace kiesel::geometry
