// The CPU engine's memory order (sim/cpu/particle_order.hpp): the sort runs the shortest axis
// fastest, and far_partners, the measure CpuEngine::order_that_pays judges an order by, counts
// the list entries whose partner is more than near_slots away in memory.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "kiesel/sim/cpu/particle_order.hpp"

using namespace kiesel;
using namespace kiesel::sim;

namespace {

// A flat lattice of nx x ny x nz points 1 apart, in x-fastest id order (as gen_lattice.py makes
// B1's and B2's beds).
std::vector<Vec3> lattice(int nx, int ny, int nz) {
    std::vector<Vec3> x;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) x.push_back({real(i), real(j), real(k)});
    return x;
}

// The half list of the lattice's face neighbours (+x, +y, +z), as CSR rows in id order.
void face_list(int nx, int ny, int nz, std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& partner) {
    offsets.assign(1, 0);
    partner.clear();
    const auto id = [&](int i, int j, int k) { return static_cast<std::uint32_t>((k * ny + j) * nx + i); };
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                if (i + 1 < nx) partner.push_back(id(i + 1, j, k));
                if (j + 1 < ny) partner.push_back(id(i, j + 1, k));
                if (k + 1 < nz) partner.push_back(id(i, j, k + 1));
                offsets.push_back(static_cast<std::uint32_t>(partner.size()));
            }
}

}  // namespace

// B2's 100k bed in miniature: 100 x 100 x 4. In id order (x fastest) every +z partner is 10,000
// slots away, beyond the 2,048 of near_slots; sorted with z fastest, no partner is.
TEST(ParticleOrder, AFlatBedIsSortedWithItsShortAxisFastest) {
    const int nx = 100, ny = 100, nz = 4;
    const std::vector<Vec3> x = lattice(nx, ny, nz);
    const std::vector<std::uint8_t> active(x.size(), 1);
    const std::vector<std::uint32_t> from = spatial_order(x.data(), active.data(), x.size(), 1.0);
    ASSERT_EQ(from.size(), x.size());
    // z runs fastest: the first slots hold one column of 4 points, then the next x (x and y
    // tie, and x comes first).
    for (int k = 0; k < nz; ++k) EXPECT_EQ(x[from[k]], (Vec3{0, 0, real(k)}));
    EXPECT_EQ(x[from[nz]], (Vec3{1, 0, 0}));
    EXPECT_EQ(x[from[nz * nx]], (Vec3{0, 1, 0}));

    std::vector<std::uint32_t> offsets, partner;
    face_list(nx, ny, nz, offsets, partner);
    const std::uint32_t near = near_slots(x.size());
    EXPECT_EQ(near, 2048u);
    const std::vector<std::uint32_t> to = inverse_order(from);
    const std::uint64_t now = far_partners(offsets, partner, nullptr, near);
    EXPECT_EQ(now, static_cast<std::uint64_t>(nx) * ny * (nz - 1));  // every +z neighbour
    EXPECT_EQ(far_partners(offsets, partner, to.data(), near), 0u);
}

// A bed small enough for the cache: the window shrinks with it (a sixteenth of the particles),
// so that a shuffled order still counts as far and a coherent one as near.
TEST(ParticleOrder, TheWindowShrinksWithTheBed) {
    EXPECT_EQ(near_slots(1200), 75u);
    EXPECT_EQ(near_slots(100), 16u);
    EXPECT_EQ(near_slots(1u << 20), 2048u);
    const int nx = 10, ny = 10, nz = 12;
    std::vector<std::uint32_t> offsets, partner;
    face_list(nx, ny, nz, offsets, partner);
    // x fastest: the +z partners are a plane (100 slots) away, beyond 75.
    EXPECT_EQ(far_partners(offsets, partner, nullptr, near_slots(1200)), 100u * 11);
    // Reversed (the last id first), the distances stay the same.
    std::vector<std::uint32_t> to(1200);
    for (std::uint32_t m = 0; m < 1200; ++m) to[m] = 1199 - m;
    EXPECT_EQ(far_partners(offsets, partner, to.data(), near_slots(1200)), 100u * 11);
}
