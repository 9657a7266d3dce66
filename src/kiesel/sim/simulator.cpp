#include "kiesel/sim/simulator.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "kiesel/core/error.hpp"
#include "kiesel/core/malloc_policy.hpp"

#include "kiesel/sim/collision_tracker.hpp"
#include "kiesel/sim/engine.hpp"

namespace kiesel::sim {

struct Simulator::Impl {
    std::unique_ptr<Engine> engine;
    double dt;
    // The initial state's contacts are still to be counted: until the first
    // step or the first look at the state, whichever comes first. Counted on
    // that look, not at construction, so that a run that only steps builds
    // its first lists in its first step as before (and a device memory error
    // of that build comes from step()). Not after a restore: the saved counts hold.
    bool initial_counts_due = false;
    // Scenes with `collisions` only: the step samples the contacts for it (no cost otherwise).
    std::optional<CollisionTracker> collisions;
    ContactSamples samples;

    void count_initial_contacts_if_due() {
        if (!initial_counts_due) return;
        initial_counts_due = false;
        engine->count_initial_contacts();
    }
};

const char* backend_name(Backend b) {
    switch (b) {
        case Backend::Cpu:
            return "cpu";
        case Backend::DeviceHost:
            return "device-host";
        case Backend::Cuda:
            return "cuda";
    }
    return "?";
}

Backend parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::Cpu;
    if (name == "device-host") return Backend::DeviceHost;
    if (name == "cuda" || name == "gpu") return Backend::Cuda;
    throw std::invalid_argument("unknown device '" + name + "' (valid: cpu, gpu, device-host)");
}

Simulator::Simulator(const Scene& scene, SimulatorOptions options)
    : Simulator(std::make_shared<const Scene>(scene), options) {}

Simulator::Simulator(SharedScene shared, SimulatorOptions options) : impl_(std::make_unique<Impl>()) {
    set_malloc_policy();  // before the engine allocates its state
    const Scene& scene = *shared;
    switch (options.backend) {
        case Backend::Cpu:
            impl_->engine = make_cpu_engine(shared, options);
            break;
        case Backend::DeviceHost:
            impl_->engine = make_device_host_engine(shared, options);
            break;
        case Backend::Cuda:
            impl_->engine = make_cuda_engine(shared, options);
            break;
    }
    impl_->dt = scene.time_step;
    impl_->initial_counts_due = true;
    if (scene.collisions.any()) {
        impl_->collisions.emplace(scene.collisions, scene.time_step);
        impl_->samples.want_pairs = scene.collisions.pairs;
        impl_->samples.want_walls = scene.collisions.walls;
    }
}

Simulator::Simulator(const Scene& scene, SimulatorOptions options, const Frame& restart)
    : Simulator(std::make_shared<const Scene>(scene), options, restart) {}

Simulator::Simulator(SharedScene shared, SimulatorOptions options, const Frame& restart) : Simulator(shared, options) {
    check_restart_frame(*shared, restart);
    impl_->engine->restore(restart);
    impl_->initial_counts_due = false;
    if (impl_->collisions) impl_->collisions->restore(restart.history.open_collisions);
}

void check_restart_frame(const Scene& scene, const Frame& f) {
    const std::size_t n = scene.particles.size();
    auto fail = [&](const std::string& why) { throw InputError(scene.source_file, 0, "", "cannot resume: " + why); };
    if (f.position.size() != n || f.velocity.size() != n || f.angular_velocity.size() != n ||
        f.orientation.size() != n || f.active.size() != n)
        fail("the saved frame has " + std::to_string(f.position.size()) + " particles, the scene " + std::to_string(n));
    if (!f.history.valid) fail("the saved frame at t = " + std::to_string(f.time) + " s holds no contact history");
    if (f.history.pair_ids.size() != 2 * f.history.pair_count() ||
        f.history.wall_ids.size() != 2 * f.history.wall_count())
        fail("the contact history is inconsistent");
    if ((!f.history.pair_aux.empty() && f.history.pair_aux.size() != f.history.pair_count()) ||
        (!f.history.wall_aux.empty() && f.history.wall_aux.size() != f.history.wall_count()))
        fail("the contact history's model states do not match its contacts");
    if ((!f.history.pair_rolling.empty() && f.history.pair_rolling.size() != f.history.pair_count()) ||
        (!f.history.wall_rolling.empty() && f.history.wall_rolling.size() != f.history.wall_count()))
        fail("the contact history's rolling springs do not match its contacts");
    if (!f.temperature.empty() && f.temperature.size() != n)
        fail("the saved frame has " + std::to_string(f.temperature.size()) + " temperatures for " + std::to_string(n) +
             " particles");
    // A periodic run continues the unwrapped displacements (or the resumed ones would restart at 0).
    if (scene.domain.any_periodic() && f.displacement.size() != n)
        fail("the scene has periodic faces, but the saved frame holds " + std::to_string(f.displacement.size()) +
             " unwrapped displacements for " + std::to_string(n) + " particles");
    // Every bond's state, or the bonds would restart unloaded (and broken ones whole).
    if (f.bond_state.size() != scene.bonds.size())
        fail("the saved frame holds the state of " + std::to_string(f.bond_state.size()) +
             " solid bonds, the scene has " + std::to_string(scene.bonds.size()));
    if ((!f.bond_force.empty() && f.bond_force.size() != scene.bonds.size()) ||
        (!f.bond_strain.empty() && f.bond_strain.size() != scene.bonds.size()))
        fail("the saved frame's bond forces or strains do not match its bonds");
    // The walls' state: a force-driven wall continues from its saved pose, velocities and interval.
    if (f.walls.size() != scene.walls.size())
        fail("the saved frame holds the state of " + std::to_string(f.walls.size()) + " walls, the scene has " +
             std::to_string(scene.walls.size()));
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
        const WallMotion& m = scene.walls[w].motion;
        const std::uint32_t k = f.walls[w].motion_interval;
        if (m.kind == WallMotion::Kind::ForceIntervals && k != kNoMotionInterval && k >= m.force_intervals.size())
            fail("wall " + std::to_string(w) + "'s saved motion interval " + std::to_string(k) +
                 " does not exist in its program of " + std::to_string(m.force_intervals.size()) + " intervals");
    }
    std::size_t triangles = 0;
    for (const WallSpec& w : scene.walls) triangles += w.mesh.triangles.size();
    for (std::size_t k = 0; k < f.history.pair_count(); ++k)
        if (f.history.pair_ids[2 * k] >= n || f.history.pair_ids[2 * k + 1] >= n ||
            f.history.pair_ids[2 * k] >= f.history.pair_ids[2 * k + 1])
            fail("a pair contact names particles that do not exist");
    for (std::size_t k = 0; k < f.history.wall_count(); ++k)
        if (f.history.wall_ids[2 * k] >= n || f.history.wall_ids[2 * k + 1] >= triangles)
            fail("a wall contact names a particle or triangle that does not exist");
    const double steps = f.time / scene.time_step;
    if (std::abs(steps - static_cast<double>(f.step)) > 1e-6 * std::max(1.0, steps))
        fail("the frame's step and time do not match the scene's time step");
}

Simulator::~Simulator() = default;

void Simulator::step() {
    impl_->initial_counts_due = false;  // the step's own pass counts them
    impl_->engine->step();
    if (impl_->collisions) {
        impl_->samples.clear();
        impl_->engine->sample_contacts(impl_->samples);
        impl_->collisions->record_step(impl_->engine->steps(), impl_->samples);
    }
}

void Simulator::advance_to(double t) {
    while (impl_->engine->current_time() < t - 0.5 * impl_->dt) step();
}

double Simulator::time() const { return impl_->engine->current_time(); }
std::uint64_t Simulator::step_count() const { return impl_->engine->steps(); }
double Simulator::time_step() const { return impl_->dt; }
StepStats Simulator::stats() const {
    impl_->count_initial_contacts_if_due();
    return impl_->engine->current_stats();
}
int Simulator::threads() const { return impl_->engine->thread_count(); }
Frame Simulator::frame() const {
    impl_->count_initial_contacts_if_due();
    Frame f = impl_->engine->snapshot();
    if (impl_->collisions) f.history.open_collisions = impl_->collisions->open();
    return f;
}
Frame Simulator::take_frame() {
    Frame f = frame();
    if (impl_->collisions) f.collisions = impl_->collisions->take_records();
    return f;
}
std::vector<std::pair<std::string, double>> Simulator::phase_seconds() const { return impl_->engine->phase_seconds(); }
DeviceMemory Simulator::device_memory() const { return impl_->engine->device_memory(); }

}  // namespace kiesel::sim
