#pragma once
#include <array>
#include <cstdint>
#include <type_traits>

#include "kiesel/core/periodic_box.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::contact {

// One candidate contact of a particle with a wall triangle.
struct WallTouch {
    std::uint32_t slot;      // index in the particle's wall list
    std::uint32_t triangle;  // global triangle id
    Vec3 point;              // closest point on the triangle
    real distance;           // from the particle centre to `point`
    geometry::Feature feature;
    std::uint32_t feature_vertices[2];  // global vertex ids of the edge / vertex (second unused for a vertex)
    bool kept;
};

// Fills `t` if the particle (centre p, radius r) overlaps triangle `tri`.
KIESEL_HDI bool touch_triangle(const Vec3& p, real r, const Vec3* vertices, const std::array<std::uint32_t, 3>& tri,
                               WallTouch& t) {
    const geometry::ClosestPoint cp =
        geometry::closest_point_on_triangle(p, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    const real d2 = norm2(p - cp.point);
    if (d2 >= r * r) return false;
    t.point = cp.point;
    t.distance = sqrt(d2);
    t.feature = cp.feature;
    if (cp.feature == geometry::Feature::Edge) {
        t.feature_vertices[0] = tri[cp.index];
        t.feature_vertices[1] = tri[(cp.index + 1) % 3];
    } else {
        t.feature_vertices[0] = t.feature_vertices[1] = tri[cp.index];
    }
    return true;
}

KIESEL_HDI bool triangle_has_vertex(const std::array<std::uint32_t, 3>& tri, std::uint32_t v) {
    return tri[0] == v || tri[1] == v || tri[2] == v;
}

// Uniqueness rule: a sphere touching a flat or convex part of a mesh feels
// one contact. Face contacts always count. An edge or vertex contact is a
// true contact only if it is a local minimum of the distance over the
// surface: it is dropped when a triangle sharing a vertex with that feature
// reaches closer, and when the same point is seen from several triangles,
// only a face or else the lowest triangle id keeps it. Distinct points at
// equal distance (a concave corner) remain distinct contacts.
KIESEL_HDI void apply_uniqueness_rule(WallTouch* touches, int count, const std::array<std::uint32_t, 3>* triangles,
                                      real tolerance) {
    for (int a = 0; a < count; ++a) {
        WallTouch& t = touches[a];
        t.kept = true;
        if (t.feature == geometry::Feature::Face) continue;
        for (int b = 0; b < count && t.kept; ++b) {
            if (b == a) continue;
            const WallTouch& o = touches[b];
            const auto& tri = triangles[o.triangle];
            if (!triangle_has_vertex(tri, t.feature_vertices[0]) && !triangle_has_vertex(tri, t.feature_vertices[1]))
                continue;
            if (o.distance < t.distance - tolerance) {
                t.kept = false;
            } else if (norm2(o.point - t.point) <= tolerance * tolerance &&
                       (o.feature == geometry::Feature::Face || o.triangle < t.triangle)) {
                t.kept = false;  // the same point seen from another triangle
            }
        }
    }
}

// Overlap of the physical sphere (radius r) with the wall at a touch (< 0: apart).
KIESEL_HDI real wall_overlap(const WallTouch& t, real r) { return r - t.distance; }

// Contact state of a particle with a wall point. The arm runs from the
// centre to the wall surface; overlap = r - distance (< 0 while apart).
KIESEL_HDI models::ContactState wall_contact_state(const WallTouch& t, const Vec3& p, const Vec3& v, const Vec3& w,
                                                   real r, real m, const Vec3& wall_velocity,
                                                   const Vec3& wall_angular_velocity, const Vec3& face_normal) {
    models::ContactState c;
    c.normal = t.distance > 1e-12 * r ? (p - t.point) * (1 / t.distance) : face_normal;
    c.overlap = wall_overlap(t, r);
    c.arm_i = t.distance;
    c.rel_velocity = v - c.arm_i * cross(w, c.normal) - wall_velocity;
    c.rel_angular_velocity = w - wall_angular_velocity;
    c.r_eff = r;
    c.m_eff = m;
    c.radius_i = r;
    c.radius_j = 0;  // a wall: arm_j and mass_j stay 0
    c.mass_i = m;
    return c;
}

}  // namespace kiesel::contact

namespace kiesel::contact {

// Raw views of the walls for the per-particle contact routine (host or device memory).
struct WallGeometryView {
    const Vec3* vertices;
    const std::array<std::uint32_t, 3>* triangles;
    const Vec3* normals;        // unit triangle normals
    const real* plane_offsets;  // n . x of each triangle's plane
    const std::uint32_t* triangle_wall;
    const std::int32_t* wall_material;
    const Vec3* wall_velocity;
    const Vec3* wall_angular_velocity;
    const Vec3* wall_centre;  // rotation centre now
};

// ---- walls across periodic faces (docs/scene.md "Periodic boundaries") ----
// Open runs take the tag NoWallImages: the routines below are then what they were.
struct NoWallImages {};

// A particle touches each wall triangle at the image nearest to it (the triangle shifted by
// n L along the periodic axes, n whole numbers; the image moves at n dL/dt on top of the wall's
// velocity). A wall at least as long as the period along an axis (bit a of `span`, per wall)
// overlaps its own images there: only its part inside the box [lo, lo + L) acts along that axis,
// so that each point of the periodic surface acts once (a drum's cylinder a little longer than
// the period is the infinite cylinder). The Lees-Edwards gradient axis takes no images: walls
// near those faces are refused when the scene is read.
struct WallImages {
    PeriodicBox box;
    const std::uint8_t* span;          // per wall
    std::uint8_t axes[3] = {0, 0, 0};  // 1: the walls have images along this axis
};

// A touch at an image: `point` is where the particle sees it (on the image), `wall_point` the
// same point on the wall itself, `shift` = point - wall_point as whole periods.
struct PeriodicWallTouch : WallTouch {
    Vec3 shift;
    Vec3 wall_point;
    Vec3 image_velocity;  // m/s, the image's velocity on top of the wall's
};

template <class Images>
using WallTouchOf = std::conditional_t<std::is_same_v<Images, NoWallImages>, WallTouch, PeriodicWallTouch>;

KIESEL_HDI const Vec3& wall_point(const WallTouch& t) { return t.point; }
KIESEL_HDI const Vec3& wall_point(const PeriodicWallTouch& t) { return t.wall_point; }
KIESEL_HDI Vec3 image_velocity(const WallTouch&) { return Vec3{}; }
KIESEL_HDI Vec3 image_velocity(const PeriodicWallTouch& t) { return t.image_velocity; }

// The touch of the particle (centre x, contact radius `range`) with the nearest image of
// triangle `tri` that it reaches, if any: every image whose bounds come within `range` is
// tried (at most two per axis, as range < L / 2), and the nearest one kept (the first of equals).
KIESEL_HDI bool nearest_image_touch(const Vec3& x, real range, const WallGeometryView& g, std::uint32_t tri,
                                    const WallImages& im, PeriodicWallTouch& out) {
    const auto& t = g.triangles[tri];
    const Vec3 a = g.vertices[t[0]], b = g.vertices[t[1]], c = g.vertices[t[2]];
    const std::uint8_t span = im.span[g.triangle_wall[tri]];
    int first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
        if (!im.axes[d]) continue;
        const real l = im.box.length[d];
        real lo = fmin(fmin(a[d], b[d]), c[d]), hi = fmax(fmax(a[d], b[d]), c[d]);
        if ((span >> d) & 1) {
            lo = fmax(lo, im.box.lo[d]);
            hi = fmin(hi, im.box.lo[d] + l);
            if (lo > hi) return false;  // the triangle lies beyond the part of its wall that acts
        }
        first[d] = static_cast<int>(ceil((x[d] - hi - range) / l));
        last[d] = static_cast<int>(floor((x[d] - lo + range) / l));
        if (first[d] > last[d]) return false;
    }
    bool found = false;
    int n[3];
    for (n[2] = first[2]; n[2] <= last[2]; ++n[2])
        for (n[1] = first[1]; n[1] <= last[1]; ++n[1])
            for (n[0] = first[0]; n[0] <= last[0]; ++n[0]) {
                Vec3 shift{}, image_v{};
                for (int d = 0; d < 3; ++d)
                    if (im.axes[d]) {
                        shift[d] = n[d] * im.box.length[d];
                        image_v[d] = n[d] * im.box.length_rate[d];
                    }
                const Vec3 xs = x - shift;  // the particle against the wall itself
                if (fabs(dot(g.normals[tri], xs) - g.plane_offsets[tri]) >= range) continue;
                PeriodicWallTouch wt;
                if (!touch_triangle(xs, range, g.vertices, t, wt)) continue;
                bool acts = true;
                for (int d = 0; d < 3; ++d)
                    if (im.axes[d] && ((span >> d) & 1))
                        acts = acts && wt.point[d] >= im.box.lo[d] && wt.point[d] < im.box.lo[d] + im.box.length[d];
                if (!acts || (found && !(wt.distance < out.distance))) continue;
                wt.shift = shift;
                wt.image_velocity = image_v;
                out = wt;
                found = true;
            }
    if (found) {
        out.wall_point = out.point;
        out.point = out.wall_point + out.shift;
    }
    return found;
}

// The uniqueness rule (apply_uniqueness_rule) for touches at images: two triangles are
// neighbours when their images share a vertex position (not an id: a mesh that spans the period
// meets its own image at a seam), or when the other triangle holds the touch point (a seam whose
// vertices do not match).
KIESEL_HDI void apply_uniqueness_rule(PeriodicWallTouch* touches, int count, const WallGeometryView& g,
                                      real tolerance) {
    const real tol2 = tolerance * tolerance;
    for (int a = 0; a < count; ++a) {
        PeriodicWallTouch& t = touches[a];
        t.kept = true;
        if (t.feature == geometry::Feature::Face) continue;
        const Vec3 f0 = g.vertices[t.feature_vertices[0]] + t.shift, f1 = g.vertices[t.feature_vertices[1]] + t.shift;
        for (int b = 0; b < count && t.kept; ++b) {
            if (b == a) continue;
            const PeriodicWallTouch& o = touches[b];
            const auto& tri = g.triangles[o.triangle];
            bool neighbour = false;
            for (int k = 0; k < 3; ++k) {
                const Vec3 v = g.vertices[tri[k]] + o.shift;
                neighbour = neighbour || norm2(v - f0) <= tol2 || norm2(v - f1) <= tol2;
            }
            if (!neighbour) {
                const Vec3 q = t.point - o.shift;
                const Vec3 cp =
                    geometry::closest_point_on_triangle(q, g.vertices[tri[0]], g.vertices[tri[1]], g.vertices[tri[2]])
                        .point;
                neighbour = norm2(cp - q) <= tol2;
            }
            if (!neighbour) continue;
            if (o.distance < t.distance - tolerance) {
                t.kept = false;
            } else if (norm2(o.point - t.point) <= tol2 &&
                       (o.feature == geometry::Feature::Face || o.triangle < t.triangle)) {
                t.kept = false;
            }
        }
    }
}

template <class Touch>
KIESEL_HDI void apply_uniqueness_rule(Touch* touches, int count, const WallGeometryView& g, real tolerance) {
    apply_uniqueness_rule(static_cast<WallTouch*>(touches), count, g.triangles, tolerance);
}

template <class History>
struct WallSlot {
    History model;
    std::uint8_t active = 0;  // 1: a kept contact (within contact range) in the last step
};

// By the model's history type, so that laws with one history (a composite
// and its sole-model fast path, sole_contact_law.hpp) share the slots.
template <class Model>
using WallSlotHistory = WallSlot<typename Model::History>;

// One particle as the wall routine sees it.
struct WallBody {
    Vec3 x, v, w;      // m, m/s, rad/s
    real r;            // m, physical radius
    real range;        // m, contact radius (>= r): models act within it
    real m;            // kg
    real temperature;  // K (0 without temperatures)
};

// What the wall contacts of one particle add up to.
struct WallContactSums {
    int contacts = 0;            // kept contacts with overlap > 0; -1: too many triangles
    real max_overlap_ratio = 0;  // largest overlap / r
    real heat = 0;               // W, into the particle
};

// Most triangles one particle may touch at once; more means the mesh is far
// finer than the particles, which the caller reports as an error.
constexpr int kMaxWallTouches = 32;

// Room for the touches of one particle, left uninitialised: WallTouch's Vec3 members have
// default initialisers, and zeroing 32 touches took ~100 instructions a call (callgrind, B1).
template <class Touch>
struct TouchBuffer {
    union {
        Touch items[kMaxWallTouches];
    };
    KIESEL_HDI TouchBuffer() {}
};

// Whether particle_wall_contacts can find anything for the particle (centre x, contact radius
// `range`): a slot in contact in the last step, or a triangle whose plane the sphere reaches
// (find_wall_touches' first test, written alike so that NaN answers as there). Without either it
// returns at once with nothing changed; the CPU loop asks this inline and skips the call.
template <class History>
KIESEL_HDI bool wall_contacts_possible(const Vec3& x, real range, const WallGeometryView& g, std::uint32_t begin,
                                       std::uint32_t end, const std::uint32_t* slot_triangle,
                                       const WallSlot<History>* history) {
    for (std::uint32_t s = begin; s < end; ++s) {
        const std::uint32_t tri = slot_triangle[s];
        if (history[s].active || !(fabs(dot(g.normals[tri], x) - g.plane_offsets[tri]) >= range)) return true;
    }
    return false;
}

// The triangles of slots [begin, end) of a particle's wall list that its
// contact sphere (centre x, radius `range`) reaches, in slot order: the
// candidates of the uniqueness rule. Returns their number, -1 if more than
// kMaxWallTouches. `visit(slot)` sees every slot on the way (the force pass
// reads the slots' histories in the same loop: a second loop cost the
// general CUDA wall kernel registers).
// Images: NoWallImages, or WallImages (each triangle at its nearest image).
template <class Visit, class Images = NoWallImages>
KIESEL_HDI int find_wall_touches(const Vec3& x, real range, const WallGeometryView& g, std::uint32_t begin,
                                 std::uint32_t end, const std::uint32_t* slot_triangle, WallTouchOf<Images>* touches,
                                 Visit&& visit, const Images& images = Images{}) {
    int count = 0;
    for (std::uint32_t s = begin; s < end; ++s) {
        const std::uint32_t tri = slot_triangle[s];
        visit(s);
        WallTouchOf<Images> wt;
        if constexpr (std::is_same_v<Images, NoWallImages>) {
            if (fabs(dot(g.normals[tri], x) - g.plane_offsets[tri]) >= range) continue;  // beyond the triangle's plane
            if (!touch_triangle(x, range, g.vertices, g.triangles[tri], wt)) continue;
        } else {
            if (!nearest_image_touch(x, range, g, tri, images, wt)) continue;
        }
        wt.slot = s;
        wt.triangle = tri;
        if (count == kMaxWallTouches) return -1;
        touches[count++] = wt;
    }
    return count;
}

// The wall contacts of one particle (physical radius r, contact radius
// `range`) as particle_wall_contacts counts them (kept by the uniqueness rule,
// overlap > 0), without evaluating a model or touching a history: for the
// counts of a state that no step has evaluated yet. -1: too many triangles.
template <class Images = NoWallImages>
KIESEL_HDI int count_wall_contacts(const Vec3& x, real r, real range, const WallGeometryView& g, std::uint32_t begin,
                                   std::uint32_t end, const std::uint32_t* slot_triangle,
                                   const Images& images = Images{}) {
    TouchBuffer<WallTouchOf<Images>> buffer;
    WallTouchOf<Images>* touches = buffer.items;
    const int count = find_wall_touches(
        x, range, g, begin, end, slot_triangle, touches, [](std::uint32_t) {}, images);
    if (count <= 0) return count;
    apply_uniqueness_rule(touches, count, g, 1e-9 * r);
    int contacts = 0;
    for (int a = 0; a < count; ++a)
        if (touches[a].kept && wall_overlap(touches[a], r) > 0) ++contacts;
    return contacts;
}

// All wall contacts of one particle, written once for the CPU loop and the
// CUDA kernel: closest points within the contact radius, uniqueness rule,
// history hand-over between neighbouring triangles, the model, and the
// reactions on the walls (passed to `sink(slot, wall, force, torque)`). Adds
// to f and t; returns the counts (contacts -1 if more than kMaxWallTouches
// triangles are in range).
// `images`: walls across periodic faces (WallImages), or none.
// Out of line on the host: inlined into the CPU gather loop (as GCC chose to once the images
// came) it took 9 % more instructions in that loop (callgrind, examples/hopper).
#if defined(__CUDACC__)
#define KIESEL_WALL_CONTACTS KIESEL_HDI
#else
#define KIESEL_WALL_CONTACTS KIESEL_HDI __attribute__((noinline))
#endif
template <class Model, class Sink, class Images = NoWallImages>
KIESEL_WALL_CONTACTS WallContactSums particle_wall_contacts(const WallBody& b, std::size_t mat_row,
                                                            const typename Model::Params* params,
                                                            const WallGeometryView& g, std::uint32_t begin,
                                                            std::uint32_t end, const std::uint32_t* slot_triangle,
                                                            WallSlotHistory<Model>* history, real dt, Vec3& f, Vec3& t,
                                                            Sink&& sink, const Images& images = Images{}) {
    WallContactSums sums;
    TouchBuffer<WallTouchOf<Images>> buffer;
    WallTouchOf<Images>* touches = buffer.items;
    bool had_contact = false;
    const int count = find_wall_touches(
        b.x, b.range, g, begin, end, slot_triangle, touches,
        [&](std::uint32_t s) { had_contact = had_contact || history[s].active; }, images);
    if (count < 0) {
        sums.contacts = -1;
        return sums;
    }
    if (count == 0 && !had_contact) return sums;
    apply_uniqueness_rule(touches, count, g, 1e-9 * b.r);

    for (int a = 0; a < count; ++a) {
        const WallTouchOf<Images>& wt = touches[a];
        if (!wt.kept) continue;
        WallSlotHistory<Model>& h = history[wt.slot];
        const std::uint32_t wall = g.triangle_wall[wt.triangle];
        if (!h.active) {
            // A contact sliding onto a neighbouring triangle of the same wall
            // keeps its tangential spring: take it from a contact of that
            // wall which ended in this step.
            for (std::uint32_t s = begin; s < end; ++s) {
                WallSlotHistory<Model>& old = history[s];
                if (old.active != 1 || g.triangle_wall[slot_triangle[s]] != wall) continue;
                bool still = false;
                for (int k = 0; k < count; ++k) still = still || (touches[k].kept && touches[k].slot == s);
                if (still) continue;
                h.model = old.model;
                old = WallSlotHistory<Model>{};
                break;
            }
        }
        h.active = 2;  // in range in this step; becomes 1 below
        // On the wall itself (the image moves with it, plus the box's rate): the same point and
        // velocity as an open run's when there are no images.
        const Vec3& on_wall = wall_point(wt);
        Vec3 wall_v = g.wall_velocity[wall] + cross(g.wall_angular_velocity[wall], on_wall - g.wall_centre[wall]);
        if constexpr (!std::is_same_v<Images, NoWallImages>) wall_v += image_velocity(wt);
        models::ContactState c = wall_contact_state(wt, b.x, b.v, b.w, b.r, b.m, wall_v, g.wall_angular_velocity[wall],
                                                    g.normals[wt.triangle]);
        c.temperature_i = b.temperature;
        if (c.overlap > sums.max_overlap_ratio * b.r) sums.max_overlap_ratio = c.overlap / b.r;
        const models::ContactForce cf =
            Model::evaluate(params[mat_row + static_cast<std::size_t>(g.wall_material[wall])], c, h.model, dt);
        f += cf.force;
        t += cf.rolling_torque - c.arm_i * cross(c.normal, cf.force);
        sums.heat += cf.heat;
        sink(wt.slot, wall, -cf.force, cross(on_wall - g.wall_centre[wall], -cf.force) - cf.rolling_torque);
        if (c.overlap > 0) ++sums.contacts;
    }
    for (std::uint32_t s = begin; s < end; ++s) {
        WallSlotHistory<Model>& h = history[s];
        if (h.active == 2)
            h.active = 1;
        else
            h = WallSlotHistory<Model>{};
    }
    return sums;
}

}  // namespace kiesel::contact
