// The device engine compiled for the host with Thrust's OpenMP backend
// ("device on host"): CI runs the GPU engine's code through this target.
#include <omp.h>

#define KIESEL_DEVICE_NS device_host
#include "kiesel/sim/device/device_engine.inl"

namespace kiesel::sim {

std::size_t device_host::free_device_bytes() { return 0; }

std::unique_ptr<Engine> make_device_host_engine(SharedScene scene, const SimulatorOptions& options) {
    const int threads = effective_threads(scene->particles.size(), options.threads);
    return device_host::make_engine(std::move(scene), options, threads);
}

}  // namespace kiesel::sim
