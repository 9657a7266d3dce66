#pragma once
// Is there memory for a run? Checked before the engine is built (run_setup.hpp), like the disk
// space: a scene too large for the machine is refused with both numbers instead of ending in
// std::bad_alloc or the kernel's OOM killer.
#include <cstdint>
#include <optional>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::run {

// Estimated peak memory of a run of `scene` on `device` ("cpu", "device-host", "gpu"), in bytes,
// the scene itself included: a fixed part, the scene text and wall meshes, and per particle the
// bytes measured with /usr/bin/time -v (peak RSS) on touching lattices of 1e3 to 1e6 particles
// in a box, saving frames: the scene and its engine copy, the engine's state and neighbour
// lists, the contact histories, the frames the run keeps and the writer's buffers. Measured
// slopes: 1440 B per particle (CPU engine, 1e5 -> 1e6 particles), 2040 B (device-host engine,
// 1e4 -> 1e5); the estimate rounds them up (docs/scene.md, "Memory").
std::uint64_t estimate_run_memory_bytes(const Scene& scene, const std::string& device);

// Memory this process may still take, plus what it holds now (its resident set, which counts
// towards the run's peak): the smallest of MemAvailable (/proc/meminfo), the address-space limit
// (RLIMIT_AS, `ulimit -v`) less the address space already mapped, and the cgroup's memory.max
// less memory.current. nullopt when none can be read. Testing hook: the environment variable
// KIESEL_FAKE_AVAILABLE_MEMORY=N makes it N bytes.
std::optional<std::uint64_t> available_memory_bytes();

// "" when the estimate fits in `available` (or it is unknown); otherwise the message, naming both
// numbers: "not enough memory: a run of 100000000 particles on the cpu engine needs about
// 140 GiB (...), but 21 GiB (...) are available; ...".
std::string memory_shortage(const Scene& scene, const std::string& device, std::optional<std::uint64_t> available);

// The same with available_memory_bytes().
std::string memory_shortage(const Scene& scene, const std::string& device);

}  // namespace kiesel::run
