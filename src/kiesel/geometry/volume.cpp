#include "kiesel/geometry/volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "kiesel/geometry/triangle_distance.hpp"

namespace kiesel::geometry {

namespace {

constexpr real kPi = 3.14159265358979323846;

std::string point_text(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
    return buf;
}

// Twice the signed area of (a, b, q) in the xy plane, computed from the vertex with the smaller
// index so that the two triangles of a shared edge see exactly opposite values.
real orient_xy(const std::vector<Vec3>& v, std::uint32_t i0, std::uint32_t i1, const Vec3& q) {
    const bool swap = i1 < i0;
    const Vec3& a = v[swap ? i1 : i0];
    const Vec3& b = v[swap ? i0 : i1];
    const real o = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    return swap ? -o : o;
}

// Tie-break for a point on an edge (a -> b) of a counter-clockwise triangle (the rasteriser's
// top-left rule): exactly one of the two directions of an edge counts, so a point on a shared edge
// or vertex of the projection is covered by exactly one triangle on each side of the surface.
bool edge_owns(const Vec3& a, const Vec3& b) {
    const real dy = b.y - a.y, dx = b.x - a.x;
    return dy > 0 || (dy == 0 && dx < 0);
}

}  // namespace

void check_closed(const TriangleMesh& mesh) {
    if (mesh.triangles.empty()) throw std::invalid_argument("the mesh has no triangles");
    std::unordered_map<std::uint64_t, std::uint32_t> uses;
    uses.reserve(mesh.triangles.size() * 2);
    for (const auto& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = t[e], b = t[(e + 1) % 3];
            ++uses[(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b)];
        }
    std::size_t bad = 0;
    std::uint64_t first = 0;
    for (const auto& [key, n] : uses)
        if (n != 2 && (bad++ == 0 || key < first)) first = key;
    if (bad == 0) return;
    const auto a = static_cast<std::uint32_t>(first >> 32), b = static_cast<std::uint32_t>(first);
    throw std::invalid_argument(
        "the mesh is not closed: " + std::to_string(bad) + " of its " + std::to_string(uses.size()) +
        " edges belong to other than two triangles (e.g. the edge " + point_text(mesh.vertices[a]) + " - " +
        point_text(mesh.vertices[b]) + "), so it has no inside; a volume needs a closed (watertight) surface");
}

real enclosed_volume(const TriangleMesh& mesh) {
    real six_v = 0;
    for (const auto& t : mesh.triangles)
        six_v += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
    return std::abs(six_v) / 6;
}

Volume::Volume(const VolumeSpec& spec) : spec_(spec) {
    switch (spec_.shape) {
        case VolumeShape::box:
            for (int i = 0; i < 3; ++i)
                if (!(spec_.max[i] > spec_.min[i]))
                    throw std::invalid_argument("a box needs max > min in every component");
            bounds_ = {spec_.min, spec_.max};
            volume_ = (spec_.max.x - spec_.min.x) * (spec_.max.y - spec_.min.y) * (spec_.max.z - spec_.min.z);
            break;
        case VolumeShape::sphere:
            if (!(spec_.radius > 0)) throw std::invalid_argument("a sphere needs a radius > 0");
            bounds_ = {spec_.center - Vec3{spec_.radius, spec_.radius, spec_.radius},
                       spec_.center + Vec3{spec_.radius, spec_.radius, spec_.radius}};
            volume_ = 4 * kPi / 3 * spec_.radius * spec_.radius * spec_.radius;
            break;
        case VolumeShape::cylinder: {
            if (!(spec_.radius > 0) || !(spec_.height > 0))
                throw std::invalid_argument("a cylinder needs a radius > 0 and a height > 0");
            const real n = norm(spec_.axis);
            if (!(n > 0)) throw std::invalid_argument("a cylinder needs a non-zero axis");
            spec_.axis = spec_.axis / n;
            const Vec3 top = spec_.base + spec_.height * spec_.axis;
            // The discs' extent along axis i: r sqrt(1 - a_i^2).
            Vec3 e;
            for (int i = 0; i < 3; ++i)
                e[i] = spec_.radius * std::sqrt(std::max<real>(0, 1 - spec_.axis[i] * spec_.axis[i]));
            bounds_ = {vmin(spec_.base, top) - e, vmax(spec_.base, top) + e};
            volume_ = kPi * spec_.radius * spec_.radius * spec_.height;
            break;
        }
        case VolumeShape::mesh: {
            check_closed(spec_.mesh);
            bounds_ = bounding_box(spec_.mesh);
            volume_ = enclosed_volume(spec_.mesh);
            if (!(volume_ > 0)) throw std::invalid_argument("the closed mesh encloses no volume");
            const std::size_t n = spec_.mesh.triangles.size();
            const real wx = bounds_.max.x - bounds_.min.x, wy = bounds_.max.y - bounds_.min.y;
            // About two triangles per cell, the cells as square as the bounds allow.
            const real cells = std::max<real>(1, static_cast<real>(n) / 2);
            const real side = std::sqrt(std::max(wx, 1e-300) * std::max(wy, 1e-300) / cells);
            nx_ = std::clamp(static_cast<int>(std::ceil(wx / side)), 1, 4096);
            ny_ = std::clamp(static_cast<int>(std::ceil(wy / side)), 1, 4096);
            cell_x_ = wx > 0 ? wx / nx_ : 1;
            cell_y_ = wy > 0 ? wy / ny_ : 1;
            auto cell_range = [&](const std::array<std::uint32_t, 3>& t, int& i0, int& i1, int& j0, int& j1) {
                real x0 = std::numeric_limits<real>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
                for (std::uint32_t k : t) {
                    const Vec3& v = spec_.mesh.vertices[k];
                    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
                }
                i0 = std::clamp(static_cast<int>((x0 - bounds_.min.x) / cell_x_), 0, nx_ - 1);
                i1 = std::clamp(static_cast<int>((x1 - bounds_.min.x) / cell_x_), 0, nx_ - 1);
                j0 = std::clamp(static_cast<int>((y0 - bounds_.min.y) / cell_y_), 0, ny_ - 1);
                j1 = std::clamp(static_cast<int>((y1 - bounds_.min.y) / cell_y_), 0, ny_ - 1);
            };
            cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
            for (const auto& t : spec_.mesh.triangles) {
                int i0, i1, j0, j1;
                cell_range(t, i0, i1, j0, j1);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i) ++cell_start_[static_cast<std::size_t>(j) * nx_ + i + 1];
            }
            for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
            cell_triangles_.resize(cell_start_.back());
            std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
            for (std::uint32_t k = 0; k < n; ++k) {
                int i0, i1, j0, j1;
                cell_range(spec_.mesh.triangles[k], i0, i1, j0, j1);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i) cell_triangles_[fill[static_cast<std::size_t>(j) * nx_ + i]++] = k;
            }
            break;
        }
    }
}

bool Volume::inside(const Vec3& p) const {
    switch (spec_.shape) {
        case VolumeShape::box:
            return p.x >= spec_.min.x && p.x <= spec_.max.x && p.y >= spec_.min.y && p.y <= spec_.max.y &&
                   p.z >= spec_.min.z && p.z <= spec_.max.z;
        case VolumeShape::sphere:
            return norm2(p - spec_.center) <= spec_.radius * spec_.radius;
        case VolumeShape::cylinder: {
            const Vec3 d = p - spec_.base;
            const real h = dot(d, spec_.axis);
            if (h < 0 || h > spec_.height) return false;
            return norm2(d - h * spec_.axis) <= spec_.radius * spec_.radius;
        }
        case VolumeShape::mesh:
            return inside_mesh(p);
    }
    return false;
}

bool Volume::inside_mesh(const Vec3& p) const {
    if (p.x < bounds_.min.x || p.x > bounds_.max.x || p.y < bounds_.min.y || p.y > bounds_.max.y ||
        p.z < bounds_.min.z || p.z > bounds_.max.z)
        return false;
    const int i = std::clamp(static_cast<int>((p.x - bounds_.min.x) / cell_x_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y - bounds_.min.y) / cell_y_), 0, ny_ - 1);
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    const std::vector<Vec3>& v = spec_.mesh.vertices;
    bool in = false;
    // Parity of the crossings of the ray from p along +z: each crossing of the surface flips it.
    for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        auto t = spec_.mesh.triangles[cell_triangles_[k]];
        const real area = orient_xy(v, t[0], t[1], v[t[2]]);
        if (area == 0) continue;  // seen edge-on from the ray: its neighbours' edges cover the line
        if (area < 0) std::swap(t[1], t[2]);
        real w[3];
        bool covered = true;
        for (int e = 0; e < 3 && covered; ++e) {
            const std::uint32_t a = t[(e + 1) % 3], b = t[(e + 2) % 3];  // the edge opposite vertex e
            w[e] = orient_xy(v, a, b, p);
            covered = w[e] > 0 || (w[e] == 0 && edge_owns(v[a], v[b]));
        }
        if (!covered) continue;
        const real sum = w[0] + w[1] + w[2];
        const real z = (w[0] * v[t[0]].z + w[1] * v[t[1]].z + w[2] * v[t[2]].z) / sum;
        if (z > p.z) in = !in;
    }
    return in;
}

bool Volume::mesh_cuts_sphere(const Vec3& c, real r) const {
    if (spec_.shape != VolumeShape::mesh) return false;
    if (c.x + r < bounds_.min.x || c.x - r > bounds_.max.x || c.y + r < bounds_.min.y || c.y - r > bounds_.max.y ||
        c.z + r < bounds_.min.z || c.z - r > bounds_.max.z)
        return false;
    // The xy cells the sphere's shadow covers hold every triangle that can come within r of c.
    const auto cell = [](real x, real lo, real size, int n) {
        return std::clamp(static_cast<int>((x - lo) / size), 0, n - 1);
    };
    const int i0 = cell(c.x - r, bounds_.min.x, cell_x_, nx_), i1 = cell(c.x + r, bounds_.min.x, cell_x_, nx_);
    const int j0 = cell(c.y - r, bounds_.min.y, cell_y_, ny_), j1 = cell(c.y + r, bounds_.min.y, cell_y_, ny_);
    const std::vector<Vec3>& v = spec_.mesh.vertices;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
            for (std::uint32_t t = cell_start_[k]; t < cell_start_[k + 1]; ++t) {
                const auto& tri = spec_.mesh.triangles[cell_triangles_[t]];
                const Vec3 q = closest_point_on_triangle(c, v[tri[0]], v[tri[1]], v[tri[2]]).point;
                if (norm2(q - c) < r * r) return true;
            }
        }
    return false;
}

}  // namespace kiesel::geometry
