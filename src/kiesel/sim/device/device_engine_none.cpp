// Stand-ins when this build has no CUDA compiler or no Thrust headers.
#include "kiesel/core/error.hpp"
#include "kiesel/sim/engine.hpp"

namespace kiesel::sim {

#ifndef KIESEL_HAVE_CUDA
bool cuda_device_available() { return false; }
std::size_t device_memory_used_bytes() { return 0; }
void device_synchronize() {}

std::unique_ptr<Engine> make_cuda_engine(SharedScene, const SimulatorOptions&) {
    throw SimulationError(
        "this Kiesel was built without CUDA (no nvcc found at configure time); run with --device cpu");
}
#endif

#ifndef KIESEL_HAVE_THRUST
std::unique_ptr<Engine> make_device_host_engine(SharedScene, const SimulatorOptions&) {
    throw SimulationError("this Kiesel was built without Thrust headers: the device-host engine is not available");
}
#endif

}  // namespace kiesel::sim
