#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/nsearch/cell_grid.hpp"

namespace kiesel::nsearch {

// Items (particles or triangle entries) binned into grid cells by a stable
// counting sort: within a cell, items keep ascending order, which makes
// every list built from it deterministic.
struct CellList {
    CellGrid grid;
    std::vector<std::uint32_t> cell_start;  // size cells + 1
    std::vector<std::uint32_t> items;       // item ids grouped by cell
};

// Bins ids 0..n-1 with cell[i]; ids with cell[i] == UINT32_MAX are skipped.
void bin_items(CellList& list, const std::vector<std::uint32_t>& cell);

}  // namespace kiesel::nsearch
