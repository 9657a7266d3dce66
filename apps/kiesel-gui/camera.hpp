#pragma once
// The 3D view's camera, without Qt or OpenGL: an orbit camera around a target point (z up, as
// the scenes' gravity), its matrices for the shaders and the ray through a pixel for picking, so
// that the view's geometry is tested without a window (tests/gui/test_gui.cpp).
#include <array>

#include "kiesel/core/vec3.hpp"

namespace kiesel::gui {

// Column-major 4x4 matrix, as glUniformMatrix4fv takes it.
using Mat4 = std::array<float, 16>;

struct Ray {
    Vec3 origin;
    Vec3 direction;  // unit
};

// The views of the toolbar: along an axis, or the isometric one.
enum class StandardView { Front, Back, Left, Right, Top, Bottom, Isometric };

class Camera {
public:
    // Looks at the box [lo, hi] from the current direction, from far enough that all of it shows.
    void fit(const Vec3& lo, const Vec3& hi);
    void set_view(StandardView view);

    // Mouse actions, in pixels of a viewport `height` pixels high.
    void orbit(double dx_pixels, double dy_pixels);
    void pan(double dx_pixels, double dy_pixels, int height);
    void zoom(double factor);  // < 1 moves closer

    Vec3 eye() const;
    Vec3 target() const { return target_; }
    double distance() const { return distance_; }
    double fov_y_radians() const { return fov_y_; }
    Mat4 view_matrix() const;
    Mat4 projection_matrix(double aspect) const;
    // The ray from the eye through pixel (x, y) (origin top left, as Qt's mouse events) of a
    // width x height viewport.
    Ray ray_through(double x, double y, int width, int height) const;
    // Where world point p lands in a width x height viewport (pixels, origin top left); z < 0 when
    // p is behind the eye.
    Vec3 project(const Vec3& p, int width, int height) const;

private:
    void basis(Vec3& forward, Vec3& right, Vec3& up) const;
    double near_plane() const;
    double far_plane() const;

    Vec3 target_{0, 0, 0};
    double distance_ = 1;
    // The viewing direction: yaw about z from +x, pitch above the horizontal (< 0: looking down).
    double yaw_ = 1.5707963267948966;  // the front view: along +y
    double pitch_ = -0.35;
    double fov_y_ = 0.6108652381980153;  // 35 degrees
    double scene_radius_ = 0.5;          // the fitted box's half diagonal: near and far planes
};

}  // namespace kiesel::gui
