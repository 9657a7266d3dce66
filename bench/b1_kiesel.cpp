// Kiesel side of benchmark B1 "settle" (../shared/bench/B1.md): reads the
// particle file written by gen_lattice.py, runs the scene for a number of
// steps without output and prints timings, memory and the physics checks
// (contacts, kinetic energies, centre of mass) as one JSON line.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "b1_scene.hpp"
#include "kiesel/core/omp_wait_policy.hpp"
#include "kiesel/sim/simulator.hpp"
#include "python_random.hpp"

using namespace kiesel;

namespace {

// The same lattice built in memory, as gen_lattice.py does (seed 12345).
Scene make_b1(int nx, int ny, int nz, bench::Skin skin) {
    const real d = 1.0e-3, rho = 2500, s = 1.2 * d;
    bench::PythonRandom rng(12345);
    std::vector<ParticleInit> ps;
    ps.reserve(static_cast<std::size_t>(nx) * ny * nz);
    ParticleInit p;
    p.radius = p.contact_radius = d / 2;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                p.velocity.x = rng.uniform(-0.01, 0.01);
                p.velocity.y = rng.uniform(-0.01, 0.01);
                p.velocity.z = rng.uniform(-0.01, 0.01);
                p.position = {(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s};
                ps.push_back(p);
            }
    return bench::b1_scene(std::move(ps), nx * s, ny * s, (nz + 2) * s, rho, skin);
}

}  // namespace

int main(int argc, char** argv) {
    kiesel::use_passive_omp_wait(argv);  // as the kiesel program does: what a user gets is measured
    if (argc < 2 || std::string(argv[1]) == "--help") {
        std::printf(
            "usage: kiesel_b1 LATTICE.txt [steps=20000] [threads=1] [skin: auto | factor of radius] "
            "[device: cpu | device-host | gpu]\n"
            "       kiesel_b1 NXxNYxNZ ...  (the lattice of gen_lattice.py built in memory, e.g. 1000x1000x10)\n"
            "env KIESEL_PROFILE=1: time the phases of the step (both engines; the device one synchronises after each)\n"
            "env KIESEL_CUDA_LAUNCH=own|thrust: how the step kernels are launched on CUDA (default own)\n"
            "env KIESEL_MEMORY_PER_PARTICLE=B: device memory limit of B bytes per particle (device engines)\n"
            "env KIESEL_ORIENTATIONS=1: turn the orientations (simulation.orientations; off as in LAMMPS)\n");
        return argc < 2 ? 2 : 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t steps = argc > 2 ? std::stoull(argv[2]) : 20000;
    const int threads = argc > 3 ? std::stoi(argv[3]) : 1;
    const bench::Skin skin = bench::parse_skin(argc > 4 ? argv[4] : "auto");
    const std::string input = argv[1];
    int nx = 0, ny = 0, nz = 0;
    // The simulator shares the scene (one copy of the particles, as a user's run has).
    const sim::SharedScene shared = std::make_shared<const Scene>(
        std::sscanf(input.c_str(), "%dx%dx%d", &nx, &ny, &nz) == 3 ? make_b1(nx, ny, nz, skin)
                                                                   : bench::read_particle_file(input, false, skin));
    const Scene& scene = *shared;
    const sim::Backend backend = sim::parse_backend(argc > 5 ? argv[5] : "cpu");
    const char* profile_env = std::getenv("KIESEL_PROFILE");
    const bool profile = profile_env != nullptr && std::string(profile_env) != "0";
    const char* launch_env = std::getenv("KIESEL_CUDA_LAUNCH");  // the device engine's step kernels on CUDA
    const std::string launch = launch_env ? launch_env : "own";
    const std::size_t gpu_before = sim::device_memory_used_bytes();
    sim::SimulatorOptions options{threads, backend, profile};
    // KIESEL_MEMORY_PER_PARTICLE=B: a device memory limit of B bytes per particle (the 600 B target).
    const char* per_particle = std::getenv("KIESEL_MEMORY_PER_PARTICLE");
    if (per_particle) options.device_memory_limit = std::stoull(per_particle) * scene.particles.size();
    sim::Simulator sim(shared, options);
    const auto t1 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    const auto t2 = std::chrono::steady_clock::now();
    const std::size_t gpu_after = sim::device_memory_used_bytes();  // after the last list build, before the copy
    const sim::DeviceMemory memory = sim.device_memory();           // the engine's own count (device engines)
    const Frame f = sim.frame();
    const bench::StateFigures end = bench::state_figures(scene, f);
    const double loop = std::chrono::duration<double>(t2 - t1).count();
    const double wall = std::chrono::duration<double>(t2 - t0).count();
    const auto st = sim.stats();
    std::printf(
        "{\"code\": \"kiesel\", \"device\": \"%s\", \"particles\": %zu, \"steps\": %llu, \"threads\": %d, \"loop_s\": "
        "%.3f, \"wall_s\": %.3f, "
        "\"particle_steps_per_s\": %.4g, \"peak_rss_mb\": %.1f, \"contacts_pp\": %llu, \"contacts_pw\": %llu, "
        "\"ke_trans_J\": %.4g, \"ke_rot_J\": %.4g, \"z_cm_mm\": %.4f, \"z_max_mm\": %.4f, \"skin_m\": %.4g, "
        "\"rebuilds\": %llu, \"gpu_bytes_per_particle\": %.0f, \"device_bytes_per_particle\": %.0f, "
        "\"device_peak_bytes_per_particle\": %.0f, \"skin_memory_cap_m\": %.4g, \"launch\": \"%s\"",
        sim::backend_name(backend), f.position.size(), static_cast<unsigned long long>(steps), threads, loop, wall,
        f.position.size() * static_cast<double>(steps) / loop, bench::peak_rss_mb(),
        static_cast<unsigned long long>(f.contacts_pp), static_cast<unsigned long long>(f.contacts_pw), end.ke_trans,
        end.ke_rot, 1e3 * end.centre.z, 1e3 * end.z_max, st.skin, static_cast<unsigned long long>(st.verlet_rebuilds),
        static_cast<double>(gpu_after - gpu_before) / static_cast<double>(f.position.size()),
        static_cast<double>(memory.current_bytes) / static_cast<double>(f.position.size()),
        static_cast<double>(memory.peak_bytes) / static_cast<double>(f.position.size()), st.skin_memory_cap,
        launch.c_str());
    std::printf(", \"orientations\": %s", scene.orientations ? "true" : "false");
    for (const auto& [phase, seconds] : sim.phase_seconds())
        std::printf(", \"phase %s s\": %.3f", phase.c_str(), seconds);
    std::printf("}\n");
    return 0;
}
