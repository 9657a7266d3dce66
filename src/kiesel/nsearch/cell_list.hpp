#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/nsearch/cell_grid.hpp"
#include "kiesel/nsearch/cell_levels.hpp"

namespace kiesel::nsearch {

// Items (particles or triangle entries) binned into grid cells by a stable
// counting sort: within a cell, items keep ascending order, which makes
// every list built from it deterministic.
// The particle cells of a pair-list build may come in size levels (nsearch/cell_levels.hpp):
// `levels` then holds each level's grid, and the cells of all levels are numbered in one range
// (level L's from levels.first_cell[L] on). With one level (narrow size distributions), `grid`
// is that level's grid and the cells are its own.
struct CellList {
    CellGrid grid;
    std::vector<std::uint32_t> cell_start;  // size cells + 1
    std::vector<std::uint32_t> items;       // item ids grouped by cell
    LevelGrids levels;                      // of the particles' cells; one level: `grid`

    LevelsView levels_view() const { return {levels, cell_start.data(), items.data()}; }
};

// Bins ids 0..n-1 with cell[i]; ids with cell[i] == UINT32_MAX are skipped.
void bin_items(CellList& list, const std::vector<std::uint32_t>& cell);
// The same into `cells` cells (those of all size levels).
void bin_items(CellList& list, const std::vector<std::uint32_t>& cell, std::uint64_t cells);

}  // namespace kiesel::nsearch
