#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "kiesel/core/mesh.hpp"
#include "kiesel/core/vec3.hpp"

namespace kiesel::analysis {

// A particle-particle contact found from a frame's geometry: the physical spheres overlap.
struct PairContact {
    std::uint32_t i, j;  // particle ids, i < j
    double overlap;      // m, r_i + r_j - |x_j - x_i| > 0
    Vec3 normal;         // unit, from i to j
};

// Every overlapping pair among the particles with active[id] != 0, by a cell grid of cells twice
// the largest radius (each pair tested once, from the lower cell of a 13-cell half stencil), sorted
// by (i, j). O(N) for a bed of bounded size ratio; particles far outside the others' bounds are
// clamped into the border cells, which keeps it exact.
std::vector<PairContact> find_pair_contacts(std::span<const Vec3> position, std::span<const double> radius,
                                            std::span<const std::uint8_t> active);

// A particle-wall contact: a particle touching a wall's surface (distance from the centre to the
// nearest point of the wall's triangles below the radius), one per (particle, wall).
struct WallContact {
    std::uint32_t particle;
    std::uint32_t wall;
    std::uint32_t triangle;  // global triangle id (the walls' triangles in order) of the nearest point
    double overlap;          // m, r - distance
    Vec3 normal;             // unit, from the particle's centre to the nearest point
};

// The contacts of the active particles with `walls` (meshes at the frame's pose), sorted by
// (particle, wall).
std::vector<WallContact> find_wall_contacts(std::span<const Vec3> position, std::span<const double> radius,
                                            std::span<const std::uint8_t> active, std::span<const TriangleMesh> walls);

}  // namespace kiesel::analysis
