// The device engine: the whole time step written with Thrust primitives and
// host/device functors over structure-of-arrays data.
//
// One source, two Thrust systems. This file and the files it includes are
// compiled twice: by nvcc for CUDA (device_engine_cuda.cu) and by the host
// compiler against Thrust's OpenMP backend (device_engine_omp.cpp), which is
// how CI tests the GPU code without a GPU. The contract of the scheme:
//   - the includer defines KIESEL_DEVICE_NS to a namespace name of its own
//     (device_cuda, device_host) and includes this file once; every type and
//     function of the device engine lives in kiesel::sim::KIESEL_DEVICE_NS
//     (mostly in its anonymous namespace), so the two compilations never
//     share a symbol;
//   - the includer defines what depends on the system: free_device_bytes()
//     in its namespace, and, for CUDA, kiesel::sim::device_synchronize(),
//     cuda_device_available() and device_memory_used_bytes()
//     (device_engine_none.cpp has the stand-ins of a build without CUDA);
//   - the parts, included below in this order: device_memory.hpp (the
//     metered allocator and the temporary pool), device_views.hpp (dvec,
//     raw, keys, the views), device_lists.inl (list functors),
//     device_step.inl (step functors and their launch), then the engine
//     class here. They are not headers of their own: each needs
//     KIESEL_DEVICE_NS and stops with an #error without it.
//
// Every force law, the contact geometry, the candidate scans and the end of
// the step are the CPU engine's functions (contact/*.hpp, nsearch/
// candidates.hpp, integrate/leapfrog.hpp). The force on a particle is summed
// in the same fixed order as on the CPU: own contacts in ascending partner
// id, then incoming ones in ascending owner id, then the walls in ascending
// triangle id. No floating-point atomics, so two runs give the same bits,
// and the particle order in memory (Morton re-sorting) changes nothing.
#ifndef KIESEL_DEVICE_NS
#error "include kiesel/sim/device/device_engine.inl with KIESEL_DEVICE_NS defined (see there)"
#endif
#include "kiesel/sim/contact_sampling.hpp"
#include "kiesel/sim/device/device_lists.inl"
#include "kiesel/sim/device/device_step.inl"
#include "kiesel/sim/device/device_views.hpp"
#include "kiesel/sim/phase_times.hpp"

namespace kiesel::sim::KIESEL_DEVICE_NS {
namespace {

// ---- inflow: the host placement's inputs and outputs (sim/inflow.hpp) -------

// The active particles that may touch an inflow's volume.
struct NearInflow {
    ParticleView p;
    InflowReach reach;
    KIESEL_HDI bool operator()(std::uint32_t i) const {
        return p.active[i] && reach.near(p.position[i], p.contact_radius[i]);
    }
};
// Writes a batch of inserted particles (ids first .. first + count - 1, in the scene's order)
// into their memory slots, wherever the Morton order put them.
struct InsertParticles {
    ParticleView p;
    std::uint32_t first, count;
    const Vec3 *x, *v, *w;
    const Quat* q;
    KIESEL_HDI void operator()(std::uint32_t i) const {
        const std::uint32_t k = p.id[i] - first;  // wraps below first
        if (k >= count) return;
        p.position[i] = x[k];
        p.velocity[i] = v[k];
        p.angular_velocity[i] = w[k];
        p.orientation[i] = q[k];
        p.force[i] = Vec3{};
        p.torque[i] = Vec3{};
        p.active[i] = 1;
    }
};

// ---- the engine ------------------------------------------------------------

class DeviceEngine final : public Engine {
public:
    DeviceEngine(SharedScene shared, const SimulatorOptions& options, int threads)
        : DeviceEngine(*shared, options, threads, shared) {}

private:
    // scene is *owner: the members below read it as they are made.
    DeviceEngine(const Scene& scene, const SimulatorOptions& options, int threads, SharedScene owner)
        : scene_owner_(std::move(owner)),
          scene_(scene),
          inflows_(scene_),
          threads_(threads),
          laws_(make_law_tables(scene)),
          walls_(scene.walls, scene.gravity),
          tuner_(scene.detection.skin_factor, scene.detection.auto_skin),
          phases_(options.profile, {"neighbour lists (rebuilds)", "pair and bond forces", "gather + walls + integrate",
                                    "step reduction + checks", "wall motion + upload"}) {
        memory_base_ = memory_meter().current;
        memory_meter().peak = memory_base_;
        if (!laws_.host_only.empty())
            throw InputError(scene.source_file, 0, "models",
                             "model '" + laws_.host_only.front() +
                                 "' is a plugin and runs in the CPU engine only; run with --device cpu");
        own_launch_ = own_launch_requested();
        const ParticleState s = make_particle_state(scene, laws_.temperatures, laws_.heat);
        n_ = static_cast<std::uint32_t>(s.size());
        thrust::host_vector<std::uint32_t> ids(n_);
        for (std::uint32_t i = 0; i < n_; ++i) ids[i] = i;
        particles_.id = ids;
        particles_.position = s.position;
        particles_.velocity = s.velocity;
        particles_.angular_velocity = s.angular_velocity;
        particles_.orientation = s.orientation;
        particles_.force = s.force;
        particles_.torque = s.torque;
        particles_.radius = s.radius;
        particles_.contact_radius = s.contact_radius;
        particles_.mass = s.mass;
        particles_.inv_mass = s.inv_mass;
        particles_.inv_inertia = s.inv_inertia;
        particles_.material = s.material;
        particles_.active = s.active;
        // Thermal arrays only for thermal runs (copying an empty std::vector
        // into a device_vector binds a reference to null, which UBSan reports).
        if (laws_.temperatures) {
            particles_.temperature = s.temperature;
            particles_.inv_heat_capacity = s.inv_heat_capacity;
            own_q_.assign(n_, 0);
        }
        particles_.position_at_build = s.position;
        pp_count_.assign(n_, 0);
        info_.resize(n_);
        nm_ = static_cast<std::uint32_t>(scene.materials.size());
        pp_params_ = laws_.pair;
        pw_params_ = laws_.wall;
        if (!laws_.thermal.empty()) thermal_laws_ = laws_.thermal;
        // Hertz-Mindlin alone (the default) gets its own kernels, as in the CPU engine, with the
        // thermal and field code compiled out: fewer registers (scripts/ptxas-report.sh). Not in
        // thermal runs, whose contact heat comes from additive models these exclude.
        hertz_mindlin_pairs_ = !laws_.temperatures && models::covers_all<models::SolePairHertzMindlin>(laws_.pair);
        hertz_mindlin_walls_ =
            !laws_.temperatures && !laws_.field.any && models::covers_all<models::SoleWallHertzMindlin>(laws_.wall);
        min_cr_ = n_ ? *std::min_element(s.contact_radius.begin(), s.contact_radius.end()) : 1.0;
        max_cr_ = n_ ? *std::max_element(s.contact_radius.begin(), s.contact_radius.end()) : 0.0;
        if (periodic_) {
            box_ = box_at(scene.domain, 0);
            particles_.displacement.assign(n_, Vec3{});
        }
        pairs_.offsets.assign(n_ + 1, 0);
        pairs_.in_offsets.assign(n_ + 1, 0);
        wall_list_.offsets.assign(n_ + 1, 0);
        upload_walls(true);
        upload_bonds(scene);
        stats_.active_particles = n_ - pending_inflow_count(scene, 0);
        const std::size_t free = free_device_bytes();
        limit_ = options.device_memory_limit ? options.device_memory_limit : free ? held() + free / 10 * 9 : 0;
    }

public:
    void step() override {
        set_threads();
        const auto start = std::chrono::steady_clock::now();
        phases_.start(start);
        if (!inflows_.empty()) insert_due();
        const bool rebuilt = needs_rebuild();
        if (rebuilt) rebuild_or_explain();
        lap(0);
        const real dt = scene_.time_step;
        const ParticleView p = view();
        if (hertz_mindlin_pairs_)
            pair_pass<models::SolePairHertzMindlin>(p, dt);
        else
            pair_pass<PairLaw>(p, dt);
        if (bond_count_ > 0) bond_pass(p, dt);
        lap(1);
        // Bonded runs get a kernel of their own (general wall law): with a run-time switch the
        // Hertz-Mindlin kernel of the runs without bonds spilled (scripts/ptxas-report.sh).
        if (wall_images_on()) {
            // Walls across periodic faces: the general wall law, a kernel of its own.
            if (bond_count_ > 0)
                gather_integrate<WallLaw, true, contact::WallImages>(p, dt);
            else
                gather_integrate<WallLaw, false, contact::WallImages>(p, dt);
        } else if (bond_count_ > 0)
            gather_integrate<WallLaw, true>(p, dt);
        else if (hertz_mindlin_walls_)
            gather_integrate<models::SoleWallHertzMindlin>(p, dt);
        else
            gather_integrate<WallLaw>(p, dt);
        if (periodic_) wrap_periodic(p, dt);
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
        if (walls_.needs_forces()) {  // force-driven walls: this step's reactions, as the CPU engine sums them
            for (WallState& w : walls_.mutable_states()) w.force = w.torque = Vec3{};
            add_wall_reactions(walls_.mutable_states());
        }
        walls_.step_to(time_, dt, integrate::kick_dt(step_ - 1, dt));
        upload_walls(false);
        lap(4);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // Lists built for the first step by count_initial_contacts are its rebuild for the tuner.
        if (tuner_.record_step(seconds, rebuilt || lists_for_first_step_)) force_rebuild_ = true;
        lists_for_first_step_ = false;
    }

    void count_initial_contacts() override {
        set_threads();
        if (needs_rebuild()) rebuild_or_explain();
        lists_for_first_step_ = true;
        const ContactCounts c = thrust::transform_reduce(
            exec(), count_from(0), count_from(n_),
            CountContacts{view(), raw(pairs_.offsets), raw(pairs_.partner), wall_view(), raw(wall_list_.offsets),
                          raw(wall_list_.triangle), build_box(), wall_images(), wall_images_on()},
            ContactCounts{0, 0}, MergeContactCounts{});
        stats_.contacts_pp = c.pairs;
        stats_.contacts_pw = c.walls;
    }

    double current_time() const override { return time_; }
    std::uint64_t steps() const override { return step_; }

    std::vector<std::pair<std::string, double>> phase_seconds() const override { return phases_.seconds(); }
    StepStats current_stats() const override { return stats_; }
    DeviceMemory device_memory() const override { return {held(), memory_meter().peak - memory_base_}; }
    int thread_count() const override { return threads_; }

    Frame snapshot() const override {
        Frame fr;
        fr.time = time_;
        fr.step = step_;
        const thrust::host_vector<std::uint32_t> id = particles_.id;
        const thrust::host_vector<Vec3> x = particles_.position, v = particles_.velocity,
                                        w = particles_.angular_velocity, f = particles_.force, t = particles_.torque;
        const thrust::host_vector<Quat> q = particles_.orientation;
        const thrust::host_vector<std::uint8_t> act = particles_.active;
        const thrust::host_vector<real> temp =
            laws_.temperatures ? thrust::host_vector<real>(particles_.temperature) : thrust::host_vector<real>();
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
        if (periodic_) {
            const thrust::host_vector<Vec3> disp = particles_.displacement;
            fr.displacement.resize(n_);
            for (std::uint32_t i = 0; i < n_; ++i) fr.displacement[id[i]] = disp[i];
        }
        fr.walls = walls_.states();
        if (resumed_) {  // no step since restore(): the lists are not built, the saved reactions hold
            copy_reactions(resumed_walls_, fr.walls);
        } else if (!walls_.needs_forces()) {                            // else the step summed them already
            for (WallState& w : fr.walls) w.force = w.torque = Vec3{};  // a restore left the saved ones there
            add_wall_reactions(fr.walls);
        }
        fr.contacts_pp = stats_.contacts_pp;
        fr.contacts_pw = stats_.contacts_pw;
        fr.history = contact_history();
        if (bond_count_ > 0) {
            const thrust::host_vector<BondState> state = bonds_.state;
            const thrust::host_vector<models::BondForce> load = bonds_.load;
            copy_bonds_to_frame(std::vector<BondState>(state.begin(), state.end()),
                                std::vector<models::BondForce>(load.begin(), load.end()), fr);
        }
        return fr;
    }

    // The contacts of the last step for the collision records, from host copies (a copy per step
    // on CUDA: recording collisions is meant for analysis runs). A pair slot in contact holds the
    // reaction on the partner (-force on i), a wall slot with active == 1 the reaction on the wall.
    void sample_contacts(ContactSamples& out) const override {
        if (!out.want_pairs && !out.want_walls) return;
        const thrust::host_vector<std::uint32_t> id = particles_.id;
        const thrust::host_vector<Vec3> x = particles_.position, v = particles_.velocity,
                                        w = particles_.angular_velocity;
        const thrust::host_vector<real> r = particles_.radius;
        const thrust::host_vector<std::uint8_t> act = particles_.active;
        const SampledParticles p{n_,       id.data(), x.data(),   v.data(),
                                 w.data(), r.data(),  act.data(), periodic_ ? &box_ : nullptr};
        if (out.want_pairs && pairs_.offsets.size() == static_cast<std::size_t>(n_) + 1) {
            const thrust::host_vector<std::uint32_t> offsets = pairs_.offsets, partner = pairs_.partner;
            const thrust::host_vector<std::uint8_t> in_contact = pairs_.in_contact;
            const thrust::host_vector<Vec3> react = pairs_.react_f;
            sample_pairs(
                p, offsets.data(), partner.data(),
                [&](std::uint32_t k) { return in_contact[k] == contact::SlotStates<std::uint8_t>::kInContact; },
                [&](std::uint32_t k) { return -react[k]; }, out.pairs);
        }
        if (out.want_walls && walls_.wall_count() > 0 &&
            wall_list_.offsets.size() == static_cast<std::size_t>(n_) + 1) {
            const thrust::host_vector<std::uint32_t> offsets = wall_list_.offsets, triangle = wall_list_.triangle;
            const thrust::host_vector<WallHistory> hist = wall_list_.history;
            const thrust::host_vector<Vec3> react = wall_list_.react_f;
            sample_walls(
                p, offsets.data(), triangle.data(), walls_.view(), [&](std::uint32_t s) { return hist[s].active == 1; },
                [&](std::uint32_t s) { return -react[s]; }, out.walls);
        }
    }

    // Sums the reactions of the wall slots into the walls, in a fixed order: blocks of
    // particles, each in slot-key order, then the blocks in order.
    void add_wall_reactions(std::vector<WallState>& walls) const {
        const auto nw = static_cast<std::uint32_t>(walls.size());
        const std::uint32_t blocks = (n_ + kReactionBlock - 1) / kReactionBlock;
        const OldKeys by_key = sort_keys(exec(), wall_list_.key);
        const dvec<std::uint64_t>& keys = by_key.sorted;
        const dvec<std::uint32_t>& sorted_slot = by_key.slot;
        dvec<std::uint32_t> block_start(blocks + 1);
        thrust::lower_bound(
            exec(), keys.begin(), keys.end(), thrust::make_transform_iterator(count_from(0), BlockStartKey{}),
            thrust::make_transform_iterator(count_from(blocks + 1), BlockStartKey{}), block_start.begin());
        dvec<Vec3> block_f(static_cast<std::size_t>(blocks) * nw), block_t(static_cast<std::size_t>(blocks) * nw);
        thrust::for_each(
            exec(), count_from(0), count_from(blocks),
            BlockWallReactions{raw(sorted_slot), raw(block_start), raw(wall_list_.triangle),
                               raw(wall_geometry_.triangle_wall), raw(wall_list_.history), raw(wall_list_.react_f),
                               raw(wall_list_.react_t), nw, raw(block_f), raw(block_t)});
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
        const thrust::host_vector<std::uint64_t> wk = wall_list_.key;
        const thrust::host_vector<std::uint32_t> id = particles_.id, offsets = pairs_.offsets, partner = pairs_.partner;
        const thrust::host_vector<std::uint8_t> in_contact = pairs_.in_contact;
        const thrust::host_vector<Vec3> tangential = pairs_.tangential;
        const thrust::host_vector<real> aux =
            laws_.aux ? thrust::host_vector<real>(pairs_.aux) : thrust::host_vector<real>();
        const thrust::host_vector<Vec3> rolling =
            laws_.rolling ? thrust::host_vector<Vec3>(pairs_.rolling) : thrust::host_vector<Vec3>();
        const thrust::host_vector<WallHistory> wh = wall_list_.history;
        std::vector<std::pair<std::uint64_t, PairLaw::History>> pairs, walls;
        for (std::uint32_t i = 0; i < n_; ++i)
            for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
                if (contact::was_in_contact(in_contact[k]))
                    pairs.push_back({pair_key(id[i], id[partner[k]]),
                                     {tangential[k], laws_.aux ? aux[k] : 0, laws_.rolling ? rolling[k] : Vec3{}}});
        for (std::size_t k = 0; k < wk.size(); ++k)
            if (wh[k].active == 1) walls.push_back({wk[k], wh[k].model});
        auto by_key = [](const auto& a, const auto& b) { return a.first < b.first; };
        std::sort(pairs.begin(), pairs.end(), by_key);
        std::sort(walls.begin(), walls.end(), by_key);
        const KeptHistory kept{laws_.aux, laws_.rolling};
        for (const auto& [key, xi] : pairs)
            add_pair_contact(h, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu),
                             xi, kept);
        for (const auto& [key, xi] : walls)
            add_wall_contact(h, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key & 0xFFFFFFFFu),
                             xi, kept);
        return h;
    }

    // The saved contacts become the "previous" lists (keyed by ids); the
    // first step's rebuild carries them over like any other rebuild.
    void restore(const Frame& f) override {
        thrust::host_vector<std::uint32_t> ids(n_);
        for (std::uint32_t i = 0; i < n_; ++i) ids[i] = i;
        particles_.id = ids;  // state arrives in id order
        index_bond_ends();
        if (bond_count_ > 0 && f.bond_state.size() == bond_count_) {
            bonds_.state = f.bond_state;
            bonds_.load = bond_loads_of(f);
            stats_.broken_bonds = f.broken_bond_count();
        }
        particles_.position = f.position;
        particles_.velocity = f.velocity;
        if (periodic_) {
            if (f.displacement.size() == n_)
                particles_.displacement = f.displacement;
            else
                particles_.displacement.assign(n_, Vec3{});
        }
        particles_.angular_velocity = f.angular_velocity;
        particles_.orientation = f.orientation;
        particles_.active = f.active;
        // Recomputed by the next step; restored so that a snapshot before it is the saved state.
        particles_.force = f.force;
        particles_.torque = f.torque;
        resumed_walls_ = f.walls;
        resumed_ = true;
        stats_.contacts_pp = f.contacts_pp;
        stats_.contacts_pw = f.contacts_pw;
        const ParticleState s = make_particle_state(scene_, laws_.temperatures, laws_.heat);
        if (laws_.temperatures) {
            particles_.inv_heat_capacity = s.inv_heat_capacity;
            if (f.temperature.size() == n_) {
                const std::vector<real> t(f.temperature.begin(), f.temperature.end());
                particles_.temperature = t;
            } else {
                particles_.temperature = s.temperature;
            }
        }
        particles_.radius = s.radius;
        particles_.contact_radius = s.contact_radius;
        particles_.mass = s.mass;
        particles_.inv_mass = s.inv_mass;
        particles_.inv_inertia = s.inv_inertia;
        particles_.material = s.material;
        step_ = f.step;
        time_ = static_cast<double>(step_) * scene_.time_step;
        if (periodic_) box_ = box_at(scene_.domain, time_);
        walls_.restore(time_, f.walls);
        upload_walls(true);
        // The saved pairs as rows of a list (ids are indices now: the state arrives in id order).
        const SavedContacts saved = saved_contacts(f.history, n_);
        thrust::host_vector<Vec3> tangential(saved.pair_history.size());
        thrust::host_vector<real> aux(laws_.aux ? saved.pair_history.size() : 0);
        thrust::host_vector<Vec3> rolling(laws_.rolling ? saved.pair_history.size() : 0);
        for (std::size_t k = 0; k < saved.pair_history.size(); ++k) {
            tangential[k] = saved.pair_history[k].tangential;
            if (laws_.aux) aux[k] = saved.pair_history[k].aux;
            if (laws_.rolling) rolling[k] = saved.pair_history[k].rolling;
        }
        thrust::host_vector<std::uint64_t> wk(saved.triangle.size());
        for (std::size_t k = 0; k < wk.size(); ++k)
            wk[k] = pair_key(f.history.wall_ids[2 * k], f.history.wall_ids[2 * k + 1]);
        pairs_.offsets = saved.pair_offsets;
        pairs_.partner = saved.partner;
        pairs_.tangential = tangential;
        if (laws_.aux) pairs_.aux = aux;
        if (laws_.rolling) pairs_.rolling = rolling;
        pairs_.in_contact.assign(saved.partner.size(), contact::restored_slot<std::uint8_t>());
        wall_list_.key = wk;
        wall_list_.history = saved.wall_history;
        const std::uint64_t pending = pending_inflow_count(scene_, f.step);  // inactive, not lost
        stats_.lost_particles = inactive_count(f) - pending;
        stats_.active_particles = n_ - stats_.lost_particles - pending;
        if (f.history.skin_factor > 0) tuner_.resume_at(f.history.skin_factor);
        builds_ = 0;
        force_rebuild_ = true;
    }

private:
    static constexpr int kPhases = 5;

    // The inflow particles due at this step enter, as in the CPU engine: the active particles
    // near each volume come to the host, sim::Inflows::place places the batch, the batch goes
    // back into its slots. Only steps with insertions copy anything.
    void insert_due() {
        for (std::size_t k = 0; k < inflows_.size(); ++k) {
            const InflowDue due = inflows_.due(k, step_);
            if (due.empty()) continue;
            const InflowSpec& inflow = inflows_.spec(k);
            const NearInflow near{view(), inflows_.reach(k)};
            const auto m = static_cast<std::uint32_t>(thrust::count_if(exec(), count_from(0), count_from(n_), near));
            InflowNeighbours nb;
            if (m > 0) {
                dvec<std::uint32_t> slots(m);
                thrust::copy_if(exec(), count_from(0), count_from(n_), slots.begin(), near);
                dvec<Vec3> x(m);
                dvec<real> r(m);
                thrust::gather(exec(), slots.begin(), slots.end(), particles_.position.begin(), x.begin());
                thrust::gather(exec(), slots.begin(), slots.end(), particles_.contact_radius.begin(), r.begin());
                const thrust::host_vector<Vec3> hx = x;
                const thrust::host_vector<real> hr = r;
                nb.position.assign(hx.begin(), hx.end());
                nb.contact_radius.assign(hr.begin(), hr.end());
            }
            const InflowPlacement placed = inflows_.place(k, due, step_, nb, walls_);
            const auto count = static_cast<std::uint32_t>(placed.position.size());
            const std::size_t first = inflow.first + due.begin * inflow.unit_size();
            thrust::host_vector<Vec3> hw(count);
            for (std::uint32_t j = 0; j < count; ++j) hw[j] = scene_.particles[first + j].angular_velocity;
            const thrust::host_vector<Vec3> hx(placed.position.begin(), placed.position.end());
            const thrust::host_vector<Vec3> hv(placed.velocity.begin(), placed.velocity.end());
            const thrust::host_vector<Quat> hq(placed.orientation.begin(), placed.orientation.end());
            const dvec<Vec3> x = hx, v = hv, w = hw;
            const dvec<Quat> q = hq;
            thrust::for_each(
                exec(), count_from(0), count_from(n_),
                InsertParticles{view(), static_cast<std::uint32_t>(first), count, raw(x), raw(v), raw(w), raw(q)});
            // An agglomerate's bonds start with its particles, new at their placed ends.
            if (!placed.bond_state.empty()) {
                const thrust::host_vector<BondState> hb(placed.bond_state.begin(), placed.bond_state.end());
                thrust::copy(hb.begin(), hb.end(),
                             bonds_.state.begin() +
                                 static_cast<std::ptrdiff_t>(inflow.first_bond + due.begin * inflow.bonds_per_unit));
            }
            stats_.active_particles += count;
            force_rebuild_ = true;
        }
    }

    bool needs_rebuild() const {
        const real half = 0.5 * skin_;
        return force_rebuild_ || max_disp2_ > half * half || walls_.travel_since_build() > half ||
               (periodic_ && box_drift(scene_.domain, time_at_build_, time_) > half);
    }

    BuildBox build_box() const { return {box_, periodic_}; }

    template <class Law>
    void pair_pass(const ParticleView& p, real dt) {
        if (periodic_)
            pair_pass_in<Law>(p, dt, box_);
        else
            pair_pass_in<Law>(p, dt, NoPeriodicBox{});
    }
    template <class Law, class Box>
    void pair_pass_in(const ParticleView& p, real dt, const Box& box) {
        if (laws_.rolling)
            pair_pass_with<Law, true>(p, dt, box);
        else
            pair_pass_with<Law, false>(p, dt, box);
    }
    // Conductivity laws (thermal runs of the general law whose materials have them) get their own
    // kernel, so that the other runs keep theirs (PairPass's kLaws).
    template <class Law, bool kRolling, class Box>
    void pair_pass_with(const ParticleView& p, real dt, const Box& box) {
        if constexpr (std::is_same<Law, PairLaw>::value)
            if (p.thermal && p.thermal_law != nullptr) return pair_pass_as<Law, kRolling, Box, true>(p, dt, box);
        pair_pass_as<Law, kRolling, Box, false>(p, dt, box);
    }
    template <class Law, bool kRolling, class Box, bool kLaws>
    void pair_pass_as(const ParticleView& p, real dt, const Box& box) {
        for_each_particle(exec(), own_launch_, n_,
                          PairPass<Law, kRolling, Box, kLaws>{
                              p, raw(pairs_.offsets), raw(pairs_.partner), raw(pairs_.tangential),
                              laws_.aux ? raw(pairs_.aux) : nullptr, kRolling ? raw(pairs_.rolling) : nullptr,
                              raw(pairs_.in_contact), raw(pairs_.react_f), raw(pairs_.react_t), raw(pairs_.react_q),
                              raw(own_q_), raw(pp_params_), nm_, raw(pp_count_), dt, box});
    }
    // Periodic runs: drifts into the displacements, particles into the box of the step's end.
    void wrap_periodic(const ParticleView& p, real dt) {
        box_ = box_at(scene_.domain, static_cast<double>(step_ + 1) * dt);
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         WrapPeriodic{p, raw(particles_.displacement), raw(particles_.position_at_build), box_, dt});
    }
    // Periodic runs with walls: the walls' images across the faces (contact::WallImages).
    bool wall_images_on() const { return periodic_ && !wall_geometry_.span.empty(); }
    contact::WallImages wall_images() const {
        contact::WallImages im{box_, raw(wall_geometry_.span)};
        for (int d = 0; d < 3; ++d) im.axes[d] = nsearch::wall_image_axis(box_, d) ? 1 : 0;
        return im;
    }
    template <class WallL, bool kBonds = false, class Images = contact::NoWallImages>
    void gather_integrate(const ParticleView& p, real dt) {
        Images images{};
        if constexpr (!std::is_same_v<Images, contact::NoWallImages>) images = wall_images();
        for_each_particle(
            exec(), own_launch_, n_,
            GatherIntegrate<WallL, kBonds, Images>{
                .p = p,
                .in_offsets = raw(pairs_.in_offsets),
                .in_slots = raw(pairs_.in_slots),
                .in_contact = raw(pairs_.in_contact),
                .react_f = raw(pairs_.react_f),
                .react_t = raw(pairs_.react_t),
                .react_q = raw(pairs_.react_q),
                .own_q = raw(own_q_),
                .bond_incidence = bond_count_ ? bonds_.incidence() : contact::BondIncidence{nullptr, nullptr},
                .bond_end_i = raw(bonds_.end_i),
                .bond_load = raw(bonds_.load),
                .pp_count = raw(pp_count_),
                .walls = wall_view(),
                .wall_offsets = raw(wall_list_.offsets),
                .wall_triangle = raw(wall_list_.triangle),
                .wall_history = raw(wall_list_.history),
                .wall_react_f = raw(wall_list_.react_f),
                .wall_react_t = raw(wall_list_.react_t),
                .pw_params = raw(pw_params_),
                .field = laws_.field,
                .nm = nm_,
                .step = {.gravity = scene_.gravity,
                         .dt = dt,
                         .kick_dt = integrate::kick_dt(step_, dt),
                         .time = time_,
                         .step = step_,
                         .bounded = scene_.domain.enabled,
                         .domain_min = step_domain_min(scene_.domain),
                         .domain_max = step_domain_max(scene_.domain),
                         .rotate = scene_.orientations},
                .info = raw(info_),
                .images = images});
    }
    // The scene's bonds onto the device (sim/bond_set.hpp), with their laws.
    void upload_bonds(const Scene& scene) {
        if (scene.bonds.empty()) return;
        BondSet b = make_bond_set(scene);
        bond_count_ = b.size();
        bonds_.end_i = b.end_i;
        bonds_.end_j = b.end_j;
        bonds_.diameter = b.diameter;
        bonds_.initial_length = b.initial_length;
        bonds_.material = b.material;
        bonds_.state = b.state;
        bonds_.load = b.load;
        bonds_.offsets = b.offsets;
        bonds_.bonds = b.bonds;
        bonds_.slot_of.resize(n_);
        bond_params_ = laws_.bond;
        index_bond_ends();
    }
    // Where each particle id sits in memory now: the bond pass finds a bond's ends by it.
    void index_bond_ends() {
        if (bond_count_ == 0) return;
        thrust::for_each(exec(), count_from(0), count_from(n_), SlotOfId{raw(particles_.id), raw(bonds_.slot_of)});
    }
    // The pairs the lists leave out: bonded ones, unless the scene keeps their contacts.
    nsearch::BondedPairs bonded_pairs() const {
        if (bond_count_ == 0 || scene_.bonded_contact || laws_.bonded_pairs_touch) return {};
        return {raw(bonds_.offsets), raw(bonds_.bonds), raw(bonds_.end_i), raw(bonds_.end_j), raw(bonds_.state)};
    }
    // Every bond's loads for the gather; a bond that broke lets its pair into the next lists.
    void bond_pass(const ParticleView& p, real dt) {
        const std::uint32_t broke = periodic_ ? bond_pass_in(p, dt, box_) : bond_pass_in(p, dt, NoPeriodicBox{});
        if (broke > 0) {
            stats_.broken_bonds += broke;
            force_rebuild_ = true;
        }
    }

    template <class Box>
    std::uint32_t bond_pass_in(const ParticleView& p, real dt, const Box& box) {
        return thrust::transform_reduce(
            exec(), count_from(0), count_from(static_cast<std::uint32_t>(bond_count_)),
            BondPass<Box>{p,
                          bonds_.arrays(),
                          raw(bonds_.slot_of),
                          raw(bond_params_),
                          {dt, time_, step_, scene_.seed, laws_.temperatures, thermal_law()},
                          box},
            std::uint32_t{0}, thrust::plus<std::uint32_t>());
    }

    // Thrust's algorithms on the device system, with temporaries from the pool.
    PoolPolicy exec() const { return thrust::device(pool_); }

    // Ends phase k of the step (profiling only: synchronises the device).
    void lap(int k) {
        if (!phases_.on()) return;
        device_synchronize();
        phases_.lap(k);
    }

    // Rare path: details of a blow-up from a host copy of the state.
    // Lowest id flagged with each problem, as the CPU engine reports it.
    struct Problems {
        std::uint32_t bad_id = kNone, wall_overflow_id = kNone, deep_id = kNone, deep_wall_id = kNone, fast_id = kNone;
    };
    Problems find_problems() const {
        const thrust::host_vector<StepInfo> info = info_;
        const thrust::host_vector<std::uint32_t> id = particles_.id;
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
        const Frame f = snapshot();
        if (sum.bad_id != kNone) {
            const std::uint32_t i = sum.bad_id;
            const double temperature = laws_.temperatures ? f.temperature[i] : 0;
            report_blow_up(scene_, non_finite_kind(f.position[i], f.velocity[i], laws_.temperatures, temperature), i,
                           -1, temperature, t, k);
        }
        const ParticleState s = make_particle_state(scene_);
        if (sum.deep_id != kNone) {
            const std::uint32_t i = sum.deep_id;
            std::int64_t partner = -1;
            real worst = -1;
            for (std::uint32_t j = 0; j < n_; ++j) {
                if (j == i || !f.active[j]) continue;
                const Vec3 d =
                    periodic_ ? box_.minimum_image(f.position[i], f.position[j]) : f.position[i] - f.position[j];
                const real ratio = (s.radius[i] + s.radius[j] - norm(d)) / std::min(s.radius[i], s.radius[j]);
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
        return {{.position = raw(particles_.position),
                 .velocity = raw(particles_.velocity),
                 .angular_velocity = raw(particles_.angular_velocity),
                 .orientation = raw(particles_.orientation),
                 .force = raw(particles_.force),
                 .torque = raw(particles_.torque),
                 .radius = raw(particles_.radius),
                 .contact_radius = raw(particles_.contact_radius),
                 .mass = raw(particles_.mass),
                 .inv_mass = raw(particles_.inv_mass),
                 .inv_inertia = raw(particles_.inv_inertia),
                 .material = raw(particles_.material),
                 .active = raw(particles_.active),
                 .temperature = raw(particles_.temperature),
                 .inv_heat_capacity = raw(particles_.inv_heat_capacity),
                 .position_at_build = raw(particles_.position_at_build),
                 .thermal_law = thermal_law()},
                raw(particles_.id),
                laws_.temperatures};
    }

    contact::WallGeometryView wall_view() const {
        return {raw(wall_geometry_.vertices),      raw(wall_geometry_.triangles),        raw(wall_geometry_.normals),
                raw(wall_geometry_.plane_offsets), raw(wall_geometry_.triangle_wall),    raw(wall_geometry_.material),
                raw(wall_geometry_.velocity),      raw(wall_geometry_.angular_velocity), raw(wall_geometry_.centre)};
    }

    // Walls live on the host (few triangles, closed-form motion); their
    // current geometry is copied to the device after each move.
    void upload_walls(bool first) {
        const contact::WallGeometryView h = walls_.view();
        const std::size_t nt = walls_.triangle_count(), nw = walls_.wall_count();
        const std::size_t nv = walls_.vertices().size();
        if (first) {
            wall_geometry_.triangles.assign(h.triangles, h.triangles + nt);
            wall_geometry_.triangle_wall.assign(h.triangle_wall, h.triangle_wall + nt);
            wall_geometry_.material.assign(h.wall_material, h.wall_material + nw);
        } else if (!walls_.any_moving()) {
            return;  // nothing moves
        }
        // The velocities change with a motion program (intervals, servo, free motion): uploaded when
        // they did, so that walls of constant motion cost no transfer per step.
        const bool same_velocities =
            !first && uploaded_wall_velocity_.size() == 2 * nw &&
            std::equal(h.wall_velocity, h.wall_velocity + nw, uploaded_wall_velocity_.begin(), same_vec3) &&
            std::equal(h.wall_angular_velocity, h.wall_angular_velocity + nw, uploaded_wall_velocity_.begin() + nw,
                       same_vec3);
        if (!same_velocities) {
            wall_geometry_.velocity.assign(h.wall_velocity, h.wall_velocity + nw);
            wall_geometry_.angular_velocity.assign(h.wall_angular_velocity, h.wall_angular_velocity + nw);
            uploaded_wall_velocity_.assign(h.wall_velocity, h.wall_velocity + nw);
            uploaded_wall_velocity_.insert(uploaded_wall_velocity_.end(), h.wall_angular_velocity,
                                           h.wall_angular_velocity + nw);
        }
        wall_geometry_.vertices.assign(h.vertices, h.vertices + nv);
        wall_geometry_.normals.assign(h.normals, h.normals + nt);
        wall_geometry_.plane_offsets.assign(h.plane_offsets, h.plane_offsets + nt);
        wall_geometry_.centre.assign(h.wall_centre, h.wall_centre + nw);
        if (first && periodic_ && nt > 0) {
            const std::vector<std::uint8_t> span = walls_.periodic_spans(box_at(scene_.domain, 0));
            wall_geometry_.span.assign(span.begin(), span.end());
        }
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
        permute(exec(), particles_, perm, laws_.temperatures, periodic_);
        index_bond_ends();
    }
    // The pair list's keys sorted, with their slots.
    OldKeys sorted_pair_keys() const {
        const std::uint32_t slots = static_cast<std::uint32_t>(pairs_.partner.size());
        OldKeys out{dvec<std::uint64_t>(slots), dvec<std::uint32_t>(slots)};
        thrust::for_each(
            exec(), count_from(0), count_from(n_),
            SlotKeys{raw(particles_.id), raw(pairs_.offsets), raw(pairs_.partner), raw(out.sorted), raw(out.slot)});
        thrust::sort_by_key(exec(), out.sorted.begin(), out.sorted.end(), out.slot.begin());
        return out;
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
        const Bounds b = thrust::transform_reduce(exec(), count_from(0), count_from(n_), BoundsOf{view()},
                                                  Bounds{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}, 0, 1e300, 0},
                                                  MergeBounds{});
        const Vec3 lo = b.active ? b.lo : Vec3{}, hi = b.active ? b.hi : Vec3{};
        const std::uint64_t max_cells = std::max<std::uint64_t>(2 * std::uint64_t{b.active}, 64);
        if (periodic_) check_periodic_lengths(box_, max_cr_, time_);
        // Size levels (nsearch/cell_levels.hpp), as the CPU builder: one for narrow distributions,
        // the single grid sized by the largest cutoff.
        nsearch::SizeClasses classes;
        classes.max_cr = b.max_cr;
        // Radii within a factor 2 of each other are one size class: no need to count them.
        const bool allow = 2 * b.min_cr < b.max_cr && nsearch::multigrid_allowed();
        if (allow) {
            nsearch::SizeClasses none;
            none.max_cr = b.max_cr;
            classes = thrust::transform_reduce(exec(), count_from(0), count_from(n_), ClassesOf{view(), b.max_cr}, none,
                                               MergeClasses{});
        }
        const nsearch::LevelPlan plan = nsearch::choose_levels(classes, skin_, hi - lo, allow);
        const nsearch::LevelGrids levels =
            nsearch::make_level_grids(plan, lo, hi, periodic_ ? &box_ : nullptr, skin_, max_cells);
        const nsearch::CellGrid& grid = levels.grid[0];
        // The old pairs' keys, sorted, while the rows and the ids still describe them (the
        // re-sort below moves the particles): the new slots find their springs by them.
        OldKeys old_pairs = sorted_pair_keys();
        // Arrays this build writes from scratch go first: the build's peak is then the new
        // lists beside the old springs alone (pair_build_peak).
        release(pairs_.partner);
        release(pairs_.in_slots);
        release(pairs_.react_f);
        release(pairs_.react_t);
        release(pairs_.react_q);
        release(wall_list_.react_f);
        release(wall_list_.react_t);
        if (reorders_now()) reorder(levels.grid[plan.count - 1]);  // the finest grid: near in memory at every size
        // The lists' own peak, for the memory limit's backstop at the end (the re-sort's,
        // 48 B a particle above what is held, does not depend on the skin).
        const PeakWindow window(memory_meter());

        std::uint32_t slots = 0;
        {
            // Bin particles by cell (stable: ascending index within a cell).
            const std::uint32_t cells = levels.cell_count();
            dvec<std::uint32_t> cell(n_), items(n_), cell_start(cells + 1);
            if (plan.count == 1)
                thrust::transform(exec(), count_from(0), count_from(n_), cell.begin(), CellOf{view(), grid});
            else
                thrust::transform(exec(), count_from(0), count_from(n_), cell.begin(), LevelCellOf{view(), levels});
            thrust::sequence(exec(), items.begin(), items.end());
            thrust::stable_sort_by_key(exec(), cell.begin(), cell.end(), items.begin());
            thrust::lower_bound(exec(), cell.begin(), cell.end(), count_from(0), count_from(cells + 1),
                                cell_start.begin());
            const nsearch::LevelsView cv{levels, raw(cell_start), raw(items)};
            // Pair list: count, scan, fill (rows sorted by partner id).
            dvec<std::uint32_t> count(n_ + 1, 0);
            slots = count_pairs(view(), cv, count, old_pairs.sorted.size());
            pairs_.partner.resize(slots);
            thrust::for_each(
                exec(), count_from(0), count_from(n_),
                FillPairs{view(), cv, bonded_pairs(), build_box(), skin_, raw(pairs_.offsets), raw(pairs_.partner)});
        }
        // Springs, model states and contact flags of pairs that persist.
        {
            dvec<std::uint32_t> from(slots);
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             MatchOldSlots{raw(particles_.id), raw(pairs_.offsets), raw(pairs_.partner),
                                           old_pairs.view(), raw(from)});
            release(old_pairs.sorted);
            release(old_pairs.slot);
            take(exec(), from, pairs_.tangential);
            if (laws_.aux) take(exec(), from, pairs_.aux);
            if (laws_.rolling) take(exec(), from, pairs_.rolling);
            take_slot_states(exec(), from, pairs_.in_contact);
        }
        // Transposed view: slots grouped by partner, owners by ascending id.
        {
            dvec<std::uint64_t> in_key(slots);
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             IncomingKey{view(), raw(pairs_.offsets), raw(pairs_.partner), raw(in_key)});
            pairs_.in_slots.resize(slots);
            thrust::sequence(exec(), pairs_.in_slots.begin(), pairs_.in_slots.end());
            thrust::sort_by_key(exec(), in_key.begin(), in_key.end(), pairs_.in_slots.begin());
            pairs_.in_offsets.resize(n_ + 1);
            thrust::lower_bound(
                exec(), in_key.begin(), in_key.end(), thrust::make_transform_iterator(count_from(0), RowStartKey{}),
                thrust::make_transform_iterator(count_from(n_ + 1), RowStartKey{}), pairs_.in_offsets.begin());
        }
        pairs_.react_f.resize(slots);
        pairs_.react_t.resize(slots);
        if (laws_.temperatures) pairs_.react_q.resize(slots);

        rebuild_wall_list(levels, b.max_cr);
        particles_.position_at_build = particles_.position;
        walls_.lists_built();
        time_at_build_ = time_;  // for the periodic box's drift since the build
        max_disp2_ = 0;
        force_rebuild_ = false;
        // Above the limit all the same (the estimate fell short): the next build smaller.
        if (limit_ != 0 && window.peak() - memory_base_ > limit_) lower_skin_cap();
        pool_.trim();
        ++builds_;
        ++stats_.verlet_rebuilds;
        stats_.skin = skin_;
    }

    // Counts the new pair list (row sizes into `count`, pairs_.offsets scanned) and returns its slots.
    // Lowers the skin, and caps the tuner, while the build would take more device memory than
    // the limit: the lists of a larger skin hold more pairs, and results do not depend on it.
    std::uint32_t count_pairs(const ParticleView& p, const nsearch::LevelsView& cv, dvec<std::uint32_t>& count,
                              std::size_t old_slots) {
        for (;;) {
            thrust::for_each(exec(), count_from(0), count_from(n_),
                             CountPairs{p, cv, bonded_pairs(), build_box(), skin_, raw(count)});
            pairs_.offsets.resize(n_ + 1);
            thrust::exclusive_scan(exec(), count.begin(), count.end(), pairs_.offsets.begin());
            const std::uint32_t slots = pairs_.offsets.back();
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
    // flag 1 (+ aux 8, + rolling spring 24) = k B, the reactions 48 (+ heat 8) B, the
    // transposed index 4 B. The peak is the larger of
    //   carrying the springs: H + 32 S (partners, the old slot of each new one, new springs),
    //   the finished lists:   H - (8 + k) O + (k + 4 + reactions + 12) S (the transposed sort's
    //                         buffers, if the pool cannot reuse the old sort's),
    // the latter with the wall list's build, taken as 120 B per wall slot now (48 B a particle
    // at the first build, which has no wall list yet); then a margin of 1/16 and 16 KiB for the
    // small arrays (cell starts, wall entries). Carrying the aux values and rolling springs after
    // the springs (each old array freed as its new one is made) stays below the larger of the
    // two. An upper bound: Backends.DeviceMemoryLimit* check it against the meter.
    std::size_t pair_build_peak(std::uint32_t slots, std::size_t old_slots) const {
        const std::size_t s = slots, o = old_slots, w = wall_list_.key.size();
        const std::size_t k = 29 + (laws_.aux ? 8 : 0) + (laws_.rolling ? 24 : 0);
        const std::size_t react = 48 + (laws_.temperatures ? 8 : 0);
        const std::size_t carrying = held() + 32 * s;
        const std::size_t walls = builds_ == 0 ? 48 * std::size_t{n_} : 120 * w;
        const std::size_t finished = held() + (k + 16 + react) * s + walls - std::min(held(), (8 + k) * o);
        const std::size_t peak = std::max(carrying, finished);
        return peak + peak / 16 + 16384;
    }
    bool reorders_now() const { return builds_ % kReorderEvery == 0; }
    std::size_t held() const { return memory_meter().current - memory_base_; }

    void rebuild_wall_list(const nsearch::LevelGrids& grid, real max_cr) {
        const auto nt = static_cast<std::uint32_t>(walls_.triangle_count());
        const TriangleView tv{raw(wall_geometry_.vertices), raw(wall_geometry_.triangles), raw(wall_geometry_.normals),
                              raw(wall_geometry_.plane_offsets)};
        const real reach = max_cr + skin_;
        dvec<std::uint32_t> tcount(nt + 1, 0), toffsets(nt + 1);
        const BuildBox box = build_box();
        thrust::for_each(exec(), count_from(0), count_from(nt),
                         CountTriangleCells{tv, grid, reach, skin_, box, raw(tcount)});
        thrust::exclusive_scan(exec(), tcount.begin(), tcount.end(), toffsets.begin());
        dvec<std::uint64_t> entry(toffsets.back());
        thrust::for_each(exec(), count_from(0), count_from(nt),
                         FillTriangleCells{tv, grid, reach, skin_, box, raw(toffsets), raw(entry)});
        thrust::sort(exec(), entry.begin(), entry.end());  // by cell, then triangle
        const std::uint32_t cells = grid.cell_count();
        dvec<std::uint32_t> cell_start(cells + 1);
        thrust::lower_bound(exec(), entry.begin(), entry.end(),
                            thrust::make_transform_iterator(count_from(0), RowStartKey{}),
                            thrust::make_transform_iterator(count_from(cells + 1), RowStartKey{}), cell_start.begin());
        const ParticleView p = view();
        dvec<std::uint32_t> count(n_ + 1, 0);
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         CountWallSlots{p, tv, grid, raw(cell_start), raw(entry), skin_, box, raw(count)});
        wall_list_.offsets.resize(n_ + 1);
        thrust::exclusive_scan(exec(), count.begin(), count.end(), wall_list_.offsets.begin());
        const std::uint32_t slots = wall_list_.offsets.back();
        wall_list_.triangle.resize(slots);
        dvec<std::uint64_t> key(slots);
        thrust::for_each(exec(), count_from(0), count_from(n_),
                         FillWallSlots{p, tv, grid, raw(cell_start), raw(entry), skin_, box, raw(wall_list_.offsets),
                                       raw(wall_list_.triangle), raw(key)});
        carry(exec(), sort_keys(exec(), wall_list_.key), key, wall_list_.history);
        wall_list_.key.swap(key);
        wall_list_.react_f.resize(slots);
        wall_list_.react_t.resize(slots);
    }

    mutable TemporaryPool pool_;  // first member: the last to go
    std::size_t memory_base_ = 0;
    std::size_t limit_ = 0;  // bytes this engine may hold (SimulatorOptions::device_memory_limit); 0 = none
    SharedScene scene_owner_;
    const Scene& scene_;  // *scene_owner_
    Inflows inflows_;     // of scene_
    int threads_;
    LawTables laws_;
    WallSet walls_;
    nsearch::SkinTuner tuner_;
    std::uint32_t n_ = 0, nm_ = 0;
    DeviceParticles particles_;
    dvec<std::uint32_t> pp_count_;  // per particle: the pair pass's contacts and deep-overlap flag
    dvec<real> own_q_;              // per particle: heat from its own slots (thermal runs only)
    dvec<StepInfo> info_;
    dvec<PairLaw::Params> pp_params_;
    dvec<WallLaw::Params> pw_params_;
    DevicePairList pairs_;
    DeviceWallList wall_list_;
    DeviceWallGeometry wall_geometry_;
    std::vector<Vec3> uploaded_wall_velocity_;  // the velocities, then angular velocities, last uploaded
    static bool same_vec3(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }
    DeviceBonds bonds_;
    std::size_t bond_count_ = 0;
    dvec<models::SolidBondLaw::Params> bond_params_;
    dvec<ThermalLaw> thermal_laws_;  // LawTables::thermal: runs that follow thermal laws only
    const ThermalLaw* thermal_law() const { return laws_.thermal.empty() ? nullptr : raw(thermal_laws_); }

    real min_cr_ = 1, max_cr_ = 0, skin_ = 0, max_disp2_ = 0;
    // Periodic faces (Scene::domain): the box now (sim/box_motion.hpp).
    bool periodic_ = scene_.domain.any_periodic();
    PeriodicBox box_;
    double time_ = 0, time_at_build_ = 0;
    std::uint64_t step_ = 0, builds_ = 0;
    bool force_rebuild_ = true;
    bool lists_for_first_step_ = false;     // count_initial_contacts built the lists the next step uses
    bool resumed_ = false;                  // restore() done, no step since
    std::vector<WallState> resumed_walls_;  // the walls of the frame restored from
    bool hertz_mindlin_pairs_ = false, hertz_mindlin_walls_ = false;
    StepStats stats_;
    bool own_launch_ = true;      // KIESEL_CUDA_LAUNCH: the step kernels launched by for_each_particle's own kernel
    PhaseTimes<kPhases> phases_;  // SimulatorOptions::profile
};

}  // namespace

std::unique_ptr<Engine> make_engine(SharedScene scene, const SimulatorOptions& options, int threads) {
    return std::make_unique<DeviceEngine>(std::move(scene), options, threads);
}

}  // namespace kiesel::sim::KIESEL_DEVICE_NS
