#include "kiesel/sim/collision_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace kiesel::sim {
namespace {

// One contact of a step, with its samples merged (a wall contact over several triangles).
struct StepContact {
    std::uint8_t kind;
    std::uint32_t i, j;
    Vec3 force, normal, rel_velocity;
};

auto key_of(const StepContact& c) { return std::make_tuple(c.kind, c.i, c.j); }
auto key_of(const OpenCollision& c) { return std::make_tuple(c.kind, c.i, c.j); }

// Normal and tangential parts of the relative velocity.
void split(const Vec3& v, const Vec3& n, double& normal, double& tangential) {
    normal = dot(v, n);
    tangential = norm(v - normal * n);
}

// The step's contacts, sorted by (kind, i, j). Pairs with i < j (a swap reverses the force, the
// normal and the relative velocity: exact); a particle's wall triangles merged per wall in
// triangle order, the force summed, the normal and velocity those of its lowest triangle.
void step_contacts(ContactSamples& s, std::vector<StepContact>& out) {
    out.clear();
    out.reserve(s.pairs.size() + s.walls.size());
    for (const PairSample& p : s.pairs) {
        if (p.i < p.j)
            out.push_back({0, p.i, p.j, p.force, p.normal, p.rel_velocity});
        else
            out.push_back({0, p.j, p.i, -p.force, -p.normal, -p.rel_velocity});
    }
    std::sort(s.walls.begin(), s.walls.end(), [](const WallSample& a, const WallSample& b) {
        return std::tie(a.i, a.wall, a.triangle) < std::tie(b.i, b.wall, b.triangle);
    });
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
        const WallSample& w = s.walls[k];
        if (k > 0 && s.walls[k - 1].i == w.i && s.walls[k - 1].wall == w.wall)
            out.back().force += w.force;
        else
            out.push_back({1, w.i, w.wall, w.force, w.normal, w.rel_velocity});
    }
    std::sort(out.begin(), out.end(), [](const StepContact& a, const StepContact& b) { return key_of(a) < key_of(b); });
}

}  // namespace

CollisionTracker::CollisionTracker(const CollisionRecording& recording, double dt) : recording_(recording), dt_(dt) {}

bool CollisionTracker::passes(const OpenCollision& c) const {
    if (recording_.min_normal_force > 0 && !(c.max_normal_force >= recording_.min_normal_force)) return false;
    if (recording_.min_impact_speed > 0 && !(c.impact_normal_velocity >= recording_.min_impact_speed)) return false;
    return true;
}

CollisionRecord CollisionTracker::record_of(const OpenCollision& c, double dt) {
    CollisionRecord r;
    r.i = c.i;
    r.j = c.j;
    r.kind = c.kind;
    r.start_time = static_cast<double>(c.first_step) * dt;  // as the engines' time: steps * dt
    r.end_time = static_cast<double>(c.last_step) * dt;
    r.max_normal_force = c.max_normal_force;
    r.max_force = c.max_force;
    r.impact_normal_velocity = c.impact_normal_velocity;
    r.impact_tangential_velocity = c.impact_tangential_velocity;
    r.rebound_normal_velocity = c.rebound_normal_velocity;
    r.rebound_tangential_velocity = c.rebound_tangential_velocity;
    r.dissipated_energy = c.dissipated_energy;
    return r;
}

void CollisionTracker::record_step(std::uint64_t steps, ContactSamples& samples) {
    std::vector<StepContact> now;
    step_contacts(samples, now);
    next_.clear();
    next_.reserve(now.size());
    std::size_t k = 0;  // in open_
    auto finish = [&](const OpenCollision& c) {
        if (passes(c)) done_.push_back(record_of(c, dt_));
    };
    for (const StepContact& c : now) {
        if ((c.kind == 0 && !recording_.pairs) || (c.kind == 1 && !recording_.walls)) continue;
        while (k < open_.size() && key_of(open_[k]) < key_of(c)) finish(open_[k++]);
        OpenCollision o;
        double vn = 0, vt = 0;
        split(c.rel_velocity, c.normal, vn, vt);
        Vec3 before;  // v_rel the step's force acted with: after the step before
        if (k < open_.size() && key_of(open_[k]) == key_of(c)) {
            o = open_[k++];
            before = o.last_rel_velocity;
        } else {
            // The first step: the velocity after it stands for the one before (the force of a
            // first step, at an overlap of at most one step's travel, changes it by little).
            before = c.rel_velocity;
            o.i = c.i;
            o.j = c.j;
            o.kind = c.kind;
            o.first_step = steps - 1;
            o.impact_normal_velocity = -vn;
            o.impact_tangential_velocity = vt;
            o.max_normal_force = -HUGE_VAL;
        }
        o.last_step = steps;
        o.max_normal_force = std::max(o.max_normal_force, dot(c.force, c.normal));
        o.max_force = std::max(o.max_force, norm(c.force));
        o.rebound_normal_velocity = vn;
        o.rebound_tangential_velocity = vt;
        // The work of the contact force on the relative motion of the contact points in the step,
        // with the mean of the leap-frog half-step velocities before and after the force (as the
        // kinetic energy m v(t - dt/2) . v(t + dt/2) / 2 balances it: exact for an isolated pair).
        o.dissipated_energy -= dot(c.force, 0.5 * (before + c.rel_velocity)) * dt_;
        o.last_rel_velocity = c.rel_velocity;
        next_.push_back(o);
    }
    while (k < open_.size()) finish(open_[k++]);
    open_.swap(next_);
}

void CollisionTracker::restore(const std::vector<OpenCollision>& open) {
    open_ = open;
    std::sort(open_.begin(), open_.end(),
              [](const OpenCollision& a, const OpenCollision& b) { return key_of(a) < key_of(b); });
    done_.clear();
}

std::vector<CollisionRecord> CollisionTracker::take_records() {
    std::vector<CollisionRecord> out;
    out.swap(done_);
    return out;
}

}  // namespace kiesel::sim
