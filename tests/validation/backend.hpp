#pragma once
// The backend the validation tests run on, chosen by CTest through the
// environment (KIESEL_TEST_BACKEND = cpu | device-host | cuda), so that the
// same test bodies run on every engine. CUDA tests skip without a GPU.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "kiesel/sim/engine.hpp"
#include "kiesel/sim/simulator.hpp"

namespace kiesel::testing {

inline sim::Backend test_backend() {
    const char* env = std::getenv("KIESEL_TEST_BACKEND");
    return env ? sim::parse_backend(env) : sim::Backend::Cpu;
}

inline sim::SimulatorOptions options(int threads) { return {threads, test_backend()}; }

// Skips every test of the executable when the chosen backend cannot run here.
class BackendEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        if (test_backend() == sim::Backend::Cuda && !sim::cuda_device_available())
            GTEST_SKIP() << "no CUDA device: CUDA backend tests skipped";
    }
};

}  // namespace kiesel::testing
