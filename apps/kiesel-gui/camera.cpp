#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace kiesel::gui {

namespace {

constexpr double kMaxPitch = 1.5707963267948966 - 1e-4;  // short of the pole, where "up" turns over

Vec3 unit(const Vec3& v) { return v / std::sqrt(dot(v, v)); }

}  // namespace

void Camera::fit(const Vec3& lo, const Vec3& hi) {
    target_ = 0.5 * (lo + hi);
    const Vec3 half = 0.5 * (hi - lo);
    scene_radius_ = std::max(std::sqrt(dot(half, half)), 1e-9);
    // The bounding sphere fills the vertical field of view, with a margin.
    distance_ = 1.1 * scene_radius_ / std::sin(0.5 * fov_y_);
}

void Camera::set_view(StandardView view) {
    constexpr double kHalfPi = 1.5707963267948966;
    switch (view) {
        case StandardView::Front:
            yaw_ = kHalfPi, pitch_ = 0;
            break;  // along +y, x to the right
        case StandardView::Back:
            yaw_ = -kHalfPi, pitch_ = 0;
            break;
        case StandardView::Left:
            yaw_ = 0, pitch_ = 0;
            break;  // along +x
        case StandardView::Right:
            yaw_ = 2 * kHalfPi, pitch_ = 0;
            break;
        case StandardView::Top:
            yaw_ = kHalfPi, pitch_ = -kMaxPitch;
            break;  // down, y up the screen
        case StandardView::Bottom:
            yaw_ = kHalfPi, pitch_ = kMaxPitch;
            break;
        case StandardView::Isometric:
            yaw_ = 0.7853981633974483, pitch_ = -0.6154797086703873;
            break;  // along (1, 1, -1)
    }
}

void Camera::orbit(double dx_pixels, double dy_pixels) {
    yaw_ -= 0.01 * dx_pixels;
    pitch_ = std::clamp(pitch_ - 0.01 * dy_pixels, -kMaxPitch, kMaxPitch);  // drag down: look from higher
}

void Camera::pan(double dx_pixels, double dy_pixels, int height) {
    Vec3 forward, right, up;
    basis(forward, right, up);
    // A pixel at the target's depth spans this many metres, so the point under the mouse follows it.
    const double metres_per_pixel = 2 * distance_ * std::tan(0.5 * fov_y_) / std::max(height, 1);
    target_ = target_ - (dx_pixels * metres_per_pixel) * right + (dy_pixels * metres_per_pixel) * up;
}

void Camera::zoom(double factor) {
    distance_ = std::clamp(distance_ * factor, 1e-3 * scene_radius_, 1e3 * scene_radius_);
}

Vec3 Camera::eye() const {
    // yaw and pitch give the viewing direction (pitch < 0: looking down).
    const Vec3 forward{std::cos(pitch_) * std::cos(yaw_), std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_)};
    return target_ - distance_ * forward;
}

void Camera::basis(Vec3& forward, Vec3& right, Vec3& up) const {
    forward = unit(target_ - eye());
    right = unit(cross(forward, Vec3{0, 0, 1}));
    up = cross(right, forward);
}

double Camera::near_plane() const { return std::max(distance_ - 2 * scene_radius_, 1e-3 * distance_); }
double Camera::far_plane() const { return distance_ + 2 * scene_radius_; }

Mat4 Camera::view_matrix() const {
    Vec3 f, r, u;
    basis(f, r, u);
    const Vec3 e = eye();
    // Rows: right, up, -forward; the translation brings the eye to the origin.
    return {float(r.x),        float(u.x),        float(-f.x),      0,  //
            float(r.y),        float(u.y),        float(-f.y),      0,  //
            float(r.z),        float(u.z),        float(-f.z),      0,  //
            float(-dot(r, e)), float(-dot(u, e)), float(dot(f, e)), 1};
}

Mat4 Camera::projection_matrix(double aspect) const {
    const double n = near_plane(), fa = far_plane();
    const double t = 1 / std::tan(0.5 * fov_y_);
    Mat4 m{};
    m[0] = float(t / aspect);
    m[5] = float(t);
    m[10] = float((fa + n) / (n - fa));
    m[11] = -1;
    m[14] = float(2 * fa * n / (n - fa));
    return m;
}

Ray Camera::ray_through(double x, double y, int width, int height) const {
    Vec3 f, r, u;
    basis(f, r, u);
    const double t = std::tan(0.5 * fov_y_);
    const double aspect = double(width) / std::max(height, 1);
    const double sx = (2 * x / width - 1) * t * aspect;
    const double sy = (1 - 2 * y / height) * t;
    return {eye(), unit(f + sx * r + sy * u)};
}

Vec3 Camera::project(const Vec3& p, int width, int height) const {
    Vec3 f, r, u;
    basis(f, r, u);
    const Vec3 d = p - eye();
    const double z = dot(d, f);
    const double t = std::tan(0.5 * fov_y_);
    const double aspect = double(width) / std::max(height, 1);
    const double sx = dot(d, r) / (z * t * aspect), sy = dot(d, u) / (z * t);
    return {(sx + 1) * 0.5 * width, (1 - sy) * 0.5 * height, z};
}

}  // namespace kiesel::gui
