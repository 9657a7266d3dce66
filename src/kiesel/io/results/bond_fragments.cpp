#include "kiesel/io/results/bond_fragments.hpp"

#include <numeric>
#include <utility>

namespace kiesel::io {

namespace {

// Union-find with path halving and union by size: near-linear in the bonds, which matters for the
// 10^6 bonds of a large agglomerate (`kiesel info` runs it once per file).
class DisjointSets {
public:
    explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }

    std::size_t find(std::size_t x) {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }

    void unite(std::size_t a, std::size_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (size_[a] < size_[b]) std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
    }

private:
    std::vector<std::size_t> parent_;
    std::vector<std::size_t> size_;
};

}  // namespace

BondFragments bond_fragments(std::span<const BondSpec> bonds, std::span<const std::uint8_t> broken,
                             std::span<const std::uint8_t> active) {
    const std::size_t n = active.size();
    DisjointSets sets(n);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        if (k < broken.size() && broken[k] != 0) continue;
        const int i = bonds[k].i;
        const int j = bonds[k].j;
        if (i < 0 || j < 0 || static_cast<std::size_t>(i) >= n || static_cast<std::size_t>(j) >= n) continue;
        if (active[i] == 0 || active[j] == 0) continue;
        sets.unite(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
    }
    BondFragments out;
    out.fragment.assign(n, BondFragments::kNone);
    // A root's fragment number is given when the first (smallest) particle of its set is met.
    std::vector<std::uint32_t> number_of_root(n, BondFragments::kNone);
    for (std::size_t p = 0; p < n; ++p) {
        if (active[p] == 0) continue;
        const std::size_t root = sets.find(p);
        if (number_of_root[root] == BondFragments::kNone) {
            number_of_root[root] = static_cast<std::uint32_t>(out.sizes.size());
            out.sizes.push_back(0);
        }
        out.fragment[p] = number_of_root[root];
        ++out.sizes[number_of_root[root]];
    }
    return out;
}

}  // namespace kiesel::io
