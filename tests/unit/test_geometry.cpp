#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/triangle_mesh.hpp"

namespace kiesel::geometry {
namespace {

Vec3 centroid(const TriangleMesh& m, std::size_t t) {
    const auto& tri = m.triangles[t];
    return (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
}

// Every triangle references valid, distinct vertices and every vertex is used.
void expect_valid_indexed(const TriangleMesh& m) {
    std::vector<int> used(m.vertices.size(), 0);
    for (const auto& tri : m.triangles) {
        for (auto i : tri) {
            ASSERT_LT(i, m.vertices.size());
            used[i] = 1;
        }
        EXPECT_NE(tri[0], tri[1]);
        EXPECT_NE(tri[1], tri[2]);
        EXPECT_NE(tri[0], tri[2]);
    }
    for (std::size_t i = 0; i < used.size(); ++i) EXPECT_TRUE(used[i]) << "vertex " << i << " unused";
}

// Each undirected edge of a closed, consistently oriented surface is used once in
// each direction; an open surface has boundary edges used once.
std::size_t count_edges_used_once(const TriangleMesh& m, bool& consistent) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& tri : m.triangles)
        for (int k = 0; k < 3; ++k) ++directed[{tri[k], tri[(k + 1) % 3]}];
    consistent = true;
    std::size_t boundary = 0;
    for (const auto& [e, n] : directed) {
        if (n != 1) consistent = false;
        if (!directed.count({e.second, e.first})) ++boundary;
    }
    return boundary;
}

TEST(Weld, MergesSharedVerticesInFirstSeenOrder) {
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0}, d{0, 1, 0};
    const TriangleMesh m = weld({{a, b, c}, {a, c, d}});
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.vertices[0], a);
    EXPECT_EQ(m.vertices[1], b);
    EXPECT_EQ(m.vertices[2], c);
    EXPECT_EQ(m.vertices[3], d);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
}

TEST(Weld, DropsDegenerateTrianglesWithoutLeavingUnusedVertices) {
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0};
    const TriangleMesh m = weld({{a, a, b},                              // repeated vertex
                                 {Vec3{5, 5, 5}, {6, 6, 6}, {7, 7, 7}},  // collinear: zero area
                                 {a, b, c}});
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m.vertices.size(), 3u);
    EXPECT_TRUE(weld({}).triangles.empty());
}

TEST(Weld, NegativeZeroWeldsWithPositiveZero) {
    const TriangleMesh m = weld({{Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {Vec3{-0.0, -0.0, 0}, {0, 1, 0}, {-1, 0, 0}}});
    EXPECT_EQ(m.vertices.size(), 4u);
}

TEST(Weld, BoxSoupHas8VerticesAnd12Triangles) {
    // Unweld a generated box into a soup (as an STL file would store it), then weld again.
    const TriangleMesh box = make_box({0, 0, 0}, {1, 2, 3});
    std::vector<std::array<Vec3, 3>> soup;
    for (const auto& tri : box.triangles)
        soup.push_back({box.vertices[tri[0]], box.vertices[tri[1]], box.vertices[tri[2]]});
    ASSERT_EQ(soup.size(), 12u);
    const TriangleMesh m = weld(soup);
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_EQ(m.size(), 12u);
    bool consistent = false;
    EXPECT_EQ(count_edges_used_once(m, consistent), 0u);  // closed: shared edges found
    EXPECT_TRUE(consistent);
}

TEST(MeshTransforms, TranslateRotateScaleAndBounds) {
    TriangleMesh m = make_box({0, 0, 0}, {1, 2, 3});
    translate(m, {1, 1, 1});
    Aabb b = bounding_box(m);
    EXPECT_EQ(b.min, (Vec3{1, 1, 1}));
    EXPECT_EQ(b.max, (Vec3{2, 3, 4}));
    scale(m, 2.0);
    b = bounding_box(m);
    EXPECT_EQ(b.min, (Vec3{2, 2, 2}));
    EXPECT_EQ(b.max, (Vec3{4, 6, 8}));
    const real area = surface_area(m);
    rotate(m, from_rotation_vector({0, 0, std::numbers::pi / 2}), {2, 2, 2});  // 90 degrees about z
    b = bounding_box(m);
    EXPECT_NEAR(b.min.x, -2, 1e-12);
    EXPECT_NEAR(b.max.x, 2, 1e-12);
    EXPECT_NEAR(b.min.y, 2, 1e-12);
    EXPECT_NEAR(b.max.y, 4, 1e-12);
    EXPECT_NEAR(surface_area(m), area, 1e-12 * area);
}

TEST(MakePlane, CountsNormalAreaAndVertices) {
    for (int n : {1, 2, 5}) {
        const Vec3 center{1, -2, 3};
        const Vec3 normal{1, 2, -2};  // not unit on purpose
        const Vec3 unit = normal / norm(normal);
        const TriangleMesh m = make_plane(center, normal, 4.0, n);
        EXPECT_EQ(m.size(), static_cast<std::size_t>(2 * n * n));
        EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
        expect_valid_indexed(m);
        for (std::size_t t = 0; t < m.size(); ++t) {
            const Vec3 tn = triangle_normal(m, t);
            EXPECT_NEAR(dot(tn, unit), 1.0, 1e-12);
        }
        for (const auto& v : m.vertices) {
            EXPECT_NEAR(dot(v - center, unit), 0.0, 1e-12);  // on the plane
            // inside the square: both in-plane coordinates within size/2 (corners at distance size/sqrt(2))
            EXPECT_LE(norm(v - center), 2.0 * std::sqrt(2.0) + 1e-12);
        }
        EXPECT_NEAR(surface_area(m), 16.0, 1e-12);
        bool consistent = false;
        EXPECT_EQ(count_edges_used_once(m, consistent), static_cast<std::size_t>(4 * n));  // only the rim
        EXPECT_TRUE(consistent);
    }
}

TEST(MakePlane, AxisAlignedStaysAxisAligned) {
    const TriangleMesh m = make_plane({0, 0, 0}, {0, 0, 1}, 2.0);
    const Aabb b = bounding_box(m);
    EXPECT_EQ(b.min, (Vec3{-1, -1, 0}));
    EXPECT_EQ(b.max, (Vec3{1, 1, 0}));
}

TEST(MakeBox, CountsInwardNormalsSurfacesArea) {
    const Vec3 lo{-1, 0, 2}, hi{3, 1, 5};
    const Vec3 mid = 0.5 * (lo + hi);
    for (bool open_top : {false, true}) {
        const TriangleMesh m = make_box(lo, hi, open_top);
        EXPECT_EQ(m.size(), open_top ? 10u : 12u);
        EXPECT_EQ(m.vertices.size(), 8u);
        expect_valid_indexed(m);
        for (std::size_t t = 0; t < m.size(); ++t) {
            EXPECT_GT(dot(triangle_normal(m, t), mid - centroid(m, t)), 0.0) << "triangle " << t;
            // each triangle lies in one face plane: its normal is a coordinate axis
            const Vec3 n = triangle_normal(m, t);
            EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-15);
            if (open_top) {
                EXPECT_LT(centroid(m, t).z, hi.z);
            }
        }
        for (const auto& v : m.vertices) {
            EXPECT_TRUE(v.x == lo.x || v.x == hi.x);
            EXPECT_TRUE(v.y == lo.y || v.y == hi.y);
            EXPECT_TRUE(v.z == lo.z || v.z == hi.z);
        }
        const real dx = 4, dy = 1, dz = 3;
        const real area = 2 * (dx * dy + dy * dz + dx * dz) - (open_top ? dx * dy : 0);
        EXPECT_NEAR(surface_area(m), area, 1e-12);
        bool consistent = false;
        EXPECT_EQ(count_edges_used_once(m, consistent), open_top ? 4u : 0u);
        EXPECT_TRUE(consistent);
    }
}

TEST(MakeCylinder, CountsInwardNormalsSurfacesArea) {
    const Vec3 base{1, 2, 3};
    const Vec3 axis{0, 1, 1};  // oblique, not unit
    const Vec3 w = axis / norm(axis);
    const real r = 0.5, h = 2.0;
    for (int n : {3, 7, 48}) {
        for (int caps = 0; caps < 4; ++caps) {
            const bool bottom = caps & 1, top = caps & 2;
            const TriangleMesh m = make_cylinder(base, axis, r, h, n, bottom, top);
            const std::size_t expected = 2 * n + (bottom ? n : 0) + (top ? n : 0);
            EXPECT_EQ(m.size(), expected);
            EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(2 * n + bottom + top));
            expect_valid_indexed(m);

            for (const auto& v : m.vertices) {
                const real along = dot(v - base, w);
                const real radial = norm((v - base) - along * w);
                EXPECT_TRUE(std::abs(along) < 1e-12 || std::abs(along - h) < 1e-12) << along;
                EXPECT_TRUE(std::abs(radial - r) < 1e-12 || radial < 1e-12) << radial;  // rim or cap centre
            }
            for (std::size_t t = 0; t < m.size(); ++t) {
                const Vec3 c = centroid(m, t);
                const real along = dot(c - base, w);
                const Vec3 to_axis = (base + along * w) - c;
                const Vec3 nt = triangle_normal(m, t);
                const bool is_cap = std::abs(std::abs(dot(nt, w)) - 1.0) < 1e-12;
                if (is_cap) {
                    // bottom cap normal +w, top cap normal -w: both toward the inside
                    EXPECT_GT(dot(nt, (base + 0.5 * h * w) - c), 0.0);
                } else {
                    EXPECT_NEAR(dot(nt, w), 0.0, 1e-12);
                    EXPECT_GT(dot(nt, to_axis), 0.0) << "side triangle " << t << " points outward";
                }
            }
            // exact area of the polygonal prism: n rectangles of chord width, plus n-gon caps
            const real chord = 2 * r * std::sin(std::numbers::pi / n);
            const real cap = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
            const real area = n * chord * h + (bottom ? cap : 0) + (top ? cap : 0);
            EXPECT_NEAR(surface_area(m), area, 1e-12 * area);

            bool consistent = false;
            const std::size_t rim = static_cast<std::size_t>(n) * ((bottom ? 0 : 1) + (top ? 0 : 1));
            EXPECT_EQ(count_edges_used_once(m, consistent), rim);
            EXPECT_TRUE(consistent);
        }
    }
    // many segments approach the analytic 2 pi r h
    const TriangleMesh fine = make_cylinder(base, axis, r, h, 1000, false, false);
    EXPECT_NEAR(surface_area(fine), 2 * std::numbers::pi * r * h, 1e-4);
}

TEST(Shapes, InvalidArgumentsThrow) {
    EXPECT_THROW(make_plane({0, 0, 0}, {0, 0, 1}, 0.0), std::invalid_argument);
    EXPECT_THROW(make_plane({0, 0, 0}, {0, 0, 1}, -1.0), std::invalid_argument);
    EXPECT_THROW(make_plane({0, 0, 0}, {0, 0, 1}, NAN), std::invalid_argument);
    EXPECT_THROW(make_plane({0, 0, 0}, {0, 0, 0}, 1.0), std::invalid_argument);
    EXPECT_THROW(make_plane({0, 0, 0}, {0, 0, 1}, 1.0, 0), std::invalid_argument);
    EXPECT_THROW(make_box({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
    EXPECT_THROW(make_box({0, 0, 0}, {1, 1, -1}), std::invalid_argument);
    EXPECT_THROW(make_box({0, 0, 0}, {INFINITY, 1, 1}), std::invalid_argument);
    EXPECT_THROW(make_cylinder({0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2, true, true), std::invalid_argument);
    EXPECT_THROW(make_cylinder({0, 0, 0}, {0, 0, 0}, 1.0, 1.0, 8, true, true), std::invalid_argument);
    EXPECT_THROW(make_cylinder({0, 0, 0}, {0, 0, 1}, 0.0, 1.0, 8, true, true), std::invalid_argument);
    EXPECT_THROW(make_cylinder({0, 0, 0}, {0, 0, 1}, 1.0, -1.0, 8, true, true), std::invalid_argument);
    try {
        make_cylinder({0, 0, 0}, {0, 0, 1}, 1.0, 1.0, 2, false, false);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kiesel::geometry
