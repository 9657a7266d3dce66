#pragma once
#include "kiesel/geometry/triangle_mesh.hpp"

namespace kiesel::geometry {

// Generated wall shapes. All return welded meshes whose triangle normals
// (right-hand rule on the vertex order) point to the side where particles
// are expected; contact does not depend on the normal's sign, but the
// ParaView rendering and later one-sided walls do.

// Square plane of side `size` centred on `center`, normal `normal`,
// split into 2 triangles (or 2*n*n with n subdivisions per side).
TriangleMesh make_plane(const Vec3& center, const Vec3& normal, real size, int subdivisions = 1);

// Axis-aligned box [min, max]. open_top leaves out the +z face (a container);
// normals point inwards (particles inside).
TriangleMesh make_box(const Vec3& min, const Vec3& max, bool open_top = false);

// Cylinder side surface around `axis` through base centre `base`, from the
// base to base + height*axis, with `segments` facets around; optional
// bottom / top caps. Normals point inwards.
TriangleMesh make_cylinder(const Vec3& base, const Vec3& axis, real radius, real height, int segments, bool bottom_cap,
                           bool top_cap);

}  // namespace kiesel::geometry
