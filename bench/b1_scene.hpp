#pragma once
// The B1 scene (../shared/bench/B1.md) that benchmarks B1 and B2 share: B2's
// bed is the B1 column settled, in the same material and walls. Also the
// particle files both read and the state figures both print.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/geometry/shapes.hpp"

namespace kiesel::bench {

// The skin argument of kiesel_b1 / kiesel_b2: "auto" (tuned from step times, starting where a
// scene's `skin: auto` does) or a fixed factor of the radius (0.5 = LAMMPS' 0.25 mm).
struct Skin {
    bool automatic = true;
    real factor = ContactDetection{}.skin_factor;
};

inline Skin parse_skin(const std::string& arg) {
    if (arg == "auto") return {};
    return {false, std::stod(arg)};
}

// LAMMPS and LIGGGHTS keep no orientation of spheres, so the benchmarks turn none either
// (simulation.orientations: false) unless KIESEL_ORIENTATIONS=1; bench/README.md gives the cost.
inline bool orientations_from_env() {
    const char* e = std::getenv("KIESEL_ORIENTATIONS");
    return e && std::string(e) == "1";
}

// B1's material (d = 1 mm spheres of density rho, E = 5e7 Pa, nu = 0.3), contact law
// (Hertz-Mindlin, e = 0.5, mu = 0.5, no rolling friction) and walls (a box Lx x Ly
// open at the top, floor z = 0, tall enough that nothing leaves it) around `particles`.
inline Scene b1_scene(std::vector<ParticleInit> particles, real lx, real ly, real lz, real rho, Skin skin) {
    Scene s;
    s.time_step = 1e-6;
    s.end_time = 0.02;
    s.save_interval = 0.02;
    s.gravity = {0, 0, -9.81};
    s.materials.push_back({"b1", rho, 5.0e7, 0.3, {}});
    s.interactions.fallback = {0.5, 0.5, 0.0};
    s.detection.auto_skin = skin.automatic;
    s.detection.skin_factor = skin.factor;
    s.orientations = orientations_from_env();
    s.particles = std::move(particles);
    WallSpec w;
    w.name = "container";
    w.mesh = geometry::make_box({0, 0, 0}, {lx, ly, 4 * lz}, true);
    s.walls.push_back(w);
    return s;
}

// Reads a benchmark particle file: one header line "# ... box LX LY LZ d D rho RHO",
// then one particle a line, x y z vx vy vz (B1's lattice, gen_lattice.py) or
// x y z vx vy vz wx wy wz (B2's settled bed, with spins), SI; a header that ends in
// "columns x y z vx vy vz d" gives each particle its diameter (B3's bimodal bed,
// b3/gen_bimodal.py). Returns B1's scene around them.
inline Scene read_particle_file(const std::string& path, bool with_spin, Skin skin) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string header;
    std::getline(in, header);
    std::istringstream hs(header);
    std::string tok;
    real lx = 0, ly = 0, lz = 0, d = 1e-3, rho = 2500;
    bool own_diameter = false;
    while (hs >> tok) {
        if (tok == "box") hs >> lx >> ly >> lz;
        if (tok == "d") hs >> d;
        if (tok == "rho") hs >> rho;
        if (tok == "columns") own_diameter = header.ends_with("x y z vx vy vz d");
    }
    if (own_diameter && with_spin) throw std::runtime_error(path + ": a bed with spins has no diameter column");
    if (lx <= 0 || ly <= 0 || lz <= 0) throw std::runtime_error(path + ": no 'box LX LY LZ' in the header line");
    std::vector<ParticleInit> ps;
    ParticleInit p;
    p.radius = p.contact_radius = d / 2;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        if (!(ls >> p.position.x >> p.position.y >> p.position.z >> p.velocity.x >> p.velocity.y >> p.velocity.z))
            continue;  // blank line
        if (with_spin && !(ls >> p.angular_velocity.x >> p.angular_velocity.y >> p.angular_velocity.z))
            throw std::runtime_error(path + ": a line without wx wy wz: " + line);
        if (own_diameter) {
            if (!(ls >> d) || !(d > 0)) throw std::runtime_error(path + ": a line without a diameter d > 0: " + line);
            p.radius = p.contact_radius = d / 2;
        }
        ps.push_back(p);
    }
    ps.shrink_to_fit();  // the doubling's slack would count in the peak memory measured
    return b1_scene(std::move(ps), lx, ly, lz, rho, skin);
}

// The figures that show the physics agrees: kinetic energies, centre of mass and
// highest centre, for B1's spheres of one material (I = 0.4 m r^2; B3's have two sizes).
// The centre is the mean of the centres, as LAMMPS' xcm for equal masses (B1, B2), and
// mass-weighted as xcm is, for B3.
struct StateFigures {
    real ke_trans = 0;  // J
    real ke_rot = 0;    // J
    Vec3 centre;        // m, centre of mass
    real z_max = 0;     // m, highest particle centre
};

inline StateFigures state_figures(const Scene& scene, const std::vector<Vec3>& position,
                                  const std::vector<Vec3>& velocity, const std::vector<Vec3>& angular_velocity) {
    StateFigures out;
    if (position.empty()) return out;
    const real r0 = scene.particles[0].radius;
    const bool one_size = std::all_of(scene.particles.begin(), scene.particles.end(),
                                      [&](const ParticleInit& p) { return p.radius == r0; });
    out.z_max = -1e300;
    real mass = 0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        const real r = scene.particles[i].radius;
        const real m = scene.materials[0].density * 4.0 / 3.0 * M_PI * r * r * r;
        out.ke_trans += 0.5 * m * norm2(velocity[i]);
        out.ke_rot += 0.5 * 0.4 * m * r * r * norm2(angular_velocity[i]);
        out.centre += one_size ? position[i] : m * position[i];
        mass += m;
        out.z_max = std::max(out.z_max, position[i].z);
    }
    out.centre = out.centre / (one_size ? static_cast<real>(position.size()) : mass);
    return out;
}

inline StateFigures state_figures(const Scene& scene, const Frame& f) {
    return state_figures(scene, f.position, f.velocity, f.angular_velocity);
}

// Peak resident memory of this process so far, MB.
inline double peak_rss_mb() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;
}

}  // namespace kiesel::bench
