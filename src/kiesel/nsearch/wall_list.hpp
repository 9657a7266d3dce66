#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/core/vec3.hpp"
#include "kiesel/nsearch/cell_list.hpp"

namespace kiesel::nsearch {

// Verlet list of wall triangles per particle, CSR, ascending triangle id:
// the triangles closer than cr_i + skin to particle i's centre.
struct WallList {
    std::vector<std::uint32_t> offsets;   // n + 1
    std::vector<std::uint32_t> triangle;  // slots

    std::size_t slots() const { return triangle.size(); }
};

struct WallListInput {
    const Vec3* position;
    const real* contact_radius;
    const std::uint8_t* active;
    std::size_t count;
    real skin;
    const Vec3* vertices;                           // world coordinates now
    const std::array<std::uint32_t, 3>* triangles;  // global vertex indices
    std::size_t triangle_count;
    int threads;  // OpenMP threads for the build
};

// Uses the grid of `particle_cells` (already built for this step): each
// triangle is entered in the cells it may reach, then each particle checks
// the triangles of its own cell exactly.
void build_wall_list(WallList& list, const CellList& particle_cells, const WallListInput& in);

}  // namespace kiesel::nsearch
