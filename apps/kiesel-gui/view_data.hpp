#pragma once
// What the 3D view draws, computed from a frame without Qt or OpenGL: the per-particle quantity
// the particles are coloured by, the instance buffer of the sphere impostors (the GPU upload is a
// copy of these arrays), the wall triangles at the frame's poses, the bonds and the domain box as
// lines, the cutting plane, and picking by a ray (the particle or wall under the mouse).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "camera.hpp"
#include "color_map.hpp"
#include "kiesel/core/bond.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::gui {

// What particles can be coloured by: scalars, magnitudes and the components of the vectors.
enum class Quantity {
    Material,
    Radius,
    Speed,
    VelocityX,
    VelocityY,
    VelocityZ,
    AngularSpeed,
    Force,
    ForceX,
    ForceY,
    ForceZ,
    Temperature,
    PositionX,
    PositionY,
    PositionZ,
    Id,
};

struct QuantityInfo {
    Quantity quantity;
    const char* name;  // as the colour menu and the legend show it
    const char* unit;  // SI; "" for none
};
const std::vector<QuantityInfo>& quantities();
const QuantityInfo& info(Quantity q);

// The particles' data that does not change from frame to frame.
struct StaticParticles {
    std::vector<double> radius;  // m
    std::vector<int> material;
};

// One value per particle; NaN for all where the frame lacks the data (temperature without a
// thermal model).
std::vector<double> particle_values(Quantity q, const Frame& frame, const StaticParticles& particles);

// The cutting plane hides what lies on the side its normal points to: a particle by its centre,
// walls by the fragment.
struct CutPlane {
    bool enabled = false;
    Vec3 normal{1, 0, 0};  // unit
    double offset = 0;     // m: the plane is dot(normal, p) = offset
    bool keeps(const Vec3& p) const { return !enabled || dot(normal, p) <= offset; }
};

// The instance buffer of the sphere impostors: one entry per drawn particle (active, kept by the
// cutting plane). The shaders read centre and radius as 4 floats and the colour as 4 normalised
// bytes (RGBA, alpha 255).
struct Instances {
    std::vector<float> center_radius;  // x, y, z, r per instance (m)
    std::vector<std::uint32_t> rgba;   // bytes r, g, b, a in memory order
    std::vector<std::uint32_t> ids;    // the particle each instance shows
    std::size_t size() const { return ids.size(); }
};
Instances pack_instances(const Frame& frame, const StaticParticles& particles, const std::vector<double>& values,
                         const ColorMap& colors, const CutPlane& cut);

// The walls at the frame's poses as triangles: 6 floats per vertex (position, flat normal), 3
// vertices per triangle, walls one after the other (first_vertex[w] .. first_vertex[w + 1]).
struct WallMesh {
    std::vector<float> vertices;
    std::vector<std::size_t> first_vertex;  // walls + 1 entries
};
// The mesh of wall w at `state`: the initial mesh rotated about its rotation centre, then shifted.
Vec3 wall_point(const WallSpec& wall, const WallState& state, const Vec3& initial);
WallMesh pack_walls(const std::vector<WallSpec>& walls, const std::vector<WallState>& states);

// Walls coloured by force: the magnitude of each wall's total force in the frame (N), NaN where the
// frame has no state for the wall.
std::vector<double> wall_force_magnitudes(const Frame& frame, std::size_t walls);
// Their legend's limits: 0 to the largest (a magnitude reads from zero), {0, 1} without any.
Range magnitude_range(const std::vector<double>& magnitudes);

// The level of detail while the camera moves: at most about `budget` of the instances (all where
// there are no more), chosen by a hash of the particle id, so that the subset is spread evenly
// through the packing (a stride would pick whole lattice planes) and stays the same from one
// frame to the next (no flicker while dragging).
Instances thin_instances(const Instances& instances, std::size_t budget);

// Line segments, 3 floats per end: the unbroken bonds between active particles, and the 12 edges
// of the domain box.
std::vector<float> bond_lines(const std::vector<BondSpec>& bonds, const Frame& frame);
std::vector<float> box_lines(const Vec3& lo, const Vec3& hi);

// The box all drawn things lie in (active particles with their radii, walls); the unit cube for
// an empty frame.
void frame_bounds(const Frame& frame, const StaticParticles& particles, const WallMesh& walls, Vec3& lo, Vec3& hi);

// What a click hit: the nearest particle or wall triangle along the ray, among those drawn.
struct Pick {
    enum class Kind { Particle, Wall } kind = Kind::Particle;
    std::size_t index = 0;  // particle id or wall index
    double distance = 0;    // m along the ray
};
std::optional<Pick> pick(const Ray& ray, const Instances& instances, const WallMesh& walls, const CutPlane& cut);

// The pick panel's text: a particle's id, material, radius, position, velocity, force, (temperature)
// or a wall's name, offset, velocity, force and torque, in SI units, one per line.
std::string describe_particle(std::size_t id, const Frame& frame, const StaticParticles& particles,
                              const std::vector<std::string>& material_names);
std::string describe_wall(std::size_t w, const std::vector<WallSpec>& walls, const Frame& frame);

}  // namespace kiesel::gui
