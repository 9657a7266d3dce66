// The device engine: the whole time step written with Thrust primitives and
// host/device functors over structure-of-arrays data. This one source is
// compiled twice: by nvcc for CUDA (device_engine_cuda.cu) and by the host
// compiler against Thrust's OpenMP backend (device_engine_omp.cpp), which is
// how CI tests the GPU code without a GPU. Include it with
// KIESEL_DEVICE_NS defined to a namespace name of its own.
//
// Every force law, the contact geometry and the integrator are the CPU
// engine's functions (backend/cpu/*.hpp, integrate/leapfrog.hpp). The force
// on a particle is summed in the same fixed order as on the CPU: own
// contacts in ascending partner id, then incoming ones in ascending owner
// id, then the walls in ascending triangle id. No floating-point atomics,
// so two runs give the same bits, and the particle order in memory (Morton
// re-sorting) changes nothing.
#include <thrust/binary_search.h>
#include <thrust/copy.h>
#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/fill.h>
#include <thrust/for_each.h>
#include <thrust/gather.h>
#include <thrust/host_vector.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/transform_iterator.h>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>
#include <thrust/transform.h>
#include <thrust/transform_reduce.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/contact/particle_step.hpp"
#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"
#include "kiesel/models/sole_contact_law.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_grid.hpp"
#include "kiesel/nsearch/morton.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/sim/device/device_memory.hpp"
#include "kiesel/sim/engine.hpp"
#include "kiesel/sim/frame_state.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/particle_state.hpp"
#include "kiesel/sim/stability.hpp"
#include "kiesel/sim/wall_set.hpp"

namespace kiesel::sim {
void device_synchronize();  // cudaDeviceSynchronize with CUDA, nothing otherwise
}

namespace kiesel::sim::KIESEL_DEVICE_NS {
// Device memory free now (cudaMemGetInfo), or 0 where the device is the host: the automatic
// memory limit (none on the host, whose memory the operating system manages).
std::size_t free_device_bytes();

namespace {

using PPModel = models::PairLaw;
using PWModel = models::WallLaw;
using WallHistory = contact::WallSlotHistory<PWModel>;
template <class T>
using dvec = thrust::device_vector<T, MeteredAllocator<T>>;
template <class T>
T* raw(dvec<T>& v) {
    return thrust::raw_pointer_cast(v.data());
}
template <class T>
const T* raw(const dvec<T>& v) {
    return thrust::raw_pointer_cast(v.data());
}
thrust::counting_iterator<std::uint32_t> count_from(std::uint32_t i) {
    return thrust::counting_iterator<std::uint32_t>(i);
}

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr std::uint32_t kDeepFlag = 0x80000000u;
constexpr std::uint64_t kReorderEvery = 16;  // Morton re-sort every this many list builds

KIESEL_HDI std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// First index in sorted keys[0, n) holding key, or kNone.
KIESEL_HDI std::uint32_t find_key(const std::uint64_t* keys, std::uint32_t n, std::uint64_t key) {
    std::uint32_t lo = 0, hi = n;
    while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (keys[mid] < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && keys[lo] == key ? lo : kNone;
}

// An old list's keys, sorted, with the slot each came from: how per-slot values find their
// new slots at a rebuild.
struct OldKeysView {
    const std::uint64_t* sorted;
    const std::uint32_t* slot;
    std::uint32_t count;
    // The old slot that held `key`, or kNone.
    KIESEL_HDI std::uint32_t slot_of(std::uint64_t key) const {
        const std::uint32_t at = find_key(sorted, count, key);
        return at == kNone ? kNone : slot[at];
    }
};

// ---- views -----------------------------------------------------------------

// The particle arrays (contact::ParticleArrays, named as in ParticleState) with the ids of the
// memory slots: the device engine re-sorts particles along a Morton curve.
struct ParticleView : contact::ParticleArrays {
    const std::uint32_t* id;
    bool thermal;  // the run has temperatures (temperature, inv_heat_capacity set)
};

struct Bounds {
    Vec3 lo, hi;
    real max_cr;
    std::uint32_t active;
};
struct BoundsOf {
    ParticleView p;
    KIESEL_HDI Bounds operator()(std::uint32_t i) const {
        if (!p.active[i]) return {{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}, 0, 0};
        return {p.position[i], p.position[i], p.contact_radius[i], 1};
    }
};
struct MergeBounds {
    KIESEL_HDI Bounds operator()(const Bounds& a, const Bounds& b) const {
        return {vmin(a.lo, b.lo), vmax(a.hi, b.hi), a.max_cr > b.max_cr ? a.max_cr : b.max_cr, a.active + b.active};
    }
};

struct CellOf {
    ParticleView p;
    nsearch::CellGrid grid;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t i) const {
        return p.active[i] ? grid.cell_of(p.position[i]) : kNone;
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
template <class Emit>
KIESEL_HDI void scan_candidates(const ParticleView& p, const nsearch::CellsView& c, real skin, std::uint32_t i,
                                Emit& emit) {
    nsearch::for_each_pair_candidate(c, {p.position, p.contact_radius}, IdKey{p.id}, skin, i, emit);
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
    nsearch::CellsView c;
    real skin;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Counter k;
        if (p.active[i]) scan_candidates(p, c, skin, i, k);
        count[i] = k.n;
    }
};

// Writes i's partners and sorts them by id (insertion sort: rows are short).
struct FillPairs {
    ParticleView p;
    nsearch::CellsView c;
    real skin;
    const std::uint32_t* offsets;
    std::uint32_t* partner;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Writer wr{partner + offsets[i]};
        if (p.active[i]) scan_candidates(p, c, skin, i, wr);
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
// Per-slot values of the old list moved to the new slots; new pairs get T{}.
template <class T>
struct TakeFrom {
    const std::uint32_t* from;
    const T* old_value;
    T* new_value;
    KIESEL_HDI void operator()(std::uint32_t k) const { new_value[k] = from[k] == kNone ? T{} : old_value[from[k]]; }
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

struct TriangleView {
    const Vec3* vertices;
    const std::array<std::uint32_t, 3>* triangles;
    const Vec3* normals;
    const real* plane_offsets;
};

// Cells (of the particle grid) that triangle t may reach; emit(cell).
template <class Emit>
KIESEL_HDI void triangle_cells(const TriangleView& tv, const nsearch::CellGrid& g, real reach, std::uint32_t t,
                               Emit& emit) {
    const auto& tri = tv.triangles[t];
    nsearch::for_each_triangle_cell(g, tv.vertices[tri[0]], tv.vertices[tri[1]], tv.vertices[tri[2]], reach, emit);
}

struct CountTriangleCells {
    TriangleView tv;
    nsearch::CellGrid grid;
    real reach;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t t) const {
        Counter k;
        triangle_cells(tv, grid, reach, t, k);
        count[t] = k.n;
    }
};
struct KeyWriter {
    std::uint64_t* out;
    std::uint32_t tri;
    std::uint32_t n = 0;
    KIESEL_HDI void operator()(std::uint32_t cell) { out[n++] = pair_key(cell, tri); }
};
struct FillTriangleCells {
    TriangleView tv;
    nsearch::CellGrid grid;
    real reach;
    const std::uint32_t* offsets;
    std::uint64_t* key;
    KIESEL_HDI void operator()(std::uint32_t t) const {
        KeyWriter w{key + offsets[t], t};
        triangle_cells(tv, grid, reach, t, w);
    }
};

// The triangle of a (cell, triangle) entry.
struct EntryTriangle {
    const std::uint64_t* entry;
    KIESEL_HDI std::uint32_t operator()(std::uint32_t k) const {
        return static_cast<std::uint32_t>(entry[k] & 0xFFFFFFFFu);
    }
};
// Triangles of particle i's cell closer than cr_i + skin, ascending.
template <class Emit>
KIESEL_HDI void scan_triangles(const ParticleView& p, const TriangleView& tv, const nsearch::CellGrid& g,
                               const std::uint32_t* cell_start, const std::uint64_t* entry, real skin, std::uint32_t i,
                               Emit& emit) {
    if (!p.active[i]) return;
    const Vec3 x = p.position[i];
    const std::uint32_t cell = g.cell_of(x);
    nsearch::for_each_near_triangle(x, p.contact_radius[i] + skin, cell_start[cell], cell_start[cell + 1],
                                    EntryTriangle{entry}, tv.vertices, tv.triangles, emit);
}
struct CountWallSlots {
    ParticleView p;
    TriangleView tv;
    nsearch::CellGrid grid;
    const std::uint32_t* cell_start;
    const std::uint64_t* entry;
    real skin;
    std::uint32_t* count;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Counter k;
        scan_triangles(p, tv, grid, cell_start, entry, skin, i, k);
        count[i] = k.n;
    }
};
struct FillWallSlots {
    ParticleView p;
    TriangleView tv;
    nsearch::CellGrid grid;
    const std::uint32_t* cell_start;
    const std::uint64_t* entry;
    real skin;
    const std::uint32_t* offsets;
    std::uint32_t* triangle;
    std::uint64_t* key;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Writer w{triangle + offsets[i]};
        scan_triangles(p, tv, grid, cell_start, entry, skin, i, w);
        for (std::uint32_t a = 0; a < w.n; ++a) key[offsets[i] + a] = pair_key(p.id[i], triangle[offsets[i] + a]);
    }
};

// ---- the step --------------------------------------------------------------

// Law: models::PairLaw, or a narrowed law (sole_contact_law.hpp) when every
// material pair uses one model alone: a smaller kernel, fewer registers.
template <class Law>
struct PairPass {
    ParticleView p;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    Vec3* tangential;          // per slot: the tangential spring
    real* aux;                 // per slot: the model's state (runs with such a model only, else null)
    std::uint8_t* in_contact;  // per slot: overlapping in this step
    Vec3* react_f;             // per slot: force on the partner
    Vec3* react_t;             // per slot: torque on the partner
    real* react_q;             // per slot: heat into the partner (thermal runs only)
    real* own_q;               // per particle: heat from its own slots (thermal runs only)
    const typename Law::Params* params;
    std::uint32_t nm;
    std::uint32_t* pp_count;  // per particle; the top bit flags an overlap past the blow-up limit
    real dt;
    // The narrowed laws run only without temperatures: thermal code compiled out.
    KIESEL_HDI bool thermal() const { return std::is_same<Law, PPModel>::value && p.thermal; }
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Vec3 f{}, t{};
        real q = 0;
        std::uint32_t n = 0;
        bool deep = false;
        if (p.active[i]) {
            const Vec3 xi = p.position[i];
            const real ri = p.radius[i], rci = p.contact_radius[i];
            const real ti = thermal() ? p.temperature[i] : 0;
            const std::uint32_t row = static_cast<std::uint32_t>(p.material[i]) * nm;
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                const std::uint32_t j = partner[k];
                const real range = rci + p.contact_radius[j];
                contact::PairContactResult r;
                bool in_range = norm2(xi - p.position[j]) < range * range && p.active[j];
                if (in_range) {
                    const contact::PairBodies bodies{xi,
                                                     p.position[j],
                                                     p.velocity[i],
                                                     p.velocity[j],
                                                     p.angular_velocity[i],
                                                     p.angular_velocity[j],
                                                     ri,
                                                     p.radius[j],
                                                     p.mass[i],
                                                     p.mass[j],
                                                     ti,
                                                     thermal() ? p.temperature[j] : 0};
                    typename Law::History h{tangential[k], aux ? aux[k] : 0};
                    in_range = contact::evaluate_pair<Law>(params[row + static_cast<std::uint32_t>(p.material[j])], h,
                                                           bodies, range, dt, r);
                    tangential[k] = h.tangential;
                    if (aux) aux[k] = h.aux;
                }
                if (!in_range) {
                    if (in_contact[k]) {  // the contact opened in this step
                        in_contact[k] = 0;
                        tangential[k] = Vec3{};
                        if (aux) aux[k] = 0;
                    }
                    continue;
                }
                f += r.force_i;
                t += r.torque_i;
                q += r.heat;
                deep = deep || r.overlap > kMaxOverlapFraction * (ri < p.radius[j] ? ri : p.radius[j]);
                react_f[k] = -r.force_i;
                react_t[k] = r.torque_j;
                if (thermal()) react_q[k] = -r.heat;
                in_contact[k] = 1;
                if (r.overlap > 0) ++n;
            }
        }
        p.force[i] = f;
        p.torque[i] = t;
        if (thermal()) own_q[i] = q;
        pp_count[i] = n | (deep ? kDeepFlag : 0u);
    }
};

// Per-particle outcome of a step (16 B: it is written and read every step),
// and its sum over the particles. Problems are flags here; the rare report
// finds the particles from a host copy.
enum StepFlag : std::uint8_t { kNonFinite = 1, kWallOverflow = 2, kDeepPair = 4, kDeepWall = 8, kFast = 16 };
struct StepInfo {
    real max_disp2;
    std::uint32_t pair_contacts;
    std::uint16_t wall_contacts;  // at most contact::kMaxWallTouches
    std::uint8_t lost;
    std::uint8_t flags;  // StepFlag bits
};
struct StepTotals {
    real max_disp2;
    std::uint64_t pair_contacts, wall_contacts;
    std::uint32_t lost;
    std::uint8_t flags;
};
struct TotalOf {
    KIESEL_HDI StepTotals operator()(const StepInfo& a) const {
        return {a.max_disp2, a.pair_contacts, a.wall_contacts, a.lost, a.flags};
    }
};
struct MergeTotals {
    KIESEL_HDI StepTotals operator()(const StepTotals& a, const StepTotals& b) const {
        return {a.max_disp2 > b.max_disp2 ? a.max_disp2 : b.max_disp2, a.pair_contacts + b.pair_contacts,
                a.wall_contacts + b.wall_contacts, a.lost + b.lost, static_cast<std::uint8_t>(a.flags | b.flags)};
    }
};
static_assert(sizeof(StepInfo) == 16, "StepInfo is read and written per particle and step");
static_assert(contact::kMaxWallTouches <= 0xFFFF, "wall contacts per particle must fit StepInfo");

struct NoSink {
    KIESEL_HDI void operator()(std::uint32_t, std::uint32_t, const Vec3&, const Vec3&) const {}
};
struct SlotSink {
    Vec3* force;
    Vec3* torque;
    KIESEL_HDI void operator()(std::uint32_t slot, std::uint32_t, const Vec3& f, const Vec3& t) const {
        force[slot] = f;
        torque[slot] = t;
    }
};

// The fields as contact::end_particle_step calls them: inlined here (the device has no cheap
// calls), off for the narrowed wall laws, whose runs have no fields.
struct InlineFields {
    const models::FieldLaw::Params& field;
    const std::uint32_t* id;
    bool allowed;
    KIESEL_HDI bool on() const { return allowed && field.any; }
    KIESEL_HDI std::uint32_t id_of(std::uint32_t i) const { return id[i]; }
    KIESEL_HDI models::FieldResult operator()(const models::FieldState& s, real dt) const {
        return models::FieldLaw::evaluate(field, s, dt);
    }
};

template <class WallL>  // models::WallLaw, or a narrowed one as for PairPass
struct GatherIntegrate {
    ParticleView p;
    const std::uint32_t* in_offsets;
    const std::uint32_t* in_slots;
    const std::uint8_t* in_contact;
    const Vec3* react_f;
    const Vec3* react_t;
    const real* react_q;
    const real* own_q;
    const std::uint32_t* pp_count;
    contact::WallGeometryView walls;
    const std::uint32_t* wall_offsets;
    const std::uint32_t* wall_triangle;
    WallHistory* wall_history;
    Vec3* wall_react_f;
    Vec3* wall_react_t;
    const typename WallL::Params* pw_params;
    models::FieldLaw::Params field;
    std::uint32_t nm;
    contact::StepConstants step;
    StepInfo* info;
    // The narrowed wall law runs only without temperatures and fields: their code compiled out.
    KIESEL_HDI static constexpr bool general() { return std::is_same<WallL, PWModel>::value; }
    KIESEL_HDI void operator()(std::uint32_t i) const {
        StepInfo out{0, pp_count[i] & ~kDeepFlag, 0, 0,
                     static_cast<std::uint8_t>((pp_count[i] & kDeepFlag) ? kDeepPair : 0)};
        if (!p.active[i]) {
            info[i] = out;
            return;
        }
        Vec3 f = p.force[i], t = p.torque[i];
        real q = general() && p.thermal ? own_q[i] : 0;
        for (std::uint32_t s = in_offsets[i]; s < in_offsets[i + 1]; ++s) {
            const std::uint32_t k = in_slots[s];
            if (!in_contact[k]) continue;
            f += react_f[k];
            t += react_t[k];
            if (general() && p.thermal) q += react_q[k];
        }
        const std::uint32_t wb = wall_offsets[i], we = wall_offsets[i + 1];
        const real ti = general() && p.thermal ? p.temperature[i] : 0;
        if (wb != we) {
            const contact::WallBody body{
                p.position[i], p.velocity[i], p.angular_velocity[i], p.radius[i], p.contact_radius[i], p.mass[i], ti};
            const contact::WallContactSums c = contact::particle_wall_contacts<WallL>(
                body, static_cast<std::size_t>(p.material[i]) * nm, pw_params, walls, wb, we, wall_triangle,
                wall_history, step.dt, f, t, SlotSink{wall_react_f, wall_react_t});
            if (c.max_overlap_ratio > kMaxOverlapFraction) out.flags |= kDeepWall;
            if (c.contacts < 0)
                out.flags |= kWallOverflow;
            else
                out.wall_contacts = static_cast<std::uint16_t>(c.contacts);
            q += c.heat;
        }
        const contact::ParticleStepOutcome o = contact::end_particle_step(p, i, f, t, q, ti, general() && p.thermal,
                                                                          InlineFields{field, p.id, general()}, step);
        out.flags |= (o.non_finite ? kNonFinite : 0) | (o.too_fast ? kFast : 0);
        out.max_disp2 = o.disp2;
        out.lost = o.left_domain ? 1 : 0;
        info[i] = out;
    }
};

// Wall reactions summed per block of 4096 particle ids, serially in (id,
// triangle) order within a block: the CPU engine's order, whatever the
// thread count, the skin or the particles' order in memory.
constexpr std::uint32_t kReactionBlock = 4096;
struct BlockWallReactions {
    const std::uint32_t* sorted_slot;  // wall slots in ascending (id, triangle)
    const std::uint32_t* block_start;  // first sorted slot of each id block (blocks + 1)
    const std::uint32_t* wall_triangle;
    const std::uint32_t* triangle_wall;
    const WallHistory* history;
    const Vec3* react_f;
    const Vec3* react_t;
    std::uint32_t walls;
    Vec3* block_f;  // blocks x walls
    Vec3* block_t;
    KIESEL_HDI void operator()(std::uint32_t b) const {
        Vec3* f = block_f + static_cast<std::size_t>(b) * walls;
        Vec3* t = block_t + static_cast<std::size_t>(b) * walls;
        for (std::uint32_t w = 0; w < walls; ++w) f[w] = t[w] = Vec3{};
        for (std::uint32_t k = block_start[b]; k < block_start[b + 1]; ++k) {
            const std::uint32_t s = sorted_slot[k];
            if (history[s].active != 1) continue;
            const std::uint32_t w = triangle_wall[wall_triangle[s]];
            f[w] += react_f[s];
            t[w] += react_t[s];
        }
    }
};
struct BlockStartKey {
    KIESEL_HDI std::uint64_t operator()(std::uint32_t b) const { return std::uint64_t{b} * kReactionBlock << 32; }
};

// ---- launching the step kernels ------------------------------------------------
// One thread per particle. On CUDA the two step kernels are launched here, with launch bounds of
// their own: Thrust's for_each caps them at 128 registers and they spill there, while this launch
// compiles them without a spill, the Hertz-Mindlin ones in fewer registers (110 and 120 against
// 118 and 128 on sm_90; scripts/ptxas-report.sh). KIESEL_CUDA_LAUNCH=thrust goes back to
// thrust::for_each, for the comparison in scripts/gpu-check.sh. The functor is the same one, so
// the host build tests it through thrust::for_each: this is the portable twin.
#ifdef __CUDACC__
// 128 threads a block: at the 110-142 registers these kernels take, blocks of 4 warps waste
// less of an SM's 64k registers than blocks of 8 (at 142: 12 warps resident against 8).
constexpr int kOwnBlock = 128;
template <class F>
__global__ void __launch_bounds__(kOwnBlock) each_particle(F f, std::uint32_t n) {
    const std::uint32_t i = blockIdx.x * kOwnBlock + threadIdx.x;
    if (i < n) f(i);
}
#endif

template <class F>
void for_each_particle(const PoolPolicy& policy, bool own_launch, std::uint32_t n, const F& f) {
#ifdef __CUDACC__
    if (own_launch) {
        if (n == 0) return;
        each_particle<<<(n + kOwnBlock - 1) / kOwnBlock, kOwnBlock>>>(f, n);  // default stream, as Thrust's
        const cudaError_t e = cudaGetLastError();
        if (e != cudaSuccess)
            throw SimulationError(std::string("CUDA launch of a step kernel failed: ") + cudaGetErrorString(e));
        return;
    }
#else
    (void)own_launch;
#endif
    thrust::for_each(policy, count_from(0), count_from(n), f);
}

// KIESEL_CUDA_LAUNCH: own (the default) or thrust. CUDA only; elsewhere it changes nothing.
inline bool own_launch_requested() {
    const char* v = std::getenv("KIESEL_CUDA_LAUNCH");
    if (v == nullptr || std::string(v) == "own") return true;
    if (std::string(v) == "thrust") return false;
    throw SimulationError("KIESEL_CUDA_LAUNCH is '" + std::string(v) + "': use own or thrust");
}

// ---- the engine ------------------------------------------------------------

class DeviceEngine final : public Engine {
public:
    DeviceEngine(const Scene& scene, const SimulatorOptions& options, int threads)
        : scene_(scene),
          threads_(threads),
          laws_(make_law_tables(scene)),
          walls_(scene.walls),
          tuner_(scene.detection.skin_factor, scene.detection.auto_skin) {
        memory_base_ = memory_meter().current;
        memory_meter().peak = memory_base_;
        if (!laws_.host_only.empty())
            throw InputError(scene.source_file, 0, "models",
                             "model '" + laws_.host_only.front() +
                                 "' is a plugin and runs in the CPU engine only; run with --device cpu");
        profile_ = options.profile;
        own_launch_ = own_launch_requested();
        const ParticleState s = make_particle_state(scene, laws_.temperatures, laws_.heat);
        n_ = static_cast<std::uint32_t>(s.size());
        thrust::host_vector<std::uint32_t> ids(n_);
        for (std::uint32_t i = 0; i < n_; ++i) ids[i] = i;
        id_ = ids;
        x_ = s.position;
        v_ = s.velocity;
        w_ = s.angular_velocity;
        q_ = s.orientation;
        f_ = s.force;
        t_ = s.torque;
        r_ = s.radius;
        cr_ = s.contact_radius;
        m_ = s.mass;
        inv_m_ = s.inv_mass;
        inv_i_ = s.inv_inertia;
        mat_ = s.material;
        act_ = s.active;
        // Thermal arrays only for thermal runs (copying an empty std::vector
        // into a device_vector binds a reference to null, which UBSan reports).
        if (laws_.temperatures) {
            temp_ = s.temperature;
            inv_cp_ = s.inv_heat_capacity;
            own_q_.assign(n_, 0);
        }
        x_build_ = s.position;
        pp_count_.assign(n_, 0);
        info_.resize(n_);
        nm_ = static_cast<std::uint32_t>(scene.materials.size());
        pp_params_ = laws_.pair;
        pw_params_ = laws_.wall;
        // Hertz-Mindlin alone (the default) gets its own kernels, as in the CPU engine, with the
        // thermal and field code compiled out: fewer registers (scripts/ptxas-report.sh). Not in
        // thermal runs, whose contact heat comes from additive models these exclude.
        hertz_mindlin_pairs_ = !laws_.temperatures && models::covers_all<models::SolePairHertzMindlin>(laws_.pair);
        hertz_mindlin_walls_ =
            !laws_.temperatures && !laws_.field.any && models::covers_all<models::SoleWallHertzMindlin>(laws_.wall);
        min_cr_ = n_ ? *std::min_element(s.contact_radius.begin(), s.contact_radius.end()) : 1.0;
        offsets_.assign(n_ + 1, 0);
        in_offsets_.assign(n_ + 1, 0);
        wall_offsets_.assign(n_ + 1, 0);
        upload_walls(true);
        stats_.active_particles = n_;
        const std::size_t free = free_device_bytes();
        limit_ = options.device_memory_limit ? options.device_memory_limit : free ? held() + free / 10 * 9 : 0;
    }

    void step() override {
        set_threads();
        const auto start = std::chrono::steady_clock::now();
        phase_start_ = start;
        const real half = 0.5 * skin_;
        const bool rebuilt =
            force_rebuild_ || max_disp2_ > half * half || walls_.max_displacement(time_at_build_, time_) > half;
        if (rebuilt) rebuild_or_explain();
        lap(0);
        const real dt = scene_.time_step;
        const ParticleView p = view();
        if (hertz_mindlin_pairs_)
            pair_pass<models::SolePairHertzMindlin>(p, dt);
        else
            pair_pass<PPModel>(p, dt);
        lap(1);
        if (hertz_mindlin_walls_)
            gather_integrate<models::SoleWallHertzMindlin>(p, dt);
        else
            gather_integrate<PWModel>(p, dt);
        lap(2);
        const StepTotals sum = thrust::transform_reduce(exec(), info_.begin(), info_.end(), TotalOf{},
                                                        StepTotals{0, 0, 0, 0, 0}, MergeTotals{});
        if (sum.flags) report(dt);
        max_disp2_ = std::max(max_disp2_, sum.max_disp2);
        stats_.contacts_pp = sum.pair_contacts;
        stats_.contacts_pw = sum.wall_contacts;
        stats_.lost_particles += sum.lost;
        stats_.active_particles -= sum.lost;
        ++step_;
        time_ = static_cast<double>(step_) * dt;
        resumed_ = false;
        lap(3);
        walls_.move_to(time_);
        upload_walls(false);
        lap(4);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (tuner_.record_step(seconds, rebuilt)) force_rebuild_ = true;
    }

    double current_time() const override { return time_; }
    std::uint64_t steps() const override { return step_; }

    std::vector<std::pair<std::string, double>> phase_seconds() const override {
        if (!profile_) return {};
        static const char* names[kPhases] = {"neighbour lists (rebuilds)", "pair forces", "gather + walls + integrate",
                                             "step reduction + checks", "wall motion + upload"};
        std::vector<std::pair<std::string, double>> out;
        for (int k = 0; k < kPhases; ++k) out.push_back({names[k], phase_[k]});
        return out;
    }
    StepStats current_stats() const override { return stats_; }
    DeviceMemory device_memory() const override { return {held(), memory_meter().peak - memory_base_}; }
    int thread_count() const override { return threads_; }

    Frame snapshot() const override {
        Frame fr;
        fr.time = time_;
        fr.step = step_;
        const thrust::host_vector<std::uint32_t> id = id_;
        const thrust::host_vector<Vec3> x = x_, v = v_, w = w_, f = f_, t = t_;
        const thrust::host_vector<Quat> q = q_;
        const thrust::host_vector<std::uint8_t> act = act_;
        const thrust::host_vector<real> temp =
            laws_.temperatures ? thrust::host_vector<real>(temp_) : thrust::host_vector<real>();
        fr.resize(n_, laws_.temperatures);
        for (std::uint32_t i = 0; i < n_; ++i) {  // back into id order
            const std::uint32_t k = id[i];
            fr.position[k] = x[i];
            fr.velocity[k] = v[i];
            fr.angular_velocity[k] = w[i];
            fr.force[k] = f[i];
            fr.torque[k] = t[i];
            fr.orientation[k] = q[i];
            fr.active[k] = act[i];
            if (laws_.temperatures) fr.temperature[k] = temp[i];
        }
        fr.walls = walls_.states();
        if (resumed_) {  // no step since restore(): the lists are not built, the saved reactions hold
            copy_reactions(resumed_walls_, fr.walls);
        } else {
            add_wall_reactions(fr.walls);
        }
        fr.contacts_pp = stats_.contacts_pp;
        fr.contacts_pw = stats_.contacts_pw;
        fr.history = contact_history();
        return fr;
    }

    // Sums the reactions of the wall slots into the walls, in a fixed order: blocks of
    // particles, each in slot-key order, then the blocks in order.
    void add_wall_reactions(std::vector<WallState>& walls) const {
        const auto nw = static_cast<std::uint32_t>(walls.size());
        const std::uint32_t blocks = (n_ + kReactionBlock - 1) / kReactionBlock;
        const OldKeys by_key = sort_keys(wall_key_);
        const dvec<std::uint64_t>& keys = by_key.sorted;
        const dvec<std::uint32_t>& sorted_slot = by_key.slot;
        dvec<std::uint32_t> block_start(blocks + 1);
        thrust::lower_bound(
            exec(), keys.begin(), keys.end(), thrust::make_transform_iterator(count_from(0), BlockStartKey{}),
            thrust::make_transform_iterator(count_from(blocks + 1), BlockStartKey{}), block_start.begin());
        dvec<Vec3> block_f(static_cast<std::size_t>(blocks) * nw), block_t(static_cast<std::size_t>(blocks) * nw);
        thrust::for_each(exec(), count_from(0), count_from(blocks),
                         BlockWallReactions{raw(sorted_slot), raw(block_start), raw(wall_triangle_),
                                            raw(triangle_wall_), raw(wall_history_), raw(wall_react_f_),
                                            raw(wall_react_t_), nw, raw(block_f), raw(block_t)});
        const thrust::host_vector<Vec3> hf = block_f, ht = block_t;
        for (std::uint32_t b = 0; b < blocks; ++b)
            for (std::uint32_t wall = 0; wall < nw; ++wall) {
                walls[wall].force += hf[static_cast<std::size_t>(b) * nw + wall];
                walls[wall].torque += ht[static_cast<std::size_t>(b) * nw + wall];
            }
    }

    // Contacts of the last step with their springs, sorted by (id, id).
    ContactHistory contact_history() const {
        ContactHistory h;
        h.valid = true;
        h.skin_factor = tuner_.factor();
        const thrust::host_vector<std::uint64_t> wk = wall_key_;
        const thrust::host_vector<std::uint32_t> id = id_, offsets = offsets_, partner = partner_;
        const thrust::host_vector<std::uint8_t> in_contact = in_contact_;
        const thrust::host_vector<Vec3> tangential = tangential_;
        const thrust::host_vector<real> aux = laws_.aux ? thrust::host_vector<real>(aux_) : thrust::host_vector<real>();
        const thrust::host_vector<WallHistory> wh = wall_history_;
        std::vector<std::pair<std::uint64_t, PPModel::History>> pairs, walls;
        for (std::uint32_t i = 0; i < n_; ++i)
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
                if (in_contact[k])
                    pairs.push_back({pair_key(id[i], id[partner[k]]), {tangential[k], laws_.aux ? aux[k] : 0}});
        for (std::size_t k = 0; k < wk.size(); ++k)
            if (wh[k].active == 1) walls.push_back({wk[k], wh[k].model});
        auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
        std::sort(pairs.begin(), pairs.end(), by_key);
        std::sort(walls.begin(), walls.end(), by_key);
        for (const auto& [key, xi] : pairs)
            add_pair_contact(h, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu),
                             xi, laws_.aux);
        for (const auto& [key, xi] : walls)
            add_wall_contact(h, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu),
                             xi, laws_.aux);
        return h;
    }

    // The saved contacts become the "previous" lists (keyed by ids); the
    // first step's rebuild carries them over like any other rebuild.
    void restore(const Frame& f) override {
        thrust::host_vector<std::uint32_t> ids(n_);
        for (std::uint32_t i = 0; i < n_; ++i) ids[i] = i;
        id_ = ids;  // state arrives in id order
        x_ = f.position;
        v_ = f.velocity;
        w_ = f.angular_velocity;
        q_ = f.orientation;
        act_ = f.active;
        // Recomputed by the next step; restored so that a snapshot before it is the saved state.
        f_ = f.force;
        t_ = f.torque;
        resumed_walls_ = f.walls;
        resumed_ = true;
        stats_.contacts_pp = f.contacts_pp;
        stats_.contacts_pw = f.contacts_pw;
        const ParticleState s = make_particle_state(scene_, laws_.temperatures, laws_.heat);
        if (laws_.temperatures) {
            inv_cp_ = s.inv_heat_capacity;
            if (f.temperature.size() == n_) {
                const std::vector<real> t(f.temperature.begin(), f.temperature.end());
                temp_ = t;
            } else {
                temp_ = s.temperature;
            }
        }
        r_ = s.radius;
        cr_ = s.contact_radius;
        m_ = s.mass;
        inv_m_ = s.inv_mass;
        inv_i_ = s.inv_inertia;
        mat_ = s.material;
        step_ = f.step;
        time_ = static_cast<double>(step_) * scene_.time_step;
        walls_.move_to(time_);
        upload_walls(true);
        // The saved pairs as rows of a list (ids are indices now: the state arrives in id order).
        const SavedContacts saved = saved_contacts(f.history, n_);
        thrust::host_vector<Vec3> tangential(saved.pair_history.size());
        thrust::host_vector<real> aux(laws_.aux ? saved.pair_history.size() : 0);
        for (std::size_t k = 0; k < saved.pair_history.size(); ++k) {
            tangential[k] = saved.pair_history[k].tangential;
            if (laws_.aux) aux[k] = saved.pair_history[k].aux;
        }
        thrust::host_vector<std::uint64_t> wk(saved.triangle.size());
        for (std::size_t k = 0; k < wk.size(); ++k)
            wk[k] = pair_key(f.history.wall_ids[2 * k], f.history.wall_ids[2 * k + 1]);
        offsets_ = saved.pair_offsets;
        partner_ = saved.partner;
        tangential_ = tangential;
        if (laws_.aux) aux_ = aux;
        in_contact_.assign(saved.partner.size(), 1);
        wall_key_ = wk;
        wall_history_ = saved.wall_history;
        stats_.lost_particles = inactive_count(f);
        stats_.active_particles = n_ - stats_.lost_particles;
        if (f.history.skin_factor > 0) tuner_.resume_at(f.history.skin_factor);
        builds_ = 0;
        force_rebuild_ = true;
    }

private:
    static constexpr int kPhases = 5;

    template <class Law>
    void pair_pass(const ParticleView& p, real dt) {
        for_each_particle(exec(), own_launch_, n_,
                          PairPass<Law>{p, raw(offsets_), raw(partner_), raw(tangential_),
                                        laws_.aux ? raw(aux_) : nullptr, raw(in_contact_), raw(react_f_), raw(react_t_),
                                        raw(react_q_), raw(own_q_), raw(pp_params_), nm_, raw(pp_count_), dt});
    }
    template <class WallL>
    void gather_integrate(const ParticleView& p, real dt) {
        for_each_particle(exec(), own_launch_, n_,
                          GatherIntegrate<WallL>{.p = p,
                                                 .in_offsets = raw(in_offsets_),
                                                 .in_slots = raw(in_slots_),
                                                 .in_contact = raw(in_contact_),
                                                 .react_f = raw(react_f_),
                                                 .react_t = raw(react_t_),
                                                 .react_q = raw(react_q_),
                                                 .own_q = raw(own_q_),
                                                 .pp_count = raw(pp_count_),
                                                 .walls = wall_view(),
                                                 .wall_offsets = raw(wall_offsets_),
                                                 .wall_triangle = raw(wall_triangle_),
                                                 .wall_history = raw(wall_history_),
                                                 .wall_react_f = raw(wall_react_f_),
                                                 .wall_react_t = raw(wall_react_t_),
                                                 .pw_params = raw(pw_params_),
                                                 .field = laws_.field,
                                                 .nm = nm_,
                                                 .step = {.gravity = scene_.gravity,
                                                          .dt = dt,
                                                          .kick_dt = integrate::kick_dt(step_, dt),
                                                          .time = time_,
                                                          .step = step_,
                                                          .bounded = scene_.domain.enabled,
                                                          .domain_min = scene_.domain.min,
                                                          .domain_max = scene_.domain.max},
                                                 .info = raw(info_)});
    }
    // Thrust's algorithms on the device system, with temporaries from the pool.
    PoolPolicy exec() const { return thrust::device(pool_); }

    // Ends phase k of the step (profiling only: synchronises the device).
    void lap(int k) {
        if (!profile_) return;
        device_synchronize();
        const auto now = std::chrono::steady_clock::now();
        phase_[k] += std::chrono::duration<double>(now - phase_start_).count();
        phase_start_ = now;
    }

    // Rare path: details of a blow-up from a host copy of the state.
    // Lowest id flagged with each problem, as the CPU engine reports it.
    struct Problems {
        std::uint32_t bad_id = kNone, wall_overflow_id = kNone, deep_id = kNone, deep_wall_id = kNone, fast_id = kNone;
    };
    Problems find_problems() const {
        const thrust::host_vector<StepInfo> info = info_;
        const thrust::host_vector<std::uint32_t> id = id_;
        Problems out;
        auto lowest = [](std::uint32_t& slot, std::uint32_t i) { slot = i < slot ? i : slot; };
        for (std::uint32_t i = 0; i < n_; ++i) {
            const std::uint8_t fl = info[i].flags;
            if (fl & kNonFinite) lowest(out.bad_id, id[i]);
            if (fl & kWallOverflow) lowest(out.wall_overflow_id, id[i]);
            if (fl & kDeepPair) lowest(out.deep_id, id[i]);
            if (fl & kDeepWall) lowest(out.deep_wall_id, id[i]);
            if (fl & kFast) lowest(out.fast_id, id[i]);
        }
        return out;
    }

    [[noreturn]] void report(real dt) const {
        const double t = time_ + dt;
        const std::uint64_t k = step_ + 1;
        const Problems sum = find_problems();
        if (sum.wall_overflow_id != kNone)
            report_blow_up(scene_, BlowUp::TooManyWallTriangles, sum.wall_overflow_id, -1, contact::kMaxWallTouches, t,
                           k);
        if (sum.bad_id != kNone) report_blow_up(scene_, BlowUp::NonFinite, sum.bad_id, -1, 0, t, k);
        const Frame f = snapshot();
        const ParticleState s = make_particle_state(scene_);
        if (sum.deep_id != kNone) {
            const std::uint32_t i = sum.deep_id;
            std::int64_t partner = -1;
            real worst = -1;
            for (std::uint32_t j = 0; j < n_; ++j) {
                if (j == i || !f.active[j]) continue;
                const real ratio = (s.radius[i] + s.radius[j] - norm(f.position[i] - f.position[j])) /
                                   std::min(s.radius[i], s.radius[j]);
                if (ratio > worst) {
                    worst = ratio;
                    partner = j;
                }
            }
            report_blow_up(scene_, BlowUp::Overlap, i, partner, worst, t, k);
        }
        if (sum.deep_wall_id != kNone) {
            const std::uint32_t i = sum.deep_wall_id;
            real ratio = 0;
            const auto& vx = walls_.vertices();
            for (const auto& tri : walls_.triangles()) {
                const Vec3 cp =
                    geometry::closest_point_on_triangle(f.position[i], vx[tri[0]], vx[tri[1]], vx[tri[2]]).point;
                ratio = std::max(ratio, (s.radius[i] - norm(f.position[i] - cp)) / s.radius[i]);
            }
            report_blow_up(scene_, BlowUp::WallOverlap, i, -1, ratio, t, k);
        }
        report_blow_up(scene_, BlowUp::Speed, sum.fast_id, -1,
                       norm(f.velocity[sum.fast_id]) * dt / s.radius[sum.fast_id], t, k);
    }

    void set_threads() const {
#if THRUST_DEVICE_SYSTEM == THRUST_DEVICE_SYSTEM_OMP
        omp_set_num_threads(threads_);
#endif
    }

    ParticleView view() {
        return {{.position = raw(x_),
                 .velocity = raw(v_),
                 .angular_velocity = raw(w_),
                 .orientation = raw(q_),
                 .force = raw(f_),
                 .torque = raw(t_),
                 .radius = raw(r_),
                 .contact_radius = raw(cr_),
                 .mass = raw(m_),
                 .inv_mass = raw(inv_m_),
                 .inv_inertia = raw(inv_i_),
                 .material = raw(mat_),
                 .active = raw(act_),
                 .temperature = raw(temp_),
                 .inv_heat_capacity = raw(inv_cp_),
                 .position_at_build = raw(x_build_)},
                raw(id_),
                laws_.temperatures};
    }

    contact::WallGeometryView wall_view() const {
        return {raw(vertices_),      raw(triangles_),     raw(normals_),      raw(plane_offsets_), raw(triangle_wall_),
                raw(wall_material_), raw(wall_velocity_), raw(wall_angular_), raw(wall_centre_)};
    }

    // Walls live on the host (few triangles, closed-form motion); their
    // current geometry is copied to the device after each move.
    void upload_walls(bool first) {
        const contact::WallGeometryView h = walls_.view();
        const std::size_t nt = walls_.triangle_count(), nw = walls_.wall_count();
        const std::size_t nv = walls_.vertices().size();
        if (first) {
            triangles_.assign(h.triangles, h.triangles + nt);
            triangle_wall_.assign(h.triangle_wall, h.triangle_wall + nt);
            wall_material_.assign(h.wall_material, h.wall_material + nw);
            wall_velocity_.assign(h.wall_velocity, h.wall_velocity + nw);
            wall_angular_.assign(h.wall_angular_velocity, h.wall_angular_velocity + nw);
        } else if (walls_.max_displacement(0, 1) == 0) {
            return;  // nothing moves
        }
        vertices_.assign(h.vertices, h.vertices + nv);
        normals_.assign(h.normals, h.normals + nt);
        plane_offsets_.assign(h.plane_offsets, h.plane_offsets + nt);
        wall_centre_.assign(h.wall_centre, h.wall_centre + nw);
    }

    // Sorts the particles along a Morton curve of the grid's cells. All
    // per-particle arrays move together; lists are rebuilt right after and
    // matched by ids, so results do not change.
    void reorder(const nsearch::CellGrid& grid) {
        dvec<std::uint64_t> code(n_);
        thrust::transform(exec(), count_from(0), count_from(n_), code.begin(), MortonOf{view(), grid});
        dvec<std::uint32_t> perm(n_);
        thrust::sequence(exec(), perm.begin(), perm.end());
        thrust::stable_sort_by_key(exec(), code.begin(), code.end(), perm.begin());
        release(code);
        permute(id_, perm);
        permute(x_, perm);
        permute(v_, perm);
        permute(w_, perm);
        permute(q_, perm);
        permute(f_, perm);
        permute(t_, perm);
        permute(r_, perm);
        permute(cr_, perm);
        permute(m_, perm);
        permute(inv_m_, perm);
        permute(inv_i_, perm);
        permute(mat_, perm);
        permute(act_, perm);
        if (laws_.temperatures) {
            permute(temp_, perm);
            permute(inv_cp_, perm);
        }
    }
    template <class T>
    static void release(dvec<T>& v) {
        dvec<T>().swap(v);
    }
    template <class T>
    void permute(dvec<T>& v, const dvec<std::uint32_t>& perm) const {
        dvec<T> out(v.size());
        thrust::gather(exec(), perm.begin(), perm.end(), v.begin(), out.begin());
        v.swap(out);
    }

    // A list's keys sorted, with the slot each came from: the lookup table
    // that carries per-slot values over a rebuild.
    struct OldKeys {
        dvec<std::uint64_t> sorted;
        dvec<std::uint32_t> slot;
        OldKeysView view() const { return {raw(sorted), raw(slot), static_cast<std::uint32_t>(sorted.size())}; }
    };
    OldKeys sort_keys(const dvec<std::uint64_t>& keys) const {
        OldKeys out{keys, dvec<std::uint32_t>(keys.size())};
        thrust::sequence(exec(), out.slot.begin(), out.slot.end());
        thrust::sort_by_key(exec(), out.sorted.begin(), out.sorted.end(), out.slot.begin());
        return out;
    }
    // The pair list's keys sorted, with their slots.
    OldKeys sorted_pair_keys() const {
        const std::uint32_t slots = static_cast<std::uint32_t>(partner_.size());
        OldKeys out{dvec<std::uint64_t>(slots), dvec<std::uint32_t>(slots)};
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         SlotKeys{raw(id_), raw(offsets_), raw(partner_), raw(out.sorted), raw(out.slot)});
        thrust::sort_by_key(exec(), out.sorted.begin(), out.sorted.end(), out.slot.begin());
        return out;
    }
    // values (per old slot) become values per new slot: from[k] is slot k's old slot or kNone.
    template <class T>
    void take(const dvec<std::uint32_t>& from, dvec<T>& values) const {
        dvec<T> out(from.size());
        thrust::for_each(exec(), count_from(0), count_from(static_cast<std::uint32_t>(from.size())),
                         TakeFrom<T>{raw(from), raw(values), raw(out)});
        values.swap(out);
    }
    // values (per old slot) become values per new slot, matched by key; new pairs get T{}.
    template <class T>
    void carry(const OldKeys& old, const dvec<std::uint64_t>& new_keys, dvec<T>& values) const {
        dvec<T> out(new_keys.size());
        thrust::for_each(exec(), count_from(0), count_from(static_cast<std::uint32_t>(new_keys.size())),
                         CarryOver<T>{raw(new_keys), old.view(), raw(values), raw(out)});
        values.swap(out);
    }

    // A list build is where the engine allocates; running out of device memory there (the
    // limit above the memory really free, or bins and sort buffers beyond the estimate) ends
    // the run with the numbers, not an exception from deep inside Thrust.
    void rebuild_or_explain() {
        try {
            rebuild();
        } catch (const std::bad_alloc&) {
            std::ostringstream msg;
            msg << "out of device memory in the neighbour-list build at time " << time_ << " s (step " << step_
                << "): the engine held " << held() / 1e6 << " MB for " << n_ << " particles with a skin of " << skin_
                << " m; set --device-memory-limit below the device's free memory, or use a smaller "
                << "skin or a device with more memory";
            throw DeviceMemoryError(msg.str());
        }
    }

    void rebuild() {
        skin_ = tuner_.factor() * min_cr_;
        const Bounds b =
            thrust::transform_reduce(exec(), count_from(0), count_from(n_), BoundsOf{view()},
                                     Bounds{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}, 0, 0}, MergeBounds{});
        const Vec3 lo = b.active ? b.lo : Vec3{}, hi = b.active ? b.hi : Vec3{};
        const nsearch::CellGrid grid = nsearch::make_cell_grid(
            lo, hi, 2 * b.max_cr + skin_, std::max<std::uint64_t>(2 * std::uint64_t{b.active}, 64));
        // The old pairs' keys, sorted, while the rows and the ids still describe them (the
        // re-sort below moves the particles): the new slots find their springs by them.
        OldKeys old_pairs = sorted_pair_keys();
        // Arrays this build writes from scratch go first: the build's peak is then the new
        // lists beside the old springs alone (pair_build_peak).
        release(partner_);
        release(in_slots_);
        release(react_f_);
        release(react_t_);
        release(react_q_);
        release(wall_react_f_);
        release(wall_react_t_);
        if (reorders_now()) reorder(grid);
        // The lists' own peak, for the memory limit's backstop at the end (the re-sort's,
        // 48 B a particle above what is held, does not depend on the skin).
        const PeakWindow window(memory_meter());

        std::uint32_t slots = 0;
        {
            // Bin particles by cell (stable: ascending index within a cell).
            const auto cells = static_cast<std::uint32_t>(grid.cell_count());
            dvec<std::uint32_t> cell(n_), items(n_), cell_start(cells + 1);
            thrust::transform(exec(), count_from(0), count_from(n_), cell.begin(), CellOf{view(), grid});
            thrust::sequence(exec(), items.begin(), items.end());
            thrust::stable_sort_by_key(exec(), cell.begin(), cell.end(), items.begin());
            thrust::lower_bound(exec(), cell.begin(), cell.end(), count_from(0), count_from(cells + 1),
                                cell_start.begin());
            const nsearch::CellsView cv{grid, raw(cell_start), raw(items)};
            // Pair list: count, scan, fill (rows sorted by partner id).
            dvec<std::uint32_t> count(n_ + 1, 0);
            slots = count_pairs(view(), cv, count, old_pairs.sorted.size());
            partner_.resize(slots);
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             FillPairs{view(), cv, skin_, raw(offsets_), raw(partner_)});
        }
        // Springs, model states and contact flags of pairs that persist.
        {
            dvec<std::uint32_t> from(slots);
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             MatchOldSlots{raw(id_), raw(offsets_), raw(partner_), old_pairs.view(), raw(from)});
            release(old_pairs.sorted);
            release(old_pairs.slot);
            take(from, tangential_);
            if (laws_.aux) take(from, aux_);
            take(from, in_contact_);
        }
        // Transposed view: slots grouped by partner, owners by ascending id.
        {
            dvec<std::uint64_t> in_key(slots);
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             IncomingKey{view(), raw(offsets_), raw(partner_), raw(in_key)});
            in_slots_.resize(slots);
            thrust::sequence(exec(), in_slots_.begin(), in_slots_.end());
            thrust::sort_by_key(exec(), in_key.begin(), in_key.end(), in_slots_.begin());
            in_offsets_.resize(n_ + 1);
            thrust::lower_bound(
                exec(), in_key.begin(), in_key.end(), thrust::make_transform_iterator(count_from(0), RowStartKey{}),
                thrust::make_transform_iterator(count_from(n_ + 1), RowStartKey{}), in_offsets_.begin());
        }
        react_f_.resize(slots);
        react_t_.resize(slots);
        if (laws_.temperatures) react_q_.resize(slots);

        rebuild_wall_list(grid, b.max_cr);
        x_build_ = x_;
        time_at_build_ = time_;
        max_disp2_ = 0;
        force_rebuild_ = false;
        // Above the limit all the same (the estimate fell short): the next build smaller.
        if (limit_ != 0 && window.peak() - memory_base_ > limit_) lower_skin_cap();
        pool_.trim();
        ++builds_;
        ++stats_.verlet_rebuilds;
        stats_.skin = skin_;
    }

    // Counts the new pair list (row sizes into `count`, offsets_ scanned) and returns its slots.
    // Lowers the skin, and caps the tuner, while the build would take more device memory than
    // the limit: the lists of a larger skin hold more pairs, and results do not depend on it.
    std::uint32_t count_pairs(const ParticleView& p, const nsearch::CellsView& cv, dvec<std::uint32_t>& count,
                              std::size_t old_slots) {
        for (;;) {
            thrust::for_each(exec(), count_from(0), count_from(n_), CountPairs{p, cv, skin_, raw(count)});
            offsets_.resize(n_ + 1);
            thrust::exclusive_scan(exec(), count.begin(), count.end(), offsets_.begin());
            const std::uint32_t slots = offsets_.back();
            const std::size_t need = pair_build_peak(slots, old_slots);
            if (limit_ == 0 || need <= limit_) return slots;
            if (tuner_.factor() <= tuner_.min_factor()) {
                std::ostringstream msg;
                msg << "device memory limit of " << limit_ / 1e6 << " MB is too small for this scene: at time " << time_
                    << " s the neighbour-list build needs about " << need / 1e6 << " MB even at the "
                    << "smallest skin (" << skin_ << " m, " << slots << " pairs for " << n_
                    << " particles); raise --device-memory-limit or use a device with more memory";
                throw DeviceMemoryError(msg.str());
            }
            skin_ = lower_skin_cap();
        }
    }
    // Caps the skin a step (x 0.8) below the present one for the memory limit; returns the cap, m.
    real lower_skin_cap() {
        tuner_.cap(tuner_.factor() * 0.8);
        stats_.skin_memory_cap = tuner_.factor() * min_cr_;
        return stats_.skin_memory_cap;
    }
    // Device memory at the peak of the list build with `slots` (S) pair slots where the old
    // list had O, from what is held now (H: the particles, this build's bins and counts, the
    // old keys sorted with their slots (12 B a slot) and the sort's buffers, the old springs,
    // the pool's other cached buffers). Per slot, the list keeps partner 4 + spring 24 +
    // flag 1 (+ aux 8) = k B, the reactions 48 (+ heat 8) B, the transposed index 4 B. The
    // peak is the larger of
    //   carrying the springs: H + 32 S (partners, the old slot of each new one, new springs),
    //   the finished lists:   H - (8 + k) O + (k + 4 + reactions + 12) S (the transposed sort's
    //                         buffers, if the pool cannot reuse the old sort's),
    // the latter with the wall list's build, taken as 120 B per wall slot now (48 B a particle
    // at the first build, which has no wall list yet); then a margin of 1/16 and 16 KiB for the
    // small arrays (cell starts, wall entries). An upper bound: Backends.DeviceMemoryLimit*
    // check it against the meter.
    std::size_t pair_build_peak(std::uint32_t slots, std::size_t old_slots) const {
        const std::size_t s = slots, o = old_slots, w = wall_key_.size();
        const std::size_t k = 29 + (laws_.aux ? 8 : 0), react = 48 + (laws_.temperatures ? 8 : 0);
        const std::size_t carrying = held() + 32 * s;
        const std::size_t walls = builds_ == 0 ? 48 * std::size_t{n_} : 120 * w;
        const std::size_t finished = held() + (k + 16 + react) * s + walls - std::min(held(), (8 + k) * o);
        const std::size_t peak = std::max(carrying, finished);
        return peak + peak / 16 + 16384;
    }
    bool reorders_now() const { return builds_ % kReorderEvery == 0; }
    std::size_t held() const { return memory_meter().current - memory_base_; }

    void rebuild_wall_list(const nsearch::CellGrid& grid, real max_cr) {
        const auto nt = static_cast<std::uint32_t>(walls_.triangle_count());
        const TriangleView tv{raw(vertices_), raw(triangles_), raw(normals_), raw(plane_offsets_)};
        const real reach = max_cr + skin_;
        dvec<std::uint32_t> tcount(nt + 1, 0), toffsets(nt + 1);
        thrust::for_each(exec(), count_from(0), count_from(nt), CountTriangleCells{tv, grid, reach, raw(tcount)});
        thrust::exclusive_scan(exec(), tcount.begin(), tcount.end(), toffsets.begin());
        dvec<std::uint64_t> entry(toffsets.back());
        thrust::for_each(exec(), count_from(0), count_from(nt),
                         FillTriangleCells{tv, grid, reach, raw(toffsets), raw(entry)});
        thrust::sort(exec(), entry.begin(), entry.end());  // by cell, then triangle
        const auto cells = static_cast<std::uint32_t>(grid.cell_count());
        dvec<std::uint32_t> cell_start(cells + 1);
        thrust::lower_bound(exec(), entry.begin(), entry.end(),
                            thrust::make_transform_iterator(count_from(0), RowStartKey{}),
                            thrust::make_transform_iterator(count_from(cells + 1), RowStartKey{}), cell_start.begin());
        const ParticleView p = view();
        dvec<std::uint32_t> count(n_ + 1, 0);
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         CountWallSlots{p, tv, grid, raw(cell_start), raw(entry), skin_, raw(count)});
        wall_offsets_.resize(n_ + 1);
        thrust::exclusive_scan(exec(), count.begin(), count.end(), wall_offsets_.begin());
        const std::uint32_t slots = wall_offsets_.back();
        wall_triangle_.resize(slots);
        dvec<std::uint64_t> key(slots);
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         FillWallSlots{p, tv, grid, raw(cell_start), raw(entry), skin_, raw(wall_offsets_),
                                       raw(wall_triangle_), raw(key)});
        carry(sort_keys(wall_key_), key, wall_history_);
        wall_key_.swap(key);
        wall_react_f_.resize(slots);
        wall_react_t_.resize(slots);
    }

    mutable TemporaryPool pool_;  // first member: the last to go
    std::size_t memory_base_ = 0;
    std::size_t limit_ = 0;  // bytes this engine may hold (SimulatorOptions::device_memory_limit); 0 = none
    Scene scene_;
    int threads_;
    LawTables laws_;
    WallSet walls_;
    nsearch::SkinTuner tuner_;
    std::uint32_t n_ = 0, nm_ = 0;
    dvec<std::uint32_t> id_;
    dvec<Vec3> x_, v_, w_, f_, t_, x_build_;
    dvec<Quat> q_;
    dvec<real> r_, cr_, m_, inv_m_, inv_i_;
    dvec<real> temp_, inv_cp_, own_q_;  // thermal runs only
    dvec<std::int32_t> mat_;
    dvec<std::uint8_t> act_;
    dvec<std::uint32_t> pp_count_;
    dvec<StepInfo> info_;
    dvec<PPModel::Params> pp_params_;
    dvec<PWModel::Params> pw_params_;
    // particle-particle list
    dvec<std::uint32_t> offsets_, partner_, in_offsets_, in_slots_;
    dvec<Vec3> tangential_;
    dvec<real> aux_;  // runs whose models keep a per-contact state only (LawTables::aux)
    dvec<std::uint8_t> in_contact_;
    dvec<Vec3> react_f_, react_t_;
    dvec<real> react_q_;  // thermal runs only
    // particle-wall list and walls
    dvec<std::uint32_t> wall_offsets_, wall_triangle_;
    dvec<std::uint64_t> wall_key_;
    dvec<WallHistory> wall_history_;
    dvec<Vec3> wall_react_f_, wall_react_t_;
    dvec<Vec3> vertices_, normals_, wall_velocity_, wall_angular_, wall_centre_;
    dvec<std::array<std::uint32_t, 3>> triangles_;
    dvec<real> plane_offsets_;
    dvec<std::uint32_t> triangle_wall_;
    dvec<std::int32_t> wall_material_;

    real min_cr_ = 1, skin_ = 0, max_disp2_ = 0;
    double time_ = 0, time_at_build_ = 0;
    std::uint64_t step_ = 0, builds_ = 0;
    bool force_rebuild_ = true;
    bool resumed_ = false;                  // restore() done, no step since
    std::vector<WallState> resumed_walls_;  // the walls of the frame restored from
    bool hertz_mindlin_pairs_ = false, hertz_mindlin_walls_ = false;
    StepStats stats_;
    bool profile_ = false;
    bool own_launch_ = true;  // KIESEL_CUDA_LAUNCH: the step kernels launched by for_each_particle's own kernel
    double phase_[kPhases] = {};
    std::chrono::steady_clock::time_point phase_start_;
};

}  // namespace

std::unique_ptr<Engine> make_engine(const Scene& scene, const SimulatorOptions& options, int threads) {
    return std::make_unique<DeviceEngine>(scene, options, threads);
}

}  // namespace kiesel::sim::KIESEL_DEVICE_NS
