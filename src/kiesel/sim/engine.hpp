#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kiesel/sim/contact_samples.hpp"
#include "kiesel/sim/simulator.hpp"

namespace kiesel::sim {

// One way of advancing a scene: the CPU (OpenMP) engine, or the device
// engine built on Thrust for CUDA or for the host ("device on host").
// Engines share every physics function; they differ in how they loop.
class Engine {
public:
    virtual ~Engine() = default;
    virtual void step() = 0;
    virtual double current_time() const = 0;
    virtual std::uint64_t steps() const = 0;
    virtual Frame snapshot() const = 0;
    virtual StepStats current_stats() const = 0;
    virtual int thread_count() const = 0;
    // Builds the neighbour lists of a state that no step has evaluated (the
    // one the engine was made with) and sets the stats' contact counts from
    // them, with the pair passes' tests (physical overlap > 0, the walls'
    // uniqueness rule), so that frames before the first step report the
    // contacts the run starts from. Changes no particle, wall or contact
    // state; the first step uses these lists instead of building its own.
    virtual void count_initial_contacts() = 0;
    // Replaces the state with a saved one (positions, half-step velocities,
    // spins, orientations, activity, step counter, contact history).
    virtual void restore(const Frame& frame) = 0;
    // Wall seconds spent per phase of the step since the start, when the
    // engine was asked to profile (SimulatorOptions::profile).
    virtual std::vector<std::pair<std::string, double>> phase_seconds() const { return {}; }
    // The contacts that acted in the last step (out.want_pairs, out.want_walls say which kinds),
    // appended to `out` in any order, from the state after the step: for the collision records
    // (sim/collision_tracker.hpp). Computed by both engines with the same functions
    // (contact/collision_kinematics.hpp) from the same bits, so the samples are equal.
    virtual void sample_contacts(ContactSamples& out) const = 0;
    virtual DeviceMemory device_memory() const { return {}; }
};

// Checks a restart frame against the scene; throws InputError naming the problem.
void check_restart_frame(const Scene& scene, const Frame& frame);

// The engines share the scene with whoever made it (the Simulator's copy, or a caller's scene that
// outlives it: sim::SharedScene) instead of holding a copy of their own: at 100k particles the
// scene's particle list alone is 14 MB.
std::unique_ptr<Engine> make_cpu_engine(SharedScene scene, const SimulatorOptions& options);
// Thrust's OpenMP backend: the GPU engine's source, compiled for the host.
std::unique_ptr<Engine> make_device_host_engine(SharedScene scene, const SimulatorOptions& options);
// Thrust's CUDA backend; throws SimulationError when built without CUDA or
// when no GPU is present.
std::unique_ptr<Engine> make_cuda_engine(SharedScene scene, const SimulatorOptions& options);
// device_memory_used_bytes() and cuda_device_available() are public: simulator.hpp.

}  // namespace kiesel::sim
