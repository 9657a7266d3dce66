#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/core/volume.hpp"
#include "kiesel/geometry/triangle_mesh.hpp"

namespace kiesel::geometry {

// The geometry of an analysis volume (core/volume.hpp): inside test, bounding box and exact
// volume. A closed mesh's inside test is a ray-parity count along +z over a grid of the
// triangles' xy projections, so a query costs the triangles of one grid cell, not all of them.
class Volume {
public:
    // Throws std::invalid_argument, saying why, for a spec that encloses nothing: a box with
    // max <= min, a non-positive radius or height, a zero axis, or a mesh that is not closed
    // (an edge not shared by exactly two triangles: the inside of an open surface is undefined).
    explicit Volume(const VolumeSpec& spec);

    // Whether p lies inside (points on the boundary may go either way, within rounding).
    bool inside(const Vec3& p) const;
    const Aabb& bounds() const { return bounds_; }
    // Mesh volumes: whether some triangle of the surface lies closer than r to c, i.e. whether the
    // sphere (c, r) is cut by the surface (else it lies wholly inside or wholly outside, as its
    // centre does). Always false for the other shapes.
    bool mesh_cuts_sphere(const Vec3& c, real r) const;
    // The exact enclosed volume [m^3]: closed forms, or the divergence theorem over a mesh.
    real volume() const { return volume_; }
    const VolumeSpec& spec() const { return spec_; }

private:
    bool inside_mesh(const Vec3& p) const;

    VolumeSpec spec_;
    Aabb bounds_;
    real volume_ = 0;
    // Mesh only: the xy grid over the bounds, cell (i, j) holding the triangles (indices into
    // spec_.mesh.triangles) whose projected bounding box meets it, in CSR form.
    int nx_ = 0, ny_ = 0;
    real cell_x_ = 0, cell_y_ = 0;
    std::vector<std::uint32_t> cell_start_;
    std::vector<std::uint32_t> cell_triangles_;
};

// Throws std::invalid_argument when `mesh` is not closed: some edge (pair of welded vertices)
// belongs to other than two triangles. The message names the count and one such edge.
void check_closed(const TriangleMesh& mesh);

// The volume a closed mesh encloses, |sum over triangles of a . (b x c)| / 6.
real enclosed_volume(const TriangleMesh& mesh);

}  // namespace kiesel::geometry
