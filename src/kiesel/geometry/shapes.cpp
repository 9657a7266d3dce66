#include "kiesel/geometry/shapes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace kiesel::geometry {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Vec3 unit_or_throw(const Vec3& v, const char* what) {
    const real len = norm(v);
    if (!finite(v) || !(len > 0)) throw std::invalid_argument(std::string(what) + " must be a finite non-zero vector");
    return v / len;
}

void require_positive(real value, const char* what) {
    if (!std::isfinite(value) || !(value > 0))
        throw std::invalid_argument(std::string(what) + " must be positive and finite, got " + std::to_string(value));
}

// Orthonormal u, v with cross(u, v) == n (n unit). u comes from the coordinate
// axis least aligned with n, so for n = +z it is +x and v is +y: generated
// shapes stay aligned with the axes when the user's input is.
void tangent_basis(const Vec3& n, Vec3& u, Vec3& v) {
    const real ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
    Vec3 a = ax <= ay && ax <= az ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
    u = a - n * dot(a, n);
    u = u / norm(u);
    v = cross(n, u);
}

std::uint32_t idx(std::size_t i) { return static_cast<std::uint32_t>(i); }

}  // namespace

TriangleMesh make_plane(const Vec3& center, const Vec3& normal, real size, int subdivisions) {
    if (!finite(center)) throw std::invalid_argument("make_plane: center must be finite");
    const Vec3 n = unit_or_throw(normal, "make_plane: normal");
    require_positive(size, "make_plane: size");
    // 4096 per side is already 33M triangles; beyond that the int arithmetic
    // below and any sane use case end.
    if (subdivisions < 1 || subdivisions > 4096)
        throw std::invalid_argument("make_plane: subdivisions must be in [1, 4096], got " +
                                    std::to_string(subdivisions));
    Vec3 u, v;
    tangent_basis(n, u, v);

    const int m = subdivisions;
    const std::size_t row = static_cast<std::size_t>(m) + 1;
    TriangleMesh mesh;
    mesh.vertices.reserve(row * row);
    for (int j = 0; j <= m; ++j) {
        const real t = size * (static_cast<real>(j) / m - 0.5);
        for (int i = 0; i <= m; ++i) {
            const real s = size * (static_cast<real>(i) / m - 0.5);
            mesh.vertices.push_back(center + s * u + t * v);
        }
    }
    // Counter-clockwise in (u, v), so the right-hand normal is cross(u, v) = n.
    mesh.triangles.reserve(2 * static_cast<std::size_t>(m) * m);
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < m; ++i) {
            const std::size_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
            mesh.triangles.push_back({idx(a), idx(b), idx(c)});
            mesh.triangles.push_back({idx(a), idx(c), idx(d)});
        }
    }
    return mesh;
}

TriangleMesh make_box(const Vec3& min, const Vec3& max, bool open_top) {
    if (!finite(min) || !finite(max)) throw std::invalid_argument("make_box: corners must be finite");
    if (!(min.x < max.x && min.y < max.y && min.z < max.z))
        throw std::invalid_argument("make_box: min must be below max in x, y and z");

    TriangleMesh mesh;
    // Corner index bit a says whether coordinate a is at max.
    for (int c = 0; c < 8; ++c)
        mesh.vertices.push_back({c & 1 ? max.x : min.x, c & 2 ? max.y : min.y, c & 4 ? max.z : min.z});

    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;  // e_b x e_c = e_a
        for (int side = 0; side < 2; ++side) {
            if (open_top && a == 2 && side == 1) continue;
            auto corner = [&](int in_b, int in_c) { return idx((side << a) | (in_b << b) | (in_c << c)); };
            // Counter-clockwise in (b, c) gives normal +e_a: inward on the min face;
            // the max face takes the reverse order.
            std::array<std::uint32_t, 4> q = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
            if (side == 1) std::swap(q[1], q[3]);
            mesh.triangles.push_back({q[0], q[1], q[2]});
            mesh.triangles.push_back({q[0], q[2], q[3]});
        }
    }
    return mesh;
}

TriangleMesh make_cylinder(const Vec3& base, const Vec3& axis, real radius, real height, int segments, bool bottom_cap,
                           bool top_cap) {
    if (!finite(base)) throw std::invalid_argument("make_cylinder: base must be finite");
    const Vec3 w = unit_or_throw(axis, "make_cylinder: axis");
    require_positive(radius, "make_cylinder: radius");
    require_positive(height, "make_cylinder: height");
    if (segments < 3 || segments > (1 << 24))
        throw std::invalid_argument("make_cylinder: segments must be in [3, 2^24], got " + std::to_string(segments));
    Vec3 u, v;
    tangent_basis(w, u, v);

    const std::size_t n = static_cast<std::size_t>(segments);
    const Vec3 top = base + height * w;
    TriangleMesh mesh;
    mesh.vertices.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
        const real phi = 2 * std::numbers::pi * static_cast<real>(k) / static_cast<real>(n);
        const Vec3 r = radius * (std::cos(phi) * u + std::sin(phi) * v);
        mesh.vertices[k] = base + r;
        mesh.vertices[n + k] = top + r;
    }

    // Side: quad (b_k, b_k1, t_k1, t_k) ordered clockwise seen from outside, so
    // the right-hand normal points to the axis.
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1) % n;
        mesh.triangles.push_back({idx(k), idx(n + k1), idx(k1)});
        mesh.triangles.push_back({idx(k), idx(n + k), idx(n + k1)});
    }
    if (bottom_cap) {  // inward = +axis
        const std::uint32_t c = idx(mesh.vertices.size());
        mesh.vertices.push_back(base);
        for (std::size_t k = 0; k < n; ++k) mesh.triangles.push_back({c, idx(k), idx((k + 1) % n)});
    }
    if (top_cap) {  // inward = -axis
        const std::uint32_t c = idx(mesh.vertices.size());
        mesh.vertices.push_back(top);
        for (std::size_t k = 0; k < n; ++k) mesh.triangles.push_back({c, idx(n + (k + 1) % n), idx(n + k)});
    }
    return mesh;
}

}  // namespace kiesel::geometry
