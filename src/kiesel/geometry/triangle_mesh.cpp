#include "kiesel/geometry/triangle_mesh.hpp"

#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace kiesel::geometry {

namespace {

// Key of a vertex: its coordinates' bit patterns. Exact equality is what an STL
// file gives us for shared vertices (the same text or the same float), and it
// keeps welding free of tolerances that could merge genuinely distinct points.
struct VertexKey {
    std::uint64_t x, y, z;
    bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        // splitmix64-style mixing: coordinates on a regular grid differ only in a
        // few bits, which a plain xor would collide.
        auto mix = [](std::uint64_t h) {
            h ^= h >> 30;
            h *= 0xbf58476d1ce4e5b9ULL;
            h ^= h >> 27;
            h *= 0x94d049bb133111ebULL;
            return h ^ (h >> 31);
        };
        return static_cast<std::size_t>(mix(k.x ^ mix(k.y ^ mix(k.z))));
    }
};

// +0.0 and -0.0 compare equal but differ in bits; adding +0.0 maps -0.0 to +0.0
// so that "0" and "-0" written by an exporter still weld.
VertexKey key_of(const Vec3& v) {
    return {std::bit_cast<std::uint64_t>(v.x + 0.0), std::bit_cast<std::uint64_t>(v.y + 0.0),
            std::bit_cast<std::uint64_t>(v.z + 0.0)};
}

Vec3 canonical(const Vec3& v) { return {v.x + 0.0, v.y + 0.0, v.z + 0.0}; }

}  // namespace

TriangleMesh weld(const std::vector<std::array<Vec3, 3>>& soup) {
    TriangleMesh mesh;
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> index_of;
    index_of.reserve(soup.size());  // a closed mesh has about half as many vertices as triangles
    mesh.triangles.reserve(soup.size());

    for (const auto& tri : soup) {
        const VertexKey keys[3] = {key_of(tri[0]), key_of(tri[1]), key_of(tri[2])};
        // Degenerate triangles are rejected before their vertices are inserted, so
        // no unreferenced vertex is left behind.
        if (keys[0] == keys[1] || keys[1] == keys[2] || keys[0] == keys[2]) continue;
        if (norm2(cross(tri[1] - tri[0], tri[2] - tri[0])) == 0) continue;

        std::array<std::uint32_t, 3> ids{};
        for (int k = 0; k < 3; ++k) {
            auto [it, inserted] = index_of.try_emplace(keys[k], static_cast<std::uint32_t>(mesh.vertices.size()));
            if (inserted) {
                if (mesh.vertices.size() >= std::numeric_limits<std::uint32_t>::max())
                    throw std::length_error("weld: more than 2^32-1 vertices");
                mesh.vertices.push_back(canonical(tri[k]));
            }
            ids[k] = it->second;
        }
        mesh.triangles.push_back(ids);
    }
    return mesh;
}

void translate(TriangleMesh& mesh, const Vec3& offset) {
    for (auto& v : mesh.vertices) v += offset;
}

void rotate(TriangleMesh& mesh, const Quat& rotation, const Vec3& center) {
    for (auto& v : mesh.vertices) v = center + kiesel::rotate(rotation, v - center);
}

void scale(TriangleMesh& mesh, real factor) {
    for (auto& v : mesh.vertices) v *= factor;
}

Vec3 triangle_normal(const TriangleMesh& mesh, std::size_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    const Vec3 n = cross(mesh.vertices[tri[1]] - a, mesh.vertices[tri[2]] - a);
    const real len = norm(n);
    return len > 0 ? n / len : Vec3{};
}

real triangle_area(const TriangleMesh& mesh, std::size_t t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    return 0.5 * norm(cross(mesh.vertices[tri[1]] - a, mesh.vertices[tri[2]] - a));
}

real surface_area(const TriangleMesh& mesh) {
    real sum = 0;
    for (std::size_t t = 0; t < mesh.size(); ++t) sum += triangle_area(mesh, t);
    return sum;
}

Aabb bounding_box(const TriangleMesh& mesh) {
    constexpr real inf = std::numeric_limits<real>::infinity();
    Aabb box{{inf, inf, inf}, {-inf, -inf, -inf}};
    for (const auto& v : mesh.vertices) {
        box.min = vmin(box.min, v);
        box.max = vmax(box.max, v);
    }
    return box;
}

}  // namespace kiesel::geometry
