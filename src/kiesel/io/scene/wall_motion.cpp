// A wall's `motion` program (docs/scene.md, "Wall motion"): time intervals, force intervals, a
// servo or free motion, and the wall's reference point (`rotation_center`, a point or `centroid`).
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {
namespace {

// Area-weighted centroid of the mesh's triangles (the vertex mean for a mesh of no area).
Vec3 mesh_centroid(const TriangleMesh& mesh) {
    Vec3 sum{};
    real area = 0;
    for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
        const real ta = 0.5 * norm(cross(b - a, c - a));
        sum += ta * (a + b + c) / 3.0;
        area += ta;
    }
    if (area > 0) return sum / area;
    Vec3 mean{};
    for (const Vec3& v : mesh.vertices) mean += v;
    return mesh.vertices.empty() ? mean : mean / static_cast<real>(mesh.vertices.size());
}

// Area of the mesh's triangles projected on the plane normal to the unit vector `axis`.
real projected_area(const TriangleMesh& mesh, const Vec3& axis) {
    real area = 0;
    for (const auto& t : mesh.triangles) {
        const Vec3 a = mesh.vertices[t[0]];
        area += 0.5 * std::abs(dot(axis, cross(mesh.vertices[t[1]] - a, mesh.vertices[t[2]] - a)));
    }
    return area;
}

}  // namespace

Vec3 Parser::wall_point(const Field& f, const TriangleMesh& mesh) const {
    if (f.node.IsScalar() && f.node.Scalar() == "centroid") return mesh_centroid(mesh);
    if (f.node.IsScalar()) fail(f, "expected a list of 3 numbers or 'centroid', got " + describe(f.node));
    return vec3(f);
}

// x, y, z (or -x, ...) or a vector, made a unit vector.
Vec3 Parser::axis_of(const Field& f) const {
    if (f.node.IsScalar()) {
        const std::string s = f.node.Scalar();
        const std::vector<std::pair<std::string, Vec3>> names = {{"x", {1, 0, 0}},   {"y", {0, 1, 0}},
                                                                 {"z", {0, 0, 1}},   {"-x", {-1, 0, 0}},
                                                                 {"-y", {0, -1, 0}}, {"-z", {0, 0, -1}}};
        for (const auto& [n, v] : names)
            if (s == n) return v;
        fail(f, "expected x, y, z, -x, -y, -z or a list of 3 numbers, got " + describe(f.node));
    }
    const Vec3 v = vec3(f);
    if (!(norm2(v) > 0)) fail(f, "the axis must not be zero");
    return unit_to_rounding(norm2(v)) ? v : v / norm(v);
}

MotionRates Parser::motion_rates(const MapView& m, const WallSpec& w) const {
    MotionRates r;
    if (m.has("velocity")) r.velocity = vec3(m.get("velocity"));
    if (m.has("angular_velocity")) r.angular_velocity = vec3(m.get("angular_velocity"));
    r.rotation_center = m.has("rotation_center") ? wall_point(m.get("rotation_center"), w.mesh) : w.rotation_center;
    return r;
}

// A target: one number, or a list of [time, value] points with non-decreasing times.
TimeTable Parser::time_table(const Field& f) const {
    TimeTable table;
    if (f.node.IsScalar()) {
        table.points.push_back({0.0, number(f)});
        return table;
    }
    const std::vector<Field> items = list(f);
    if (items.empty()) fail(f, "expected a number or a list of [time, value] points, got an empty list");
    for (const Field& item : items) {
        if (!item.node.IsSequence() || item.node.size() != 2)
            fail(item, "expected a [time, value] point, got " + describe(item.node));
        const std::vector<Field> tv = list(item);
        const double t = non_negative(tv[0]);
        if (!table.points.empty() && t < table.points.back().first)
            fail(tv[0], fmt::format("times must not decrease: {} s after {} s", t, table.points.back().first));
        table.points.push_back({t, number(tv[1])});
    }
    return table;
}

void Parser::read_wall_motion(const Field& f, WallSpec& w) const {
    const MapView m = map(f, {"intervals", "force_intervals", "servo", "free"});
    if (m.entries.size() != 1)
        fail(f, "a motion has exactly one of intervals, force_intervals, servo, free (got " +
                    std::to_string(m.entries.size()) + ")");
    const auto& [kind, body] = m.entries.front();
    WallMotion& motion = w.motion;
    if (kind == "intervals") {
        motion.kind = WallMotion::Kind::Intervals;
        double previous_end = 0;
        const std::vector<Field> items = list(body);
        if (items.empty()) fail(body, "give at least one interval");
        for (std::size_t k = 0; k < items.size(); ++k) {
            const MapView im = map(items[k], {"start", "end", "velocity", "angular_velocity", "rotation_center"});
            TimeInterval in;
            in.start = im.has("start") ? non_negative(im.get("start")) : previous_end;
            if (k > 0 && in.start < previous_end)
                fail(im.has("start") ? im.get("start") : items[k],
                     fmt::format("intervals must not overlap: this one starts at {} s, the one before ends at {} s",
                                 in.start, previous_end));
            if (im.has("end")) {
                in.end = number(im.get("end"));
                if (!(in.end > in.start))
                    fail(im.get("end"), fmt::format("must be after the start ({} s), got {} s", in.start, in.end));
            } else if (k + 1 == items.size()) {
                in.end = std::numeric_limits<double>::infinity();
            } else {
                missing(im.get("end"));  // only the last interval may last for ever
            }
            in.rates = motion_rates(im, w);
            motion.intervals.push_back(in);
            previous_end = in.end;
        }
    } else if (kind == "force_intervals") {
        motion.kind = WallMotion::Kind::ForceIntervals;
        const MapView fm = map(body, {"axis", "intervals"});
        motion.force_axis = axis_of(required(fm, "axis"));
        const Field list_f = required(fm, "intervals");
        const std::vector<Field> items = list(list_f);
        if (items.empty()) fail(list_f, "give at least one interval");
        for (std::size_t k = 0; k < items.size(); ++k) {
            const MapView im = map(items[k], {"until", "velocity", "angular_velocity", "rotation_center"});
            ForceInterval in;
            in.rates = motion_rates(im, w);
            if (im.has("until")) {
                const MapView um = map(im.get("until"), {"force_above", "force_below"});
                if (um.entries.size() != 1) fail(im.get("until"), "give exactly one of force_above, force_below");
                const auto& [limit, value] = um.entries.front();
                in.limit = limit == "force_above" ? ForceInterval::Limit::Above : ForceInterval::Limit::Below;
                in.force = number(value);
            } else if (k + 1 < items.size()) {
                fail(items[k], "only the last interval may have no 'until' (the ones after it would never start)");
            }
            motion.force_intervals.push_back(in);
        }
    } else if (kind == "servo") {
        motion.kind = WallMotion::Kind::Servo;
        const MapView sm = map(body, {"axis", "target_force", "target_stress", "gain", "max_speed", "area"});
        ServoMotion& s = motion.servo;
        s.axis = axis_of(required(sm, "axis"));
        if (sm.has("target_force") == sm.has("target_stress"))
            fail(body, "give exactly one of target_force (N) and target_stress (Pa)");
        s.stress = sm.has("target_stress");
        s.target = time_table(sm.get(s.stress ? "target_stress" : "target_force"));
        s.gain = positive(required(sm, "gain"));
        s.max_speed = positive(required(sm, "max_speed"));
        if (sm.has("area")) {
            if (!s.stress) fail(sm.get("area"), "an area is only used with target_stress");
            s.area = positive(sm.get("area"));
        } else if (s.stress) {
            s.area = projected_area(w.mesh, s.axis);
            if (!(s.area > 0)) fail(body, "the wall has no area normal to the axis: give 'area'");
        }
    } else {
        motion.kind = WallMotion::Kind::Free;
        const MapView fm = map(body, {"mass", "translate", "rotation_axis", "moment_of_inertia", "external_force",
                                      "velocity", "angular_velocity"});
        FreeMotion& fr = motion.free;
        fr.mass = positive(required(fm, "mass"));
        if (fm.has("translate")) {
            for (const Field& a : list(fm.get("translate"))) {
                const std::string s = a.node.IsScalar() ? a.node.Scalar() : "";
                if (s != "x" && s != "y" && s != "z") fail(a, "expected x, y or z, got " + describe(a.node));
                const int i = s[0] - 'x';
                if (fr.translate[i]) fail(a, "axis " + s + " is given twice");
                fr.translate[i] = true;
            }
        }
        if (fm.has("rotation_axis")) {
            fr.rotate = true;
            fr.rotation_axis = axis_of(fm.get("rotation_axis"));
            fr.moment_of_inertia = positive(required(fm, "moment_of_inertia"));
            if (fm.has("angular_velocity")) fr.initial_angular_velocity = number(fm.get("angular_velocity"));
        } else {
            for (const char* key : {"moment_of_inertia", "angular_velocity"})
                if (fm.has(key)) fail(fm.get(key), "only used with a rotation_axis");
        }
        if (!fr.rotate && !fr.translate[0] && !fr.translate[1] && !fr.translate[2])
            fail(body, "a free wall needs 'translate' (free axes) or a 'rotation_axis'");
        if (fm.has("external_force")) fr.external_force = vec3(fm.get("external_force"));
        if (fm.has("velocity")) {
            fr.initial_velocity = vec3(fm.get("velocity"));
            for (int a = 0; a < 3; ++a)
                if (!fr.translate[a] && fr.initial_velocity[a] != 0)
                    fail(fm.get("velocity"), fmt::format("component {} is not 0, but the wall is not free along {}", a,
                                                         static_cast<char>('x' + a)));
        }
    }
}

}  // namespace kiesel::io::scene_detail
