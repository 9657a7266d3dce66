#pragma once
// The step functors of the device engine and their launch: PairPass (each
// particle's own contacts), BondPass (each bond's loads), GatherIntegrate
// (incoming reactions, bond loads, walls, then contact::end_particle_step), the per-particle StepInfo and its sum, and
// the wall reactions summed in a fixed order. Part of the one device-engine source (device_engine.inl).
#include "kiesel/contact/reaction_blocks.hpp"
#include "kiesel/sim/device/device_views.hpp"

namespace kiesel::sim::KIESEL_DEVICE_NS {
namespace {

// ---- the step --------------------------------------------------------------

// A pair slot's history in the split per-slot arrays (the spring; the model's
// state and the rolling spring where a run has such a model), as
// contact::open_slot writes it.
template <class History>
struct SplitHistoryRef {
    Vec3* tangential;
    real* aux;      // null in runs without such a model
    Vec3* rolling;  // null in runs without rolling_model: epsd
    KIESEL_HDI void operator=(const History& h) const {
        *tangential = h.tangential;
        if (aux) *aux = h.aux;
        if (rolling) *rolling = h.rolling;
    }
};
// Slot k's SplitHistoryRef, for contact::open_row.
template <class History>
struct SplitHistoryAt {
    Vec3* tangential;
    real* aux;
    Vec3* rolling;
    KIESEL_HDI SplitHistoryRef<History> operator()(std::uint32_t k) const {
        return {tangential + k, aux ? aux + k : nullptr, rolling ? rolling + k : nullptr};
    }
};

// Law: models::PairLaw, or a narrowed law (sole_contact_law.hpp) when every
// material pair uses one model alone: a smaller kernel, fewer registers.
// kRolling: the run keeps rolling springs (rolling_model: epsd). A template
// argument, not only a null pointer, so that the other runs' kernels neither
// load nor keep a spring: with a runtime check alone they took 8 to 10 more
// registers on sm_90 (docs/gpu.md).
// Box: NoPeriodicBox, or the PeriodicBox of a periodic run (each partner at its nearest image).
// kLaws: the run's conductivities follow temperature laws (ParticleView::thermal_law set; PairLaw
// only). A template parameter, not a branch: one kernel holding both contact paths went from
// 146-158 registers without spills to 255 with 800 B of spills on sm_90 (scripts/ptxas-report.sh).
template <class Law, bool kRolling, class Box = NoPeriodicBox, bool kLaws = false>
struct PairPass {
    ParticleView p;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    Vec3* tangential;          // per slot: the tangential spring
    real* aux;                 // per slot: the model's state (runs with such a model only, else null)
    Vec3* rolling;             // per slot: the rolling spring (kRolling runs only, else null)
    std::uint8_t* in_contact;  // per slot: its state, a contact::SlotStates<std::uint8_t> byte
    Vec3* react_f;             // per slot: force on the partner
    Vec3* react_t;             // per slot: torque on the partner
    real* react_q;             // per slot: heat into the partner (thermal runs only)
    real* own_q;               // per particle: heat from its own slots (thermal runs only)
    const typename Law::Params* params;
    std::uint32_t nm;
    std::uint32_t* pp_count;  // per particle; the top bit flags an overlap past the blow-up limit
    real dt;
    Box box;
    // The narrowed laws run only without temperatures: thermal code compiled out.
    KIESEL_HDI bool thermal() const { return std::is_same<Law, PairLaw>::value && p.thermal; }
    KIESEL_HDI void operator()(std::uint32_t i) const {
        Vec3 f{}, t{};
        real q = 0;
        std::uint32_t n = 0;
        bool deep = false;
        const SplitHistoryAt<typename Law::History> history_at{tangential, aux, kRolling ? rolling : nullptr};
        if (p.active[i]) {
            const Vec3 xi = p.position[i];
            const real ri = p.radius[i], rci = p.contact_radius[i];
            const real ti = thermal() ? p.temperature[i] : 0;
            // Each particle's conductivity at its temperature, where the run follows such laws.
            constexpr bool laws = kLaws && std::is_same<Law, PairLaw>::value;
            real ki = 0;
            if constexpr (laws) ki = conductivity_at(p.thermal_law[p.material[i]], ti);
            const std::uint32_t row = static_cast<std::uint32_t>(p.material[i]) * nm;
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                const std::uint32_t j = partner[k];
                const real range = rci + p.contact_radius[j];
                contact::PairContactResult r;
                Vec3 xj = p.position[j];
                const auto image = box.move_to_nearest_image(xi, xj);
                bool in_range = norm2(xi - xj) < range * range && p.active[j];
                if (in_range) {
                    Vec3 vj = p.velocity[j];
                    Box::add_shift(image, vj);
                    const contact::PairBodies bodies{xi,
                                                     xj,
                                                     p.velocity[i],
                                                     vj,
                                                     p.angular_velocity[i],
                                                     p.angular_velocity[j],
                                                     ri,
                                                     p.radius[j],
                                                     p.mass[i],
                                                     p.mass[j],
                                                     ti,
                                                     thermal() ? p.temperature[j] : 0};
                    typename Law::History h{tangential[k], aux ? aux[k] : 0, kRolling ? rolling[k] : Vec3{}};
                    constexpr int kCopy = std::is_same<Box, NoPeriodicBox>::value ? 0 : 1;
                    const typename Law::Params& pp = params[row + static_cast<std::uint32_t>(p.material[j])];
                    if constexpr (laws) {  // the law runs' own instantiation (kCopy + 2)
                        in_range = contact::evaluate_pair<Law, kCopy + 2>(
                            contact::with_conductivities(
                                pp, ki, conductivity_at(p.thermal_law[p.material[j]], p.temperature[j])),
                            h, bodies, range, dt, r);
                    } else {
                        in_range = contact::evaluate_pair<Law, kCopy>(pp, h, bodies, range, dt, r);
                    }
                    tangential[k] = h.tangential;
                    if (aux) aux[k] = h.aux;
                    if (kRolling) rolling[k] = h.rolling;
                }
                if (!in_range) {
                    if (contact::was_in_contact(in_contact[k]))  // the contact opened in this step
                        contact::open_slot<typename Law::History>(in_contact[k], history_at(k));
                    continue;
                }
                f += r.force_i;
                t += r.torque_i;
                q += r.heat;
                deep = deep || contact::past_overlap_limit(r.overlap, ri, p.radius[j]);
                react_f[k] = -r.force_i;
                react_t[k] = r.torque_j;
                if (thermal()) react_q[k] = -r.heat;
                in_contact[k] = contact::SlotStates<std::uint8_t>::kInContact;
                if (r.overlap > 0) ++n;
            }
        } else {
            contact::open_row<typename Law::History>(offsets[i], offsets[i + 1], in_contact, history_at);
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

// The contacts of a state that no step has evaluated, per particle as PairPass and
// GatherIntegrate count them (own pair slots, wall slots) but without a model, and their sum.
struct ContactCounts {
    std::uint64_t pairs, walls;
};
struct CountContacts {
    ParticleView p;
    const std::uint32_t* offsets;
    const std::uint32_t* partner;
    contact::WallGeometryView walls;
    const std::uint32_t* wall_offsets;
    const std::uint32_t* wall_triangle;
    BuildBox box;
    contact::WallImages images;  // used when images_on (periodic runs with walls)
    bool images_on;
    KIESEL_HDI ContactCounts operator()(std::uint32_t i) const {
        ContactCounts c{0, 0};
        if (!p.active[i]) return c;
        const Vec3 xi = p.position[i];
        const real ri = p.radius[i], rci = p.contact_radius[i];
        for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
            const std::uint32_t j = partner[k];
            const Vec3 xj = box.on ? xi - box.box.minimum_image(xi, p.position[j]) : p.position[j];
            if (p.active[j] && contact::counts_as_contact(xi, xj, ri, p.radius[j], rci + p.contact_radius[j]))
                ++c.pairs;
        }
        const int w = images_on ? contact::count_wall_contacts(xi, ri, rci, walls, wall_offsets[i], wall_offsets[i + 1],
                                                               wall_triangle, images)
                                : contact::count_wall_contacts(xi, ri, rci, walls, wall_offsets[i], wall_offsets[i + 1],
                                                               wall_triangle);
        if (w > 0) c.walls = static_cast<std::uint64_t>(w);  // -1 (too many triangles): the first step reports it
        return c;
    }
};
struct MergeContactCounts {
    KIESEL_HDI ContactCounts operator()(const ContactCounts& a, const ContactCounts& b) const {
        return {a.pairs + b.pairs, a.walls + b.walls};
    }
};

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

// The bond pass: one bond per thread, its loads into its own record (contact/bond_step.hpp);
// the sum is the number of bonds that broke in this step. Box as for PairPass.
template <class Box = NoPeriodicBox>
struct BondPass {
    ParticleView p;
    contact::BondArrays bonds;
    const std::uint32_t* slot_of;  // per particle id: its memory slot
    const models::SolidBondLaw::Params* params;
    contact::BondStepConstants step;
    Box box;
    struct SlotOf {
        const std::uint32_t* slot;
        KIESEL_HDI std::uint32_t operator()(std::uint32_t id) const { return slot[id]; }
    };
    KIESEL_HDI std::uint32_t operator()(std::uint32_t bond) const {
        return contact::bond_step(bonds, bond, p, SlotOf{slot_of}, params, step, box);
    }
};

// Periodic runs, after GatherIntegrate: each active particle's drift into its displacement, then
// into the box (contact/periodic_step.hpp).
struct WrapPeriodic {
    ParticleView p;
    Vec3* displacement;
    Vec3* position_at_build;
    PeriodicBox box;
    real dt;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        if (!p.active[i]) return;
        contact::periodic_end_of_step(box, p.position[i], p.velocity[i], displacement[i], position_at_build[i], dt);
    }
};

// Per particle slot: slot_of[id[i]] = i.
struct SlotOfId {
    const std::uint32_t* id;
    std::uint32_t* slot_of;
    KIESEL_HDI void operator()(std::uint32_t i) const { slot_of[id[i]] = i; }
};

// WallL: models::WallLaw, or a narrowed one as for PairPass; kBonds: the run has solid bonds
// (their loads are added; compiled out otherwise); Images: contact::WallImages in periodic runs
// with walls (the walls' images across the faces), else the empty contact::NoWallImages.
template <class WallL, bool kBonds = false, class Images = contact::NoWallImages>
struct GatherIntegrate {
    ParticleView p;
    const std::uint32_t* in_offsets;
    const std::uint32_t* in_slots;
    const std::uint8_t* in_contact;
    const Vec3* react_f;
    const Vec3* react_t;
    const real* react_q;
    const real* own_q;
    contact::BondIncidence bond_incidence;  // kBonds runs only
    const std::uint32_t* bond_end_i;
    const models::BondForce* bond_load;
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
    Images images;
    // The narrowed wall law runs only without temperatures and fields: their code compiled out.
    KIESEL_HDI static constexpr bool general() { return std::is_same<WallL, WallLaw>::value; }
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
            if (!contact::was_in_contact(in_contact[k])) continue;
            f += react_f[k];
            t += react_t[k];
            if (general() && p.thermal) q += react_q[k];
        }
        if (kBonds) {
            real bond_heat = 0;
            contact::add_bond_loads(bond_incidence, bond_end_i, bond_load, p.id[i], f, t, bond_heat);
            if (general() && p.thermal) q += bond_heat;
        }
        const std::uint32_t wb = wall_offsets[i], we = wall_offsets[i + 1];
        const real ti = general() && p.thermal ? p.temperature[i] : 0;
        if (wb != we) {
            const contact::WallBody body{
                p.position[i], p.velocity[i], p.angular_velocity[i], p.radius[i], p.contact_radius[i], p.mass[i], ti};
            const contact::WallContactSums c = contact::particle_wall_contacts<WallL>(
                body, static_cast<std::size_t>(p.material[i]) * nm, pw_params, walls, wb, we, wall_triangle,
                wall_history, step.dt, f, t, SlotSink{wall_react_f, wall_react_t}, images);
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

// Wall reactions summed per block of particle ids, serially in (id, triangle) order within a
// block: the CPU engine's order, whatever the thread count, the skin or the particles' order in
// memory (contact/reaction_blocks.hpp).
constexpr std::uint32_t kReactionBlock = contact::kWallReactionBlock;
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
// compiles them without a spill, the Hertz-Mindlin ones in fewer registers (the figures are in
// docs/gpu.md, from scripts/ptxas-report.sh). KIESEL_CUDA_LAUNCH=thrust goes back to
// thrust::for_each, for the comparison in scripts/gpu-check.sh. The functor is the same one, so
// the host build tests it through thrust::for_each: this is the portable twin.
#ifdef __CUDACC__
// 128 threads a block: at the register counts these kernels take (above 100), blocks of 4 warps
// waste less of an SM's 64k registers than blocks of 8 (docs/gpu.md).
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

}  // namespace
}  // namespace kiesel::sim::KIESEL_DEVICE_NS
