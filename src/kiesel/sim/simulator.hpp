#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::sim {

// Where a scene runs. DeviceHost is the GPU engine's very source compiled
// for the host (Thrust's OpenMP backend): what CI tests without a GPU.
enum class Backend { Cpu, DeviceHost, Cuda };
const char* backend_name(Backend backend);
Backend parse_backend(const std::string& name);  // cpu | gpu (= cuda) | device-host

// A scene the simulator reads for as long as it lives, shared rather than copied. A caller that
// keeps its scene alive longer than the simulator (the run library) passes a non-owning one:
// SharedScene(SharedScene{}, &scene).
using SharedScene = std::shared_ptr<const Scene>;

struct SimulatorOptions {
    int threads = 0;  // OpenMP threads; 0 = OpenMP's default
    Backend backend = Backend::Cpu;
    bool profile = false;  // time the phases of the step (the device engine synchronises after each)
    // Bytes of device memory the device engine may hold (its arrays and temporaries). The skin
    // is lowered when a larger one's lists would need more; results do not depend on it.
    // 0 = automatic: on CUDA, 90 % of the memory free when the engine starts; on the host, none.
    std::size_t device_memory_limit = 0;
};

// Counters describing the current state, for progress display and logs.
struct StepStats {
    std::uint64_t contacts_pp = 0;  // particle-particle contacts (overlapping pairs)
    std::uint64_t contacts_pw = 0;  // particle-wall contacts
    std::uint64_t active_particles = 0;
    std::uint64_t lost_particles = 0;  // deactivated on leaving the domain
    std::uint64_t verlet_rebuilds = 0;
    std::uint64_t memory_reorders = 0;  // CPU engine: re-sorts of its memory order (docs/models.md)
    std::uint64_t broken_bonds = 0;     // solid bonds broken so far (of the scene's bonds)
    // CPU engine: particles the last step integrated inside its fused sweep (CpuEngine::fused_step),
    // 0 where the step took two passes.
    std::uint64_t swept_particles = 0;
    double skin = 0;             // m, current Verlet skin
    double skin_memory_cap = 0;  // m, largest skin the device memory limit allows; 0 = never capped
};

// Device memory the device engine holds: its arrays and Thrust's temporary
// buffers, counted by the engine (the same count on CUDA and on the host).
// Zero for the CPU engine.
struct DeviceMemory {
    std::size_t current_bytes = 0;
    std::size_t peak_bytes = 0;  // since the engine was made
};

// Threads the simulator really uses for `particles` when `requested` are
// asked for (0 = OpenMP's default): at most one per 512 particles, since
// fork/join costs more than it saves below that, and at most 64. Results
// never depend on it.
int effective_threads(std::size_t particles, int requested);

// Bytes of GPU memory in use on the current device (0 without CUDA), and whether a CUDA device can
// run the device engine: for benchmarks and tests that decide before making a Simulator.
std::size_t device_memory_used_bytes();
bool cuda_device_available();

// Soft-sphere DEM simulator: a scene advanced by one of the engines (CPU
// OpenMP, or the device engine on CUDA or on the host). Owns the state as
// structure of arrays; the scene is copied at construction, or shared (SharedScene).
class Simulator {
public:
    explicit Simulator(const Scene& scene, SimulatorOptions options = {});
    explicit Simulator(SharedScene scene, SimulatorOptions options = {});
    // Continues a run from a saved frame that carries its contact history:
    // the continuation is bitwise identical to the run that was not stopped.
    Simulator(const Scene& scene, SimulatorOptions options, const Frame& restart);
    Simulator(SharedScene scene, SimulatorOptions options, const Frame& restart);
    ~Simulator();
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    void step();                   // one time step
    void advance_to(double time);  // steps while time() < time - dt/2
    double time() const;           // s
    std::uint64_t step_count() const;
    double time_step() const;  // s
    // State now; velocities are the half-step ones, v(time - dt/2). Before the
    // first step, frame() and stats() count the initial state's contacts (on
    // the first call; the first step then uses the lists built for it). In scenes with
    // `collisions`, its history holds the open contacts' accumulators (what a resume needs).
    Frame frame() const;
    // The frame to save: frame() with the collision records completed since the previous
    // take_frame() (Frame::collisions), each record handed out once. The run library saves these;
    // frame() may be called in between (for a view) without losing records.
    Frame take_frame();
    StepStats stats() const;
    int threads() const;  // OpenMP threads in use (see effective_threads)
    // Seconds per phase of the step with SimulatorOptions::profile.
    std::vector<std::pair<std::string, double>> phase_seconds() const;
    DeviceMemory device_memory() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace kiesel::sim
