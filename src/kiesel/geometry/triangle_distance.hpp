#pragma once
#include "kiesel/core/vec3.hpp"

namespace kiesel::geometry {

// Which part of a triangle holds the closest point to a query point.
enum class Feature : unsigned char { Face = 0, Edge = 1, Vertex = 2 };

struct ClosestPoint {
    Vec3 point;
    Feature feature = Feature::Face;
    // Edge: 0 = (a,b), 1 = (b,c), 2 = (c,a). Vertex: 0 = a, 1 = b, 2 = c.
    unsigned char index = 0;
};

// Closest point of triangle (a, b, c) to p, with the feature it lies on
// (Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the
// vertices, then edges, then the face). Degenerate triangles fall back to
// their edges through the same region tests.
KIESEL_HDI ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const real d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {a, Feature::Vertex, 0};

    const Vec3 bp = p - b;
    const real d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {b, Feature::Vertex, 1};

    const real vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const real v = d1 / (d1 - d3);
        return {a + v * ab, Feature::Edge, 0};
    }

    const Vec3 cp = p - c;
    const real d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {c, Feature::Vertex, 2};

    const real vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const real w = d2 / (d2 - d6);
        return {a + w * ac, Feature::Edge, 2};
    }

    const real va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const real w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), Feature::Edge, 1};
    }

    const real denom = 1.0 / (va + vb + vc);
    const real v = vb * denom, w = vc * denom;
    return {a + ab * v + ac * w, Feature::Face, 0};
}

}  // namespace kiesel::geometry
