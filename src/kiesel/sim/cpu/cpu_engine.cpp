#include "kiesel/sim/engine.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/contact/particle_step.hpp"
#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"
#include "kiesel/models/sole_contact_law.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/nsearch/wall_list.hpp"
#include "kiesel/sim/frame_state.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/particle_state.hpp"
#include "kiesel/sim/stability.hpp"
#include "kiesel/sim/wall_set.hpp"

namespace kiesel::sim {
namespace {

using models::PairLaw;
using models::WallLaw;
// Fast paths for tables that hold Hertz-Mindlin alone, the default model:
// the passes run with its evaluate inlined (sole_contact_law.hpp), B1 needs
// 2 % fewer instructions. Only in runs without temperatures: with them the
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

constexpr std::uint32_t kNoResult = 0xFFFFFFFFu;
constexpr std::uint32_t kWasInContact = 0xFFFFFFFEu;  // after a rebuild, until the next pair pass
constexpr int kThreadBits = 6;                        // up to 64 threads
constexpr std::uint32_t kIndexMask = (1u << (32 - kThreadBits)) - 1;
constexpr std::size_t kBlock = 4096;  // particles per reduction block (thread-count independent)

using WallHistory = contact::WallSlotHistory<WallLaw>;

// Out of line on purpose: inlined, the field models' code (random streams,
// drag correlations) raised the register pressure of the whole integration
// loop and cost runs without fields ~10 % (B1).
[[gnu::noinline]] models::FieldResult field_action(const models::FieldLaw::Params& field, const models::FieldState& s,
                                                   real dt) {
    return models::FieldLaw::evaluate(field, s, dt);
}
// The fields as contact::end_particle_step calls them (memory order = id order here).
struct OutOfLineFields {
    const models::FieldLaw::Params& field;
    bool on() const { return true; }
    std::uint32_t id_of(std::size_t i) const { return static_cast<std::uint32_t>(i); }
    models::FieldResult operator()(const models::FieldState& s, real dt) const { return field_action(field, s, dt); }
};

}  // namespace

class CpuEngine final : public Engine {
public:
    Scene scene;
    int threads;
    LawTables laws;
    ParticleState p;
    WallSet walls;
    std::size_t nm;          // materials
    std::vector<real> heat;  // W per particle, this step's contact heat flows (thermal runs only)
    bool pair_hertz_mindlin_only, wall_hertz_mindlin_only;  // the fast paths apply

    nsearch::CellList cells;
    nsearch::PairList pairs;
    std::vector<PairLaw::History> pair_history;
    std::vector<std::uint32_t> pair_result;  // per slot: (thread, index) into reactions, or kNoResult
    // One buffer per thread, each on its own cache line: push_back updates
    // the vector's end pointer, which must not be shared between cores.
    struct alignas(64) ReactionBuffer {
        std::vector<PairReaction> items;
    };
    std::vector<ReactionBuffer> reactions;
    nsearch::WallList wall_list;
    std::vector<WallHistory> wall_history;

    nsearch::SkinTuner tuner;
    real min_contact_radius = 0;
    real skin = 0;  // skin of the current lists
    std::vector<Vec3> position_at_build;
    double time_at_build = 0;
    real max_disp2 = 0;  // largest squared particle displacement since the build
    bool force_rebuild = true;

    double time = 0;
    std::uint64_t step_index = 0;
    StepStats stats;
    std::size_t blocks = 0;
    std::vector<Vec3> block_wall_force, block_wall_torque;  // blocks x walls

    CpuEngine(const Scene& s, const SimulatorOptions& o)
        : scene(s),
          threads(effective_threads(s.particles.size(), o.threads)),
          laws(make_law_tables(s)),
          p(make_particle_state(s, laws.temperatures, laws.heat)),
          walls(s.walls),
          nm(s.materials.size()),
          pair_hertz_mindlin_only(models::covers_all<PPHertzMindlin>(laws.pair)),
          wall_hertz_mindlin_only(models::covers_all<PWHertzMindlin>(laws.wall)),
          tuner(s.detection.skin_factor, s.detection.auto_skin) {
        if (laws.temperatures) heat.assign(p.size(), 0);
        min_contact_radius = std::numeric_limits<real>::max();
        for (const real r : p.contact_radius) min_contact_radius = std::min(min_contact_radius, r);
        if (p.size() == 0) min_contact_radius = 1;
        reactions.resize(static_cast<std::size_t>(threads));
        blocks = (p.size() + kBlock - 1) / kBlock;
        block_wall_force.assign(blocks * walls.wall_count(), Vec3{});
        block_wall_torque.assign(blocks * walls.wall_count(), Vec3{});
        stats.active_particles = p.size();
    }

    void rebuild() {
        skin = tuner.factor() * min_contact_radius;
        nsearch::PairList new_pairs;
        nsearch::build_pair_list(
            new_pairs, cells, {p.position.data(), p.contact_radius.data(), p.active.data(), p.size(), skin, threads});
        std::vector<PairLaw::History> new_history;
        nsearch::carry_over(pairs, pair_history, new_pairs, new_history, PairLaw::History{}, threads);
        // Remember which carried slots were in contact: if one opens in the
        // next step, its history must be cleared (see pair_pass).
        std::vector<std::uint32_t> new_result;
        nsearch::carry_over(pairs, pair_result, new_pairs, new_result, kNoResult, threads);
        for (std::uint32_t& r : new_result)
            if (r != kNoResult) r = kWasInContact;
        pairs = std::move(new_pairs);
        pair_history = std::move(new_history);
        pair_result = std::move(new_result);

        nsearch::WallList new_walls;
        nsearch::build_wall_list(new_walls, cells,
                                 {p.position.data(), p.contact_radius.data(), p.active.data(), p.size(), skin,
                                  walls.vertices().data(), walls.triangles().data(), walls.triangle_count(), threads});
        std::vector<WallHistory> new_wall_history;
        nsearch::carry_over(wall_list, wall_history, new_walls, new_wall_history, threads);
        wall_list = std::move(new_walls);
        wall_history = std::move(new_wall_history);

        position_at_build = p.position;
        time_at_build = time;
        max_disp2 = 0;
        force_rebuild = false;
        ++stats.verlet_rebuilds;
        stats.skin = skin;
    }

    bool needs_rebuild() const {
        const real half = 0.5 * skin;
        return force_rebuild || max_disp2 > half * half || walls.max_displacement(time_at_build, time) > half;
    }

    // Pass 1: every particle evaluates its own half-list contacts, sums the
    // forces on itself in partner order and leaves the reactions for the
    // partners.
    void pair_pass(real dt) {
        if (laws.temperatures)
            pair_pass_as<true, PairLaw>(dt);
        else if (pair_hertz_mindlin_only)
            pair_pass_as<false, PPHertzMindlin>(dt);
        else
            pair_pass_as<false, PairLaw>(dt);
    }

    template <bool kThermal, class PPLaw>
    void pair_pass_as(real dt) {
        std::uint64_t contacts = 0;
        bool overflow = false;
        const std::size_t n = p.size();
        // Raw pointers: the compiler cannot prove that stores to the history
        // do not alias the particle arrays, and would reload them per slot.
        const Vec3* __restrict x = p.position.data();
        const Vec3* __restrict v = p.velocity.data();
        const Vec3* __restrict w = p.angular_velocity.data();
        const real* __restrict rad = p.radius.data();
        const real* __restrict crad = p.contact_radius.data();
        const real* __restrict mass = p.mass.data();
        const real* __restrict temp = laws.temperatures ? p.temperature.data() : nullptr;
        real* __restrict heat_i = laws.temperatures ? heat.data() : nullptr;
        const std::int32_t* __restrict mat = p.material.data();
        const std::uint8_t* __restrict act = p.active.data();
        const std::uint32_t* __restrict offsets = pairs.offsets.data();
        const std::uint32_t* __restrict partner = pairs.partner.data();
        std::uint32_t* __restrict result = pair_result.data();
        PairLaw::History* __restrict history = pair_history.data();
        const PairLaw::Params* __restrict params = laws.pair.data();
        Vec3* __restrict force = p.force.data();
        Vec3* __restrict torque = p.torque.data();
        bool deep = false;  // an overlap beyond the blow-up limit
#pragma omp parallel num_threads(threads) reduction(+ : contacts) reduction(|| : overflow, deep)
        {
            const int tid = omp_get_thread_num();
            std::vector<PairReaction>& out = reactions[static_cast<std::size_t>(tid)].items;
            out.clear();
            const std::uint32_t tag = static_cast<std::uint32_t>(tid) << (32 - kThreadBits);
#pragma omp for schedule(dynamic, 512)
            for (std::size_t i = 0; i < n; ++i) {
                Vec3 f{}, t{};
                real q = 0;
                if (act[i]) {
                    const Vec3 xi = x[i];
                    const real ri = rad[i], rci = crad[i];
                    const std::size_t mat_row = static_cast<std::size_t>(mat[i]) * nm;
                    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
                        const std::uint32_t j = partner[k];
                        const real range = rci + crad[j];
                        // Cheap rejection first: most list entries are out of contact range.
                        if (norm2(xi - x[j]) >= range * range || !act[j]) {
                            if (result[k] != kNoResult) {  // the contact opened in this step
                                result[k] = kNoResult;
                                history[k] = PairLaw::History{};
                            }
                            continue;
                        }
                        contact::PairContactResult r;
                        const contact::PairBodies bodies{xi,
                                                         x[j],
                                                         v[i],
                                                         v[j],
                                                         w[i],
                                                         w[j],
                                                         ri,
                                                         rad[j],
                                                         mass[i],
                                                         mass[j],
                                                         kThermal ? temp[i] : 0,
                                                         kThermal ? temp[j] : 0};
                        if (!contact::evaluate_pair<PPLaw>(params[mat_row + static_cast<std::size_t>(mat[j])],
                                                           history[k], bodies, range, dt, r)) {
                            result[k] = kNoResult;
                            history[k] = PairLaw::History{};
                            continue;
                        }
                        f += r.force_i;
                        t += r.torque_i;
                        if constexpr (kThermal) q += r.heat;
                        deep = deep || r.overlap > kMaxOverlapFraction * std::min(ri, rad[j]);
                        overflow = overflow || out.size() >= kIndexMask - 1;
                        result[k] = tag | static_cast<std::uint32_t>(out.size());
                        out.push_back({-r.force_i, r.torque_j, -r.heat});
                        if (r.overlap > 0) ++contacts;
                    }
                }
                force[i] = f;
                torque[i] = t;
                if constexpr (kThermal) heat_i[i] = q;
            }
        }
        if (overflow) throw SimulationError("too many contacts for one thread's reaction buffer");
        if (deep) report_deepest_pair();
        stats.contacts_pp = contacts;
    }

    // Rare path: find the pair that overlaps most (lowest ids first) and stop.
    [[noreturn]] void report_deepest_pair() const {
        std::size_t bi = 0, bj = 0;
        real worst = -1;
        for (std::size_t i = 0; i + 1 < pairs.offsets.size(); ++i)
            for (std::uint32_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
                const std::uint32_t j = pairs.partner[k];
                if (!p.active[i] || !p.active[j]) continue;
                const real ratio = (p.radius[i] + p.radius[j] - norm(p.position[i] - p.position[j])) /
                                   std::min(p.radius[i], p.radius[j]);
                if (ratio > worst) {
                    worst = ratio;
                    bi = i;
                    bj = j;
                }
            }
        report_blow_up(scene, BlowUp::Overlap, bi, static_cast<std::int64_t>(bj), worst, time + scene.time_step,
                       step_index + 1);
    }

    // Pass 2: gather reactions in partner order, add wall contacts, integrate.
    // The thermal and field parts are compile-time switches: as run-time
    // branches they cost runs without them ~8 % more instructions (B1).
    void gather_and_integrate(real dt, real kick_dt) {
        if (laws.temperatures)
            laws.field.any ? gather_and_integrate_as<true, true, WallLaw>(dt, kick_dt)
                           : gather_and_integrate_as<true, false, WallLaw>(dt, kick_dt);
        else if (wall_hertz_mindlin_only)
            laws.field.any ? gather_and_integrate_as<false, true, PWHertzMindlin>(dt, kick_dt)
                           : gather_and_integrate_as<false, false, PWHertzMindlin>(dt, kick_dt);
        else
            laws.field.any ? gather_and_integrate_as<false, true, WallLaw>(dt, kick_dt)
                           : gather_and_integrate_as<false, false, WallLaw>(dt, kick_dt);
    }

    template <bool kThermal, bool kFields, class PWLaw>
    void gather_and_integrate_as(real dt, real kick_dt) {
        const std::size_t n = p.size();
        const std::size_t nw = walls.wall_count();
        std::uint64_t wall_contacts_total = 0, lost = 0;
        real disp2 = 0;
        std::size_t first_bad = std::numeric_limits<std::size_t>::max();
        std::fill(block_wall_force.begin(), block_wall_force.end(), Vec3{});
        std::fill(block_wall_torque.begin(), block_wall_torque.end(), Vec3{});
        Vec3* __restrict x = p.position.data();
        Vec3* __restrict v = p.velocity.data();
        Vec3* __restrict w = p.angular_velocity.data();
        Quat* __restrict q = p.orientation.data();
        Vec3* __restrict force = p.force.data();
        Vec3* __restrict torque = p.torque.data();
        const real* __restrict inv_mass = p.inv_mass.data();
        const real* __restrict inv_inertia = p.inv_inertia.data();
        const Vec3* __restrict x_build = position_at_build.data();
        std::uint8_t* __restrict act = p.active.data();
        const std::uint32_t* __restrict in_offsets = pairs.in_offsets.data();
        const std::uint32_t* __restrict in_slots = pairs.in_slots.data();
        const std::uint32_t* __restrict result = pair_result.data();
        const real* __restrict radius = p.radius.data();
        const real* __restrict mass = p.mass.data();
        const std::int32_t* __restrict mat = p.material.data();
        const real* __restrict crad = p.contact_radius.data();
        real* __restrict temp = laws.temperatures ? p.temperature.data() : nullptr;
        const real* __restrict inv_cp = laws.temperatures ? p.inv_heat_capacity.data() : nullptr;
        const real* __restrict heat_i = laws.temperatures ? heat.data() : nullptr;
        const std::uint32_t* __restrict wall_offsets = wall_list.offsets.data();
        const std::uint32_t* __restrict wall_triangle = wall_list.triangle.data();
        WallHistory* __restrict wall_hist = wall_history.data();
        const contact::WallGeometryView wall_view = walls.view();
        std::size_t too_many_touches = std::numeric_limits<std::size_t>::max();
        std::size_t deep_wall = too_many_touches, too_fast = too_many_touches;
#pragma omp parallel num_threads(threads) reduction(+ : wall_contacts_total, lost) reduction(max : disp2) \
    reduction(min : first_bad, too_many_touches, deep_wall, too_fast)
        {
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
                                             .position_at_build = x_build};
            const contact::StepConstants sc{.gravity = scene.gravity,
                                            .dt = dt,
                                            .kick_dt = kick_dt,
                                            .time = time,
                                            .step = step_index,
                                            .bounded = scene.domain.enabled,
                                            .domain_min = scene.domain.min,
                                            .domain_max = scene.domain.max};
            const auto fields = [&] {
                if constexpr (kFields)
                    return OutOfLineFields{laws.field};
                else
                    return contact::NoFields{};
            }();
#pragma omp for schedule(dynamic, 1)
            for (std::size_t b = 0; b < blocks; ++b) {
                Vec3* wf = block_wall_force.data() + b * nw;
                Vec3* wt = block_wall_torque.data() + b * nw;
                const std::size_t end = std::min(n, (b + 1) * kBlock);
                for (std::size_t i = b * kBlock; i < end; ++i) {
                    if (!act[i]) continue;
                    Vec3 f = force[i], t = torque[i];  // own contacts, from the pair pass
                    real qh = kThermal ? heat_i[i] : 0;
                    for (std::uint32_t s = in_offsets[i]; s < in_offsets[i + 1]; ++s) {
                        const std::uint32_t ref = result[in_slots[s]];
                        if (ref >= kWasInContact) continue;
                        const PairReaction& r = reactions[ref >> (32 - kThreadBits)].items[ref & kIndexMask];
                        f += r.force;
                        t += r.torque;
                        if constexpr (kThermal) qh += r.heat;
                    }
                    const std::uint32_t wb = wall_offsets[i], we = wall_offsets[i + 1];
                    real wall_ratio = 0;
                    if (wb != we) {
                        const contact::WallBody body{
                            x[i], v[i], w[i], radius[i], crad[i], mass[i], kThermal ? temp[i] : 0};
                        const contact::WallContactSums c = contact::particle_wall_contacts<PWLaw>(
                            body, static_cast<std::size_t>(mat[i]) * nm, laws.wall.data(), wall_view, wb, we,
                            wall_triangle, wall_hist, dt, f, t,
                            [&](std::uint32_t, std::uint32_t wall, const Vec3& rf, const Vec3& rt) {
                                wf[wall] += rf;
                                wt[wall] += rt;
                            });
                        if (c.contacts < 0) {
                            too_many_touches = std::min(too_many_touches, i);
                        } else {
                            wall_contacts_total += static_cast<std::uint64_t>(c.contacts);
                        }
                        wall_ratio = c.max_overlap_ratio;
                        qh += c.heat;
                    }
                    if (wall_ratio > kMaxOverlapFraction) deep_wall = std::min(deep_wall, i);
                    const contact::ParticleStepOutcome o =
                        contact::end_particle_step(pa, i, f, t, qh, kThermal ? temp[i] : 0, kThermal, fields, sc);
                    if (o.non_finite) {
                        first_bad = std::min(first_bad, i);
                        continue;
                    }
                    if (o.too_fast) too_fast = std::min(too_fast, i);
                    disp2 = std::max(disp2, o.disp2);
                    if (o.left_domain) ++lost;
                }
            }
        }
        constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
        const double t_next = time + dt;
        if (too_many_touches != kNone)
            report_blow_up(scene, BlowUp::TooManyWallTriangles, too_many_touches, -1, contact::kMaxWallTouches, t_next,
                           step_index + 1);
        if (first_bad != kNone) report_blow_up(scene, BlowUp::NonFinite, first_bad, -1, 0, t_next, step_index + 1);
        if (deep_wall != kNone) {
            // The ratio of that particle, recomputed on the rare path.
            real ratio = 0;
            for (std::uint32_t s = wall_list.offsets[deep_wall]; s < wall_list.offsets[deep_wall + 1]; ++s) {
                const auto& tri = walls.triangles()[wall_list.triangle[s]];
                const auto& vx = walls.vertices();
                const Vec3 cp =
                    geometry::closest_point_on_triangle(p.position[deep_wall], vx[tri[0]], vx[tri[1]], vx[tri[2]])
                        .point;
                ratio = std::max(ratio, (p.radius[deep_wall] - norm(p.position[deep_wall] - cp)) / p.radius[deep_wall]);
            }
            report_blow_up(scene, BlowUp::WallOverlap, deep_wall, -1, ratio, t_next, step_index + 1);
        }
        if (too_fast != kNone)
            report_blow_up(scene, BlowUp::Speed, too_fast, -1, norm(p.velocity[too_fast]) * dt / p.radius[too_fast],
                           t_next, step_index + 1);
        max_disp2 = std::max(max_disp2, disp2);
        stats.contacts_pw = wall_contacts_total;
        stats.lost_particles += lost;
        stats.active_particles -= lost;
        auto& states = walls.mutable_states();
        for (std::size_t w = 0; w < nw; ++w) {
            Vec3 f{}, t{};
            for (std::size_t b = 0; b < blocks; ++b) {
                f += block_wall_force[b * nw + w];
                t += block_wall_torque[b * nw + w];
            }
            states[w].force = f;
            states[w].torque = t;
        }
    }

    void do_step() {
        const auto start = std::chrono::steady_clock::now();
        const bool rebuilt = needs_rebuild();
        if (rebuilt) rebuild();
        const real dt = scene.time_step;
        pair_pass(dt);
        gather_and_integrate(dt, integrate::kick_dt(step_index, dt));
        ++step_index;
        time = static_cast<double>(step_index) * dt;
        walls.move_to(time);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (tuner.record_step(seconds, rebuilt)) force_rebuild = true;
    }

    void step() override { do_step(); }
    double current_time() const override { return time; }
    std::uint64_t steps() const override { return step_index; }
    StepStats current_stats() const override { return stats; }
    int thread_count() const override { return threads; }
    Frame snapshot() const override {
        Frame f;
        f.time = time;
        f.step = step_index;
        f.position = p.position;
        f.velocity = p.velocity;
        f.angular_velocity = p.angular_velocity;
        f.orientation = p.orientation;
        f.force = p.force;
        f.torque = p.torque;
        f.active = p.active;
        f.walls = walls.states();
        if (laws.temperatures) f.temperature.assign(p.temperature.begin(), p.temperature.end());
        f.contacts_pp = stats.contacts_pp;
        f.contacts_pw = stats.contacts_pw;
        f.history = contact_history();
        return f;
    }

    // Contacts of the last step with their springs, in (id, id) order: row
    // owners ascend and rows are sorted, so no sort is needed.
    ContactHistory contact_history() const {
        ContactHistory h;
        h.valid = true;
        h.skin_factor = tuner.factor();
        for (std::size_t i = 0; i + 1 < pairs.offsets.size(); ++i)
            for (std::uint32_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k)
                if (pair_result[k] != kNoResult)
                    add_pair_contact(h, static_cast<std::uint32_t>(i), pairs.partner[k], pair_history[k], laws.aux);
        for (std::size_t i = 0; i + 1 < wall_list.offsets.size(); ++i)
            for (std::uint32_t s = wall_list.offsets[i]; s < wall_list.offsets[i + 1]; ++s)
                if (wall_history[s].active == 1)
                    add_wall_contact(h, static_cast<std::uint32_t>(i), wall_list.triangle[s], wall_history[s].model,
                                     laws.aux);
        return h;
    }

    // The saved contacts become the "previous" lists; the first step's
    // rebuild carries them over like any other rebuild does.
    void restore(const Frame& f) override {
        p.position = f.position;
        p.velocity = f.velocity;
        p.angular_velocity = f.angular_velocity;
        p.orientation = f.orientation;
        p.active = f.active;
        // Forces are recomputed by the next step; restored so that the state at the resume
        // (which `kiesel run --resume` saves first) is the saved one, forces included.
        p.force = f.force;
        p.torque = f.torque;
        if (laws.temperatures && f.temperature.size() == p.size())
            p.temperature.assign(f.temperature.begin(), f.temperature.end());
        step_index = f.step;
        time = static_cast<double>(step_index) * scene.time_step;
        walls.move_to(time);
        copy_reactions(f.walls, walls.mutable_states());
        stats.contacts_pp = f.contacts_pp;
        stats.contacts_pw = f.contacts_pw;
        SavedContacts saved = saved_contacts(f.history, p.size());
        pairs = nsearch::PairList{};
        pairs.offsets = std::move(saved.pair_offsets);
        pairs.partner = std::move(saved.partner);
        pair_history = std::move(saved.pair_history);
        pair_result.assign(pairs.slots(), kWasInContact);
        wall_list = nsearch::WallList{};
        wall_list.offsets = std::move(saved.wall_offsets);
        wall_list.triangle = std::move(saved.triangle);
        wall_history = std::move(saved.wall_history);
        stats.lost_particles = inactive_count(f);
        stats.active_particles = p.size() - stats.lost_particles;
        if (f.history.skin_factor > 0) tuner.resume_at(f.history.skin_factor);
        force_rebuild = true;
    }
};

std::unique_ptr<Engine> make_cpu_engine(const Scene& scene, const SimulatorOptions& options) {
    return std::make_unique<CpuEngine>(scene, options);
}

int effective_threads(std::size_t particles, int requested) {
    const int wanted = requested > 0 ? requested : omp_get_max_threads();
    const std::size_t useful = 1 + particles / 512;  // fork/join costs more than it saves below that
    return static_cast<int>(
        std::min<std::size_t>({static_cast<std::size_t>(wanted), useful, std::size_t{1} << kThreadBits}));
}

}  // namespace kiesel::sim
