#include "kiesel/analysis/sphere_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace kiesel::analysis {

namespace {

constexpr double kPi = std::numbers::pi;

// Area of the disc (origin, rho) above the line y = b: a circular segment.
double above(double rho, double b) {
    if (b >= rho) return 0;
    if (b <= -rho) return kPi * rho * rho;
    return rho * rho * std::acos(b / rho) - b * std::sqrt(rho * rho - b * b);
}

// Area of the disc (origin, rho) in the quadrant {x > a, y > b}; negative a or b by reflection:
// {x > a} is the whole minus the mirror image {x > -a}.
double corner(double rho, double a, double b) {
    if (a < 0) return above(rho, b) - corner(rho, -a, b);
    if (b < 0) return above(rho, a) - corner(rho, a, -b);
    if (a * a + b * b >= rho * rho) return 0;
    const double xm = std::sqrt(rho * rho - b * b);
    // integral of sqrt(rho^2 - x^2) - b over x from a to xm
    const auto primitive = [rho](double x) {
        const double s = std::clamp(x / rho, -1.0, 1.0);
        return 0.5 * (x * std::sqrt(std::max(0.0, rho * rho - x * x)) + rho * rho * std::asin(s));
    };
    return primitive(xm) - primitive(a) - b * (xm - a);
}

// 16-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kNodes = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                          0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                          0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kWeights = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                            0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                            0.0622535239386479, 0.0271524594117541};

// Integral over z in [z0, z1] (within the sphere's [-r, r] about its centre) of area(rho(z), z),
// rho = sqrt(r^2 - z^2), with z = r sin(theta), dz = r cos(theta) dtheta; `breaks` are slice
// radii at which area() changes form: the theta range is split there, and in each piece the
// integrand is smooth.
template <class Area>
double integrate_slices(double r, double z0, double z1, const std::vector<double>& rho_breaks, Area area) {
    z0 = std::max(z0, -r);
    z1 = std::min(z1, r);
    if (z1 <= z0) return 0;
    const double t0 = std::asin(std::clamp(z0 / r, -1.0, 1.0)), t1 = std::asin(std::clamp(z1 / r, -1.0, 1.0));
    std::vector<double> cuts{t0, t1, 0.0};
    for (double rho : rho_breaks) {
        if (rho <= 0 || rho >= r) continue;
        const double t = std::acos(rho / r);
        cuts.push_back(t);
        cuts.push_back(-t);
    }
    std::sort(cuts.begin(), cuts.end());
    double sum = 0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double a = std::max(cuts[k], t0), b = std::min(cuts[k + 1], t1);
        if (b <= a) continue;
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        for (std::size_t q = 0; q < kNodes.size(); ++q)
            for (double sign : {-1.0, 1.0}) {
                const double t = mid + sign * half * kNodes[q];
                const double rho = r * std::cos(t);
                sum += kWeights[q] * half * area(rho, r * std::sin(t)) * r * std::cos(t);
            }
    }
    return sum;
}

}  // namespace

double disc_rectangle_area(double rho, double x0, double x1, double y0, double y1) {
    if (rho <= 0 || x1 <= x0 || y1 <= y0) return 0;
    const double a = corner(rho, x0, y0) - corner(rho, x1, y0) - corner(rho, x0, y1) + corner(rho, x1, y1);
    return std::max(0.0, a);
}

double disc_disc_area(double a, double b, double d) {
    if (a <= 0 || b <= 0 || d >= a + b) return 0;
    if (d <= std::abs(a - b)) return kPi * std::min(a, b) * std::min(a, b);
    // The lens is two circular segments cut by the common chord, at x_a from a's centre and
    // d - x_a from b's. Each segment from its height h (R - x) in a form without cancellation, so
    // that a small disc at the rim of a very large one (a particle at a cylinder's mantle) keeps
    // its digits: R^2 (u - sin u) / 2 with u = 4 asin(sqrt(h / 2R)), by its series for small u.
    const auto segment = [](double r, double h) {
        h = std::clamp(h, 0.0, 2 * r);
        const double u = 4 * std::asin(std::min(1.0, std::sqrt(h / (2 * r))));
        const double u3 = u * u * u;
        const double u_minus_sin = u < 1e-2 ? u3 / 6 - u3 * u * u / 120 + u3 * u3 * u / 5040 : u - std::sin(u);
        return 0.5 * r * r * u_minus_sin;
    };
    const double x_a = (a * a + (d - b) * (d + b)) / (2 * d);
    return segment(a, a - x_a) + segment(b, (b - d) + x_a);
}

double sphere_volume_inside(const VolumeSpec& v, const Vec3& c, double r) {
    if (r <= 0) return 0;
    const double full = 4.0 / 3.0 * kPi * r * r * r;
    switch (v.shape) {
        case VolumeShape::sphere: {
            const double big = v.radius, d = norm(c - v.center);
            if (d >= r + big) return 0;
            if (d + r <= big) return full;
            if (d + big <= r) return 4.0 / 3.0 * kPi * big * big * big;
            // the lens of two spheres (radii r, R, centres d apart)
            const double s = r + big - d;
            return kPi * s * s * (d * d + 2 * d * big - 3 * big * big + 2 * d * r + 6 * big * r - 3 * r * r) / (12 * d);
        }
        case VolumeShape::box: {
            const Vec3 lo = v.min - c, hi = v.max - c;  // relative to the sphere's centre
            if (lo.x >= r || lo.y >= r || lo.z >= r || hi.x <= -r || hi.y <= -r || hi.z <= -r) return 0;
            if (lo.x <= -r && lo.y <= -r && lo.z <= -r && hi.x >= r && hi.y >= r && hi.z >= r) return full;
            // the slice's area changes form where its radius reaches a side or a corner
            std::vector<double> breaks;
            for (double x : {lo.x, hi.x}) {
                breaks.push_back(std::abs(x));
                for (double y : {lo.y, hi.y}) breaks.push_back(std::sqrt(x * x + y * y));
            }
            for (double y : {lo.y, hi.y}) breaks.push_back(std::abs(y));
            return integrate_slices(r, lo.z, hi.z, breaks, [&](double rho, double) {
                return disc_rectangle_area(rho, lo.x, hi.x, lo.y, hi.y);
            });
        }
        case VolumeShape::cylinder: {
            const Vec3 axis = v.axis / norm(v.axis);
            const Vec3 rel = c - v.base;
            const double along = dot(rel, axis);        // the sphere centre's height above the base
            const double d = norm(rel - along * axis);  // and its distance from the axis
            if (d >= r + v.radius) return 0;
            const std::vector<double> breaks{std::abs(v.radius - d), v.radius + d};
            return integrate_slices(r, -along, v.height - along, breaks,
                                    [&](double rho, double) { return disc_disc_area(rho, v.radius, d); });
        }
        case VolumeShape::mesh:
            break;
    }
    throw std::invalid_argument(
        "the porosity of a volume given as a mesh is not computed (only box, cylinder, sphere)");
}

namespace {

// kMeshPoints points of the unit ball, quasi-random: Roberts' R3 sequence (the generalised golden
// ratio phi3, the root of x^4 = x + 1), cube points outside the ball skipped. Low discrepancy keeps
// the count's error far below that of a regular lattice, which a plane along its rows cuts by
// whole layers.
constexpr int kMeshPoints = 2048;
const std::vector<Vec3>& unit_ball_points() {
    static const std::vector<Vec3> points = [] {
        const double phi = 1.2207440846057596;
        const double a[3] = {1 / phi, 1 / (phi * phi), 1 / (phi * phi * phi)};
        std::vector<Vec3> p;
        for (long k = 1; static_cast<int>(p.size()) < kMeshPoints; ++k) {
            Vec3 q;
            for (int d = 0; d < 3; ++d) {
                const double u = 0.5 + a[d] * static_cast<double>(k);
                q[d] = 2 * (u - std::floor(u)) - 1;
            }
            if (norm2(q) < 1) p.push_back(q);
        }
        return p;
    }();
    return points;
}

}  // namespace

double sphere_volume_inside(const geometry::Volume& v, const Vec3& c, double r) {
    if (v.spec().shape != VolumeShape::mesh) return sphere_volume_inside(v.spec(), c, r);
    if (r <= 0) return 0;
    const double full = 4.0 / 3.0 * kPi * r * r * r;
    if (!v.mesh_cuts_sphere(c, r)) return v.inside(c) ? full : 0;
    std::size_t in = 0;
    for (const Vec3& q : unit_ball_points()) in += v.inside(c + r * q);
    return full * static_cast<double>(in) / static_cast<double>(unit_ball_points().size());
}

}  // namespace kiesel::analysis
