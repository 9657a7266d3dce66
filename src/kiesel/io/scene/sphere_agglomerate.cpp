// The spherical agglomerate generator: a lattice (the scene's `lattice` block's simple cubic one, or
// face-centred cubic) centred on the origin, with the lattice block's random draws, cut to a sphere
// and bonded by MUSEN's bonds generator (the pair search of the `bonds` section's generate blocks).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kiesel/io/scene/agglomerate.hpp"
#include "kiesel/io/scene/gap_pairs.hpp"
#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io {
namespace {

// The sites of one lattice cell, in units of the cell edge.
struct Packing {
    double edge_per_spacing;  // cell edge / nearest-neighbour centre distance
    std::vector<Vec3> sites;
};

Packing packing_of(const std::string& name) {
    if (name == "cubic") return {1.0, {{0, 0, 0}}};
    // fcc: neighbours at half a face diagonal, a / sqrt(2), so a = sqrt(2) times the spacing.
    return {std::sqrt(2.0), {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}};
}

// Cells from -half to half along each axis cover the sphere (sites up to sphere_radius from the
// origin). In double: the problem check estimates it before the sizes are known to be sane.
double half_cells(const SphereAgglomerateSpec& s, double edge) { return std::ceil(s.sphere_radius / edge) + 1; }

bool plain_name(const std::string& n) {
    if (n.empty()) return false;
    for (const char c : n)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
    return true;
}

}  // namespace

std::pair<std::string, std::string> sphere_agglomerate_problem(const SphereAgglomerateSpec& s) {
    const auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
    const auto finite_non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
    if (!finite_positive(s.sphere_radius))
        return {"sphere_radius", fmt::format("must be > 0, got {}", s.sphere_radius)};
    if (!finite_positive(s.particle_radius))
        return {"particle_radius", fmt::format("must be > 0, got {}", s.particle_radius)};
    if (s.particle_radius > s.sphere_radius)
        return {"particle_radius", fmt::format("particle_radius {} exceeds sphere_radius {}: no particle fits",
                                               s.particle_radius, s.sphere_radius)};
    if (s.particle_radius_min != 0 &&
        !(finite_positive(s.particle_radius_min) && s.particle_radius_min <= s.particle_radius))
        return {"particle_radius_min",
                fmt::format("must lie in (0, particle_radius = {}], got {}", s.particle_radius, s.particle_radius_min)};
    if (s.packing != "fcc" && s.packing != "cubic")
        return {"packing", "unknown packing '" + s.packing + "' (valid: fcc, cubic)"};
    if (!finite_non_negative(s.gap)) return {"gap", fmt::format("must be >= 0, got {}", s.gap)};
    if (!finite_non_negative(s.jitter)) return {"jitter", fmt::format("must be >= 0, got {}", s.jitter)};
    if (!plain_name(s.particle_material))
        return {"particle_material", "expected a name of letters, digits, _ - . (got '" + s.particle_material + "')"};
    if (!plain_name(s.bond_material))
        return {"bond_material", "expected a name of letters, digits, _ - . (got '" + s.bond_material + "')"};
    if (!std::isfinite(s.max_distance))
        return {"max_distance", fmt::format("expected a finite number, got {}", s.max_distance)};
    if (s.has_min_distance) {
        if (!std::isfinite(s.min_distance))
            return {"min_distance", fmt::format("expected a finite number, got {}", s.min_distance)};
        if (s.max_distance < s.min_distance)
            return {"max_distance",
                    fmt::format("max_distance {} is less than min_distance {}", s.max_distance, s.min_distance)};
    }
    const bool fixed = s.bond_diameter != 0, fraction = s.bond_diameter_fraction != 0;
    if (fixed == fraction)
        return {
            "bond_diameter",
            "give exactly one of bond_diameter (m) and bond_diameter_fraction (of the smaller particle's diameter)"};
    const double smallest = s.particle_radius_min > 0 ? s.particle_radius_min : s.particle_radius;
    if (fixed && !(finite_positive(s.bond_diameter) && s.bond_diameter <= 2 * smallest))
        return {"bond_diameter", fmt::format("must lie in (0, {}] (the smallest particle's diameter), got {}",
                                             2 * smallest, s.bond_diameter)};
    if (fraction && !(s.bond_diameter_fraction > 0 && s.bond_diameter_fraction <= 1))
        return {"bond_diameter_fraction", fmt::format("must lie in (0, 1], got {}", s.bond_diameter_fraction)};
    const Packing packing = packing_of(s.packing);
    const double edge = packing.edge_per_spacing * (2 * s.particle_radius + s.gap);
    const double sites = static_cast<double>(packing.sites.size()) * std::pow(2.0 * half_cells(s, edge) + 1, 3);
    // The sphere holds about pi/6 of the lattice's cube of sites.
    if (!(sites * (std::numbers::pi / 6) <= kMaxAgglomerateParticles))
        return {"sphere_radius", fmt::format("too many particles: about {:.3g}, at most {:g} in an agglomerate "
                                             "(a smaller sphere_radius or a larger particle_radius)",
                                             sites * (std::numbers::pi / 6), kMaxAgglomerateParticles)};
    return {"", ""};
}

Agglomerate generate_sphere_agglomerate(const SphereAgglomerateSpec& s) {
    if (const auto [key, why] = sphere_agglomerate_problem(s); !key.empty())
        throw std::invalid_argument(key + ": " + why);
    const Packing packing = packing_of(s.packing);
    const double spacing = 2 * s.particle_radius + s.gap;
    const double edge = packing.edge_per_spacing * spacing;
    const double r_min = s.particle_radius_min > 0 ? s.particle_radius_min : s.particle_radius;
    const auto half = static_cast<std::int64_t>(half_cells(s, edge));  // small: the problem check caps the sites

    // Four draws per site, always (radius, then x, y, z offsets), also outside the sphere and where
    // an amplitude is 0, so that one parameter does not change the draws of the others.
    std::mt19937_64 gen(s.seed);
    Agglomerate a;
    for (std::int64_t k = -half; k <= half; ++k)
        for (std::int64_t j = -half; j <= half; ++j)
            for (std::int64_t i = -half; i <= half; ++i)
                for (const Vec3& site : packing.sites) {
                    AgglomerateParticle p;
                    p.radius = r_min + (s.particle_radius - r_min) * scene_detail::uniform01(gen);
                    p.contact_radius = p.radius;
                    p.position = edge * (Vec3{static_cast<real>(i), static_cast<real>(j), static_cast<real>(k)} + site);
                    for (int c = 0; c < 3; ++c) p.position[c] += s.jitter * (2 * scene_detail::uniform01(gen) - 1);
                    if (norm(p.position) + p.radius > s.sphere_radius) continue;
                    p.material = s.particle_material;
                    a.particles.push_back(std::move(p));
                }

    std::vector<ParticleInit> ps(a.particles.size());
    for (std::size_t k = 0; k < ps.size(); ++k) {
        ps[k].position = a.particles[k].position;
        ps[k].radius = a.particles[k].radius;
    }
    // No lower limit: a gap is never below -2 r_max.
    const double min_gap = s.has_min_distance ? s.min_distance : -4 * s.particle_radius;
    scene_detail::for_each_gap_pair(
        ps, min_gap, s.max_distance, [](std::size_t) { return true; },
        [&](std::size_t i, std::size_t j) {
            AgglomerateBond b;
            b.i = static_cast<int>(i);
            b.j = static_cast<int>(j);
            const double smaller = 2 * std::min(ps[i].radius, ps[j].radius);
            b.diameter = s.bond_diameter != 0 ? s.bond_diameter : s.bond_diameter_fraction * smaller;
            b.material = s.bond_material;
            a.bonds.push_back(std::move(b));
        });
    return a;
}

}  // namespace kiesel::io
