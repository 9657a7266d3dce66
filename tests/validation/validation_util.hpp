#pragma once
// Small scene builders and probes shared by the validation tests.
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "backend.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/geometry/triangle_mesh.hpp"
#include "kiesel/sim/simulator.hpp"

namespace kiesel::testing {

inline Material material(const std::string& name, real e, real nu, real rho) {
    Material m;
    m.name = name;
    m.youngs_modulus = e;
    m.poisson_ratio = nu;
    m.density = rho;
    return m;
}

inline ParticleInit sphere(real r, const Vec3& x, const Vec3& v, int mat = 0) {
    ParticleInit p;
    p.radius = p.contact_radius = r;
    p.position = x;
    p.velocity = v;
    p.material = mat;
    return p;
}

inline Scene base_scene(real dt, real end_time) {
    Scene s;
    s.time_step = dt;
    s.end_time = end_time;
    s.save_interval = end_time;
    s.gravity = {0, 0, 0};
    s.detection.auto_skin = false;
    s.detection.skin_factor = 0.2;
    return s;
}

// A square plane z = z0 of half-width L, built as a fan of 4 triangles
// around the centre vertex (0, 0): the diagonals are edges and the centre is
// a vertex shared by 4 triangles, so impacts can hit a facet, an edge or a
// vertex. Normals +z.
inline geometry::TriangleMesh fan_plane(real half_width, real z0) {
    const real l = half_width;
    geometry::TriangleMesh m;
    m.vertices = {{0, 0, z0}, {l, -l, z0}, {l, l, z0}, {-l, l, z0}, {-l, -l, z0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
    return m;
}

inline WallSpec wall(const geometry::TriangleMesh& mesh, int mat) {
    WallSpec w;
    w.name = "wall";
    w.material = mat;
    w.mesh = mesh;
    return w;
}

// Hertz quantities of Chung & Ooi / REFERENCE_CASES.md for a normal impact.
struct HertzImpact {
    real delta_max, force_max, contact_time;
};
inline HertzImpact hertz_impact(real e_star, real r_star, real m_star, real v) {
    HertzImpact h;
    h.delta_max = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
    h.force_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(h.delta_max, 1.5);
    h.contact_time = 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
    return h;
}

inline real sphere_mass(real rho, real r) { return rho * 4.0 / 3.0 * M_PI * r * r * r; }

// Whether two arrays hold the same bytes: the test of "same bits" (results do not depend on the
// thread count, the skin, the search or the engine).
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace kiesel::testing
