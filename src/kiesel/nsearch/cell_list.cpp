#include "kiesel/nsearch/cell_list.hpp"

namespace kiesel::nsearch {

void bin_items(CellList& list, const std::vector<std::uint32_t>& cell) {
    bin_items(list, cell, list.grid.cell_count());
}

void bin_items(CellList& list, const std::vector<std::uint32_t>& cell, std::uint64_t cells) {
    list.cell_start.assign(cells + 1, 0);
    for (const std::uint32_t c : cell)
        if (c != UINT32_MAX) ++list.cell_start[c + 1];
    for (std::uint64_t c = 0; c < cells; ++c) list.cell_start[c + 1] += list.cell_start[c];
    list.items.resize(list.cell_start[cells]);
    std::vector<std::uint32_t> fill(list.cell_start.begin(), list.cell_start.end() - 1);
    for (std::size_t i = 0; i < cell.size(); ++i)
        if (cell[i] != UINT32_MAX) list.items[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace kiesel::nsearch
