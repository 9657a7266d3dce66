#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "kiesel/core/bond.hpp"

namespace kiesel::io {

// The fragments of a bonded assembly at one frame: the connected components of the active
// particles, two particles being connected when an unbroken bond joins them (directly or through
// others). A particle without an unbroken bond to an active particle is a fragment of its own.
struct BondFragments {
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    // Per particle: its fragment (0 .. sizes.size() - 1), kNone for an inactive particle.
    // Fragments are numbered in the order of their smallest particle id, so the same frame always
    // gives the same numbers.
    std::vector<std::uint32_t> fragment;
    std::vector<std::size_t> sizes;  // particles per fragment

    std::size_t count() const { return sizes.size(); }
};

// Union-find over the bonds: bond k joins bonds[k].i and bonds[k].j unless broken[k] != 0 or either
// particle is inactive (active[id] == 0). `active` has one entry per particle, `broken` one per
// bond. A bond whose ids are out of range (a damaged file: results_check.hpp reports it) joins
// nothing.
BondFragments bond_fragments(std::span<const BondSpec> bonds, std::span<const std::uint8_t> broken,
                             std::span<const std::uint8_t> active);

}  // namespace kiesel::io
