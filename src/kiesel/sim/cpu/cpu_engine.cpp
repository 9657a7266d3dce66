#include "kiesel/sim/engine.hpp"

#include <omp.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <string>

#include "kiesel/contact/bond_step.hpp"
#include "kiesel/contact/contact_slots.hpp"
#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/contact/particle_step.hpp"
#include "kiesel/contact/periodic_step.hpp"
#include "kiesel/contact/reaction_blocks.hpp"
#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"
#include "kiesel/models/sole_contact_law.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/nsearch/wall_images.hpp"
#include "kiesel/nsearch/wall_list.hpp"
#include "kiesel/sim/bond_set.hpp"
#include "kiesel/sim/box_motion.hpp"
#include "kiesel/sim/contact_sampling.hpp"
#include "kiesel/sim/cpu/contact_lanes.hpp"
#include "kiesel/sim/cpu/particle_order.hpp"
#include "kiesel/sim/cpu/thread_tuner.hpp"
#include "kiesel/sim/frame_state.hpp"
#include "kiesel/sim/inflow.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/particle_state.hpp"
#include "kiesel/sim/phase_times.hpp"
#include "kiesel/sim/stability.hpp"
#include "kiesel/sim/wall_set.hpp"

namespace kiesel::sim {
namespace {

using models::PairLaw;
using models::WallLaw;
// Fast paths for tables that hold Hertz-Mindlin alone, the default model:
// the passes run with its evaluate inlined (sole_contact_law.hpp), fewer
// instructions per contact. Only in runs without temperatures: with them the
// contact heat comes from additive models, which these paths exclude, so
// more instantiations of the passes would buy nothing.
using PPHertzMindlin = models::SolePairHertzMindlin;
using PWHertzMindlin = models::SoleWallHertzMindlin;

// Reaction of a contact on the partner particle, kept until the partner
// gathers it (a fixed-order reduction instead of atomics or races).
struct PairReaction {
    Vec3 force;
    Vec3 torque;
    real heat;  // W, into the partner
};

// The deepest pair overlap a pass met past the limit (contact::past_overlap_limit), for the
// report: the largest ratio of overlap to the smaller radius, the lowest ids among equals, as
// CpuEngine::report_deepest_pair finds it by a search of the list.
struct DeepestPair {
    real ratio = -std::numeric_limits<real>::infinity();
    std::uint32_t id_i = 0, id_j = 0;  // the row's particle and its partner
    bool any() const { return ratio != -std::numeric_limits<real>::infinity(); }
    void consider(real r, std::uint32_t a, std::uint32_t b) {
        if (r > ratio || (r == ratio && (a < id_i || (a == id_i && b < id_j)))) {
            ratio = r;
            id_i = a;
            id_j = b;
        }
    }
    void merge(const DeepestPair& o) {
        if (o.any()) consider(o.ratio, o.id_i, o.id_j);
    }
};

// What a thread's gather found, merged over the threads after the loop. Particles are named by
// id, the lowest where several qualify.
struct GatherTally {
    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::uint64_t wall_contacts = 0, lost = 0;
    std::uint64_t swept = 0;  // integrated inside the fused step's sweep
    real disp2 = 0, speed2 = 0;
    std::size_t first_bad = kNone, too_many_touches = kNone, deep_wall = kNone, too_fast = kNone;
    void merge(const GatherTally& o) {
        wall_contacts += o.wall_contacts;
        lost += o.lost;
        swept += o.swept;
        disp2 = std::max(disp2, o.disp2);
        speed2 = std::max(speed2, o.speed2);
        first_bad = std::min(first_bad, o.first_bad);
        too_many_touches = std::min(too_many_touches, o.too_many_touches);
        deep_wall = std::min(deep_wall, o.deep_wall);
        too_fast = std::min(too_fast, o.too_fast);
    }
};

// gather_and_integrate_as's kSweep: after the passes, or the fused step's sweep of the lane pass
// with one material or several.
constexpr int kNoSweep = 0, kSweepOneMaterial = 1, kSweepMaterials = 2;
// Rows of the fused step's lane pass between integrations. The integration runs in the parallel
// region's own loop: called back from inside the lane pass, its pointers were reloaded from the
// closure, and a B1 step took 23 % longer. Stretches of 256 rows were 10 % slower than two passes
// on B1 100k before its contacts (the data streams switch too often), 1,024 and 2,048 as fast;
// on B2 100k all three took 15 % less than two passes. The lanes' last pack of a stretch is
// part-filled, a loss of at most a pack per 1,024 rows.
constexpr std::size_t kSweepRows = 1024;

// Per pair slot, the result word (contact/contact_slots.hpp): open, was in
// contact, or the (thread, index) of the reaction it left in this step.
using SlotState = contact::SlotStates<std::uint32_t>;
constexpr int kThreadBits = 6;  // up to 64 threads
constexpr std::uint32_t kIndexMask = (1u << (32 - kThreadBits)) - 1;
constexpr std::size_t kBlock = contact::kWallReactionBlock;  // particles per reduction block
// The gather fetches reactions this many slots ahead, on beds of at least kFetchAheadFrom
// particles (smaller ones stay in the cache, where the prefetches only cost).
constexpr std::uint32_t kGatherAhead = 4;
constexpr std::size_t kFetchAheadFrom = 32768;
// The particles whose steps gather_and_integrate_as takes together (contact::end_particle_steps).
constexpr std::size_t kStepBlock = 8;

using WallHistory = contact::WallSlotHistory<WallLaw>;

// Particle id -> memory slot (ParticleOrder::slot; null: memory order is id order).
struct SlotOfId {
    const std::uint32_t* slot;
    std::uint32_t operator()(std::uint32_t id) const { return slot ? slot[id] : id; }
};

// Out of line on purpose: inlined, the field models' code (random streams,
// drag correlations) raised the register pressure of the whole integration
// loop and slowed runs without fields.
[[gnu::noinline]] models::FieldResult field_action(const models::FieldLaw::Params& field, const models::FieldState& s,
                                                   real dt) {
    return models::FieldLaw::evaluate(field, s, dt);
}
// The fields as contact::end_particle_step calls them (id: ParticleOrder::id, null in id order).
struct OutOfLineFields {
    const models::FieldLaw::Params& field;
    const std::uint32_t* id;
    bool on() const { return true; }
    std::uint32_t id_of(std::size_t i) const { return id ? id[i] : static_cast<std::uint32_t>(i); }
    models::FieldResult operator()(const models::FieldState& s, real dt) const { return field_action(field, s, dt); }
};

// Whether every pair of the table takes the lane pass (CpuEngine::pair_pass_lanes): Hertz-Mindlin
// alone (the sole fast path), under Coulomb's tangential law and without rolling friction, the
// parts of the law written lane-generic. Other tables keep the one-contact-at-a-time passes.
// Only with AVX2 (KIESEL_NATIVE_ARCH on such a machine): in SSE2's two-wide registers the lanes
// measured no faster than one contact at a time. KIESEL_CONTACT_LANES=0 turns the lanes off (the
// tests compare both passes, bit for bit).
bool lanes_cover(const std::vector<PairLaw::Params>& table) {
#if !defined(__AVX2__)
    return false;
#endif
    if (const char* e = std::getenv("KIESEL_CONTACT_LANES"); e != nullptr && std::string(e) == "0") return false;
    return std::all_of(table.begin(), table.end(), [](const PairLaw::Params& p) {
        return p.hertz_mindlin.tangential_law == models::TangentialLaw::Coulomb && !(p.hertz_mindlin.mu_r > 0);
    });
}

// KIESEL_FUSED_STEP=0 keeps the pair pass and the gather apart (CpuEngine::fused_step), e.g. to
// compare the two.
bool fused_step_enabled() {
    const char* v = std::getenv("KIESEL_FUSED_STEP");
    return v == nullptr || std::string(v) != "0";
}

// KIESEL_THREAD_TUNING=0 keeps the thread count fixed (sim/cpu/thread_tuner.hpp), e.g. to measure
// how the engine scales.
bool thread_tuning_enabled() {
    const char* v = std::getenv("KIESEL_THREAD_TUNING");
    return v == nullptr || std::string(v) != "0";
}

}  // namespace

class CpuEngine final : public Engine {
public:
    CpuEngine(SharedScene shared, const SimulatorOptions& o) : CpuEngine(*shared, o, shared) {}

private:
    // s is *owner: the members below read it as they are made.
    CpuEngine(const Scene& s, const SimulatorOptions& o, SharedScene owner)
        : scene_owner_(std::move(owner)),
          scene_(s),
          inflows_(scene_),
          threads_(effective_threads(s.particles.size(), o.threads)),
          thread_tuner_(threads_, thread_tuning_enabled()),
          phases_(o.profile, {"neighbour lists (rebuilds)", "pair and bond forces", "gather + walls + integrate",
                              "wrap + wall motion", "fused pair forces + gather + integrate"}),
          laws_(make_law_tables(s)),
          p_(make_particle_state(s, laws_.temperatures, laws_.heat)),
          walls_(s.walls, s.gravity),
          bonds_(make_bond_set(s)),
          nm_(s.materials.size()),
          pair_hertz_mindlin_only_(models::covers_all<PPHertzMindlin>(laws_.pair)),
          wall_hertz_mindlin_only_(models::covers_all<PWHertzMindlin>(laws_.wall)),
          pair_lanes_(pair_hertz_mindlin_only_ && lanes_cover(laws_.pair)),
          tuner_(s.detection.skin_factor, s.detection.auto_skin) {
        if (laws_.temperatures) heat_.assign(p_.size(), 0);
        min_contact_radius_ = std::numeric_limits<real>::max();
        for (const real r : p_.contact_radius) min_contact_radius_ = std::min(min_contact_radius_, r);
        for (const real r : p_.contact_radius) max_contact_radius_ = std::max(max_contact_radius_, r);
        if (periodic_) {
            box_ = box_at(scene_.domain, 0);
            displacement_.assign(p_.size(), Vec3{});
            if (walls_.triangle_count() > 0) wall_span_ = walls_.periodic_spans(box_);
        }
        if (p_.size() == 0) min_contact_radius_ = 1;
        reactions_.resize(static_cast<std::size_t>(threads_));
        blocks_ = (p_.size() + kBlock - 1) / kBlock;
        block_wall_force_.assign(blocks_ * walls_.wall_count(), Vec3{});
        block_wall_torque_.assign(blocks_ * walls_.wall_count(), Vec3{});
        stats_.active_particles = p_.size() - pending_inflow_count(s, 0);
    }

public:
    // Allocations that fail (the lists grow with the contacts, a frame is a copy of the state) end
    // the run with what was being done and the particle count, not a bare std::bad_alloc; the
    // state is sound, so it is a DeviceMemoryError (no last good state to recompute).
    template <class F>
    auto out_of_memory_explained(const char* doing, const F& f) const {
        try {
            return f();
        } catch (const std::bad_alloc&) {
            throw DeviceMemoryError(
                fmt::format("out of memory while {} at t = {:.6g} s (step {}, {} particles); "
                            "use fewer particles or a machine with more memory",
                            doing, time_, step_index_, p_.size()));
        }
    }
    void step() override {
        out_of_memory_explained("stepping (the neighbour lists grow with the contacts)", [&] { do_step(); });
    }
    void count_initial_contacts() override {
        out_of_memory_explained("building the first neighbour lists", [&] {
            if (needs_rebuild()) rebuild();
            lists_for_first_step_ = true;
            count_contacts();
        });
    }
    double current_time() const override { return time_; }
    std::uint64_t steps() const override { return step_index_; }
    StepStats current_stats() const override { return stats_; }
    int thread_count() const override { return thread_tuner_.most(); }
    std::vector<std::pair<std::string, double>> phase_seconds() const override { return phases_.seconds(); }
    Frame snapshot() const override {
        return out_of_memory_explained("copying the state for a frame", [&] { return copy_state(); });
    }
    // The contacts of the last step for the collision records: the pair pass left each pair
    // contact's reaction (-force on i) where its result word points, the gather each wall
    // contact's reaction on the wall in wall_react_f_ (slots with active == 1).
    void sample_contacts(ContactSamples& out) const override {
        const SampledParticles p{p_.size(),
                                 order_.identity() ? nullptr : order_.id.data(),
                                 p_.position.data(),
                                 p_.velocity.data(),
                                 p_.angular_velocity.data(),
                                 p_.radius.data(),
                                 p_.active.data(),
                                 periodic_ ? &box_ : nullptr};
        if (out.want_pairs && pairs_.offsets.size() == p_.size() + 1) {
            const std::uint32_t* result = pair_result_.data();
            sample_pairs(
                p, pairs_.offsets.data(), pairs_.partner.data(),
                [&](std::uint32_t k) { return SlotState::holds_reaction(result[k]); },
                [&](std::uint32_t k) {
                    const std::uint32_t ref = result[k];
                    return -reactions_[ref >> (32 - kThreadBits)].items[ref & kIndexMask].force;
                },
                out.pairs);
        }
        if (out.want_walls && walls_.wall_count() > 0 && wall_list_.offsets.size() == p_.size() + 1 &&
            wall_react_f_.size() >= wall_list_.slots()) {
            sample_walls(
                p, wall_list_.offsets.data(), wall_list_.triangle.data(), walls_.view(),
                [&](std::uint32_t s) { return wall_history_[s].active == 1; },
                [&](std::uint32_t s) { return -wall_react_f_[s]; }, out.walls);
        }
    }
    Frame copy_state() const {
        Frame f;
        f.time = time_;
        f.step = step_index_;
        f.position = in_id_order(p_.position);
        f.velocity = in_id_order(p_.velocity);
        f.angular_velocity = in_id_order(p_.angular_velocity);
        f.orientation = in_id_order(p_.orientation);
        f.force = in_id_order(p_.force);
        f.torque = in_id_order(p_.torque);
        f.active = in_id_order(p_.active);
        f.walls = walls_.states();
        if (laws_.temperatures) {
            const std::vector<real> t = in_id_order(p_.temperature);
            f.temperature.assign(t.begin(), t.end());
        }
        f.contacts_pp = stats_.contacts_pp;
        f.contacts_pw = stats_.contacts_pw;
        f.history = contact_history();
        copy_bonds_to_frame(bonds_.state, bonds_.load, f);
        if (periodic_) f.displacement = in_id_order(displacement_);
        return f;
    }
    // A per-particle array in id order (the engine's arrays are in memory order): id i takes
    // slot[i]'s entry.
    template <class T>
    std::vector<T> in_id_order(std::vector<T> a) const {
        if (!order_.identity()) move_entries(a, order_.slot);
        return a;
    }
    // An array in id order (a frame's) into memory order: slot m takes id[m]'s entry.
    template <class T>
    std::vector<T> in_memory_order(std::vector<T> a) const {
        if (!order_.identity()) move_entries(a, order_.id);
        return a;
    }

    // The saved contacts become the "previous" lists; the first step's
    // rebuild carries them over like any other rebuild does.
    void restore(const Frame& f) override {
        // The frame is in id order; the engine's memory order stays as it is.
        p_.position = in_memory_order(f.position);
        p_.velocity = in_memory_order(f.velocity);
        p_.angular_velocity = in_memory_order(f.angular_velocity);
        p_.orientation = in_memory_order(f.orientation);
        p_.active = in_memory_order(f.active);
        // Forces are recomputed by the next step; restored so that the state at the resume
        // (which `kiesel run --resume` saves first) is the saved one, forces included.
        p_.force = in_memory_order(f.force);
        p_.torque = in_memory_order(f.torque);
        if (laws_.temperatures && f.temperature.size() == p_.size())
            p_.temperature = in_memory_order(std::vector<real>(f.temperature.begin(), f.temperature.end()));
        step_index_ = f.step;
        time_ = static_cast<double>(step_index_) * scene_.time_step;
        if (periodic_) {
            box_ = box_at(scene_.domain, time_);
            if (f.displacement.size() == p_.size())
                displacement_ = in_memory_order(f.displacement);
            else
                displacement_.assign(p_.size(), Vec3{});
        }
        walls_.restore(time_, f.walls);
        stats_.contacts_pp = f.contacts_pp;
        stats_.contacts_pw = f.contacts_pw;
        SavedContacts saved = saved_contacts(f.history, p_.size());
        pairs_ = nsearch::PairList{};
        pair_lag_ = std::numeric_limits<std::size_t>::max();  // no fused step before the next build
        pairs_.offsets = std::move(saved.pair_offsets);
        pairs_.partner = std::move(saved.partner);
        pair_history_ = std::move(saved.pair_history);
        pair_result_.assign(pairs_.slots(), contact::restored_slot<std::uint32_t>());
        wall_list_ = nsearch::WallList{};
        wall_list_.offsets = std::move(saved.wall_offsets);
        wall_list_.triangle = std::move(saved.triangle);
        wall_history_ = std::move(saved.wall_history);
        if (!order_.identity()) {
            // The saved lists' rows and partners are ids: into memory slots (rows stay sorted by id).
            const std::vector<std::uint32_t> pair_source = move_rows(pairs_.offsets, order_.id);
            move_entries(pairs_.partner, pair_source);
            for (std::uint32_t& j : pairs_.partner) j = order_.slot[j];
            move_entries(pair_history_, pair_source);
            pair_result_.assign(pairs_.slots(), contact::restored_slot<std::uint32_t>());
            const std::vector<std::uint32_t> wall_source = move_rows(wall_list_.offsets, order_.id);
            move_entries(wall_list_.triangle, wall_source);
            move_entries(wall_history_, wall_source);
        }
        const std::uint64_t pending = pending_inflow_count(scene_, f.step);  // inactive, not lost
        stats_.lost_particles = inactive_count(f) - pending;
        stats_.active_particles = p_.size() - stats_.lost_particles - pending;
        if (f.history.skin_factor > 0) tuner_.resume_at(f.history.skin_factor);
        if (!bonds_.empty() && f.bond_state.size() == bonds_.size()) {
            bonds_.state = f.bond_state;
            bonds_.load = bond_loads_of(f);
            stats_.broken_bonds = f.broken_bond_count();
        }
        force_rebuild_ = true;
    }

private:
    void rebuild() {
        skin_ = tuner_.factor() * min_contact_radius_;
        if (periodic_) check_periodic_lengths(box_, max_contact_radius_, time_);
        if (reorder_every_ > 0 && (order_check_due_ || builds_ % static_cast<std::uint64_t>(reorder_every_) == 0)) {
            order_check_due_ = false;
            if (std::vector<std::uint32_t> from = order_that_pays(); !from.empty()) reorder(from);
        }
        ++builds_;
        nsearch::PairListInput in{p_.position.data(),
                                  p_.contact_radius.data(),
                                  p_.active.data(),
                                  p_.size(),
                                  skin_,
                                  threads_,
                                  bonds_.bonded_pairs(scene_.bonded_contact || laws_.bonded_pairs_touch),
                                  periodic_ ? &box_ : nullptr};
        if (!order_.identity()) {
            in.id = order_.id.data();
            in.slot_of = order_.slot.data();
        }
        nsearch::PairList new_pairs;
        nsearch::build_pair_list(new_pairs, cells_, in);
        std::vector<PairLaw::History> new_history;
        std::vector<std::uint32_t> new_result;
        // Remember which carried slots were in contact: if one opens in the
        // next step, its history must be cleared (see pair_pass).
        if (order_.identity()) {
            nsearch::carry_over(pairs_, pair_history_, new_pairs, new_history, PairLaw::History{}, threads_);
            nsearch::carry_over(pairs_, pair_result_, new_pairs, new_result, contact::new_slot<std::uint32_t>(),
                                threads_);
        } else {
            const nsearch::SlotIdKey key{order_.id.data()};
            nsearch::carry_over(pairs_, pair_history_, new_pairs, new_history, PairLaw::History{}, threads_, key);
            nsearch::carry_over(pairs_, pair_result_, new_pairs, new_result, contact::new_slot<std::uint32_t>(),
                                threads_, key);
        }
        for (std::uint32_t& r : new_result) r = contact::carried_slot(r);
        pairs_ = std::move(new_pairs);
        pair_lag_ = pair_lag(pairs_, threads_);
        pair_history_ = std::move(new_history);
        pair_result_ = std::move(new_result);

        nsearch::WallList new_walls;
        nsearch::build_wall_list(
            new_walls, cells_,
            {p_.position.data(), p_.contact_radius.data(), p_.active.data(), p_.size(), skin_, walls_.vertices().data(),
             walls_.triangles().data(), walls_.triangle_count(), threads_, periodic_ ? &box_ : nullptr});
        std::vector<WallHistory> new_wall_history;
        nsearch::carry_over(wall_list_, wall_history_, new_walls, new_wall_history, threads_);
        wall_list_ = std::move(new_walls);
        wall_history_ = std::move(new_wall_history);
        index_wall_rows();

        position_at_build_ = p_.position;
        walls_.lists_built();
        time_at_build_ = time_;  // for the periodic box's drift since the build
        max_disp2_ = 0;
        force_rebuild_ = false;
        ++stats_.verlet_rebuilds;
        stats_.skin = skin_;
        // The first build had no list to judge the order by (order_that_pays): now there is one,
        // and where sorting pays, the next step builds again, sorted.
        if (builds_ == 1 && reorder_every_ > 0 && !order_that_pays().empty()) order_check_due_ = force_rebuild_ = true;
    }

    // The particles' order sorted by cells of the finest size (particle_order.hpp) where it pays,
    // else empty. It pays where the present order has many partners far from their rows in
    // memory (far_partners: at least 2 % of the list's entries) and the sorted one has fewer than
    // half as many. Judged on the list of the last build (none before the first build: empty).
    // A bed whose ids already follow space closely enough keeps its order, since a re-sorted
    // engine pays for slot <-> id lookups (once 6 % of a B1 10k step); B2's 100k bed, whose
    // lattice ids put a third of the partners 10,000 slots away, is re-sorted (its pair pass took
    // 28 % less), and so are the 10k lattices of B1 and B2, whose planes of 1,000 exceed the
    // 625-slot window of a 10k bed (B2 10k's pair pass: 1.75 s against 1.88 s for 2,000 steps).
    std::vector<std::uint32_t> order_that_pays() const {
        const std::size_t n = p_.size();
        if (pairs_.offsets.size() != n + 1 || pairs_.partner.empty()) return {};
        std::vector<std::uint32_t> from =
            spatial_order(p_.position.data(), p_.active.data(), n, 2 * min_contact_radius_ + skin_);
        const std::vector<std::uint32_t> to = inverse_order(from);
        const std::uint32_t near = near_slots(n);
        const std::uint64_t now = far_partners(pairs_.offsets, pairs_.partner, nullptr, near);
        const std::uint64_t sorted = far_partners(pairs_.offsets, pairs_.partner, to.data(), near);
        if (50 * now < pairs_.partner.size() || !(2 * sorted < now)) return {};
        return from;
    }

    // Moves the particles to the order `from` (order_that_pays) before a list build: every
    // per-particle array moves, and so do the old lists' rows with their springs, so that the
    // build carries them over in the new order.
    void reorder(const std::vector<std::uint32_t>& from) {
        const std::size_t n = p_.size();
        ++stats_.memory_reorders;
        const std::vector<std::uint32_t> to = inverse_order(from);  // old slot -> new slot
        permute_particles(p_, from);
        if (periodic_) move_entries(displacement_, from);
        if (pairs_.offsets.size() == n + 1) {
            const std::vector<std::uint32_t> source = move_rows(pairs_.offsets, from);
            move_entries(pairs_.partner, source);
            for (std::uint32_t& j : pairs_.partner) j = to[j];
            move_entries(pair_history_, source);
            move_entries(pair_result_, source);
        }
        pairs_.in_offsets.clear();
        pairs_.in_slots.clear();
        if (wall_list_.offsets.size() == n + 1) {
            const std::vector<std::uint32_t> source = move_rows(wall_list_.offsets, from);
            move_entries(wall_list_.triangle, source);
            move_entries(wall_history_, source);
        }
        std::vector<std::uint32_t> id(n);
        for (std::size_t m = 0; m < n; ++m) id[m] = order_.id_of(from[m]);
        order_.id = std::move(id);
        order_.slot = inverse_order(order_.id);
    }

    // The wall list's rows in id order, by block of kBlock ids: the order in which the wall
    // reactions are summed (contact/reaction_blocks.hpp), whatever the memory order.
    void index_wall_rows() {
        wall_rows_by_id_.clear();
        wall_rows_block_.assign(blocks_ + 1, 0);
        if (walls_.wall_count() == 0) return;
        const std::size_t n = p_.size();
        for (std::size_t b = 0; b < blocks_; ++b) {
            wall_rows_block_[b] = static_cast<std::uint32_t>(wall_rows_by_id_.size());
            for (std::size_t id = b * kBlock; id < std::min(n, (b + 1) * kBlock); ++id) {
                const std::uint32_t m = order_.slot_of(id);
                if (wall_list_.offsets[m] != wall_list_.offsets[m + 1]) wall_rows_by_id_.push_back(m);
            }
        }
        wall_rows_block_[blocks_] = static_cast<std::uint32_t>(wall_rows_by_id_.size());
        wall_react_f_.resize(wall_list_.slots());
        wall_react_t_.resize(wall_list_.slots());
        wall_touched_.assign(n, 0);
    }

    bool needs_rebuild() const {
        const real half = 0.5 * skin_;
        return force_rebuild_ || max_disp2_ > half * half || walls_.travel_since_build() > half ||
               (periodic_ && box_drift(scene_.domain, time_at_build_, time_) > half);
    }

    // Pass 1: every particle evaluates its own half-list contacts, sums the
    // forces on itself in partner order and leaves the reactions for the
    // partners.
    void pair_pass(real dt) {
        if (periodic_)
            pair_pass_in<true>(dt);
        else
            pair_pass_in<false>(dt);
    }
    template <bool kPeriodic>
    void pair_pass_in(real dt) {
        if (laws_.temperatures && !laws_.thermal.empty())
            pair_pass_as<kFollowLaws, PairLaw, kPeriodic>(dt);
        else if (laws_.temperatures)
            pair_pass_as<kTemperatures, PairLaw, kPeriodic>(dt);
        else if (pair_lanes_ && !kPeriodic)
            nm_ == 1 ? pair_pass_lanes<true>(dt) : pair_pass_lanes<false>(dt);
        else if (pair_hertz_mindlin_only_)
            pair_pass_as<kNoTemperatures, PPHertzMindlin, kPeriodic>(dt);
        else
            pair_pass_as<kNoTemperatures, PairLaw, kPeriodic>(dt);
    }

    // kThermal: kNoTemperatures, kTemperatures, or kFollowLaws where the conductivities follow
    // the particles' temperatures (LawTables::thermal): only those runs evaluate the laws per pair.
    static constexpr int kNoTemperatures = 0, kTemperatures = 1, kFollowLaws = 2;
    // kPeriodic: each partner at its nearest image in box_. A compile-time switch whose code is
    // absent from the other runs' loop: as a template argument of an empty box type, the loop
    // grew enough for the compiler to stop inlining the contact law (+15 % on examples/default).
    // The law's parameters for the contact of i (conductivity ki at its temperature) with j: as
    // built, or with kLaws the heat conduction at both particles' conductivity laws.
    template <bool kLaws>
    static decltype(auto) contact_params(const PairLaw::Params& p, real ki, const ThermalLaw* laws,
                                         const std::int32_t* mat, const real* temp, std::uint32_t j) {
        if constexpr (kLaws)
            return contact::with_conductivities(p, ki, conductivity_at(laws[mat[j]], temp[j]));
        else
            return (p);
    }

    template <int kThermal, class PPLaw, bool kPeriodic>
    void pair_pass_as(real dt) {
        const PeriodicBox box = box_;
        std::uint64_t contacts = 0;
        bool overflow = false;
        const std::size_t n = p_.size();
        // Raw pointers: the compiler cannot prove that stores to the history
        // do not alias the particle arrays, and would reload them per slot.
        const Vec3* __restrict x = p_.position.data();
        const Vec3* __restrict v = p_.velocity.data();
        const Vec3* __restrict w = p_.angular_velocity.data();
        const real* __restrict rad = p_.radius.data();
        const real* __restrict crad = p_.contact_radius.data();
        const real* __restrict mass = p_.mass.data();
        const real* __restrict temp = laws_.temperatures ? p_.temperature.data() : nullptr;
        real* __restrict heat_i = laws_.temperatures ? heat_.data() : nullptr;
        const std::int32_t* __restrict mat = p_.material.data();
        const ThermalLaw* __restrict thermal_law = laws_.thermal.data();
        const std::uint8_t* __restrict act = p_.active.data();
        const std::uint32_t* __restrict offsets = pairs_.offsets.data();
        const std::uint32_t* __restrict partner = pairs_.partner.data();
        std::uint32_t* __restrict result = pair_result_.data();
        PairLaw::History* __restrict history = pair_history_.data();
        const PairLaw::Params* __restrict params = laws_.pair.data();
        Vec3* __restrict force = p_.force.data();
        Vec3* __restrict torque = p_.torque.data();
        bool deep = false;  // an overlap beyond the blow-up limit
#pragma omp parallel num_threads(threads_) reduction(+ : contacts) reduction(|| : overflow, deep)
        {
            const int tid = omp_get_thread_num();
            ReactionBuffer& out = reactions_[static_cast<std::size_t>(tid)];
            std::uint32_t used = 0;  // reactions in out.items; its size is the capacity
            const std::uint32_t tag = static_cast<std::uint32_t>(tid) << (32 - kThreadBits);
            // Static, as the gather: each thread then produces and gathers the reactions of the
            // same contiguous range of particles (in memory order, so most partners), and they
            // stay in its core's cache. With dynamic chunks the gather read half of them from the
            // other core: on bench B2 10k two threads were no faster than one (3.24 s against
            // 3.15 s, 2,000 steps), the gather slower (1.64 s against 1.22 s).
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                Vec3 f{}, t{};
                real q = 0;
                if (act[i]) {
                    const Vec3 xi = x[i];
                    const Vec3 vi = v[i], wi = w[i];
                    const real ri = rad[i], rci = crad[i], mi = mass[i];
                    const std::size_t mat_row = static_cast<std::size_t>(mat[i]) * nm_;
                    const real ki = kThermal == kFollowLaws ? conductivity_at(thermal_law[mat[i]], temp[i]) : 0;
                    overflow = reserve_row(out.items, used, offsets[i + 1] - offsets[i]) || overflow;
                    PairReaction* __restrict reaction = out.items.data();
                    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                        const std::uint32_t j = partner[k];
                        const real range = rci + crad[j];
                        Vec3 xj = x[j];
                        Vec3 image{};  // the partner image's velocity shift
                        if constexpr (kPeriodic) image = box.move_to_nearest_image(xi, xj);
                        // Cheap rejection first: most list entries are out of contact range.
                        if (norm2(xi - xj) >= range * range || !act[j]) {
                            if (contact::was_in_contact(result[k]))  // the contact opened in this step
                                contact::open_slot<PairLaw::History>(result[k], history[k]);
                            continue;
                        }
                        Vec3 vj = v[j];
                        if constexpr (kPeriodic) vj += image;
                        contact::PairContactResult r;
                        const contact::PairBodies bodies{xi,
                                                         xj,
                                                         vi,
                                                         vj,
                                                         wi,
                                                         w[j],
                                                         ri,
                                                         rad[j],
                                                         mi,
                                                         mass[j],
                                                         kThermal ? temp[i] : 0,
                                                         kThermal ? temp[j] : 0};
                        if (!contact::evaluate_pair<PPLaw, (kPeriodic ? 1 : 0) + (kThermal == kFollowLaws ? 2 : 0)>(
                                contact_params<kThermal == kFollowLaws>(
                                    params[mat_row + static_cast<std::size_t>(mat[j])], ki, thermal_law, mat, temp, j),
                                history[k], bodies, range, dt, r)) {
                            contact::open_slot<PairLaw::History>(result[k], history[k]);
                            continue;
                        }
                        f += r.force_i;
                        t += r.torque_i;
                        if constexpr (kThermal != kNoTemperatures) q += r.heat;
                        deep = deep || contact::past_overlap_limit(r.overlap, ri, rad[j]);
                        result[k] = tag | used;
                        reaction[used++] = {-r.force_i, r.torque_j, -r.heat};
                        if (r.overlap > 0) ++contacts;
                    }
                } else
                    open_inactive_row(i, offsets, result, history);
                force[i] = f;
                torque[i] = t;
                if constexpr (kThermal != kNoTemperatures) heat_i[i] = q;
            }
        }
        if (overflow) throw SimulationError("too many contacts for one thread's reaction buffer");
        if (deep) report_deepest_pair();
        stats_.contacts_pp = contacts;
    }

    // Room in a thread's reaction buffer (ReactionBuffer::items, `used` of them taken) for a whole row of `row` list
    // entries before the row starts: its contacts then store their reactions without a capacity
    // test each. Grown by a quarter, not doubled: the buffer settles after the first steps, and
    // doubling's slack (up to 7 MB at 100k particles in a dense bed) stays. (reserve first: resize
    // alone would double the capacity.) Returns whether the indices would overflow the slot word.
    static bool reserve_row(std::vector<PairReaction>& items, std::uint32_t used, std::uint32_t row) {
        if (used + row > items.size()) {
            const std::size_t size = std::max<std::size_t>(items.size() + items.size() / 4 + 1024, used + row);
            items.reserve(size);
            items.resize(size);
        }
        return used + row >= kIndexMask - 1;
    }

    // An inactive particle's row (contact::open_row): the contacts it had when it left (the
    // domain) open, so that its partners gather no reaction from it (the slot words held
    // references into the last step's reaction buffers) and its springs are cleared.
    static void open_inactive_row(std::size_t i, const std::uint32_t* offsets, std::uint32_t* result,
                                  PairLaw::History* history) {
        contact::open_row<PairLaw::History>(offsets[i], offsets[i + 1], result,
                                            [history](std::uint32_t k) -> PairLaw::History& { return history[k]; });
    }

    // The pair pass of the default law (Hertz-Mindlin, Coulomb, no rolling friction, no
    // temperatures, no periodic box) with kContactLanes contacts at a time (sim/cpu/contact_lanes.hpp).
    // Each thread first collects its rows' list entries in contact range, in (i, k) order, with
    // the reaction index each will have; every kChunk of them are evaluated in packs of lanes,
    // which may mix rows; then, lane by lane in that order, the forces are added to force[i] and
    // torque[i] and the reactions stored. Every sum is thus taken in the order of pair_pass_as,
    // and every lane has the scalar law's bits: the same results, faster.
    // kOneMaterial: a scene of one material, whose one set of parameters is broadcast to the lanes
    // instead of looked up per lane (two material loads and four parameter loads a lane).
    template <bool kOneMaterial>
    void pair_pass_lanes(real dt) {
        LaneTally total;
#pragma omp parallel num_threads(threads_)
        {
            LaneTally mine;
            const auto [begin, end] = thread_rows(p_.size(), omp_get_thread_num(), omp_get_num_threads());
            lane_rows<kOneMaterial>(dt, begin, end, mine);
#pragma omp critical(kiesel_lane_tally)
            total.merge(mine);
        }
        finish_lane_pass(total);
    }

    // A thread's lane pass in this step: the reactions it stored in its buffer (from its start), and
    // what its rows found: their contacts, whether the buffer overflowed, the deepest overlap past
    // the limit.
    struct LaneTally {
        std::uint32_t used = 0;
        std::uint64_t contacts = 0;
        bool overflow = false;
        DeepestPair deep;
        void merge(const LaneTally& o) {
            contacts += o.contacts;
            overflow = overflow || o.overflow;
            deep.merge(o.deep);
        }
    };
    void finish_lane_pass(const LaneTally& t) {
        if (t.overflow) throw SimulationError("too many contacts for one thread's reaction buffer");
        if (t.deep.any())
            report_blow_up(scene_, BlowUp::Overlap, t.deep.id_i, static_cast<std::int64_t>(t.deep.id_j), t.deep.ratio,
                           time_ + scene_.time_step, step_index_ + 1);
        stats_.contacts_pp = t.contacts;
    }

    // Thread `tid` of `threads` takes rows [first, second) of n: contiguous ranges in thread order.
    static std::pair<std::size_t, std::size_t> thread_rows(std::size_t n, int tid, int threads) {
        const auto t = static_cast<std::size_t>(tid), k = static_cast<std::size_t>(threads);
        return {n * t / k, n * (t + 1) / k};
    }

    // The lane pass over rows [begin, end) by the calling thread (inside a parallel region), its
    // reactions stored from tally.used on. On return the rows are done: their forces summed,
    // their reactions stored, and every read of their partners' state made. The fused step calls
    // it for one stretch of rows after another and integrates behind it (gather_and_integrate_as).
    template <bool kOneMaterial>
    void lane_rows(real dt, std::size_t begin, std::size_t end, LaneTally& tally) {
        using models::HertzMindlin;
        std::uint64_t contacts = 0;
        bool overflow = false;
        const Vec3* __restrict x = p_.position.data();
        const Vec3* __restrict v = p_.velocity.data();
        const Vec3* __restrict w = p_.angular_velocity.data();
        const real* __restrict rad = p_.radius.data();
        const real* __restrict crad = p_.contact_radius.data();
        const real* __restrict mass = p_.mass.data();
        const std::int32_t* __restrict mat = p_.material.data();
        const std::uint8_t* __restrict act = p_.active.data();
        const std::uint32_t* __restrict offsets = pairs_.offsets.data();
        const std::uint32_t* __restrict partner = pairs_.partner.data();
        std::uint32_t* __restrict result = pair_result_.data();
        PairLaw::History* __restrict history = pair_history_.data();
        const PairLaw::Params* __restrict params = laws_.pair.data();
        Vec3* __restrict force = p_.force.data();
        Vec3* __restrict torque = p_.torque.data();
        const std::uint32_t* id_of = order_.identity() ? nullptr : order_.id.data();
        const std::size_t nm = nm_;
        constexpr int kLanes = kContactLanes;
        constexpr std::uint32_t kChunk = 64;  // entries collected before they are evaluated
        const int tid = omp_get_thread_num();
        ReactionBuffer& out = reactions_[static_cast<std::size_t>(tid)];
        std::uint32_t used = tally.used;
        const std::uint32_t tag = static_cast<std::uint32_t>(tid) << (32 - kThreadBits);
        // The collected entries: particle, list slot, reaction index.
        std::uint32_t pend_i[kChunk + kLanes], pend_k[kChunk + kLanes], pend_r[kChunk + kLanes];
        std::uint32_t pending = 0;
        const auto evaluate_pending = [&]() __attribute__((flatten)) {
            PairReaction* __restrict reaction = out.items.data();
            for (std::uint32_t p0 = 0; p0 < pending; p0 += kLanes) {
                const int valid = static_cast<int>(std::min<std::uint32_t>(kLanes, pending - p0));
                // Lanes past the last entry repeat the first; their results are dropped.
                std::uint32_t li[kLanes], lj[kLanes], lk[kLanes];
                for (int l = 0; l < kLanes; ++l) {
                    const std::uint32_t e = p0 + static_cast<std::uint32_t>(l < valid ? l : 0);
                    li[l] = pend_i[e];
                    lk[l] = pend_k[e];
                    lj[l] = partner[lk[l]];
                }
                const auto gather3 = [&](const Vec3* a, const std::uint32_t* idx) {
                    return LaneVec3{Lanes::generate([&](int l) { return a[idx[l]].x; }),
                                    Lanes::generate([&](int l) { return a[idx[l]].y; }),
                                    Lanes::generate([&](int l) { return a[idx[l]].z; })};
                };
                const auto gather = [&](const real* a, const std::uint32_t* idx) {
                    return Lanes::generate([&](int l) { return a[idx[l]]; });
                };
                Lanes e_star, g_star, beta, mu_s;
                if constexpr (kOneMaterial) {
                    const HertzMindlin::Params& hp = params[0].hertz_mindlin;
                    e_star = hp.e_star;
                    g_star = hp.g_star;
                    beta = hp.beta;
                    mu_s = hp.mu_s;
                } else {
                    const HertzMindlin::Params* lp[kLanes];
                    for (int l = 0; l < kLanes; ++l)
                        lp[l] =
                            &params[static_cast<std::size_t>(mat[li[l]]) * nm + static_cast<std::size_t>(mat[lj[l]])]
                                 .hertz_mindlin;
                    e_star = Lanes::generate([&](int l) { return lp[l]->e_star; });
                    g_star = Lanes::generate([&](int l) { return lp[l]->g_star; });
                    beta = Lanes::generate([&](int l) { return lp[l]->beta; });
                    mu_s = Lanes::generate([&](int l) { return lp[l]->mu_s; });
                }
                const LaneVec3 xi = gather3(x, li), xj = gather3(x, lj);
                const Lanes ri = gather(rad, li), rj = gather(rad, lj);
                const LaneVec3 d = xi - xj;
                const contact::PairGeometry<Lanes, LaneVec3> g =
                    contact::pair_geometry(d, norm2(d), ri, rj, gather3(v, li), gather3(v, lj), gather3(w, li),
                                           gather3(w, lj), gather(mass, li), gather(mass, lj));
                const LaneMask pressed = g.overlap > 0;
                const models::HertzMindlinLoad<Lanes, LaneVec3> hm = models::hertz_mindlin_load(
                    e_star, g_star, beta, g.normal, g.overlap, g.rel_velocity, g.r_eff, g.m_eff);
                const Lanes load = models::coulomb_friction_load(hm.f_elastic);
                LaneVec3 spring{Lanes::generate([&](int l) { return history[lk[l]].tangential.x; }),
                                Lanes::generate([&](int l) { return history[lk[l]].tangential.y; }),
                                Lanes::generate([&](int l) { return history[lk[l]].tangential.z; })};
                models::turn_spring_into_plane<Lanes>(spring, g.normal);
                spring += hm.v_t * dt;
                const LaneVec3 f_t = models::coulomb_tangential_force<Lanes>(
                    spring, hm.v_t, hm.s_t, mu_s * load, models::tsuji_damping_coefficient(beta, hm.s_t, g.m_eff));
                // Apart (overlap <= 0) within contact range: no force, and no spring.
                const LaneVec3 f = select(pressed, hm.f_n * g.normal + f_t, LaneVec3{});
                const contact::PairTorques<LaneVec3> tq =
                    contact::pair_torques(g.normal, f, LaneVec3{}, g.arm_i, g.arm_j);
                // Lanes past `valid` repeat the first entry: they change neither test.
                if (any_lane(contact::past_overlap_limit(g.overlap, ri, rj))) [[unlikely]]
                    note_deep_lanes(li, lj, g.overlap, ri, rj, valid, id_of, tally.deep);
                for (int l = 0; l < valid; ++l) {
                    const std::uint32_t i = li[l], k = lk[l];
                    const Vec3 fl = f.lane(l);
                    force[i] += fl;
                    torque[i] += tq.i.lane(l);
                    reaction[pend_r[p0 + static_cast<std::uint32_t>(l)]] = {-fl, tq.j.lane(l), -real{0}};
                    if (pressed[l]) {
                        history[k].tangential = spring.lane(l);
                        ++contacts;
                    } else {
                        history[k].tangential = Vec3{};
                        history[k].rolling = Vec3{};
                    }
                }
            }
            pending = 0;
        };
        for (std::size_t i = begin; i < end; ++i) {
            force[i] = Vec3{};
            torque[i] = Vec3{};
            if (!act[i]) {
                open_inactive_row(i, offsets, result, history);
                continue;
            }
            const Vec3 xi = x[i];
            const real rci = crad[i];
            // Pending entries hold indices into the buffer: they survive its growth.
            overflow = reserve_row(out.items, used, offsets[i + 1] - offsets[i]) || overflow;
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                const std::uint32_t j = partner[k];
                const real range = rci + crad[j];
                const real dist2 = norm2(xi - x[j]);
                // In contact range and not coincident (contact::out_of_contact_range), both
                // active. Without branches on it: whether an entry is in range is as good as
                // random, and a mispredicted branch costs more than the stores below. Written
                // as the negation of the scalar test, so that a NaN distance is evaluated (and
                // reported) as there.
                const bool in = !(dist2 >= range * range) & (dist2 != 0) & (act[j] != 0);
                const std::uint32_t state = result[k];
                // in ? tag | used : state, as a mask: GCC made a branch of the conditional.
                const std::uint32_t take = 0u - static_cast<std::uint32_t>(in);
                result[k] = (state & ~take) | ((tag | used) & take);
                // The contact opened in this step (rare). The empty asm keeps the test whole: GCC
                // otherwise branched on `in` first, which mispredicts half the time.
                std::uint32_t opened =
                    static_cast<std::uint32_t>(contact::was_in_contact(state)) & (static_cast<std::uint32_t>(in) ^ 1u);
                asm("" : "+r"(opened));
                if (opened) [[unlikely]]
                    contact::open_slot<PairLaw::History>(result[k], history[k]);
                pend_i[pending] = static_cast<std::uint32_t>(i);
                pend_k[pending] = k;
                pend_r[pending] = used;
                used += in;
                pending += in;
                if (pending == kChunk) evaluate_pending();
            }
        }
        evaluate_pending();
        tally.used = used;
        tally.contacts += contacts;
        tally.overflow = tally.overflow || overflow;
    }

    // A pack of lanes with an overlap past the limit (rare): its pairs past it, as
    // report_deepest_pair measures them, go to `deep`. The positions are still those the pack
    // saw: no particle of an unfinished row has been integrated.
    void note_deep_lanes(const std::uint32_t* li, const std::uint32_t* lj, const Lanes& overlap, const Lanes& r_i,
                         const Lanes& r_j, int valid, const std::uint32_t* id_of, DeepestPair& deep) const {
        for (int l = 0; l < valid; ++l) {
            if (!contact::past_overlap_limit(overlap[l], r_i[l], r_j[l])) continue;
            const std::uint32_t i = li[l], j = lj[l];
            const real ri = p_.radius[i], rj = p_.radius[j];
            const real ratio = (ri + rj - norm(p_.position[i] - p_.position[j])) / std::min(ri, rj);
            deep.consider(ratio, id_of ? id_of[i] : i, id_of ? id_of[j] : j);
        }
    }

    // The contacts of the present state, counted as the passes count them
    // (pair_pass_as, particle_wall_contacts) but without evaluating a model.
    void count_contacts() {
        const std::size_t n = p_.size();
        const contact::WallGeometryView wall_view = walls_.view();
        std::uint64_t pairs = 0, walls = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(+ : pairs, walls)
        for (std::size_t i = 0; i < n; ++i) {
            if (!p_.active[i]) continue;
            const Vec3 xi = p_.position[i];
            const real ri = p_.radius[i], rci = p_.contact_radius[i];
            for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
                const std::uint32_t j = pairs_.partner[k];
                const Vec3 xj = periodic_ ? xi - box_.minimum_image(xi, p_.position[j]) : p_.position[j];
                if (p_.active[j] && contact::counts_as_contact(xi, xj, ri, p_.radius[j], rci + p_.contact_radius[j]))
                    ++pairs;
            }
            const int c =
                wall_images()
                    ? contact::count_wall_contacts(xi, ri, rci, wall_view, wall_list_.offsets[i],
                                                   wall_list_.offsets[i + 1], wall_list_.triangle.data(), images_now())
                    : contact::count_wall_contacts(xi, ri, rci, wall_view, wall_list_.offsets[i],
                                                   wall_list_.offsets[i + 1], wall_list_.triangle.data());
            if (c > 0) walls += static_cast<std::uint64_t>(c);  // -1 (too many triangles): the first step reports it
        }
        stats_.contacts_pp = pairs;
        stats_.contacts_pw = walls;
    }

    // Rare path: find the pair that overlaps most (lowest ids first) and stop.
    [[noreturn]] void report_deepest_pair() const {
        std::size_t bi = 0, bj = 0;
        real worst = -1;
        for (std::size_t id = 0; id + 1 < pairs_.offsets.size(); ++id) {
            const std::size_t i = order_.slot_of(id);  // rows in id order, partners ascending by id
            for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
                const std::uint32_t j = pairs_.partner[k];
                if (!p_.active[i] || !p_.active[j]) continue;
                const Vec3 d =
                    periodic_ ? box_.minimum_image(p_.position[i], p_.position[j]) : p_.position[i] - p_.position[j];
                const real ratio = (p_.radius[i] + p_.radius[j] - norm(d)) / std::min(p_.radius[i], p_.radius[j]);
                if (ratio > worst) {
                    worst = ratio;
                    bi = id;
                    bj = order_.id_of(j);
                }
            }
        }
        report_blow_up(scene_, BlowUp::Overlap, bi, static_cast<std::int64_t>(bj), worst, time_ + scene_.time_step,
                       step_index_ + 1);
    }

    // The bond pass: every bond evaluates its law and leaves its loads for the gather. Bonds
    // that break let their pairs' contacts back into the lists, from the next step's rebuild on.
    void bond_pass(real dt) {
        const contact::BondArrays b = bonds_.arrays();
        const contact::ParticleArrays pa{.position = p_.position.data(),
                                         .velocity = p_.velocity.data(),
                                         .angular_velocity = p_.angular_velocity.data(),
                                         .orientation = nullptr,
                                         .force = nullptr,
                                         .torque = nullptr,
                                         .radius = p_.radius.data(),
                                         .contact_radius = nullptr,
                                         .mass = nullptr,
                                         .inv_mass = nullptr,
                                         .inv_inertia = nullptr,
                                         .material = nullptr,
                                         .active = p_.active.data(),
                                         .temperature = laws_.temperatures ? p_.temperature.data() : nullptr,
                                         .inv_heat_capacity = nullptr,
                                         .position_at_build = nullptr,
                                         .thermal_law = nullptr};
        const contact::BondStepConstants c{dt,
                                           time_,
                                           step_index_,
                                           scene_.seed,
                                           laws_.temperatures,
                                           laws_.thermal.empty() ? nullptr : laws_.thermal.data()};
        const models::SolidBondLaw::Params* params = laws_.bond.data();
        const auto nb = static_cast<std::int64_t>(bonds_.size());
        const std::uint32_t* slot_of = order_.identity() ? nullptr : order_.slot.data();
        std::uint64_t broke = 0;
        if (periodic_) {
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(+ : broke)
            for (std::int64_t k = 0; k < nb; ++k)
                broke += contact::bond_step(b, static_cast<std::uint32_t>(k), pa, SlotOfId{slot_of}, params, c, box_);
        } else {
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(+ : broke)
            for (std::int64_t k = 0; k < nb; ++k)
                broke += contact::bond_step(b, static_cast<std::uint32_t>(k), pa, SlotOfId{slot_of}, params, c);
        }
        if (broke > 0) {
            stats_.broken_bonds += broke;
            force_rebuild_ = true;
        }
    }

    // Pass 2: gather reactions in partner order, add the bonds' loads in bond order and the wall
    // contacts, integrate.
    // The thermal and field parts are compile-time switches: as run-time
    // branches they cost runs without them instructions in every particle's
    // update.
    void gather_and_integrate(real dt, real kick_dt) {
        // Walls across periodic faces: a compile-time switch, with the general wall law only.
        if (wall_images()) {
            using Images = contact::WallImages;
            if (bonds_.empty()) {
                if (laws_.temperatures)
                    laws_.field.any ? gather_and_integrate_as<true, true, WallLaw, false, Images>(dt, kick_dt)
                                    : gather_and_integrate_as<true, false, WallLaw, false, Images>(dt, kick_dt);
                else
                    laws_.field.any ? gather_and_integrate_as<false, true, WallLaw, false, Images>(dt, kick_dt)
                                    : gather_and_integrate_as<false, false, WallLaw, false, Images>(dt, kick_dt);
            } else {
                if (laws_.temperatures)
                    laws_.field.any ? gather_and_integrate_as<true, true, WallLaw, true, Images>(dt, kick_dt)
                                    : gather_and_integrate_as<true, false, WallLaw, true, Images>(dt, kick_dt);
                else
                    laws_.field.any ? gather_and_integrate_as<false, true, WallLaw, true, Images>(dt, kick_dt)
                                    : gather_and_integrate_as<false, false, WallLaw, true, Images>(dt, kick_dt);
            }
            return;
        }
        // Bonds are a compile-time switch too (6 instructions a particle-step less without them);
        // bonded runs take the general wall law only, which halves the instantiations they add.
        if (!bonds_.empty()) {
            if (laws_.temperatures)
                laws_.field.any ? gather_and_integrate_as<true, true, WallLaw, true>(dt, kick_dt)
                                : gather_and_integrate_as<true, false, WallLaw, true>(dt, kick_dt);
            else
                laws_.field.any ? gather_and_integrate_as<false, true, WallLaw, true>(dt, kick_dt)
                                : gather_and_integrate_as<false, false, WallLaw, true>(dt, kick_dt);
            return;
        }
        if (laws_.temperatures)
            laws_.field.any ? gather_and_integrate_as<true, true, WallLaw>(dt, kick_dt)
                            : gather_and_integrate_as<true, false, WallLaw>(dt, kick_dt);
        else if (wall_hertz_mindlin_only_)
            laws_.field.any ? gather_and_integrate_as<false, true, PWHertzMindlin>(dt, kick_dt)
                            : gather_and_integrate_as<false, false, PWHertzMindlin>(dt, kick_dt);
        else
            laws_.field.any ? gather_and_integrate_as<false, true, WallLaw>(dt, kick_dt)
                            : gather_and_integrate_as<false, false, WallLaw>(dt, kick_dt);
    }

    // The fused step where it applies and pays: the lane pass's law (pair_pass_lanes) without
    // temperatures, fields, bonds or a periodic box, on a list whose partners lie close enough in
    // memory (pair_lag_) that most particles are integrated inside the sweep, while their data and
    // reactions are still in the cache. Returns whether it ran; the same bits either way.
    // KIESEL_FUSED_STEP=0 turns it off (the tests compare both).
    bool fused_step(real dt, real kick_dt) {
        if (!fuse_ || !pair_lanes_ || periodic_ || laws_.temperatures || laws_.field.any || !bonds_.empty())
            return false;
        if (pair_lag_ > p_.size() / (4 * static_cast<std::size_t>(threads_))) return false;  // mostly deferred
        if (wall_hertz_mindlin_only_)
            nm_ == 1
                ? gather_and_integrate_as<false, false, PWHertzMindlin, false, contact::NoWallImages,
                                          kSweepOneMaterial>(dt, kick_dt)
                : gather_and_integrate_as<false, false, PWHertzMindlin, false, contact::NoWallImages, kSweepMaterials>(
                      dt, kick_dt);
        else
            nm_ == 1 ? gather_and_integrate_as<false, false, WallLaw, false, contact::NoWallImages, kSweepOneMaterial>(
                           dt, kick_dt)
                     : gather_and_integrate_as<false, false, WallLaw, false, contact::NoWallImages, kSweepMaterials>(
                           dt, kick_dt);
        return true;
    }

    // The largest distance in memory between a row and a partner of the list: the particles a
    // row reads lie within it, and so do the rows that read a particle.
    static std::size_t pair_lag(const nsearch::PairList& list, int threads) {
        const std::size_t n = list.offsets.empty() ? 0 : list.offsets.size() - 1;
        std::size_t lag = 0;
        const std::uint32_t* offsets = list.offsets.data();
        const std::uint32_t* partner = list.partner.data();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : lag)
        for (std::size_t i = 0; i < n; ++i)
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                const std::size_t j = partner[k];
                lag = std::max(lag, j > i ? j - i : i - j);
            }
        return lag;
    }

    // Periodic runs with walls: the walls' images across the faces (contact::WallImages).
    bool wall_images() const { return periodic_ && !wall_span_.empty(); }
    contact::WallImages images_now() const {
        contact::WallImages im{box_, wall_span_.data()};
        for (int d = 0; d < 3; ++d) im.axes[d] = nsearch::wall_image_axis(box_, d) ? 1 : 0;
        return im;
    }

    // kSweep: kNoSweep after the pair and bond passes; kSweepOneMaterial or kSweepMaterials for
    // the fused step, which runs the lane pass (lane_rows) in the same parallel region and
    // integrates each particle behind it, as soon as no row left to do reads it (see fused_step).
    template <bool kThermal, bool kFields, class PWLaw, bool kBonds = false, class Images = contact::NoWallImages,
              int kSweep = kNoSweep>
    void gather_and_integrate_as(real dt, real kick_dt) {
        static_assert(kSweep == kNoSweep || (!kThermal && !kBonds && std::is_same_v<Images, contact::NoWallImages>),
                      "the fused step is the lane pass's: no temperatures, bonds or periodic walls");
        const std::size_t n = p_.size();
        const std::size_t nw = walls_.wall_count();
        GatherTally total;
        LaneTally lane_total;
        Vec3* __restrict x = p_.position.data();
        Vec3* __restrict v = p_.velocity.data();
        Vec3* __restrict w = p_.angular_velocity.data();
        Quat* __restrict q = p_.orientation.data();
        Vec3* __restrict force = p_.force.data();
        Vec3* __restrict torque = p_.torque.data();
        const real* __restrict inv_mass = p_.inv_mass.data();
        const real* __restrict inv_inertia = p_.inv_inertia.data();
        const Vec3* __restrict x_build = position_at_build_.data();
        std::uint8_t* __restrict act = p_.active.data();
        const std::uint32_t* __restrict in_offsets = pairs_.in_offsets.data();
        const std::uint32_t* __restrict in_slots = pairs_.in_slots.data();
        const std::uint32_t* __restrict result = pair_result_.data();
        const real* __restrict radius = p_.radius.data();
        const real* __restrict mass = p_.mass.data();
        const std::int32_t* __restrict mat = p_.material.data();
        const real* __restrict crad = p_.contact_radius.data();
        real* __restrict temp = laws_.temperatures ? p_.temperature.data() : nullptr;
        const real* __restrict inv_cp = laws_.temperatures ? p_.inv_heat_capacity.data() : nullptr;
        const ThermalLaw* thermal_law = laws_.thermal.empty() ? nullptr : laws_.thermal.data();
        const real* __restrict heat_i = laws_.temperatures ? heat_.data() : nullptr;
        const std::uint32_t* __restrict wall_offsets = wall_list_.offsets.data();
        const std::uint32_t* __restrict wall_triangle = wall_list_.triangle.data();
        WallHistory* __restrict wall_hist = wall_history_.data();
        const contact::WallGeometryView wall_view = walls_.view();
        const contact::BondIncidence bond_incidence = bonds_.incidence();
        const Images images = [&] {
            if constexpr (std::is_same_v<Images, contact::NoWallImages>)
                return Images{};
            else
                return images_now();
        }();
        const std::uint32_t* __restrict bond_end_i = bonds_.end_i.data();
        // Per memory slot its particle id (null: id order), for the reports, the bonds and the fields.
        const std::uint32_t* __restrict id_of = order_.identity() ? nullptr : order_.id.data();
        Vec3* __restrict wall_react_f = wall_react_f_.data();
        Vec3* __restrict wall_react_t = wall_react_t_.data();
        std::uint8_t* __restrict wall_touched = wall_touched_.data();
        const models::BondForce* __restrict bond_load = bonds_.load.data();
        const bool displacement = start_travel_bound();
        if (travel2_floor_ < 0) {
            const real r_min = p_.size() ? *std::min_element(p_.radius.begin(), p_.radius.end()) : 0;
            travel2_floor_ = (contact::kMaxStepTravelFraction * r_min) * (contact::kMaxStepTravelFraction * r_min);
        }
        static constexpr PairReaction kNoReaction{};
        // The sweep's reactions are in the cache: no fetching ahead.
        const bool fetch_ahead = kSweep == kNoSweep && n >= kFetchAheadFrom;
        const std::uint32_t last_slot =
            pairs_.in_slots.empty() ? 0 : static_cast<std::uint32_t>(pairs_.in_slots.size() - 1);
        const std::size_t lag = pair_lag_;
        std::atomic<bool> overflowed{false};
#pragma omp parallel num_threads(threads_)
        {
            // Each pair-pass thread's reactions: one load per reaction instead of three. Per
            // thread, since the sweep's own buffer may grow (and move) while it integrates.
            const PairReaction* reaction_of[std::size_t{1} << kThreadBits];
            const auto point_at_buffers = [&] {
                for (std::size_t k = 0; k < reactions_.size(); ++k) reaction_of[k] = reactions_[k].items.data();
            };
            point_at_buffers();
            const auto reaction_at = [&reaction_of](std::uint32_t ref) {
                return SlotState::holds_reaction(ref) ? &reaction_of[ref >> (32 - kThreadBits)][ref & kIndexMask]
                                                      : &kNoReaction;
            };
            GatherTally tally;
            // Built inside the parallel region: thread-private, so that the compiler keeps them in
            // registers rather than reloading them from the shared frame.
            const contact::ParticleArrays pa{.position = x,
                                             .velocity = v,
                                             .angular_velocity = w,
                                             .orientation = q,
                                             .force = force,
                                             .torque = torque,
                                             .radius = radius,
                                             .contact_radius = crad,
                                             .mass = mass,
                                             .inv_mass = inv_mass,
                                             .inv_inertia = inv_inertia,
                                             .material = mat,
                                             .active = act,
                                             .temperature = temp,
                                             .inv_heat_capacity = inv_cp,
                                             .position_at_build = x_build,
                                             .thermal_law = thermal_law};
            const contact::StepConstants sc{.gravity = scene_.gravity,
                                            .dt = dt,
                                            .kick_dt = kick_dt,
                                            .time = time_,
                                            .step = step_index_,
                                            .bounded = scene_.domain.enabled,
                                            .domain_min = step_domain_min(scene_.domain),
                                            .domain_max = step_domain_max(scene_.domain),
                                            .displacement = displacement,
                                            .travel2_floor = travel2_floor_,
                                            .rotate = scene_.orientations};
            const auto fields = [&] {
                if constexpr (kFields)
                    return OutOfLineFields{laws_.field, id_of};
                else
                    return contact::NoFields{};
            }();
            // Particle i's loads (active): f and t start as its own contacts' sums from the pair
            // pass, and qh as their heat; the gather adds the reactions, the bonds and the walls.
            const auto add_loads = [&](std::size_t i, std::size_t id, Vec3 & f, Vec3 & t, real & qh)
                __attribute__((always_inline)) {
                // The slots of consecutive particles follow each other in in_slots: the
                // reaction kGatherAhead slots on is fetched ahead. The pair pass wrote it a whole
                // pass ago, so on a large bed it has left the cache, and it is the third load of a
                // dependent chain (slot, result, reaction). Without branches: whether a slot holds
                // a reaction is as good as random, and a slot without one reads a zero reaction,
                // which adds nothing (a sum that starts at +0 is never -0, and s + 0 == s).
                const std::uint32_t s_end = in_offsets[i + 1];
                for (std::uint32_t s = in_offsets[i]; s < s_end; ++s) {
                    if (fetch_ahead)
                        __builtin_prefetch(reaction_at(result[in_slots[std::min(s + kGatherAhead, last_slot)]]));
                    const PairReaction& r = *reaction_at(result[in_slots[s]]);
                    f += r.force;
                    t += r.torque;
                    if constexpr (kThermal) qh += r.heat;
                }
                if constexpr (kBonds) {
                    real bond_heat = 0;
                    contact::add_bond_loads(bond_incidence, bond_end_i, bond_load, static_cast<std::uint32_t>(id), f, t,
                                            bond_heat);
                    if constexpr (kThermal) qh += bond_heat;
                }
                const std::uint32_t wb = wall_offsets[i], we = wall_offsets[i + 1];
                real wall_ratio = 0;
                // Most particles with wall candidates are far from them: the call (out of line)
                // is skipped where it would return at once.
                bool near_wall = wb != we;
                if constexpr (std::is_same_v<Images, contact::NoWallImages>)
                    near_wall = near_wall && contact::wall_contacts_possible(x[i], crad[i], wall_view, wb, we,
                                                                             wall_triangle, wall_hist);
                if (near_wall) {
                    const contact::WallBody body{x[i], v[i], w[i], radius[i], crad[i], mass[i], kThermal ? temp[i] : 0};
                    const contact::WallContactSums c = contact::particle_wall_contacts<PWLaw>(
                        body, static_cast<std::size_t>(mat[i]) * nm_, laws_.wall.data(), wall_view, wb, we,
                        wall_triangle, wall_hist, dt, f, t,
                        [&](std::uint32_t slot, std::uint32_t, const Vec3& rf, const Vec3& rt) {
                            wall_react_f[slot] = rf;  // summed in id order after the loop
                            wall_react_t[slot] = rt;
                        },
                        images);
                    if (c.contacts < 0) {
                        tally.too_many_touches = std::min(tally.too_many_touches, id);
                    } else {
                        tally.wall_contacts += static_cast<std::uint64_t>(c.contacts);
                        wall_touched[i] = 1;
                    }
                    wall_ratio = c.max_overlap_ratio;
                    qh += c.heat;
                }
                if (wall_ratio > kMaxOverlapFraction) tally.deep_wall = std::min(tally.deep_wall, id);
            };
            const auto take = [&](std::size_t id, const contact::ParticleStepOutcome& o) {
                if (o.non_finite) {
                    tally.first_bad = std::min(tally.first_bad, id);
                    return;
                }
                if (o.too_fast) tally.too_fast = std::min(tally.too_fast, id);
                tally.disp2 = std::max(tally.disp2, o.disp2);
                tally.speed2 = std::max(tally.speed2, o.speed2);
                if (o.left_domain) ++tally.lost;
            };
            // The id of the particle in memory slot i: reports name the lowest id, as in id order.
            const auto id_at = [&](std::size_t i) -> std::size_t { return id_of ? id_of[i] : i; };
            // Particle i's gather, wall contacts and step.
            const auto integrate = [&](std::size_t i) __attribute__((always_inline)) {
                if (!act[i]) return;
                const std::size_t id = id_at(i);
                Vec3 f = force[i], t = torque[i];
                real qh = kThermal ? heat_i[i] : 0;
                add_loads(i, id, f, t, qh);
                take(id, contact::end_particle_step(pa, i, f, t, qh, kThermal ? temp[i] : 0, kThermal, fields, sc));
            };
            // Particles [a, e): without temperatures or fields, kStepBlock at a time, their loads
            // first and then their steps together (contact::end_particle_steps: the same bits).
            const auto integrate_range = [&](std::size_t a, std::size_t e) __attribute__((always_inline)) {
                if constexpr (!kThermal && !kFields) {
                    for (; a + kStepBlock <= e; a += kStepBlock) {
                        bool all_active = true;
                        for (std::size_t l = 0; l < kStepBlock; ++l) all_active = all_active && act[a + l];
                        if (!all_active) {
                            for (std::size_t l = 0; l < kStepBlock; ++l) integrate(a + l);
                            continue;
                        }
                        Vec3 f[kStepBlock], t[kStepBlock];
                        for (std::size_t l = 0; l < kStepBlock; ++l) {
                            const std::size_t i = a + l;
                            real qh = 0;
                            f[l] = force[i];
                            t[l] = torque[i];
                            add_loads(i, id_at(i), f[l], t[l], qh);
                        }
                        if (!contact::end_particle_steps(pa, a, f, t, sc, tally.disp2, tally.speed2))
                            for (std::size_t l = 0; l < kStepBlock; ++l) {
                                const std::size_t i = a + l;
                                take(id_at(i), contact::assess_particle_step(pa, i, x[i], v[i], 0, false, false, sc));
                            }
                    }
                }
                for (; a < e; ++a) integrate(a);
            };
            if constexpr (kSweep == kNoSweep) {
                // Static, as the pair passes: a thread gathers the reactions its own pair pass made.
#pragma omp for schedule(static)
                for (std::size_t b = 0; b < blocks_; ++b) integrate_range(b * kBlock, std::min(n, (b + 1) * kBlock));
            } else {
                // The thread's rows [begin, end). Particle m is read by the rows within `lag` of it
                // (pair_lag_), and only those gather its reactions: once the rows before m + lag + 1
                // are done, m can be integrated, if they are all this thread's. The particles within
                // `lag` of the range's ends are read by other threads' rows too: they wait for the
                // barrier. The sums are those of the two passes, in the same order: the same bits.
                const int tid = omp_get_thread_num();
                const auto [begin, end] = thread_rows(n, tid, omp_get_num_threads());
                const std::size_t low = std::min(begin + lag, end);                   // [begin, low) waits
                const std::size_t high = end > lag ? std::max(end - lag, low) : low;  // [high, end) waits
                std::size_t next = low;  // the next particle the sweep integrates
                LaneTally lanes;
                for (std::size_t row = begin; row < end;) {
                    const std::size_t stop = std::min(end, row + kSweepRows);
                    lane_rows<kSweep == kSweepOneMaterial>(dt, row, stop, lanes);
                    row = stop;
                    if (lanes.overflow) continue;  // the slot words no longer name the reactions
                    reaction_of[tid] = reactions_[static_cast<std::size_t>(tid)].items.data();  // it may have grown
                    const std::size_t upto = row > lag ? std::min(row - lag, high) : 0;
                    if (upto > next) {
                        integrate_range(next, upto);
                        next = upto;
                    }
                }
                tally.swept += next - low;
                if (lanes.overflow) overflowed.store(true, std::memory_order_relaxed);
#pragma omp barrier
                if (!overflowed.load(std::memory_order_relaxed)) {
                    point_at_buffers();  // the buffers as the sweep left them
                    integrate_range(begin, low);
                    integrate_range(next, end);
                }
#pragma omp critical(kiesel_lane_tally)
                lane_total.merge(lanes);
            }
#pragma omp critical(kiesel_gather_tally)
            total.merge(tally);
        }
        if constexpr (kSweep != kNoSweep) finish_lane_pass(lane_total);  // the pair pass's reports first
        const std::uint64_t wall_contacts_total = total.wall_contacts, lost = total.lost;
        real disp2 = total.disp2;
        const real speed2 = total.speed2;
        std::size_t first_bad = total.first_bad, too_many_touches = total.too_many_touches;
        std::size_t deep_wall = total.deep_wall, too_fast = total.too_fast;
        stats_.swept_particles = total.swept;
        constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
        const double t_next = time_ + dt;
        if (too_many_touches != kNone)
            report_blow_up(scene_, BlowUp::TooManyWallTriangles, too_many_touches, -1, contact::kMaxWallTouches, t_next,
                           step_index_ + 1);
        if (first_bad != kNone) {
            // The same kind and value as the device engine reports (non_finite_kind).
            const std::size_t m = order_.slot_of(first_bad);
            const double temperature = kThermal ? p_.temperature[m] : 0;
            report_blow_up(scene_, non_finite_kind(p_.position[m], p_.velocity[m], kThermal, temperature), first_bad,
                           -1, temperature, t_next, step_index_ + 1);
        }
        if (deep_wall != kNone) {
            const std::size_t id = deep_wall;
            deep_wall = order_.slot_of(id);
            // The ratio of that particle, recomputed on the rare path.
            real ratio = 0;
            for (std::uint32_t s = wall_list_.offsets[deep_wall]; s < wall_list_.offsets[deep_wall + 1]; ++s) {
                const auto& tri = walls_.triangles()[wall_list_.triangle[s]];
                const auto& vx = walls_.vertices();
                const Vec3 cp =
                    geometry::closest_point_on_triangle(p_.position[deep_wall], vx[tri[0]], vx[tri[1]], vx[tri[2]])
                        .point;
                ratio =
                    std::max(ratio, (p_.radius[deep_wall] - norm(p_.position[deep_wall] - cp)) / p_.radius[deep_wall]);
            }
            report_blow_up(scene_, BlowUp::WallOverlap, id, -1, ratio, t_next, step_index_ + 1);
        }
        if (too_fast != kNone) {
            const std::size_t m = order_.slot_of(too_fast);
            report_blow_up(scene_, BlowUp::Speed, too_fast, -1, norm(p_.velocity[m]) * dt / p_.radius[m], t_next,
                           step_index_ + 1);
        }
        if (end_travel_bound(speed2, dt) && !displacement) disp2 = std::max(disp2, largest_displacement2());
        max_disp2_ = std::max(max_disp2_, disp2);
        stats_.contacts_pw = wall_contacts_total;
        stats_.lost_particles += lost;
        stats_.active_particles -= lost;
        if (nw == 0) return;
        sum_wall_reactions(wall_view);
        auto& states = walls_.mutable_states();
        for (std::size_t w = 0; w < nw; ++w) {
            Vec3 f{}, t{};
            for (std::size_t b = 0; b < blocks_; ++b) {
                f += block_wall_force_[b * nw + w];
                t += block_wall_torque_[b * nw + w];
            }
            states[w].force = f;
            states[w].torque = t;
        }
    }

    // The wall reactions of this step (left per wall slot by the gather) summed per block of ids,
    // serially in (id, triangle) order within a block (contact/reaction_blocks.hpp), as the
    // device engine does: the same bits whatever the memory order or the thread count. Only
    // particles whose wall contacts the gather evaluated have this step's reactions (those slots
    // still in contact, active == 1).
    void sum_wall_reactions(const contact::WallGeometryView& g) {
        const std::size_t nw = walls_.wall_count();
        const std::uint32_t* rows = wall_rows_by_id_.data();
        const std::uint32_t* row_block = wall_rows_block_.data();
        const std::uint32_t* offsets = wall_list_.offsets.data();
        const std::uint32_t* triangle = wall_list_.triangle.data();
        const WallHistory* hist = wall_history_.data();
        const Vec3* react_f = wall_react_f_.data();
        const Vec3* react_t = wall_react_t_.data();
        std::uint8_t* touched = wall_touched_.data();
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
        for (std::size_t b = 0; b < blocks_; ++b) {
            Vec3* wf = block_wall_force_.data() + b * nw;
            Vec3* wt = block_wall_torque_.data() + b * nw;
            for (std::size_t w = 0; w < nw; ++w) wf[w] = wt[w] = Vec3{};
            for (std::uint32_t e = row_block[b]; e < row_block[b + 1]; ++e) {
                const std::uint32_t m = rows[e];
                if (!touched[m]) continue;
                touched[m] = 0;
                for (std::uint32_t s = offsets[m]; s < offsets[m + 1]; ++s) {
                    if (hist[s].active != 1) continue;
                    const std::uint32_t w = g.triangle_wall[triangle[s]];
                    wf[w] += react_f[s];
                    wt[w] += react_t[s];
                }
            }
        }
    }

    // The rebuild test without position_at_build (24 B a particle-step): since the build no
    // particle has moved farther than travel_bound_, the sum of the steps' largest |v| dt plus
    // what the rounding of x += v dt can add (4 ulp of the largest |x| a step, with build_extent_
    // the largest |x| at the build). While that stays within half of needs_rebuild's allowance
    // (0.5 skin), no displacement can reach it, whatever rounding the exact test does, so the
    // steps skip it: the same rebuilds, not fewer or more. Periodic runs (the wraps shift
    // position_at_build) always take the exact test.
    // Returns whether this step's loop computes the displacements (the bound is spent).
    bool start_travel_bound() {
        if (stats_.verlet_rebuilds != bound_rebuilds_) {  // lists built since the last step
            bound_rebuilds_ = stats_.verlet_rebuilds;
            travel_bound_ = 0;
            real r2 = 0;
            for (std::size_t i = 0; i < p_.size(); ++i)
                if (p_.active[i]) r2 = std::max(r2, norm2(position_at_build_[i]));
            build_extent_ = std::sqrt(r2) * (1 + 0x1p-40);
        }
        return periodic_ || !travel_bound_within();
    }
    bool travel_bound_within() const { return travel_bound_ <= 0.25 * skin_; }
    // After the loop: adds the step's travel (speed2: the largest |v|^2 of the drift); whether
    // the bound no longer holds, so that a step whose loop skipped the test must take it now.
    bool end_travel_bound(real speed2, real dt) {
        const real step = std::sqrt(speed2) * dt;
        travel_bound_ += (step + 0x1p-50 * (build_extent_ + travel_bound_ + step)) * (1 + 0x1p-40);
        return !travel_bound_within();
    }
    // The exact test's value after the loop, for the active particles (those that left the
    // domain in this step had theirs computed in the loop, contact::StepConstants::displacement).
    real largest_displacement2() const {
        const std::size_t n = p_.size();
        const Vec3* __restrict x = p_.position.data();
        const Vec3* __restrict x_build = position_at_build_.data();
        const std::uint8_t* __restrict act = p_.active.data();
        real d2 = 0;
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : d2)
        for (std::size_t i = 0; i < n; ++i)
            if (act[i]) d2 = std::max(d2, norm2(x[i] - x_build[i]));
        return d2;
    }

    // The inflow particles due at this step enter (sim/inflow.hpp), before the lists are checked:
    // a new particle forces a rebuild. Inflows in the scene's order, each seeing the last's.
    void insert_due() {
        for (std::size_t k = 0; k < inflows_.size(); ++k) {
            const InflowDue due = inflows_.due(k, step_index_);
            if (due.empty()) continue;
            const InflowReach& reach = inflows_.reach(k);
            // The neighbours in id order, as the placement has always seen them.
            std::vector<std::pair<std::uint32_t, std::uint32_t>> near_ids;  // (id, memory slot)
            for (std::size_t i = 0; i < p_.size(); ++i)
                if (p_.active[i] && reach.near(p_.position[i], p_.contact_radius[i]))
                    near_ids.emplace_back(order_.id_of(i), static_cast<std::uint32_t>(i));
            if (!order_.identity()) std::sort(near_ids.begin(), near_ids.end());
            InflowNeighbours near;
            for (const auto& [id, i] : near_ids) {
                near.position.push_back(p_.position[i]);
                near.contact_radius.push_back(p_.contact_radius[i]);
            }
            const InflowPlacement placed = inflows_.place(k, due, step_index_, near, walls_);
            const InflowSpec& inflow = inflows_.spec(k);
            const std::size_t first = inflow.first + due.begin * inflow.unit_size();
            for (std::size_t j = 0; j < placed.position.size(); ++j) {
                const std::size_t i = order_.slot_of(first + j);
                p_.position[i] = placed.position[j];
                p_.velocity[i] = placed.velocity[j];
                p_.angular_velocity[i] = scene_.particles[first + j].angular_velocity;
                p_.orientation[i] = placed.orientation[j];
                p_.force[i] = Vec3{};
                p_.torque[i] = Vec3{};
                p_.active[i] = 1;
            }
            // An agglomerate's bonds start with its particles, new at their placed ends.
            std::copy(placed.bond_state.begin(), placed.bond_state.end(),
                      bonds_.state.begin() +
                          static_cast<std::ptrdiff_t>(inflow.first_bond + due.begin * inflow.bonds_per_unit));
            stats_.active_particles += placed.position.size();
            force_rebuild_ = true;
        }
    }

    void do_step() {
        threads_ = thread_tuner_.threads();
        const auto start = std::chrono::steady_clock::now();
        phases_.start(start);
        if (!inflows_.empty()) insert_due();
        const bool rebuilt = needs_rebuild();
        if (rebuilt) rebuild();
        phases_.lap(0);
        const real dt = scene_.time_step;
        const real kick_dt = integrate::kick_dt(step_index_, dt);
        if (fused_step(dt, kick_dt)) {
            phases_.lap(4);
        } else {
            pair_pass(dt);
            if (!bonds_.empty()) bond_pass(dt);
            phases_.lap(1);
            gather_and_integrate(dt, kick_dt);
            phases_.lap(2);
        }
        if (periodic_) wrap_pass(dt);
        ++step_index_;
        time_ = static_cast<double>(step_index_) * dt;
        walls_.step_to(time_, dt, kick_dt);  // the step's wall reactions (gather_and_integrate) drive it
        phases_.lap(3);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // Lists built for the first step by count_initial_contacts are its rebuild for the tuner.
        // A step that probed another thread count times that count, not the skin.
        if (tuner_.record_step(seconds, rebuilt || lists_for_first_step_, !thread_tuner_.probing()))
            force_rebuild_ = true;
        thread_tuner_.record(seconds, rebuilt || lists_for_first_step_);
        lists_for_first_step_ = false;
    }

    // Periodic runs: every particle's drift adds to its unwrapped displacement, then the particle
    // moves into the box of the step's end (contact/periodic_step.hpp); the list's reference
    // positions move with it, so a wrap is no displacement for the rebuild test.
    void wrap_pass(real dt) {
        box_ = box_at(scene_.domain, static_cast<double>(step_index_ + 1) * dt);
        const std::size_t n = p_.size();
        const PeriodicBox box = box_;
#pragma omp parallel for schedule(static) num_threads(threads_)
        for (std::size_t i = 0; i < n; ++i)
            if (p_.active[i])
                contact::periodic_end_of_step(box, p_.position[i], p_.velocity[i], displacement_[i],
                                              position_at_build_[i], dt);
    }

    // Contacts of the last step with their springs, in (id, id) order: row
    // owners ascend and rows are sorted, so no sort is needed.
    ContactHistory contact_history() const {
        ContactHistory h;
        h.valid = true;
        h.skin_factor = tuner_.factor();
        const KeptHistory kept{laws_.aux, laws_.rolling};
        const std::size_t pair_contacts = static_cast<std::size_t>(std::count_if(
            pair_result_.begin(), pair_result_.end(), [](std::uint32_t r) { return contact::was_in_contact(r); }));
        const std::size_t wall_contacts = static_cast<std::size_t>(
            std::count_if(wall_history_.begin(), wall_history_.end(), [](const auto& s) { return s.active == 1; }));
        reserve_contacts(h, pair_contacts, wall_contacts, kept);
        // Rows in id order (their partners ascend by id in any memory order).
        for (std::size_t id = 0; id + 1 < pairs_.offsets.size(); ++id) {
            const std::size_t i = order_.slot_of(id);
            for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
                if (contact::was_in_contact(pair_result_[k]))
                    add_pair_contact(h, static_cast<std::uint32_t>(id), order_.id_of(pairs_.partner[k]),
                                     pair_history_[k], kept);
        }
        for (std::size_t id = 0; id + 1 < wall_list_.offsets.size(); ++id) {
            const std::size_t i = order_.slot_of(id);
            for (std::uint32_t s = wall_list_.offsets[i]; s < wall_list_.offsets[i + 1]; ++s)
                if (wall_history_[s].active == 1)
                    add_wall_contact(h, static_cast<std::uint32_t>(id), wall_list_.triangle[s], wall_history_[s].model,
                                     kept);
        }
        return h;
    }

    SharedScene scene_owner_;
    const Scene& scene_;  // *scene_owner_
    Inflows inflows_;     // of scene_
    int threads_;         // in this step: thread_tuner_'s choice, at most the count effective_threads gave
    ThreadTuner thread_tuner_;
    // Seconds per phase of the step (SimulatorOptions::profile): the lists, the pair and bond
    // passes, the gather with the walls and the integration, the rest, and the fused step's sweep
    // (in place of the second and third where it runs).
    PhaseTimes<5> phases_;
    LawTables laws_;
    ParticleState p_;
    WallSet walls_;
    BondSet bonds_;
    std::size_t nm_;          // materials
    std::vector<real> heat_;  // W per particle, this step's contact heat flows (thermal runs only)
    bool pair_hertz_mindlin_only_, wall_hertz_mindlin_only_;  // the fast paths apply
    bool pair_lanes_;  // and the pair pass evaluates its contacts in SIMD lanes (pair_pass_lanes)

    nsearch::CellList cells_;
    nsearch::PairList pairs_;
    std::vector<PairLaw::History> pair_history_;
    std::vector<std::uint32_t> pair_result_;  // per slot: its state, a contact::SlotStates<std::uint32_t> word
    std::size_t pair_lag_ = std::numeric_limits<std::size_t>::max();  // pair_lag of the list
    bool fuse_ = fused_step_enabled();
    // One buffer per thread, each on its own cache line (its vector's pointers must not share a
    // line with another thread's). The pair pass sizes it (items.size() is its capacity, most of
    // it unused) and writes the reactions from its start in each step.
    struct alignas(64) ReactionBuffer {
        std::vector<PairReaction> items;
    };
    std::vector<ReactionBuffer> reactions_;
    nsearch::WallList wall_list_;
    std::vector<WallHistory> wall_history_;
    // The particles' memory order (sim/cpu/particle_order.hpp): re-sorted every reorder_every_
    // list builds (0: never), builds_ counting them.
    ParticleOrder order_;
    int reorder_every_ = cpu_reorder_every();
    std::uint64_t builds_ = 0;
    bool order_check_due_ = false;  // judge the order at the next build (set after the first)
    // The wall reactions of a step per wall slot, whether a particle (memory slot) left some, and
    // the rows in id order by block of kBlock ids (sum_wall_reactions).
    std::vector<Vec3> wall_react_f_, wall_react_t_;
    std::vector<std::uint8_t> wall_touched_;
    std::vector<std::uint32_t> wall_rows_by_id_, wall_rows_block_;

    nsearch::SkinTuner tuner_;
    real min_contact_radius_ = 0;
    real max_contact_radius_ = 0;
    // Periodic faces (Scene::domain): the box now, and per particle the sum of its drifts since
    // t = 0 (Frame::displacement). Empty without periodic faces.
    bool periodic_ = scene_.domain.any_periodic();
    PeriodicBox box_;
    std::vector<Vec3> displacement_;
    // Per wall, contact::WallImages::span; empty without periodic faces or walls.
    std::vector<std::uint8_t> wall_span_;
    real skin_ = 0;  // skin of the current lists
    std::vector<Vec3> position_at_build_;
    real max_disp2_ = 0;  // largest squared particle displacement since the build
    // The bound on the displacements since the build (start_travel_bound): m, for the lists of
    // rebuild number bound_rebuilds_; build_extent_ the largest |x| at that build.
    real travel_bound_ = 0, build_extent_ = 0;
    std::uint64_t bound_rebuilds_ = std::numeric_limits<std::uint64_t>::max();
    real travel2_floor_ = -1;  // contact::StepConstants::travel2_floor; < 0: not computed yet
    bool force_rebuild_ = true;
    bool lists_for_first_step_ = false;  // count_initial_contacts built the lists the next step uses

    double time_ = 0, time_at_build_ = 0;
    std::uint64_t step_index_ = 0;
    StepStats stats_;
    std::size_t blocks_ = 0;
    std::vector<Vec3> block_wall_force_, block_wall_torque_;  // blocks x walls
};

std::unique_ptr<Engine> make_cpu_engine(SharedScene scene, const SimulatorOptions& options) {
    const std::size_t particles = scene->particles.size();
    try {
        return std::make_unique<CpuEngine>(std::move(scene), options);
    } catch (const std::bad_alloc&) {
        throw DeviceMemoryError(
            fmt::format("out of memory while building the CPU engine's state ({} particles); use "
                        "fewer particles or a machine with more memory",
                        particles));
    }
}

int effective_threads(std::size_t particles, int requested) {
    const int wanted = requested > 0 ? requested : omp_get_max_threads();
    const std::size_t useful = 1 + particles / 512;  // fork/join costs more than it saves below that
    return static_cast<int>(
        std::min<std::size_t>({static_cast<std::size_t>(wanted), useful, std::size_t{1} << kThreadBits}));
}

}  // namespace kiesel::sim
