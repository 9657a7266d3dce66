#include "kiesel/sim/simulator.hpp"

#include <stdexcept>

#include "kiesel/sim/engine.hpp"

namespace kiesel::sim {

struct Simulator::Impl {
    std::unique_ptr<Engine> engine;
    double dt;
};

const char* backend_name(Backend b) {
    switch (b) {
        case Backend::Cpu: return "cpu";
        case Backend::DeviceHost: return "device-host";
        case Backend::Cuda: return "cuda";
    }
    return "?";
}

Backend parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::Cpu;
    if (name == "device-host") return Backend::DeviceHost;
    if (name == "cuda" || name == "gpu") return Backend::Cuda;
    throw std::invalid_argument("unknown device '" + name + "' (valid: cpu, gpu, device-host)");
}

Simulator::Simulator(const Scene& scene, SimulatorOptions options) : impl_(std::make_unique<Impl>()) {
    switch (options.backend) {
        case Backend::Cpu: impl_->engine = make_cpu_engine(scene, options); break;
        case Backend::DeviceHost: impl_->engine = make_device_host_engine(scene, options); break;
        case Backend::Cuda: impl_->engine = make_cuda_engine(scene, options); break;
    }
    impl_->dt = scene.time_step;
}
Simulator::~Simulator() = default;

void Simulator::step() { impl_->engine->step(); }

void Simulator::advance_to(double t) {
    while (impl_->engine->current_time() < t - 0.5 * impl_->dt) impl_->engine->step();
}

double Simulator::time() const { return impl_->engine->current_time(); }
std::uint64_t Simulator::step_count() const { return impl_->engine->steps(); }
double Simulator::time_step() const { return impl_->dt; }
StepStats Simulator::stats() const { return impl_->engine->current_stats(); }
int Simulator::threads() const { return impl_->engine->thread_count(); }
Frame Simulator::frame() const { return impl_->engine->snapshot(); }

}  // namespace kiesel::sim
