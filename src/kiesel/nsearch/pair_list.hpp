#pragma once
#include <cstdint>
#include <vector>

#include "kiesel/core/periodic_box.hpp"
#include "kiesel/core/vec3.hpp"
#include "kiesel/nsearch/bonded_pairs.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_list.hpp"

namespace kiesel::nsearch {

// Verlet half list in CSR form: for each particle i, the partners j > i with
// |x_i - x_j| < cr_i + cr_j + skin that no unbroken bond joins to i
// (PairListInput::bonded), in ascending j. The transposed view
// lists, for each particle j, the slots (i, j) with i < j in ascending i.
// Sorted lists are what make force sums independent of the skin: a particle
// adds its contacts in partner order whatever non-touching candidates the
// list holds besides.
struct PairList {
    std::vector<std::uint32_t> offsets;     // n + 1
    std::vector<std::uint32_t> partner;     // slots
    std::vector<std::uint32_t> in_offsets;  // n + 1
    std::vector<std::uint32_t> in_slots;    // slot ids, grouped by partner

    std::size_t slots() const { return partner.size(); }
};

struct PairListInput {
    const Vec3* position;
    const real* contact_radius;
    const std::uint8_t* active;
    std::size_t count;
    real skin;
    int threads;           // OpenMP threads for the build
    BondedPairs bonded{};  // pairs left out (joined by an unbroken solid bond); none by default
    // The periodic box (nsearch/periodic_cells.hpp: the grid wraps, candidates at their minimum
    // image); null without periodic faces.
    const PeriodicBox* box = nullptr;
    // One grid sized by the largest cutoff whatever the sizes (the tests' reference); otherwise
    // size levels where they pay (nsearch/cell_levels.hpp) unless KIESEL_SINGLE_GRID is set.
    bool single_grid = false;
    // Particles re-sorted in memory: id[m] is the particle id in memory slot m, slot_of[id] its
    // inverse. The list is then indexed by memory slot, but "j > i" and every order above are
    // those of the ids, so the list holds the same pairs in the same order as in id order. Both
    // null: memory order = id order.
    const std::uint32_t* id = nullptr;
    const std::uint32_t* slot_of = nullptr;
};

// Bins active particles into `cells` (one grid sized for the largest cutoff, or a grid per size
// level for wide size distributions: the same pairs) and builds the list. Parallel (OpenMP)
// and deterministic.
void build_pair_list(PairList& list, CellList& cells, const PairListInput& in);

// Copies per-slot values (contact history) from an old list to a new one for
// the pairs present in both; other new slots get `empty`. Both lists indexed alike (the same
// memory order); `key` gives the ids the rows are sorted by (PairListInput::id).
template <class T, class Key = IndexKey>
void carry_over(const PairList& old_list, const std::vector<T>& old_values, const PairList& new_list,
                std::vector<T>& new_values, const T& empty, int threads, const Key& key = {}) {
    const std::size_t n = new_list.offsets.size() - 1;
    new_values.assign(new_list.slots(), empty);
    if (old_list.offsets.size() != new_list.offsets.size()) return;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t a = old_list.offsets[i];
        const std::uint32_t a_end = old_list.offsets[i + 1];
        for (std::uint32_t b = new_list.offsets[i]; b < new_list.offsets[i + 1] && a < a_end; ++b) {
            const std::uint32_t kb = key(new_list.partner[b]);
            while (a < a_end && key(old_list.partner[a]) < kb) ++a;
            if (a < a_end && old_list.partner[a] == new_list.partner[b]) new_values[b] = old_values[a];
        }
    }
}

}  // namespace kiesel::nsearch
