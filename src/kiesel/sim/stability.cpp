#include "kiesel/sim/stability.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "kiesel/core/error.hpp"

namespace kiesel::sim {

double rayleigh_time(const Scene& scene) {
    double t = std::numeric_limits<double>::infinity();
    for (const auto& p : scene.particles) {
        if (p.material < 0 || static_cast<std::size_t>(p.material) >= scene.materials.size()) continue;
        const Material& m = scene.materials[static_cast<std::size_t>(p.material)];
        const double nu = m.poisson_ratio;
        const double shear_modulus = m.youngs_modulus / (2 * (1 + nu));
        const double tr = std::numbers::pi * p.radius * std::sqrt(m.density / shear_modulus) / (0.1631 * nu + 0.8766);
        if (tr < t) t = tr;
    }
    return t;
}

namespace {

std::string likely_cause(const Scene& scene) {
    std::ostringstream s;
    const double tr = rayleigh_time(scene);
    const double share = scene.time_step / tr;
    if (std::isfinite(tr) && share > 0.2) {
        s << "likely cause: time_step " << scene.time_step << " s is " << std::lround(100 * share)
          << " % of the Rayleigh time T_R = " << tr << " s; use time_step <= " << 0.2 * tr << " s (0.2 T_R)";
    } else {
        s << "the time step is " << (std::isfinite(tr) ? std::lround(100 * share) : 0)
          << " % of the Rayleigh time, so the likely cause is elsewhere: particles that started deeply "
             "overlapping (see the warnings before the run), a wall moving into particles too fast, or a "
             "material far stiffer than the others";
    }
    return s.str();
}

}  // namespace

void report_blow_up(const Scene& scene, BlowUp kind, std::uint64_t particle, std::int64_t partner, double value,
                    double time, std::uint64_t step) {
    std::ostringstream s;
    s << "numerical blow-up at t = " << time << " s (step " << step << "): particle " << particle;
    switch (kind) {
        case BlowUp::NonFinite:
            s << " has a non-finite position or velocity";
            break;
        case BlowUp::Overlap:
            s << " overlaps particle " << partner << " by " << std::lround(100 * value)
              << " % of the smaller radius (limit " << std::lround(100 * kMaxOverlapFraction) << " %)";
            break;
        case BlowUp::WallOverlap:
            s << " overlaps a wall by " << std::lround(100 * value) << " % of its radius (limit "
              << std::lround(100 * kMaxOverlapFraction) << " %)";
            break;
        case BlowUp::Speed:
            s << " moves " << value << " radii in one step (limit " << kMaxStepTravelFraction << "): an absurd speed";
            break;
        case BlowUp::TooManyWallTriangles:
            s << " touches more than " << static_cast<long>(value)
              << " wall triangles: the wall mesh is much finer than the particles; coarsen it";
            throw SimulationError(s.str());
    }
    s << "; " << likely_cause(scene);
    throw SimulationError(s.str());
}

}  // namespace kiesel::sim
