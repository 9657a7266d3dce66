#pragma once
// The neighbour-list functors of the device engine: the bounds and cells of
// the particles, the Morton codes of the re-sort, the pair list (count,
// fill, the keys that carry values over a rebuild, the transposed view) and
// the wall list (the cells each triangle reaches, each particle's
// triangles). The candidate scans are nsearch/candidates.hpp, the CPU
// builders' own. Part of the one device-engine source (device_engine.inl).
#include "kiesel/sim/device/device_views.hpp"

namespace kiesel::sim::KIESEL_DEVICE_NS {
namespace {

struct Bounds {
    Vec3 lo, hi;
    real max_cr, min_cr;
    std::uint32_t active;
};
struct BoundsOf {
    ParticleView p;
    KIESEL_HDI Bounds operator()(std::uint32_t i) const {
        if (!p.active[i]) return {{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}, 0, 1e300, 0};
        return {p.position[i], p.position[i], p.contact_radius[i], p.contact_radius[i], 1};
    }
};
struct MergeBounds {
    KIESEL_HDI Bounds operator()(const Bounds& a, const Bounds& b) const {
        return {vmin(a.lo, b.lo), vmax(a.hi, b.hi), a.max_cr > b.max_cr ? a.max_cr : b.max_cr,
                a.min_cr < b.min_cr ? a.min_cr : b.min_cr, a.active + b.active};
    }
};

// The size classes of the active particles (nsearch/cell_levels.hpp), for the choice of levels.
struct ClassesOf {
    ParticleView p;
    real max_cr;
    KIESEL_HDI nsearch::SizeClasses operator()(std::uint32_t i) const {
        nsearch::SizeClasses c;
        c.max_cr = max_cr;
        if (p.active[i]) c.add(p.contact_radius[i]);
        return c;
    }
};
struct MergeClasses {
    KIESEL_HDI nsearch::SizeClasses operator()(const nsearch::SizeClasses& a, const nsearch::SizeClasses& b) const {
        nsearch::SizeClasses c = a;
        for (int k = 0; k < nsearch::kMaxLevels; ++k) {
            c.count[k] += b.count[k];
            c.top[k] = b.top[k] > c.top[k] ? b.top[k] : c.top[k];
        }
        return c;
    }
};

struct CellOf {
    ParticleView p;
    nsearch::CellGrid grid;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t i) const {
        return p.active[i] ? grid.cell_of(p.position[i]) : kNone;
    }
};

// The cell of particle i among the cells of all size levels.
struct LevelCellOf {
    ParticleView p;
    nsearch::LevelGrids levels;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t i) const {
        return p.active[i] ? levels.cell_of(p.position[i], p.contact_radius[i]) : kNone;
    }
};

struct MortonOf {
    ParticleView p;
    nsearch::CellGrid grid;
    KIESEL_HDI std::uint64_t operator()(std::uint32_t i) const {
        if (!p.active[i]) return ~std::uint64_t{0};
        int cx, cy, cz;
        grid.cell_coords(p.position[i], cx, cy, cz);
        return nsearch::morton_code(cx, cy, cz);
    }
};

// ---- particle-particle list ------------------------------------------------

// Candidates in the id order (the particles are re-sorted in memory).
struct IdKey {
    const std::uint32_t* id;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t j) const { return id[j]; }
};
// The periodic box of a list build: `on` false without periodic faces.
struct BuildBox {
    PeriodicBox box;
    bool on;
};
// Bonded partners (nsearch/bonded_pairs.hpp) are left out, as in the CPU builder; in a periodic
// box the cells wrap and candidates are tested at their minimum image (nsearch/periodic_cells.hpp).
template <class Emit>
KIESEL_HDI void scan_all_candidates(const ParticleView& p, const nsearch::LevelsView& c, const BuildBox& box, real skin,
                                    std::uint32_t i, Emit&& emit) {
    nsearch::for_each_level_pair_candidate(c, {p.position, p.contact_radius}, box.on ? &box.box : nullptr, IdKey{p.id},
                                           skin, i, emit);
}
template <class Emit>
KIESEL_HDI void scan_candidates(const ParticleView& p, const nsearch::LevelsView& c, const nsearch::BondedPairs& bonded,
                                const BuildBox& box, real skin, std::uint32_t i, Emit& emit) {
    if (bonded.offsets)
        scan_all_candidates(p, c, box, skin, i, nsearch::SkipBonded<IdKey, Emit>{bonded, IdKey{p.id}, p.id[i], emit});
    else
        scan_all_candidates(p, c, box, skin, i, emit);
}

struct Counter {
    std::uint32_t n = 0;
    KIESEL_HDI void operator()(std::uint32_t) { ++n; }
};
struct Writer {
    std::uint32_t* out;
    std::uint32_t n = 0;
    KIESEL_HDI void operator()(std::uint32_t j) { out[n++] = j; }
};

struct CountPairs {
    ParticleView p;
    nsearch::LevelsView c;
    nsearch::BondedPairs bonded;
    BuildBox box;
    real skin;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Counter k;
        if (p.active[i]) scan_candidates(p, c, bonded, box, skin, i, k);
        count[i] = k.n;
    }
};

// Writes i's partners and sorts them by id (insertion sort: rows are short).
struct FillPairs {
    ParticleView p;
    nsearch::LevelsView c;
    nsearch::BondedPairs bonded;
    BuildBox box;
    real skin;
    const std::uint32_t* offsets;
    std::uint32_t* partner;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Writer wr{partner + offsets[i]};
        if (p.active[i]) scan_candidates(p, c, bonded, box, skin, i, wr);
        std::uint32_t* row = partner + offsets[i];
        for (std::uint32_t a = 1; a < wr.n; ++a) {
            const std::uint32_t j = row[a];
            std::uint32_t b = a;
            while (b > 0 && p.id[row[b - 1]] > p.id[j]) {
                row[b] = row[b - 1];
                --b;
            }
            row[b] = j;
        }
    }
};

// The pair list keeps no keys: a slot's key (owner id, partner id) comes from the row it is in.
// Keys of every slot with the slot index, for sorting (the old list at a rebuild).
struct SlotKeys {
    const std::uint32_t* id;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    std::uint64_t* key;
    std::uint32_t* slot;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            key[k] = pair_key(id[i], id[partner[k]]);
            slot[k] = k;
        }
    }
};
// For each slot of the new list, the old slot of the same pair, or kNone.
struct MatchOldSlots {
    const std::uint32_t* id;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    OldKeysView old;
    std::uint32_t* from;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
            from[k] = old.slot_of(pair_key(id[i], id[partner[k]]));
    }
};
// Per-slot values of the old list moved to the new slots; new pairs get T{} (a history: History{}).
template <class T>
struct TakeFrom {
    const std::uint32_t* from;
    const T* old_value;
    T* new_value;
    KIESEL_HDI void operator()(std::uint32_t k) const { new_value[k] = from[k] == kNone ? T{} : old_value[from[k]]; }
};
// The slot states by the same match, by the rules of contact/contact_slots.hpp.
struct TakeSlotState {
    const std::uint32_t* from;
    const std::uint8_t* old_state;
    std::uint8_t* new_state;
    KIESEL_HDI void operator()(std::uint32_t k) const {
        new_state[k] = from[k] == kNone ? contact::new_slot<std::uint8_t>() : contact::carried_slot(old_state[from[k]]);
    }
};

// For the transposed view: sort slots by (partner index, owner id).
struct IncomingKey {
    ParticleView p;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    std::uint64_t* in_key;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) in_key[k] = pair_key(partner[k], p.id[i]);
    }
};
struct RowStartKey {
    KIESEL_HDI std::uint64_t operator()(std::uint32_t j) const { return std::uint64_t{j} << 32; }
};

// Copies per-slot values of pairs present before the rebuild, matched by key.
template <class T>
struct CarryOver {
    const std::uint64_t* new_key;
    OldKeysView old;
    const T* old_value;
    T* new_value;
    KIESEL_HDI void operator()(std::uint32_t k) const {
        const std::uint32_t s = old.slot_of(new_key[k]);
        new_value[k] = s == kNone ? T{} : old_value[s];
    }
};

// ---- particle-wall list ----------------------------------------------------

// Cells (of the particle grid) that triangle t may reach; emit(cell, item), item = t (open
// runs) or t * kWallImageCodes + image code (periodic runs, each image that reaches the box:
// nsearch/wall_images.hpp, as the CPU builder). With size levels, the cells of each level
// within its own reach R_L + skin (cells numbered over all levels), as the CPU builder.
template <class Emit>
KIESEL_HDI void triangle_level_cells(const nsearch::LevelGrids& lg, real skin, const Vec3& a, const Vec3& b,
                                     const Vec3& c, std::uint32_t item, Emit& emit) {
    for (int l = 0; l < lg.plan.count; ++l)
        nsearch::for_each_triangle_cell(lg.grid[l], a, b, c, lg.plan.max_cr[l] + skin,
                                        [&](std::uint32_t cell) { emit(lg.first_cell[l] + cell, item); });
}
template <class Emit>
KIESEL_HDI void triangle_cells(const TriangleView& tv, const nsearch::LevelGrids& lg, real reach, real skin,
                               const BuildBox& box, std::uint32_t t, Emit& emit) {
    const auto& tri = tv.triangles[t];
    const Vec3 a = tv.vertices[tri[0]], b = tv.vertices[tri[1]], c = tv.vertices[tri[2]];
    const nsearch::CellGrid& g = lg.grid[0];
    const bool multi = lg.plan.count > 1;
    if (!box.on) {
        if (multi)
            triangle_level_cells(lg, skin, a, b, c, t, emit);
        else
            nsearch::for_each_triangle_cell(g, a, b, c, reach, [&](std::uint32_t cell) { emit(cell, t); });
        return;
    }
    nsearch::for_each_wall_image(box.box, a, b, c, reach, [&](std::uint32_t code, const Vec3& s) {
        const std::uint32_t item = t * nsearch::kWallImageCodes + code;
        if (multi)
            triangle_level_cells(lg, skin, a + s, b + s, c + s, item, emit);
        else
            nsearch::for_each_triangle_cell(g, a + s, b + s, c + s, reach,
                                            [&](std::uint32_t cell) { emit(cell, item); });
    });
}

struct CellCounter {
    std::uint32_t n = 0;
    KIESEL_HDI void operator()(std::uint32_t, std::uint32_t) { ++n; }
};
struct CountTriangleCells {
    TriangleView tv;
    nsearch::LevelGrids grid;
    real reach, skin;
    BuildBox box;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t t) const {
        CellCounter k;
        triangle_cells(tv, grid, reach, skin, box, t, k);
        count[t] = k.n;
    }
};
struct KeyWriter {
    std::uint64_t* out;
    std::uint32_t n = 0;
    KIESEL_HDI void operator()(std::uint32_t cell, std::uint32_t item) { out[n++] = pair_key(cell, item); }
};
struct FillTriangleCells {
    TriangleView tv;
    nsearch::LevelGrids grid;
    real reach, skin;
    BuildBox box;
    const std::uint32_t* offsets;
    std::uint64_t* key;
    KIESEL_HDI void operator()(std::uint32_t t) const {
        KeyWriter w{key + offsets[t]};
        triangle_cells(tv, grid, reach, skin, box, t, w);
    }
};

// The triangle of a (cell, triangle) entry.
struct EntryTriangle {
    const std::uint64_t* entry;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t k) const {
        return static_cast<std::uint32_t>(entry[k] & 0xFFFFFFFFu);
    }
};
// The triangle and image code of a periodic run's entry.
struct EntryTriangleImage {
    const std::uint64_t* entry;
    KIESEL_HDI void operator()(std::uint32_t k, std::uint32_t& t, std::uint32_t& code) const {
        const auto item = static_cast<std::uint32_t>(entry[k] & 0xFFFFFFFFu);
        t = item / nsearch::kWallImageCodes;
        code = item % nsearch::kWallImageCodes;
    }
};
// Triangles of particle i's cell closer than cr_i + skin (at some image in periodic runs), ascending.
template <class Emit>
KIESEL_HDI void scan_triangles(const ParticleView& p, const TriangleView& tv, const nsearch::LevelGrids& lg,
                               const std::uint32_t* cell_start, const std::uint64_t* entry, real skin,
                               const BuildBox& box, std::uint32_t i, Emit& emit) {
    if (!p.active[i]) return;
    const Vec3 x = p.position[i];
    const std::uint32_t cell = lg.plan.count > 1 ? lg.cell_of(x, p.contact_radius[i]) : lg.grid[0].cell_of(x);
    if (box.on) {
        nsearch::for_each_near_triangle_image(x, p.contact_radius[i] + skin, cell_start[cell], cell_start[cell + 1],
                                              EntryTriangleImage{entry}, box.box, tv.vertices, tv.triangles, emit);
        return;
    }
    nsearch::for_each_near_triangle(x, p.contact_radius[i] + skin, cell_start[cell], cell_start[cell + 1],
                                    EntryTriangle{entry}, tv.vertices, tv.triangles, emit);
}
struct CountWallSlots {
    ParticleView p;
    TriangleView tv;
    nsearch::LevelGrids grid;
    const std::uint32_t* cell_start;
    const std::uint64_t* entry;
    real skin;
    BuildBox box;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Counter k;
        scan_triangles(p, tv, grid, cell_start, entry, skin, box, i, k);
        count[i] = k.n;
    }
};
struct FillWallSlots {
    ParticleView p;
    TriangleView tv;
    nsearch::LevelGrids grid;
    const std::uint32_t* cell_start;
    const std::uint64_t* entry;
    real skin;
    BuildBox box;
    const std::uint32_t* offsets;
    std::uint32_t* triangle;
    std::uint64_t* key;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Writer w{triangle + offsets[i]};
        scan_triangles(p, tv, grid, cell_start, entry, skin, box, i, w);
        for (std::uint32_t a = 0; a < w.n; ++a) key[offsets[i] + a] = pair_key(p.id[i], triangle[offsets[i] + a]);
    }
};

// ---- rebuild helpers -----------------------------------------------------------
// Whole-array steps of a rebuild, on the device system with temporaries from the engine's pool.

template <class T>
void release(dvec<T>& v) {
    dvec<T>().swap(v);
}
template <class T>
void permute(const PoolPolicy& policy, dvec<T>& v, const dvec<std::uint32_t>& perm) {
    dvec<T> out(v.size());
    thrust::gather(policy, perm.begin(), perm.end(), v.begin(), out.begin());
    v.swap(out);
}
// Every per-particle array moved to the order `perm` (the Morton re-sort); the thermal ones
// only with temperatures.
inline void permute(const PoolPolicy& policy, DeviceParticles& p, const dvec<std::uint32_t>& perm, bool thermal,
                    bool periodic) {
    if (periodic) permute(policy, p.displacement, perm);
    permute(policy, p.id, perm);
    permute(policy, p.position, perm);
    permute(policy, p.velocity, perm);
    permute(policy, p.angular_velocity, perm);
    permute(policy, p.orientation, perm);
    permute(policy, p.force, perm);
    permute(policy, p.torque, perm);
    permute(policy, p.radius, perm);
    permute(policy, p.contact_radius, perm);
    permute(policy, p.mass, perm);
    permute(policy, p.inv_mass, perm);
    permute(policy, p.inv_inertia, perm);
    permute(policy, p.material, perm);
    permute(policy, p.active, perm);
    if (thermal) {
        permute(policy, p.temperature, perm);
        permute(policy, p.inv_heat_capacity, perm);
    }
}

// A list's keys sorted, with the slot each came from: the lookup table
// that carries per-slot values over a rebuild.
struct OldKeys {
    dvec<std::uint64_t> sorted;
    dvec<std::uint32_t> slot;
    OldKeysView view() const { return {raw(sorted), raw(slot), static_cast<std::uint32_t>(sorted.size())}; }
};
inline OldKeys sort_keys(const PoolPolicy& policy, const dvec<std::uint64_t>& keys) {
    OldKeys out{keys, dvec<std::uint32_t>(keys.size())};
    thrust::sequence(policy, out.slot.begin(), out.slot.end());
    thrust::sort_by_key(policy, out.sorted.begin(), out.sorted.end(), out.slot.begin());
    return out;
}
// values (per old slot) become values per new slot: from[k] is slot k's old slot or kNone.
template <class T>
void take(const PoolPolicy& policy, const dvec<std::uint32_t>& from, dvec<T>& values) {
    dvec<T> out(from.size());
    thrust::for_each(policy, count_from(0), count_from(static_cast<std::uint32_t>(from.size())),
                     TakeFrom<T>{raw(from), raw(values), raw(out)});
    values.swap(out);
}
// The slot states (per old slot) become states per new slot, as take does.
inline void take_slot_states(const PoolPolicy& policy, const dvec<std::uint32_t>& from, dvec<std::uint8_t>& states) {
    dvec<std::uint8_t> out(from.size());
    thrust::for_each(policy, count_from(0), count_from(static_cast<std::uint32_t>(from.size())),
                     TakeSlotState{raw(from), raw(states), raw(out)});
    states.swap(out);
}
// values (per old slot) become values per new slot, matched by key; new pairs get T{}.
template <class T>
void carry(const PoolPolicy& policy, const OldKeys& old, const dvec<std::uint64_t>& new_keys, dvec<T>& values) {
    dvec<T> out(new_keys.size());
    thrust::for_each(policy, count_from(0), count_from(static_cast<std::uint32_t>(new_keys.size())),
                     CarryOver<T>{raw(new_keys), old.view(), raw(values), raw(out)});
    values.swap(out);
}

}  // namespace
}  // namespace kiesel::sim::KIESEL_DEVICE_NS
