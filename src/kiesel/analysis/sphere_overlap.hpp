#pragma once
#include "kiesel/core/vec3.hpp"
#include "kiesel/core/volume.hpp"
#include "kiesel/geometry/volume.hpp"

namespace kiesel::analysis {

// The volume of the part of the sphere (centre c, radius r) that lies inside `v` [m^3], for the
// porosity of a volume. Sphere in sphere: the closed form of the lens. Sphere in box and in
// cylinder: the integral over slices normal to the z axis (box) or to the cylinder's axis of the
// closed-form area of a disc cut by a rectangle (by a disc), by Gauss-Legendre quadrature in the
// angle z = c + r sin(theta) (which takes the square-root ends away), split where the slice's
// area changes form; a relative error below 1e-10 of the sphere's volume (tested against the
// closed forms of a half and a quarter sphere). Throws std::invalid_argument for a mesh volume (the overload below
// takes one).
double sphere_volume_inside(const VolumeSpec& v, const Vec3& c, double r);

// The same for any analysis volume: for a mesh volume, a sphere the surface does not cut counts
// whole or not at all, as its centre lies; one it cuts by the share of 2,048 quasi-random points
// of the ball that lie inside: an error of at most about 1 % of that sphere's volume, 0.3 % rms
// (a box as a mesh against the exact box, tests/analysis/test_analysis_geometry.cpp).
double sphere_volume_inside(const geometry::Volume& v, const Vec3& c, double r);

// The area of the disc (centre at the origin, radius rho) inside the rectangle [x0, x1] x [y0, y1].
double disc_rectangle_area(double rho, double x0, double x1, double y0, double y1);

// The area common to two discs of radii a and b whose centres lie d apart.
double disc_disc_area(double a, double b, double d);

}  // namespace kiesel::analysis
