// Kiesel side of benchmark B4 "bonded block" (bench/README.md): a simple cubic
// block of SIDE^3 touching spheres bonded to their axis neighbours, the bonds
// MUSEN's bonds generator makes of it (3 SIDE^2 (SIDE - 1) bonds),
// compressed between a floor and a plate moving down at constant speed. Runs a
// warm-up, then a number of timed steps without output on one engine, and
// prints timings, the physics at the end, the sizeof values of the bond records,
// the bytes per bond-step the bond kernels move (see bond_step_bytes) and a
// hash of the final positions (the script checks that cpu and device-host give
// the same bits) as one JSON line.
//
// The variant says what the particles are joined by:
//   bonds          the bonds; bonded pairs take no contact force (the default,
//                  interactions.bonded_contact: false), so the lists are empty
//                  of lattice neighbours and the pair pass has almost nothing to do;
//   bonds+contact  the bonds and the contact force on bonded pairs
//                  (bonded_contact: true): the pair pass of `contacts` plus
//                  the bond pass and the gather of the bonds' loads;
//   contacts       the same particles and walls without bonds.
// `bonds+contact` minus `contacts` is what the bonds add to a step.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "b1_scene.hpp"
#include "kiesel/core/bond_state.hpp"
#include "kiesel/core/omp_wait_policy.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/sim/bond_set.hpp"
#include "kiesel/sim/simulator.hpp"

using namespace kiesel;

namespace {

// A bond's load record (models::BondForce, contact/bond_step.hpp), as the engines hold it.
using BondForce = decltype(sim::BondSet::load)::value_type;

constexpr double kRadius = 0.5e-3;   // m, B1's spheres (d = 1 mm), touching: spacing 2 R
constexpr double kStrainRate = 1.0;  // 1/s, of the compression (the plate moves at kStrainRate * height)
// s: 0.07 of the bond time step tau = 2 / sqrt(E A / L0 / m*) = 7.2 us (sim::bond_time_step,
// stretching), 0.026 of the Rayleigh time (19 us)
constexpr double kTimeStep = 5.0e-7;

// The scene: a lattice of SIDE^3 spheres at spacing 2 R from (R, R, R), x fastest,
// then y, then z (the scene file's `lattice` block), the bonds between axis
// neighbours, a floor at z = 0 and a plate on the top layer. The bonds are those
// MUSEN's bonds generator (`bonds: generate`, surface gap within +-0.2 R) makes of
// this lattice, in its order, ascending (i, j): for each i its +x, +y and +z
// neighbours; the face diagonals (gap 0.83 R) stay unbonded. d = 0.8 of the particle
// diameter, L0 the centre distance, E = 1e8 Pa, strengths far above what the run
// reaches (nothing breaks). Fixed skin 0.4 R: one list build, no diagonal pairs in
// the lists. Built here rather than read: bench/ may not include io/.
Scene make_block(int side, bool bonded_contact) {
    const real height = 2 * kRadius * side;
    Scene s;
    s.time_step = kTimeStep;
    s.end_time = 1.0;
    s.save_interval = 1.0;
    s.gravity = {0, 0, 0};
    s.materials.push_back({"glass", 2500, 5.0e7, 0.3, {}});
    s.materials.push_back({"cement", 2000, 1.0e8, 0.3, {{"tensile_strength", 1e12}, {"shear_strength", 1e12}}});
    s.interactions.fallback = {0.5, 0.5, 0.0};
    s.bonded_contact = bonded_contact;
    s.detection.auto_skin = false;
    s.detection.skin_factor = 0.4;
    ParticleInit p;
    p.radius = p.contact_radius = kRadius;
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                p.position = Vec3{kRadius, kRadius, kRadius} + Vec3{i * 2 * kRadius, j * 2 * kRadius, k * 2 * kRadius};
                s.particles.push_back(p);
            }
    const auto at = [side](int i, int j, int k) { return (k * side + j) * side + i; };
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                const int a = at(i, j, k);
                for (const int b : {i + 1 < side ? at(i + 1, j, k) : -1, j + 1 < side ? at(i, j + 1, k) : -1,
                                    k + 1 < side ? at(i, j, k + 1) : -1}) {
                    if (b < 0) continue;
                    const real l0 = norm(s.particles[b].position - s.particles[a].position);
                    s.bonds.push_back({a, b, 0.8 * 2 * kRadius, l0, 1});
                }
            }
    WallSpec floor;
    floor.name = "floor";
    floor.mesh = geometry::make_plane({height / 2, height / 2, 0}, {0, 0, 1}, 2 * height);
    s.walls.push_back(floor);
    WallSpec plate;
    plate.name = "plate";
    plate.mesh = geometry::make_plane({height / 2, height / 2, height}, {0, 0, -1}, 2 * height);
    plate.velocity = {0, 0, -kStrainRate * height};
    s.walls.push_back(plate);
    return s;
}

// The bytes the device engine's bond kernels reference per bond and step
// (contact/bond_step.hpp), counted from the code:
//   bond pass (BondPass -> bond_step), per bond:
//     end_i, end_j                      2 x 4
//     diameter, initial_length          2 x 8
//     material                          4       (the law's row: one row, cached, not counted)
//     slot_of[end_i], slot_of[end_j]    2 x 4   (device engines; the CPU's slot is the id)
//     per end: active, position, velocity, angular_velocity, radius   2 x (1 + 3 x sizeof(Vec3) + 8)
//     BondState read and written        2 x sizeof(BondState)
//     BondForce written                 sizeof(BondForce)
//   gather (add_bond_loads), per particle its incidence row offsets[id], offsets[id + 1]
//   (2 x 4), and per incident bond (two per bond) bonds[k], end_i[bond] (4 + 4) and the
//   BondForce it reads (sizeof: force_i, torque_i or torque_j and heat share its lines).
// `referenced` counts every access; `compulsory` counts each datum once per step
// (a particle's data and the bond arrays end_i read by the gather stay in cache
// between its six bonds), the least a step must move from memory.
struct BondStepBytes {
    double bond_pass;   // referenced by the bond pass
    double gather;      // referenced by the gather, per bond (incidence offsets included)
    double referenced;  // bond_pass + gather
    double compulsory;  // each datum once
};

BondStepBytes bond_step_bytes(std::size_t particles, std::size_t bonds, bool device) {
    const double per_end = 1 + 3 * sizeof(Vec3) + sizeof(real);  // the radius: BondInputs carries it
    const double slot = device ? 4 : 0;
    const double p_per_b = static_cast<double>(particles) / static_cast<double>(bonds);
    BondStepBytes b;
    b.bond_pass = 2 * 4 + 2 * 8 + 4 + 2 * slot + 2 * per_end + 2 * sizeof(BondState) + sizeof(BondForce);
    b.gather = 2 * (4 + 4 + sizeof(BondForce)) + 2 * 4 * p_per_b;
    b.referenced = b.bond_pass + b.gather;
    // Once each: the bond arrays, the state (read + write), the load (written, then read by the
    // gather), the incidence list (two entries per bond), and per particle its slot, its end data
    // and one offset.
    b.compulsory =
        2 * 4 + 2 * 8 + 4 + 2 * sizeof(BondState) + 2 * sizeof(BondForce) + 2 * 4 + p_per_b * (slot + per_end + 4);
    return b;
}

// FNV-1a over the bits of the final positions: equal on two engines iff (but for a
// 2^-64 chance) the positions are the same bits.
std::uint64_t position_hash(const std::vector<Vec3>& x) {
    std::uint64_t h = 14695981039346656037ull;
    const auto* bytes = reinterpret_cast<const unsigned char*>(x.data());
    for (std::size_t k = 0; k < x.size() * sizeof(Vec3); ++k) h = (h ^ bytes[k]) * 1099511628211ull;
    return h;
}

}  // namespace

int main(int argc, char** argv) {
    kiesel::use_passive_omp_wait(argv);  // as the kiesel program does: what a user gets is measured
    if (argc < 2 || std::string(argv[1]) == "--help") {
        std::printf(
            "usage: kiesel_b4 SIDE [steps=100] [warmup=20] [variant: bonds | bonds+contact | contacts] "
            "[device: cpu | device-host | gpu] [threads=1]\n"
            "SIDE: particles along each edge of the cubic block (46: 97,336 particles, 285,660 bonds)\n"
            "env KIESEL_PROFILE=1: time the phases of the step (both engines; the device one synchronises after "
            "each)\n");
        return argc < 2 ? 2 : 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int side = std::stoi(argv[1]);
    const std::uint64_t steps = argc > 2 ? std::stoull(argv[2]) : 100;
    const std::uint64_t warmup = argc > 3 ? std::stoull(argv[3]) : 20;
    const std::string variant = argc > 4 ? argv[4] : "bonds";
    const sim::Backend backend = sim::parse_backend(argc > 5 ? argv[5] : "cpu");
    const int threads = argc > 6 ? std::stoi(argv[6]) : 1;
    if (side < 2 || (variant != "bonds" && variant != "bonds+contact" && variant != "contacts")) {
        std::fprintf(stderr, "kiesel_b4: SIDE >= 2 and a variant bonds, bonds+contact or contacts\n");
        return 2;
    }
    Scene scene = make_block(side, variant == "bonds+contact");
    const std::size_t n = scene.particles.size();
    const std::size_t n_bonds = scene.bonds.size();  // what the block has; `contacts` runs without them
    if (variant == "contacts") scene.bonds.clear();
    // Homogeneous compression from the start, v_z = -rate z: the floor at rest, the top layer
    // with the plate (rate * height), so every bond is loaded from the first step on.
    for (ParticleInit& p : scene.particles) p.velocity = {0, 0, -kStrainRate * p.position.z};
    const char* profile_env = std::getenv("KIESEL_PROFILE");
    const bool profile = profile_env != nullptr && std::string(profile_env) != "0";

    sim::Simulator sim(scene, sim::SimulatorOptions{threads, backend, profile});
    const auto t1 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < warmup; ++k) sim.step();
    const auto t2 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    const auto t3 = std::chrono::steady_clock::now();
    const Frame f = sim.frame();
    const auto st = sim.stats();
    const double loop = std::chrono::duration<double>(t3 - t2).count();
    const std::size_t run_bonds = scene.bonds.size();
    double strain_sum = 0, strain_min = 0;
    for (double e : f.bond_strain) {
        strain_sum += e;
        strain_min = std::min(strain_min, e);
    }
    const bench::StateFigures end = bench::state_figures(scene, f);
    const BondStepBytes bytes = bond_step_bytes(n, n_bonds, backend != sim::Backend::Cpu);
    std::printf(
        "{\"code\": \"kiesel\", \"device\": \"%s\", \"variant\": \"%s\", \"particles\": %zu, \"bonds\": %zu, "
        "\"steps\": %llu, \"warmup\": %llu, \"threads\": %d, \"setup_s\": %.3f, \"warmup_s\": %.3f, "
        "\"loop_s\": %.3f, \"step_ms\": %.3f, \"particle_steps_per_s\": %.4g, \"bond_steps_per_s\": %.4g, "
        "\"peak_rss_mb\": %.1f, \"rebuilds\": %llu, \"contacts_pp\": %llu, \"contacts_pw\": %llu, "
        "\"broken_bonds\": %llu, \"mean_bond_strain\": %.4g, \"min_bond_strain\": %.4g, \"ke_trans_J\": %.4g, "
        "\"z_cm_mm\": %.6f, \"position_hash\": \"%016llx\", \"sizeof_bond_state\": %zu, "
        "\"sizeof_bond_force\": %zu, \"sizeof_vec3\": %zu, \"bond_pass_bytes\": %.0f, \"gather_bytes\": %.1f, "
        "\"bytes_per_bond_step\": %.1f, \"compulsory_bytes_per_bond_step\": %.1f",
        sim::backend_name(backend), variant.c_str(), n, run_bonds, static_cast<unsigned long long>(steps),
        static_cast<unsigned long long>(warmup), threads, std::chrono::duration<double>(t1 - t0).count(),
        std::chrono::duration<double>(t2 - t1).count(), loop, 1e3 * loop / static_cast<double>(steps),
        static_cast<double>(n) * static_cast<double>(steps) / loop,
        static_cast<double>(run_bonds) * static_cast<double>(steps) / loop, bench::peak_rss_mb(),
        static_cast<unsigned long long>(st.verlet_rebuilds), static_cast<unsigned long long>(f.contacts_pp),
        static_cast<unsigned long long>(f.contacts_pw), static_cast<unsigned long long>(f.broken_bond_count()),
        run_bonds ? strain_sum / static_cast<double>(run_bonds) : 0.0, strain_min, end.ke_trans, 1e3 * end.centre.z,
        static_cast<unsigned long long>(position_hash(f.position)), sizeof(BondState), sizeof(BondForce), sizeof(Vec3),
        bytes.bond_pass, bytes.gather, bytes.referenced, bytes.compulsory);
    for (const auto& [phase, seconds] : sim.phase_seconds())
        std::printf(", \"phase %s s\": %.3f", phase.c_str(), seconds);
    std::printf("}\n");
    return 0;
}
