// Kiesel side of benchmark B2 "dense" (../shared/bench/B2.md): reads the
// settled bed (the B1 column at rest, made by LAMMPS, with its spins), tilts
// gravity by 10 degrees about the y axis, runs B1's material and walls for a
// number of steps without output from zero contact history, and prints
// timings, memory and the physics at the start and at the end as one JSON line.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "b1_scene.hpp"
#include "kiesel/core/omp_wait_policy.hpp"
#include "kiesel/sim/simulator.hpp"

using namespace kiesel;

namespace {

constexpr double kTiltDegrees = 10;  // gravity's tilt about the y axis from t = 0

void print_state(const char* suffix, std::uint64_t contacts_pp, std::size_t n, const bench::StateFigures& s) {
    std::printf(
        ", \"contacts_pp%s\": %llu, \"coordination%s\": %.4f, \"ke_trans%s_J\": %.4g, \"ke_rot%s_J\": %.4g, "
        "\"x_cm%s_mm\": %.4f, \"z_cm%s_mm\": %.4f, \"z_max%s_mm\": %.4f",
        suffix, static_cast<unsigned long long>(contacts_pp), suffix, 2.0 * static_cast<double>(contacts_pp) / n,
        suffix, s.ke_trans, suffix, s.ke_rot, suffix, 1e3 * s.centre.x, suffix, 1e3 * s.centre.z, suffix,
        1e3 * s.z_max);
}

}  // namespace

int main(int argc, char** argv) {
    kiesel::use_passive_omp_wait(argv);  // as the kiesel program does: what a user gets is measured
    if (argc < 2 || std::string(argv[1]) == "--help") {
        std::printf(
            "usage: kiesel_b2 BED.txt [steps=20000] [threads=1] [skin: auto | factor of radius] "
            "[device: cpu | device-host | gpu]\n"
            "BED.txt: the settled bed of bench/b2.sh, one header line, then x y z vx vy vz wx wy wz per particle (SI)\n"
            "env KIESEL_PROFILE=1: time the phases of the step (both engines; the device one synchronises after "
            "each)\n"
            "env KIESEL_ORIENTATIONS=1: turn the orientations (simulation.orientations; off as in LAMMPS)\n");
        return argc < 2 ? 2 : 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t steps = argc > 2 ? std::stoull(argv[2]) : 20000;
    const int threads = argc > 3 ? std::stoi(argv[3]) : 1;
    const bench::Skin skin = bench::parse_skin(argc > 4 ? argv[4] : "auto");
    Scene scene = bench::read_particle_file(argv[1], true, skin);
    const double tilt = kTiltDegrees * M_PI / 180;
    scene.gravity = {9.81 * std::sin(tilt), 0, -9.81 * std::cos(tilt)};
    scene.end_time = static_cast<double>(steps) * scene.time_step;
    scene.save_interval = scene.end_time;
    const sim::Backend backend = sim::parse_backend(argc > 5 ? argv[5] : "cpu");
    const char* profile_env = std::getenv("KIESEL_PROFILE");
    const bool profile = profile_env != nullptr && std::string(profile_env) != "0";
    const std::size_t n = scene.particles.size();
    if (n == 0) {
        std::fprintf(stderr, "kiesel_b2: no particles in %s\n", argv[1]);
        return 2;
    }

    const bench::StateFigures start = [&] {  // the copies go before the run: they are not Kiesel's memory
        std::vector<Vec3> x0(n), v0(n), w0(n);
        for (std::size_t i = 0; i < n; ++i) {
            x0[i] = scene.particles[i].position;
            v0[i] = scene.particles[i].velocity;
            w0[i] = scene.particles[i].angular_velocity;
        }
        return bench::state_figures(scene, x0, v0, w0);
    }();

    // The simulator shares the scene (one copy of the particles, as a user's run has).
    const sim::SharedScene shared = std::make_shared<const Scene>(std::move(scene));
    sim::Simulator sim(shared, sim::SimulatorOptions{threads, backend, profile});
    const auto t1 = std::chrono::steady_clock::now();
    // The first step's pair pass sees the bed as read: its count is the start's contacts.
    std::uint64_t contacts_start = 0;
    if (steps > 0) {
        sim.step();
        contacts_start = sim.stats().contacts_pp;
    }
    for (std::uint64_t k = 1; k < steps; ++k) sim.step();
    const auto t2 = std::chrono::steady_clock::now();
    const Frame f = sim.frame();
    const bench::StateFigures end = bench::state_figures(*shared, f);
    const double loop = std::chrono::duration<double>(t2 - t1).count();
    const double wall = std::chrono::duration<double>(t2 - t0).count();
    const auto st = sim.stats();
    std::printf(
        "{\"code\": \"kiesel\", \"device\": \"%s\", \"particles\": %zu, \"steps\": %llu, \"threads\": %d, "
        "\"loop_s\": %.3f, \"wall_s\": %.3f, \"particle_steps_per_s\": %.4g, \"peak_rss_mb\": %.1f, "
        "\"skin_m\": %.4g, \"rebuilds\": %llu, \"contacts_pw\": %llu",
        sim::backend_name(backend), n, static_cast<unsigned long long>(steps), threads, loop, wall,
        static_cast<double>(n) * static_cast<double>(steps) / loop, bench::peak_rss_mb(), st.skin,
        static_cast<unsigned long long>(st.verlet_rebuilds), static_cast<unsigned long long>(f.contacts_pw));
    print_state("", f.contacts_pp, n, end);
    print_state("_start", contacts_start, n, start);
    std::printf(", \"orientations\": %s", shared->orientations ? "true" : "false");
    for (const auto& [phase, seconds] : sim.phase_seconds())
        std::printf(", \"phase %s s\": %.3f", phase.c_str(), seconds);
    std::printf("}\n");
    return 0;
}
