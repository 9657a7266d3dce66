// Particle-triangle contacts: closest-point features and the uniqueness
// rule (one contact on a flat or convex surface, several in a concave
// corner), checked through the simulator's contact count.
#include <gtest/gtest.h>

#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/sim/simulator.hpp"

using namespace kiesel;
using geometry::Feature;

namespace {

TEST(ClosestPoint, FeatureRegions) {
    const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
    auto cp = geometry::closest_point_on_triangle({0.2, 0.2, 1}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Face);
    EXPECT_NEAR(cp.point.x, 0.2, 1e-15);
    EXPECT_EQ(cp.point.z, 0.0);
    cp = geometry::closest_point_on_triangle({0.5, -1, 0.3}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Edge);
    EXPECT_EQ(cp.index, 0);
    EXPECT_NEAR(cp.point.x, 0.5, 1e-15);
    cp = geometry::closest_point_on_triangle({1, 1, 0}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Edge);
    EXPECT_EQ(cp.index, 1);
    cp = geometry::closest_point_on_triangle({-1, 0.5, 0}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Edge);
    EXPECT_EQ(cp.index, 2);
    cp = geometry::closest_point_on_triangle({-1, -1, 2}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Vertex);
    EXPECT_EQ(cp.index, 0);
    cp = geometry::closest_point_on_triangle({2, -0.1, 0}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Vertex);
    EXPECT_EQ(cp.index, 1);
    cp = geometry::closest_point_on_triangle({-0.1, 3, 0}, a, b, c);
    EXPECT_EQ(cp.feature, Feature::Vertex);
    EXPECT_EQ(cp.index, 2);
}

// Wall contacts of one sphere placed at x with radius r against a mesh, after one step.
std::uint64_t wall_contacts(const geometry::TriangleMesh& mesh, const Vec3& x, real r) {
    Scene s;
    s.time_step = 1e-7;
    s.end_time = 1e-6;
    s.save_interval = 1e-6;
    s.gravity = {};
    s.materials.push_back({"m", 2500, 1e7, 0.3, {}});
    ParticleInit p;
    p.radius = p.contact_radius = r;
    p.position = x;
    s.particles.push_back(p);
    WallSpec w;
    w.mesh = mesh;
    s.walls.push_back(w);
    sim::Simulator sim(s, {1});
    sim.step();
    return sim.stats().contacts_pw;
}

TEST(WallUniqueness, FlatSubdividedPlaneGivesOneContactEverywhere) {
    const auto plane = geometry::make_plane({0, 0, 0}, {0, 0, 1}, 0.01, 8);  // 128 triangles, 1.25 mm cells
    for (const Vec3 x : {Vec3{0.0001, 0.0002, 0.9e-3}, Vec3{0, 0, 0.9e-3}, Vec3{0.00125, 0.00125, 0.9e-3},
                         Vec3{0.000625, 0.000625, 0.9e-3}, Vec3{0.00125, 0.0003, 0.9e-3}})
        EXPECT_EQ(wall_contacts(plane, x, 1e-3), 1u) << x.x << " " << x.y;
}

TEST(WallUniqueness, ConvexBoxEdgeAndCornerFromOutsideGiveOneContact) {
    // Closed box seen from outside (normals point inwards; contact is two-sided).
    const auto box = geometry::make_box({0, 0, 0}, {0.01, 0.01, 0.01}, false);
    const real r = 1e-3, d = 0.9e-3;                                 // overlaps of 10-22 %: below the blow-up limit
    EXPECT_EQ(wall_contacts(box, {0.005, 0.005, 0.01 + d}, r), 1u);  // top face
    EXPECT_EQ(wall_contacts(box, {0.005, 0.01 + d / 1.5, 0.01 + d / 1.5}, r), 1u);     // outer edge
    EXPECT_EQ(wall_contacts(box, {0.01 + d / 2, 0.01 + d / 2, 0.01 + d / 2}, r), 1u);  // outer corner
    EXPECT_EQ(wall_contacts(box, {0.0, 0.005, 0.01 + d / 1.1}, r), 1u);                // above a top edge
}

TEST(WallUniqueness, ConcaveInnerCornerGivesOneContactPerFace) {
    const auto box = geometry::make_box({0, 0, 0}, {0.01, 0.01, 0.01}, true);
    const real r = 1e-3, d = 0.9e-3;
    EXPECT_EQ(wall_contacts(box, {0.005, 0.005, d}, r), 1u);  // floor
    EXPECT_EQ(wall_contacts(box, {d, 0.005, d}, r), 2u);      // floor + side
    EXPECT_EQ(wall_contacts(box, {d, d, d}, r), 3u);          // inner corner: three faces
    EXPECT_EQ(wall_contacts(box, {0.005, 0.005, 0.02}, r), 0u);
}

TEST(WallUniqueness, SeparateWallsCountSeparately) {
    Scene s;
    s.time_step = 1e-7;
    s.gravity = {};
    s.materials.push_back({"m", 2500, 1e7, 0.3, {}});
    ParticleInit p;
    p.radius = p.contact_radius = 1e-3;
    p.position = {0, 0, 0.9e-3};
    s.particles.push_back(p);
    for (int k = 0; k < 2; ++k) {  // two coincident planes: two bodies, two contacts
        WallSpec w;
        w.mesh = geometry::make_plane({0, 0, 0}, {0, 0, 1}, 0.01, 1);
        s.walls.push_back(w);
    }
    sim::Simulator sim(s, {1});
    sim.step();
    EXPECT_EQ(sim.stats().contacts_pw, 2u);
}

}  // namespace
