// The results file of the analysis speed benchmark (bench/analysis.sh, docs/analysis.md "Speed"):
// SIDE^3 spheres of r = 0.5 mm on a simple cubic lattice of spacing 1.98 r (each overlaps its 6
// axis neighbours by 0.02 r), jittered by up to 1 um, with velocities drawn from a normal
// distribution (sigma 1 m/s per component) and new jitter in every frame, written as FRAMES
// frames with io::ResultsWriter (no engine: the file only has to look like a run's).
//
//   kiesel_analysis_file OUT.h5 [SIDE=100] [FRAMES=100] [SEED=1]
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_writer.hpp"

int main(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::printf(
            "usage: kiesel_analysis_file OUT.h5 [SIDE=100] [FRAMES=100] [SEED=1]\n"
            "Writes SIDE^3 overlapping spheres on a jittered lattice as FRAMES frames (bench/analysis.sh).\n");
        return argc < 2 ? 2 : 0;
    }
    const int side = argc > 2 ? std::atoi(argv[2]) : 100;
    const int frames = argc > 3 ? std::atoi(argv[3]) : 100;
    const unsigned seed = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 1u;
    if (side < 1 || frames < 1) {
        std::fprintf(stderr, "kiesel_analysis_file: SIDE and FRAMES must be positive integers\n");
        return 2;
    }
    using namespace kiesel;
    const double r = 0.5e-3, a = 1.98 * r, jitter = 1e-6;
    Scene s;
    s.source_file = "analysis_bench.yaml";
    s.source_text = "# analysis benchmark: written by bench/analysis_file.cpp\n";
    s.materials.push_back({"glass", 2500, 5e7, 0.3, {}});
    s.time_step = 1e-6;
    s.end_time = 1;
    s.save_interval = 1e-3;
    s.gravity = {0, 0, -9.81};
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                ParticleInit p;
                p.radius = p.contact_radius = r;
                p.position = {a * i, a * j, a * k};
                s.particles.push_back(p);
            }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::normal_distribution<double> v(0, 1);
    try {
        io::ResultsWriter w(argv[1], s);
        Frame f;
        f.resize(s.particles.size(), false);
        for (int n = 0; n < frames; ++n) {
            f.time = n * s.save_interval;
            f.step = static_cast<std::uint64_t>(n) * 1000;
            for (std::size_t p = 0; p < s.particles.size(); ++p) {
                f.position[p] = s.particles[p].position + Vec3{u(rng), u(rng), u(rng)};
                f.velocity[p] = {v(rng), v(rng), v(rng)};
                f.orientation[p] = {1, 0, 0, 0};
                f.active[p] = 1;
            }
            w.write_frame(f);
            std::fprintf(stderr, "\rframe %d of %d", n + 1, frames);
        }
        w.close();
        std::fprintf(stderr, "\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kiesel_analysis_file: %s\n", e.what());
        return 1;
    }
    return 0;
}
