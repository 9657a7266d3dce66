// Sphere-volume intersection (porosity) and contact search against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "kiesel/analysis/contact_search.hpp"
#include "kiesel/analysis/sphere_overlap.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/volume.hpp"

namespace kiesel::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

VolumeSpec box(Vec3 lo, Vec3 hi) {
    VolumeSpec v;
    v.shape = VolumeShape::box;
    v.min = lo;
    v.max = hi;
    return v;
}

TEST(SphereOverlap, DiscRectangleAreasAreTheClosedForms) {
    // whole disc, half (one side through the centre), quarter (a corner at the centre)
    EXPECT_NEAR(disc_rectangle_area(1, -2, 2, -2, 2), kPi, 1e-14);
    EXPECT_NEAR(disc_rectangle_area(1, 0, 2, -2, 2), kPi / 2, 1e-14);
    EXPECT_NEAR(disc_rectangle_area(1, 0, 2, 0, 2), kPi / 4, 1e-14);
    // a square inscribed in the disc is all inside: side sqrt(2)
    EXPECT_NEAR(disc_rectangle_area(1, -std::sqrt(0.5), std::sqrt(0.5), -std::sqrt(0.5), std::sqrt(0.5)), 2, 1e-14);
    // a segment: the part above y = 0.5 is acos(0.5) - 0.5 sqrt(0.75)
    EXPECT_NEAR(disc_rectangle_area(1, -2, 2, 0.5, 2), std::acos(0.5) - 0.5 * std::sqrt(0.75), 1e-14);
}

// A mesh volume's cut spheres are sampled (2,048 quasi-random points): against the exact box,
// spheres of radius 1 cut by a face, an edge and a corner at many offsets.
TEST(SphereOverlap, MeshVolumeSamplingErrorIsAFewThousandthsOfTheSphere) {
    const VolumeSpec exact = box({0, 0, 0}, {10, 10, 10});
    VolumeSpec as_mesh;
    as_mesh.shape = VolumeShape::mesh;
    as_mesh.mesh = geometry::make_box(exact.min, exact.max);
    const geometry::Volume mesh(as_mesh);
    const double full = 4.0 / 3.0 * kPi;
    double worst = 0, sum = 0;
    int n = 0;
    for (double u = -0.95; u < 1; u += 0.05)
        for (const Vec3 c : {Vec3{u, 5, 5}, Vec3{u, u, 5}, Vec3{u, u, u}, Vec3{5, 10 + 0.7 * u, 5}}) {
            const double e = (sphere_volume_inside(mesh, c, 1) - sphere_volume_inside(exact, c, 1)) / full;
            worst = std::max(worst, std::abs(e));
            sum += e * e;
            ++n;
        }
    std::printf("mesh sampling: %d spheres, largest error %.2e, rms %.2e of the sphere's volume\n", n, worst,
                std::sqrt(sum / n));
    // Measured: largest 9.3e-3, rms 2.8e-3 (a quasi-random count of an indicator falls like
    // N^(-2/3) for a flat cut). A volume's porosity adds these errors of random sign over its cut
    // spheres only.
    EXPECT_LT(worst, 1.5e-2);
    EXPECT_LT(std::sqrt(sum / n), 4e-3);
    // Spheres the surface does not cut are whole or nothing, exactly.
    EXPECT_EQ(sphere_volume_inside(mesh, {5, 5, 5}, 1), full);
    EXPECT_EQ(sphere_volume_inside(mesh, {5, 5, 11.5}, 1), 0);
}

TEST(SphereOverlap, DiscDiscIsTheLens) {
    EXPECT_NEAR(disc_disc_area(1, 3, 0.5), kPi, 1e-14);  // inside
    EXPECT_EQ(disc_disc_area(1, 1, 2.5), 0);
    // two unit discs d = 1 apart: 2 pi/3 - sqrt(3)/2
    EXPECT_NEAR(disc_disc_area(1, 1, 1), 2 * kPi / 3 - std::sqrt(3.0) / 2, 1e-14);
}

TEST(SphereOverlap, SphereInBoxIsHalfQuarterEighthAtFacesEdgesCorners) {
    const double r = 1e-3, v = 4.0 / 3.0 * kPi * r * r * r;
    const double tol = 1e-10 * v;  // the documented accuracy of the quadrature
    EXPECT_NEAR(sphere_volume_inside(box({0, -1, -1}, {1, 1, 1}), {0, 0, 0}, r), v / 2, tol);
    EXPECT_NEAR(sphere_volume_inside(box({0, 0, -1}, {1, 1, 1}), {0, 0, 0}, r), v / 4, tol);
    EXPECT_NEAR(sphere_volume_inside(box({0, 0, 0}, {1, 1, 1}), {0, 0, 0}, r), v / 8, tol);
    EXPECT_NEAR(sphere_volume_inside(box({-1, -1, -1}, {1, 1, 1}), {0, 0, 0}, r), v, tol);
    // a cap: the part beyond z = r/2 is pi h^2 (3 r - h) / 3 with h = r/2
    const double h = r / 2;
    EXPECT_NEAR(sphere_volume_inside(box({-1, -1, h}, {1, 1, 1}), {0, 0, 0}, r), kPi * h * h * (3 * r - h) / 3, tol);
    // a slab through the sphere off-centre in x and y at once: V(slab) against the sum of its
    // complements (the box cut into 8 boxes at the point (a, b, c) must sum to the whole)
    const Vec3 cut{0.3e-3, -0.45e-3, 0.7e-3};
    double sum = 0;
    for (int m = 0; m < 8; ++m) {
        Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
        for (int d = 0; d < 3; ++d) (m >> d & 1 ? lo : hi)[d] = cut[d];
        sum += sphere_volume_inside(box(lo, hi), {0, 0, 0}, r);
    }
    EXPECT_NEAR(sum, v, tol);
}

TEST(SphereOverlap, SphereInSphereAndCylinderAreTheClosedForms) {
    const double r = 1, v = 4.0 / 3.0 * kPi;
    VolumeSpec s;
    s.shape = VolumeShape::sphere;
    s.center = {1, 0, 0};
    s.radius = 1;
    // two unit spheres one radius apart: the lens 5 pi / 12
    EXPECT_NEAR(sphere_volume_inside(s, {0, 0, 0}, r), 5 * kPi / 12, 1e-12);
    VolumeSpec c;
    c.shape = VolumeShape::cylinder;
    c.base = {0, 0, -5};
    c.axis = {0, 0, 1};
    c.radius = 0.5;
    c.height = 10;
    // a cylinder of radius a through the centre takes (4 pi / 3)(r^3 - (r^2 - a^2)^(3/2))
    EXPECT_NEAR(sphere_volume_inside(c, {0, 0, 0}, r), 4 * kPi / 3 * (1 - std::pow(0.75, 1.5)), 1e-10 * v);
    // the base through the centre, a wide cylinder: the lower half is outside
    c.base = {0, 0, 0};
    c.radius = 5;
    EXPECT_NEAR(sphere_volume_inside(c, {0.2, -0.1, 0}, r), v / 2, 1e-10 * v);
    // half the sphere outside the mantle: a cylinder of huge radius whose mantle passes through
    // the centre is locally a plane
    c.base = {-1e6, 0, -5};
    c.radius = 1e6;
    EXPECT_NEAR(sphere_volume_inside(c, {0, 0, 0}, r), v / 2, 1e-6 * v);
}

TEST(ContactSearch, FindsTheSamePairsAsAllPairs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1e-2), ur(2e-4, 6e-4);
    std::vector<Vec3> x(600);
    std::vector<double> r(600);
    std::vector<std::uint8_t> active(600, 1);
    for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = {u(rng), u(rng), u(rng)};
        r[i] = ur(rng);
    }
    active[5] = 0;
    x[9] = {1, 1, 1};  // far away: clamped into the border cells
    const std::vector<PairContact> found = find_pair_contacts(x, r, active);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j)
            if (active[i] && active[j] && norm(x[j] - x[i]) < r[i] + r[j]) ++expected;
    ASSERT_GT(expected, 100u);
    EXPECT_EQ(found.size(), expected);
    for (const PairContact& p : found) {
        EXPECT_LT(p.i, p.j);
        EXPECT_NEAR(p.overlap, r[p.i] + r[p.j] - norm(x[p.j] - x[p.i]), 1e-15);
    }
}

}  // namespace
}  // namespace kiesel::analysis
