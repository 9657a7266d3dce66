#include "kiesel/sim/simulator.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "kiesel/backend/cpu/pair_contact.hpp"
#include "kiesel/backend/cpu/wall_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/pw/hertz_mindlin.hpp"
#include "kiesel/nsearch/pair_list.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/nsearch/wall_list.hpp"
#include "kiesel/sim/particle_state.hpp"
#include "kiesel/sim/wall_set.hpp"

namespace kiesel::sim {
namespace {

using PPModel = models::HertzMindlin;
using PWModel = models::WallHertzMindlin;

// Reaction of a contact on the partner particle, kept until the partner
// gathers it (a fixed-order reduction instead of atomics or races).
struct PairReaction {
    Vec3 force;
    Vec3 torque;
};

constexpr std::uint32_t kNoResult = 0xFFFFFFFFu;
constexpr int kThreadBits = 6;                        // up to 64 threads
constexpr std::uint32_t kIndexMask = (1u << (32 - kThreadBits)) - 1;
constexpr std::size_t kBlock = 4096;                  // particles per reduction block (thread-count independent)

struct WallHistory {
    PWModel::History model;
    std::uint8_t active = 0;  // kept as a contact in the last step
};

}  // namespace

struct Simulator::Impl {
    Scene scene;
    int threads;
    ParticleState p;
    WallSet walls;
    std::size_t nm;  // materials
    std::vector<PPModel::Params> pp_params;
    std::vector<PWModel::Params> pw_params;
    std::vector<Vec3> face_normals;

    nsearch::CellList cells;
    nsearch::PairList pairs;
    std::vector<PPModel::History> pair_history;
    std::vector<std::uint32_t> pair_result;  // per slot: (thread, index) into reactions, or kNoResult
    std::vector<std::vector<PairReaction>> reactions;  // per thread
    std::vector<Vec3> own_force, own_torque;
    nsearch::WallList wall_list;
    std::vector<WallHistory> wall_history;

    nsearch::SkinTuner tuner;
    real min_contact_radius = 0;
    real skin = 0;           // skin of the current lists
    std::vector<Vec3> position_at_build;
    double time_at_build = 0;
    real max_disp2 = 0;      // largest squared particle displacement since the build
    bool force_rebuild = true;

    double time = 0;
    std::uint64_t step = 0;
    StepStats stats;
    std::size_t blocks = 0;
    std::vector<Vec3> block_wall_force, block_wall_torque;  // blocks x walls

    Impl(const Scene& s, SimulatorOptions o)
        : scene(s),
          threads(o.threads > 0 ? o.threads : omp_get_max_threads()),
          p(make_particle_state(s)),
          walls(s.walls),
          nm(s.materials.size()),
          tuner(s.detection.skin_factor, s.detection.auto_skin) {
        if (threads > (1 << kThreadBits)) threads = 1 << kThreadBits;
        if (scene.particle_particle.name != PPModel::kName || scene.particle_wall.name != PWModel::kName)
            throw InputError(scene.source_file, 0, "models", "unknown contact model");
        pp_params.resize(nm * nm);
        pw_params.resize(nm * nm);
        for (std::size_t a = 0; a < nm; ++a)
            for (std::size_t b = 0; b < nm; ++b) {
                const Material &ma = scene.materials[a], &mb = scene.materials[b];
                const Interaction& in = scene.interactions.get(static_cast<int>(a), static_cast<int>(b));
                pp_params[a * nm + b] =
                    models::make_hertz_mindlin_params(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus,
                                                      mb.poisson_ratio, in.restitution, in.sliding_friction,
                                                      in.rolling_friction);
                pw_params[a * nm + b] = pp_params[a * nm + b];
            }
        for (const auto& t : walls.triangles()) {
            const auto& v = walls.vertices();
            const Vec3 nrm = cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
            const real len = norm(nrm);
            face_normals.push_back(len > 0 ? nrm / len : Vec3{0, 0, 1});
        }
        min_contact_radius = std::numeric_limits<real>::max();
        for (const real r : p.contact_radius) min_contact_radius = std::min(min_contact_radius, r);
        if (p.size() == 0) min_contact_radius = 1;
        reactions.resize(static_cast<std::size_t>(threads));
        own_force.assign(p.size(), Vec3{});
        own_torque.assign(p.size(), Vec3{});
        blocks = (p.size() + kBlock - 1) / kBlock;
        block_wall_force.assign(blocks * walls.wall_count(), Vec3{});
        block_wall_torque.assign(blocks * walls.wall_count(), Vec3{});
        stats.active_particles = p.size();
    }

    void rebuild() {
        skin = tuner.factor() * min_contact_radius;
        nsearch::PairList new_pairs;
        nsearch::build_pair_list(new_pairs, cells,
                                 {p.position.data(), p.contact_radius.data(), p.active.data(), p.size(), skin});
        std::vector<PPModel::History> new_history;
        nsearch::carry_over(pairs, pair_history, new_pairs, new_history, PPModel::History{});
        pairs = std::move(new_pairs);
        pair_history = std::move(new_history);
        pair_result.assign(pairs.slots(), kNoResult);

        nsearch::WallList new_walls;
        nsearch::build_wall_list(new_walls, cells,
                                 {p.position.data(), p.contact_radius.data(), p.active.data(), p.size(), skin,
                                  walls.vertices().data(), walls.triangles().data(), walls.triangle_count()});
        std::vector<WallHistory> new_wall_history(new_walls.slots());
        if (wall_list.offsets.size() == new_walls.offsets.size()) {
#pragma omp parallel for schedule(static) num_threads(threads)
            for (std::size_t i = 0; i < p.size(); ++i) {
                std::uint32_t a = wall_list.offsets[i];
                for (std::uint32_t b = new_walls.offsets[i]; b < new_walls.offsets[i + 1]; ++b) {
                    while (a < wall_list.offsets[i + 1] && wall_list.triangle[a] < new_walls.triangle[b]) ++a;
                    if (a < wall_list.offsets[i + 1] && wall_list.triangle[a] == new_walls.triangle[b])
                        new_wall_history[b] = wall_history[a];
                }
            }
        }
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
        std::uint64_t contacts = 0;
        const std::size_t n = p.size();
#pragma omp parallel num_threads(threads) reduction(+ : contacts)
        {
            const int tid = omp_get_thread_num();
            std::vector<PairReaction>& out = reactions[static_cast<std::size_t>(tid)];
            out.clear();
#pragma omp for schedule(dynamic, 512)
            for (std::size_t i = 0; i < n; ++i) {
                Vec3 f{}, t{};
                if (p.active[i]) {
                    const Vec3 xi = p.position[i], vi = p.velocity[i], wi = p.angular_velocity[i];
                    const real ri = p.radius[i], mi = p.mass[i];
                    const std::size_t mat_row = static_cast<std::size_t>(p.material[i]) * nm;
                    for (std::uint32_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
                        const std::uint32_t j = pairs.partner[k];
                        backend::PairContactResult r;
                        if (!p.active[j] ||
                            !backend::evaluate_pair<PPModel>(
                                pp_params[mat_row + static_cast<std::size_t>(p.material[j])], pair_history[k], xi,
                                p.position[j], vi, p.velocity[j], wi, p.angular_velocity[j], ri, p.radius[j], mi,
                                p.mass[j], dt, r)) {
                            pair_result[k] = kNoResult;
                            continue;
                        }
                        f += r.force_i;
                        t += r.torque_i;
                        pair_result[k] = (static_cast<std::uint32_t>(tid) << (32 - kThreadBits)) |
                                         static_cast<std::uint32_t>(out.size());
                        out.push_back({-r.force_i, r.torque_j});
                        ++contacts;
                    }
                }
                own_force[i] = f;
                own_torque[i] = t;
            }
            if (out.size() > kIndexMask)
#pragma omp critical
                contacts = std::numeric_limits<std::uint64_t>::max();
        }
        if (contacts == std::numeric_limits<std::uint64_t>::max())
            throw SimulationError("too many contacts for one thread's reaction buffer");
        stats.contacts_pp = contacts;
    }

    // Wall contacts of particle i; adds to f and t and to the block's wall
    // reactions. Returns the number of contacts.
    std::uint32_t wall_contacts(std::size_t i, Vec3& f, Vec3& t, real dt, std::vector<backend::WallTouch>& touches,
                                Vec3* wall_force, Vec3* wall_torque) {
        const std::uint32_t begin = wall_list.offsets[i], end = wall_list.offsets[i + 1];
        if (begin == end) return 0;
        const Vec3 x = p.position[i];
        const real r = p.radius[i];
        touches.clear();
        for (std::uint32_t s = begin; s < end; ++s) {
            backend::WallTouch wt;
            wt.slot = s;
            wt.triangle = wall_list.triangle[s];
            if (backend::touch_triangle(x, r, walls.vertices().data(), walls.triangles()[wt.triangle], wt))
                touches.push_back(wt);
        }
        backend::apply_uniqueness_rule(touches.data(), static_cast<int>(touches.size()), walls.triangles().data(),
                                       1e-9 * r);
        std::uint32_t contacts = 0;
        for (backend::WallTouch& wt : touches) {
            if (!wt.kept) continue;
            WallHistory& h = wall_history[wt.slot];
            const std::uint32_t wall = walls.wall_of(wt.triangle);
            if (!h.active) {
                // A contact sliding onto a neighbouring triangle of the same
                // wall keeps its tangential spring: take it from a contact of
                // that wall which ended in this step.
                for (std::uint32_t s = begin; s < end; ++s) {
                    WallHistory& old = wall_history[s];
                    if (!old.active || walls.wall_of(wall_list.triangle[s]) != wall) continue;
                    const bool still = std::any_of(touches.begin(), touches.end(), [&](const backend::WallTouch& o) {
                        return o.kept && o.slot == s;
                    });
                    if (still) continue;
                    h.model = old.model;
                    old = WallHistory{};
                    break;
                }
            }
            h.active = 2;  // touched in this step (set to 1 below)
            const Vec3 wall_v = walls.velocity_at(wall, wt.point);
            const models::ContactState c = backend::wall_contact_state(
                wt, x, p.velocity[i], p.angular_velocity[i], r, p.mass[i], wall_v, walls.angular_velocity(wall),
                face_normals[wt.triangle]);
            const std::size_t mat = static_cast<std::size_t>(p.material[i]) * nm +
                                    static_cast<std::size_t>(walls.material(wall));
            const models::ContactForce cf = PWModel::evaluate(pw_params[mat], c, h.model, dt);
            f += cf.force;
            t += cf.rolling_torque - wt.distance * cross(c.normal, cf.force);
            wall_force[wall] -= cf.force;
            wall_torque[wall] += cross(wt.point - walls.rotation_centre(wall), -cf.force) - cf.rolling_torque;
            ++contacts;
        }
        for (std::uint32_t s = begin; s < end; ++s) {
            WallHistory& h = wall_history[s];
            if (h.active == 2) {
                h.active = 1;
            } else {
                h = WallHistory{};
            }
        }
        return contacts;
    }

    // Pass 2: gather reactions in partner order, add wall contacts, integrate.
    void gather_and_integrate(real dt, real kick_dt) {
        const std::size_t n = p.size();
        const std::size_t nw = walls.wall_count();
        const Vec3 g = scene.gravity;
        const Domain dom = scene.domain;
        std::uint64_t wall_contacts_total = 0, lost = 0;
        real disp2 = 0;
        std::size_t first_bad = std::numeric_limits<std::size_t>::max();
        std::fill(block_wall_force.begin(), block_wall_force.end(), Vec3{});
        std::fill(block_wall_torque.begin(), block_wall_torque.end(), Vec3{});
#pragma omp parallel num_threads(threads) reduction(+ : wall_contacts_total, lost) reduction(max : disp2) \
    reduction(min : first_bad)
        {
            std::vector<backend::WallTouch> touches;
#pragma omp for schedule(dynamic, 1)
            for (std::size_t b = 0; b < blocks; ++b) {
                Vec3* wf = block_wall_force.data() + b * nw;
                Vec3* wt = block_wall_torque.data() + b * nw;
                const std::size_t end = std::min(n, (b + 1) * kBlock);
                for (std::size_t i = b * kBlock; i < end; ++i) {
                    if (!p.active[i]) continue;
                    Vec3 f = own_force[i], t = own_torque[i];
                    for (std::uint32_t s = pairs.in_offsets[i]; s < pairs.in_offsets[i + 1]; ++s) {
                        const std::uint32_t ref = pair_result[pairs.in_slots[s]];
                        if (ref == kNoResult) continue;
                        const PairReaction& r = reactions[ref >> (32 - kThreadBits)][ref & kIndexMask];
                        f += r.force;
                        t += r.torque;
                    }
                    wall_contacts_total += wall_contacts(i, f, t, dt, touches, wf, wt);
                    p.force[i] = f;
                    p.torque[i] = t;
                    integrate::kick_drift(p.position[i], p.velocity[i], f * p.inv_mass[i] + g, kick_dt, dt);
                    integrate::kick(p.angular_velocity[i], t * p.inv_inertia[i], kick_dt);
                    integrate::rotate_orientation(p.orientation[i], p.angular_velocity[i], dt);
                    const Vec3 x = p.position[i];
                    if (!std::isfinite(x.x + x.y + x.z + p.velocity[i].x + p.velocity[i].y + p.velocity[i].z)) {
                        first_bad = std::min(first_bad, i);
                        continue;
                    }
                    disp2 = std::max(disp2, norm2(x - position_at_build[i]));
                    if (dom.enabled && (x.x < dom.min.x || x.y < dom.min.y || x.z < dom.min.z || x.x > dom.max.x ||
                                        x.y > dom.max.y || x.z > dom.max.z)) {
                        p.active[i] = 0;
                        ++lost;
                    }
                }
            }
        }
        if (first_bad != std::numeric_limits<std::size_t>::max()) {
            std::ostringstream msg;
            msg << "numerical blow-up: particle " << first_bad << " has a non-finite position or velocity at t = "
                << time + dt << " s (step " << step + 1
                << "); the time step is probably too large for the stiffest contact (compare with the Rayleigh "
                   "time) or particles started deeply overlapping";
            throw SimulationError(msg.str());
        }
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
        gather_and_integrate(dt, step == 0 ? 0.5 * dt : dt);
        ++step;
        time = static_cast<double>(step) * dt;
        walls.move_to(time);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (tuner.record_step(seconds, rebuilt)) force_rebuild = true;
    }
};

Simulator::Simulator(const Scene& scene, SimulatorOptions options) : impl_(std::make_unique<Impl>(scene, options)) {}
Simulator::~Simulator() = default;

void Simulator::step() { impl_->do_step(); }

void Simulator::advance_to(double t) {
    const double dt = impl_->scene.time_step;
    while (impl_->time < t - 0.5 * dt) impl_->do_step();
}

double Simulator::time() const { return impl_->time; }
std::uint64_t Simulator::step_count() const { return impl_->step; }
double Simulator::time_step() const { return impl_->scene.time_step; }
StepStats Simulator::stats() const { return impl_->stats; }

Frame Simulator::frame() const {
    const ParticleState& p = impl_->p;
    Frame f;
    f.time = impl_->time;
    f.step = impl_->step;
    f.position = p.position;
    f.velocity = p.velocity;
    f.angular_velocity = p.angular_velocity;
    f.orientation = p.orientation;
    f.force = p.force;
    f.torque = p.torque;
    f.active = p.active;
    f.walls = impl_->walls.states();
    f.contacts_pp = impl_->stats.contacts_pp;
    f.contacts_pw = impl_->stats.contacts_pw;
    return f;
}

}  // namespace kiesel::sim
