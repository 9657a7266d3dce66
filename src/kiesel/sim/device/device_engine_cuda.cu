// The device engine compiled by nvcc for CUDA.
#include <cuda_runtime.h>

#define KIESEL_DEVICE_NS device_cuda
#include "kiesel/sim/device/device_engine.inl"

namespace kiesel::sim {

std::size_t device_cuda::free_device_bytes() {
    std::size_t free = 0, total = 0;
    return cudaMemGetInfo(&free, &total) == cudaSuccess ? free : 0;
}

bool cuda_device_available() {
    int count = 0;
    return cudaGetDeviceCount(&count) == cudaSuccess && count > 0;
}

std::size_t device_memory_used_bytes() {
    std::size_t free = 0, total = 0;
    if (cudaMemGetInfo(&free, &total) != cudaSuccess) return 0;
    return total - free;
}

void device_synchronize() { cudaDeviceSynchronize(); }

std::unique_ptr<Engine> make_cuda_engine(SharedScene scene, const SimulatorOptions& options) {
    if (!cuda_device_available())
        throw SimulationError("no CUDA device is available (cudaGetDeviceCount found none); run with --device cpu");
    return device_cuda::make_engine(std::move(scene), options, 1);
}

}  // namespace kiesel::sim
