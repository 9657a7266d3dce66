#pragma once
// Is there room on the disk for a run's results file? Checked before the file is made (run_setup.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::run {

// Upper bound of the results file's size for `frames` frames of `scene`, in bytes, from the
// writer's layout (docs/results-format.md) with nothing compressed: per frame 161 B per particle
// (position, velocity, angular velocity, force, torque as 3 doubles, orientation as 4, active as
// 1 byte, a temperature), 152 B per wall, the per-frame scalars and contact-history index, the
// contact history for up to 6 particle-particle and 3 particle-wall contacts per particle (40 B
// each: two ids, a tangential spring and an aux value; 64 B with the rolling spring of runs with
// rolling_model: epsd), and 8 KiB of file-format overhead (chunk index, page rounding); plus the
// static part (scene text, particles, materials, wall meshes) and 128 KiB of fixed structure.
// Compression (shuffle + deflate) usually makes the file smaller. Throws InputError for a model
// list the engines cannot run (results_contents_for).
std::uint64_t estimate_results_bytes(const Scene& scene, std::size_t frames);

// Bytes free for an unprivileged writer in the directory of `output` (std::filesystem::space's
// `available`; for a directory not made yet, that of the nearest one above it that exists: the
// writer creates the rest), plus the size of `output` itself if it exists (it is replaced).
// nullopt when it cannot be determined.
// Testing hook: the environment variable KIESEL_FAKE_FREE_BYTES=N makes the free space N bytes.
std::optional<std::uint64_t> free_bytes_for(const std::string& output);

// The largest file this process may write (RLIMIT_FSIZE's soft limit, `ulimit -f`), in bytes;
// nullopt when unlimited. A write past it fails with EFBIG (or SIGXFSZ kills the process).
std::optional<std::uint64_t> file_size_limit();

// "" when the estimate fits in the free space (or the free space is unknown) and under the
// file-size limit (file_size_limit()); otherwise the error message, naming both numbers: "out.h5: not enough disk
// space: the results need up to 1.1 GiB (1126558922 B) for 50001 frames of 32 particles and 1 wall (an upper bound,
// without compression), but 1000 B are free; ...".
std::string disk_space_problem(const Scene& scene, std::size_t frames, const std::string& output);

// The same message without the leading "out.h5: " (for an InputError naming the file).
std::string disk_space_shortage(const Scene& scene, std::size_t frames, const std::string& output);

}  // namespace kiesel::run
