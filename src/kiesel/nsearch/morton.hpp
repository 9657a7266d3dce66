#pragma once
#include <cstdint>

#include "kiesel/core/hd.hpp"

namespace kiesel::nsearch {

// Morton (Z-order) code of cell coordinates, 21 bits per axis: sorting
// particles by it keeps neighbours close in memory.
KIESEL_HDI std::uint64_t spread_bits_21(std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}

KIESEL_HDI std::uint64_t morton_code(int cx, int cy, int cz) {
    return spread_bits_21(static_cast<std::uint64_t>(cx)) | spread_bits_21(static_cast<std::uint64_t>(cy)) << 1 |
           spread_bits_21(static_cast<std::uint64_t>(cz)) << 2;
}

}  // namespace kiesel::nsearch
