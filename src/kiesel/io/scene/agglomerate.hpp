#pragma once
// Agglomerates: a set of bonded particles in their own frame, read from an agglomerate file
// (YAML, docs/scene.md#agglomerates), written back to one, or generated as a sphere of packed
// particles bonded by MUSEN's bonds generator. A scene places copies of one with its `particles`
// blocks of kind `agglomerate`, mapping the file's material aliases to scene materials.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kiesel/core/vec3.hpp"

namespace kiesel::io {

// One particle of an agglomerate, in the agglomerate's frame; `material` is an alias that the
// scene maps to one of its materials.
struct AgglomerateParticle {
    Vec3 position;            // m
    real radius = 0;          // m, > 0
    real contact_radius = 0;  // m, >= radius
    std::string material;
};

// One bond between particles i < j of the agglomerate (0-based, in file order).
struct AgglomerateBond {
    int i = 0;
    int j = 0;
    real diameter = 0;        // m, > 0
    real initial_length = 0;  // m; 0: the centre distance where the copy is placed
    std::string material;     // alias
};

struct Agglomerate {
    std::vector<AgglomerateParticle> particles;
    std::vector<AgglomerateBond> bonds;
};

// Reads an agglomerate file. Every problem is an InputError naming the file, the 1-based line,
// the dotted field (e.g. "bonds[3].particles") and why: indices out of range, a bond on one
// particle or a pair bonded twice, numbers out of range, a missing file.
Agglomerate read_agglomerate(const std::string& path);
// Same, from text in memory; `name` names it in errors.
Agglomerate parse_agglomerate(const std::string& text, const std::string& name);

// The agglomerate as an agglomerate file that read_agglomerate reads back to the same values
// (numbers written in their shortest exact form). `header` (lines without the '#') goes first
// as comments: what made the file.
std::string agglomerate_yaml(const Agglomerate& a, const std::vector<std::string>& header = {});

// A spherical agglomerate: particles on a lattice centred on the origin, kept where they lie
// wholly inside the sphere, bonded to each pair whose surface gap lies in [min_distance,
// max_distance] (MUSEN's bonds generator). Deterministic for a given seed on every platform.
struct SphereAgglomerateSpec {
    double sphere_radius = 0;        // m, > 0: the agglomerate's outer radius
    double particle_radius = 0;      // m, > 0: the (largest) particle radius
    double particle_radius_min = 0;  // m; 0: all particles have particle_radius, else uniform in [min, radius]
    std::string packing = "fcc";     // "fcc" (face-centred cubic) or "cubic" (simple cubic)
    double gap = 0;                  // m, >= 0: surface gap between neighbouring particles of the largest radius
    double jitter = 0;               // m, >= 0: each position shifted by a uniform offset in [-jitter, jitter]^3
    std::uint64_t seed = 0;          // radii and jitter
    std::string particle_material = "particle";  // alias of the particles
    std::string bond_material = "bond";          // alias of the bonds
    bool has_min_distance = false;               // false: no lower limit on the gap (overlaps bonded too)
    double min_distance = 0;                     // m
    double max_distance = 0;                     // m, >= min_distance
    double bond_diameter = 0;                    // m; exactly one of bond_diameter and
    double bond_diameter_fraction = 0;           //   bond_diameter_fraction (of the smaller particle's) > 0
};

// At most this many particles in one generated agglomerate (checked from the sphere's volume
// before any is made).
inline constexpr double kMaxAgglomerateParticles = 1e7;

// Why `spec` cannot be generated, as {key of the spec (the scene's field name), why}; {"", ""}
// when it can. The scene reader names the field with it, `kiesel agglomerate` the option.
std::pair<std::string, std::string> sphere_agglomerate_problem(const SphereAgglomerateSpec& spec);

// The agglomerate (the spec must have no problem: std::invalid_argument otherwise). Particles are
// in lattice order (z slowest, then y, then x, then the lattice cell's sites), bonds ascending.
Agglomerate generate_sphere_agglomerate(const SphereAgglomerateSpec& spec);

}  // namespace kiesel::io
