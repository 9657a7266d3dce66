#pragma once
// Small synthetic results files for the io tests (file tools, check, interpolation, crash safety):
// a scene with a few particles and one wall, and frames with distinct, exactly known values.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_writer.hpp"

namespace kiesel::testing {

inline Scene tool_scene(std::size_t particles = 3, const std::string& text = "# tool test scene\n") {
    Scene s;
    s.source_file = "tool.yaml";
    s.source_text = text;
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    s.materials.push_back({"steel", 7800, 2e11, 0.29, {}});
    for (std::size_t i = 0; i < particles; ++i) {
        ParticleInit p;
        p.radius = 1e-3 * static_cast<double>(i + 1);
        p.contact_radius = p.radius * 1.1;
        p.material = static_cast<int>(i % 2);
        s.particles.push_back(p);
    }
    WallSpec w;
    w.name = "floor";
    w.material = 1;
    w.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    w.mesh.triangles = {{0, 1, 2}};
    w.rotation_center = {0.5, 0.5, 0};
    s.walls.push_back(w);
    s.time_step = 5e-6;
    s.end_time = 1.0;
    s.save_interval = 300 * 5e-6;
    s.seed = 42;
    return s;
}

// Frame k at step 300 k (t = 300 k dt): every value a distinct function of (k, particle, component).
inline Frame tool_frame(const Scene& scene, std::uint64_t k) {
    Frame f;
    f.step = 300 * k;
    f.time = static_cast<double>(f.step) * scene.time_step;
    f.contacts_pp = k;
    f.contacts_pw = 2 * k;
    const double x = static_cast<double>(k);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const double p = static_cast<double>(i);
        f.position.push_back({x + p, 2 * x - p, 0.5 * x});
        f.velocity.push_back({-x, p, 1.0});
        f.angular_velocity.push_back({x * p, 0, -p});
        f.force.push_back({1e-3 * x, 0, -9.81});
        f.torque.push_back({0, 1e-6 * x, 0});
        f.orientation.push_back({1, 0, 0, 0});
        f.active.push_back(1);
    }
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
        WallState s;
        s.offset = {0, 0, 1e-3 * x};
        s.velocity = {0, 0, 0.1};
        s.force = {0, 0, x};
        f.walls.push_back(s);
    }
    return f;
}

// Writes frames 0 .. n-1 of tool_frame (or `frames` when given) and closes the file.
inline void write_tool_file(const std::filesystem::path& path, const Scene& scene, std::uint64_t n) {
    io::ResultsWriter w(path.string(), scene);
    for (std::uint64_t k = 0; k < n; ++k) w.write_frame(tool_frame(scene, k));
    w.close();
}

// tool_frame with a contact history: k + 3 pair contacts (particles 0-1, then 1-2, repeated) and
// one wall contact, so /frames/history_pair_count holds 3, 4, 5, ... (no other column holds that
// run of values: contacts_pp is kept below it, history_pair_first grows faster).
inline Frame history_frame(const Scene& scene, std::uint64_t k) {
    Frame f = tool_frame(scene, k);
    f.history.valid = true;
    f.history.skin_factor = 0.5;
    for (std::uint64_t c = 0; c < k + 3; ++c) {
        const std::uint32_t i = static_cast<std::uint32_t>(c % 2);
        f.history.pair_ids.insert(f.history.pair_ids.end(), {i, i + 1});
        f.history.pair_tangential.push_back({1e-6 * static_cast<double>(c), 0, 0});
    }
    f.history.wall_ids = {0, 0};
    f.history.wall_tangential = {{0, 1e-6, 0}};
    f.contacts_pp = k + 1;
    f.contacts_pw = 1;
    return f;
}

// Flips the bits `mask` in byte `byte` of the stored uint64 that holds values[index], where
// `values` is a run of consecutive little-endian uint64 values stored once in the file (a column
// of an uncompressed /frames dataset); returns false when the run is not found exactly once.
inline bool flip_stored_bits(const std::filesystem::path& path, const std::vector<std::uint64_t>& values,
                             std::size_t index, std::size_t byte, unsigned char mask) {
    std::string bytes;
    {
        std::ifstream in(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::string pattern;
    for (std::uint64_t v : values)
        for (int b = 0; b < 8; ++b) pattern += static_cast<char>((v >> (8 * b)) & 0xff);
    const std::size_t at = bytes.find(pattern);
    if (at == std::string::npos || bytes.find(pattern, at + 1) != std::string::npos) return false;
    bytes[at + 8 * index + byte] = static_cast<char>(bytes[at + 8 * index + byte] ^ mask);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return true;
}

inline void write_frames(const std::filesystem::path& path, const Scene& scene, const std::vector<Frame>& frames) {
    io::ResultsWriter w(path.string(), scene);
    for (const Frame& f : frames) w.write_frame(f);
    w.close();
}

}  // namespace kiesel::testing
