// Sphere-volume intersection (porosity) and contact search against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kiesel/analysis/contact_search.hpp"
#include "kiesel/analysis/sphere_overlap.hpp"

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
