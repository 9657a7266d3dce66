#include "kiesel/run/memory_check.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "kiesel/run/byte_counts.hpp"

namespace kiesel::run {

namespace {

namespace fs = std::filesystem;

// Per particle, peak RSS over particle count (memory_check.hpp), rounded up: the CPU engine's
// 1440 B measured, the device-host engine's 2040 B. The CUDA engine keeps its state on the GPU;
// its host side (the scene, frames, the writer) is counted as the CPU engine's, an upper bound.
constexpr std::uint64_t kCpuBytesPerParticle = 1536;
constexpr std::uint64_t kDeviceHostBytesPerParticle = 2048;
// Temperatures, heat capacities and the heat of each contact, in the engine and in each frame.
constexpr std::uint64_t kThermalBytesPerParticle = 64;
// Per wall triangle: the mesh (vertices shared: about half a vertex and an index triple) and the
// engine's moving copy, normals and bounding boxes.
constexpr std::uint64_t kBytesPerTriangle = 256;
// Per solid bond, counted from the arrays rather than measured: the engine's bond arrays (ends 8,
// sizes 16, material 4, BondState 144, the step's BondForce 104, two incidence entries 8: 284 B),
// the scene's BondSpec in the reader's and the engine's copy of the scene (2 x 32 B), and a
// frame's bond state, force and strain (176 B) in about three frames alive at once (the
// snapshot, the writer's queue, the last saved state): 876 B, rounded up.
constexpr std::uint64_t kBytesPerBond = 1024;
// The program, its libraries, HDF5 and the thread pools: 20 MB measured with 1000 particles.
constexpr std::uint64_t kFixedBytes = 24ull << 20;

std::optional<std::uint64_t> parse_u64(std::string_view s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.remove_suffix(1);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// "VmRSS:   1234 kB" of /proc/self/status (or "MemAvailable:" of /proc/meminfo), in bytes.
std::optional<std::uint64_t> kib_field(const std::string& text, std::string_view key) {
    const std::size_t at = text.find(key);
    if (at == std::string::npos) return std::nullopt;
    std::size_t p = at + key.size();
    while (p < text.size() && text[p] == ' ') ++p;
    std::size_t e = p;
    while (e < text.size() && text[e] >= '0' && text[e] <= '9') ++e;
    const auto v = parse_u64(std::string_view(text).substr(p, e - p));
    if (!v) return std::nullopt;
    return *v * 1024;
}

// The cgroup v2 limit: the smallest memory.max - memory.current of this process's cgroup and its
// ancestors (nullopt when none is set or cgroup v2 is not mounted).
std::optional<std::uint64_t> cgroup_room() {
    const std::string self = read_text("/proc/self/cgroup");
    const std::size_t at = self.find("0::");
    if (at == std::string::npos) return std::nullopt;
    const std::size_t end = self.find('\n', at);
    fs::path group = self.substr(at + 3, end == std::string::npos ? std::string::npos : end - at - 3);
    std::optional<std::uint64_t> room;
    for (;;) {
        const fs::path dir = fs::path("/sys/fs/cgroup") / group.relative_path();
        const auto max = parse_u64(read_text(dir / "memory.max"));  // "max" when unlimited
        const auto current = parse_u64(read_text(dir / "memory.current"));
        if (max && current) {
            const std::uint64_t r = *max > *current ? *max - *current : 0;
            room = room ? std::min(*room, r) : r;
        }
        if (!group.has_relative_path() || group == group.parent_path()) break;
        group = group.parent_path();
    }
    return room;
}

std::uint64_t bytes_per_particle(const Scene& scene, const std::string& device) {
    bool thermal = false;
    for (const Material& m : scene.materials) thermal = thermal || m.properties.count("heat_capacity") > 0;
    return (device == "device-host" ? kDeviceHostBytesPerParticle : kCpuBytesPerParticle) +
           (thermal ? kThermalBytesPerParticle : 0);
}

}  // namespace

std::uint64_t estimate_run_memory_bytes(const Scene& scene, const std::string& device) {
    const std::uint64_t per_particle = bytes_per_particle(scene, device);
    std::uint64_t bytes =
        saturating_mul_add(2, scene.source_text.size(), kFixedBytes);  // the text, and its copy in the file
    bytes = saturating_mul_add(scene.particles.size(), per_particle, bytes);
    for (const WallSpec& w : scene.walls) bytes = saturating_mul_add(w.mesh.triangles.size(), kBytesPerTriangle, bytes);
    bytes = saturating_mul_add(scene.bonds.size(), kBytesPerBond, bytes);
    return bytes;
}

std::optional<std::uint64_t> available_memory_bytes() {
    if (const char* fake = std::getenv("KIESEL_FAKE_AVAILABLE_MEMORY")) {
        if (const auto v = parse_u64(fake)) return v;
    }
    const std::string status = read_text("/proc/self/status");
    const std::uint64_t rss = kib_field(status, "VmRSS:").value_or(0);
    std::optional<std::uint64_t> room = kib_field(read_text("/proc/meminfo"), "MemAvailable:");
    const auto take = [&](std::uint64_t r) { room = room ? std::min(*room, r) : r; };
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
        const std::uint64_t mapped = kib_field(status, "VmSize:").value_or(0);
        const std::uint64_t limit = as.rlim_cur;
        take(limit > mapped ? limit - mapped : 0);
    }
    if (const auto c = cgroup_room()) take(*c);
    if (!room) return std::nullopt;
    return saturating_mul_add(1, *room, rss);
}

std::string memory_shortage(const Scene& scene, const std::string& device, std::optional<std::uint64_t> available) {
    if (!available) return {};
    const std::uint64_t need = estimate_run_memory_bytes(scene, device);
    if (need <= *available) return {};
    return fmt::format(
        "not enough memory: a run of {}{} on the {} engine needs about {} (an estimate from measured runs, "
        "{} B per particle{}), but {} are available (MemAvailable, ulimit -v and the cgroup's memory.max, "
        "with what this process holds); use fewer particles (a smaller lattice count or domain) or a "
        "machine with more memory",
        counted(scene.particles.size(), "particle"),
        scene.bonds.empty() ? std::string() : " and " + counted(scene.bonds.size(), "bond"), device,
        byte_count_text(need), bytes_per_particle(scene, device),
        scene.bonds.empty() ? std::string() : fmt::format(", {} B per bond", kBytesPerBond),
        byte_count_text(*available));
}

std::string memory_shortage(const Scene& scene, const std::string& device) {
    return memory_shortage(scene, device, available_memory_bytes());
}

}  // namespace kiesel::run
