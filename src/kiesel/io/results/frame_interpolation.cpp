#include "kiesel/io/results/frame_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace kiesel::io {

namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double s) { return a + (b - a) * s; }

// Normalised lerp on the shorter arc: b is flipped when a . b < 0.
Quat nlerp(const Quat& a, Quat b, double s) {
    if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0) b = {-b.w, -b.x, -b.y, -b.z};
    const Quat q{a.w + (b.w - a.w) * s, a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s, a.z + (b.z - a.z) * s};
    const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    return n2 > 0 ? normalized(q) : a;  // only exactly opposite inputs give zero, which the flip rules out
}

template <class T, class F>
std::vector<T> blend(const std::vector<T>& a, const std::vector<T>& b, F f) {
    std::vector<T> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) out[i] = f(a[i], b[i]);
    return out;
}

}  // namespace

Frame interpolate_between(const Frame& a, const Frame& b, double t) {
    const std::size_t n = a.position.size();
    // Each array has n entries in both frames, or none in either (a frame read in part:
    // ResultsReader::read_frame(k, datasets)), which stays empty.
    const auto same = [n](const auto& x, const auto& y) {
        return x.size() == y.size() && (x.size() == n || x.empty());
    };
    if (b.position.size() != n || !same(a.velocity, b.velocity) || !same(a.angular_velocity, b.angular_velocity) ||
        !same(a.force, b.force) || !same(a.torque, b.torque) || !same(a.orientation, b.orientation) ||
        !same(a.active, b.active) || a.walls.size() != b.walls.size())
        throw std::invalid_argument("interpolate_between: the two frames differ in size");
    const double s = (t - a.time) / (b.time - a.time);
    const auto vec = [s](const Vec3& x, const Vec3& y) { return lerp(x, y, s); };
    Frame f;
    f.time = t;
    const double step = static_cast<double>(a.step) + s * (static_cast<double>(b.step) - static_cast<double>(a.step));
    f.step = static_cast<std::uint64_t>(std::llround(std::max(0.0, step)));
    f.position = blend(a.position, b.position, vec);
    f.velocity = blend(a.velocity, b.velocity, vec);
    f.angular_velocity = blend(a.angular_velocity, b.angular_velocity, vec);
    f.force = blend(a.force, b.force, vec);
    f.torque = blend(a.torque, b.torque, vec);
    f.orientation = blend(a.orientation, b.orientation, [s](const Quat& x, const Quat& y) { return nlerp(x, y, s); });
    if (a.temperature.size() == n && b.temperature.size() == n)
        f.temperature = blend(a.temperature, b.temperature, [s](double x, double y) { return x + (y - x) * s; });
    f.active = blend(a.active, b.active,
                     [](std::uint8_t x, std::uint8_t y) { return static_cast<std::uint8_t>(x != 0 && y != 0); });
    f.walls = blend(a.walls, b.walls, [s](const WallState& x, const WallState& y) {
        WallState w;
        w.offset = lerp(x.offset, y.offset, s);
        w.rotation = nlerp(x.rotation, y.rotation, s);
        w.velocity = lerp(x.velocity, y.velocity, s);
        w.angular_velocity = lerp(x.angular_velocity, y.angular_velocity, s);
        w.force = lerp(x.force, y.force, s);
        w.torque = lerp(x.torque, y.torque, s);
        const WallState& nearer = s < 0.5 ? x : y;  // a state, not a quantity to blend
        w.motion_interval = nearer.motion_interval;
        w.motion_interval_start = nearer.motion_interval_start;
        return w;
    });
    const Frame& nearer = s < 0.5 ? a : b;
    f.contacts_pp = nearer.contacts_pp;
    f.contacts_pw = nearer.contacts_pw;
    // Bonds (where both frames have the same ones): force and strain like the particle forces; the
    // state (moments, broken) is not a quantity to blend, it is the nearer frame's like the counts.
    const std::size_t bonds = a.bond_state.size();
    if (b.bond_state.size() == bonds && a.bond_force.size() == bonds && b.bond_force.size() == bonds &&
        a.bond_strain.size() == bonds && b.bond_strain.size() == bonds) {
        f.bond_state = nearer.bond_state;
        f.bond_force = blend(a.bond_force, b.bond_force, vec);
        f.bond_strain = blend(a.bond_strain, b.bond_strain, [s](double x, double y) { return x + (y - x) * s; });
    }
    return f;  // history stays invalid: there is no contact history between saves
}

Frame interpolate_frame(const ResultsReader& results, double t) {
    const std::vector<double> times = results.times();
    if (times.empty()) throw std::out_of_range(results.path() + ": no frames to interpolate between");
    if (!(t >= times.front() && t <= times.back()))
        throw std::out_of_range(results.path() + ": t = " + std::to_string(t) + " s is outside the saved range " +
                                std::to_string(times.front()) + " .. " + std::to_string(times.back()) + " s");
    // First frame with time >= t: equal means exactly saved.
    const auto it = std::lower_bound(times.begin(), times.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - times.begin());
    if (*it == t) return results.read_frame(k);
    return interpolate_between(results.read_frame(k - 1), results.read_frame(k), t);
}

}  // namespace kiesel::io
