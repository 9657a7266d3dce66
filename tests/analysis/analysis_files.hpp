#pragma once
// Results files for the analysis tests: particles placed by hand, frames written with
// io::ResultsWriter (no engine), so every expected value has a closed form.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_writer.hpp"

namespace kiesel::testing {

// A scene of spheres at `positions` with radius `radius` (contact radius the same), material
// `materials[i]` (0 when not given) of two materials, glass and steel; no walls.
inline Scene particle_scene(const std::vector<Vec3>& positions, double radius, const std::vector<int>& materials = {}) {
    Scene s;
    s.source_file = "analysis.yaml";
    s.source_text = "# analysis test scene\n";
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    s.materials.push_back({"steel", 7800, 2e11, 0.29, {}});
    for (std::size_t i = 0; i < positions.size(); ++i) {
        ParticleInit p;
        p.radius = p.contact_radius = radius;
        p.position = positions[i];
        p.material = materials.empty() ? 0 : materials[i];
        s.particles.push_back(p);
    }
    s.time_step = 1e-6;
    s.end_time = 1;
    s.save_interval = 1e-3;
    s.gravity = {0, 0, -9.81};
    return s;
}

// The frame of `scene` at time t with the scene's positions (or `positions`), zero velocities.
inline Frame still_frame(const Scene& scene, double t, const std::vector<Vec3>& positions = {}) {
    Frame f;
    f.time = t;
    f.step = static_cast<std::uint64_t>(t / scene.time_step + 0.5);
    f.resize(scene.particles.size(), false);
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        f.position[i] = positions.empty() ? scene.particles[i].position : positions[i];
        f.orientation[i] = {1, 0, 0, 0};
        f.active[i] = 1;
    }
    f.walls.resize(scene.walls.size());
    f.bond_state.resize(scene.bonds.size());
    f.bond_force.resize(scene.bonds.size());
    f.bond_strain.resize(scene.bonds.size());
    for (std::size_t b = 0; b < scene.bonds.size(); ++b) f.bond_state[b].axis = {1, 0, 0};
    return f;
}

inline void write_results(const std::string& path, const Scene& scene, const std::vector<Frame>& frames) {
    io::ResultsWriter w(path, scene);
    for (const Frame& f : frames) w.write_frame(f);
    w.close();
}

// Lattice points i, j, k in [0, n) of a cubic cell `a` with the basis `basis` (in units of a).
inline std::vector<Vec3> lattice(int n, double a, const std::vector<Vec3>& basis) {
    std::vector<Vec3> out;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                for (const Vec3& b : basis) out.push_back(a * (Vec3{double(i), double(j), double(k)} + b));
    return out;
}

}  // namespace kiesel::testing
