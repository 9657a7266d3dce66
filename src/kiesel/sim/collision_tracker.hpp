#pragma once
// Collision records (docs/scene.md "collisions", docs/results-format.md "/collisions"): per
// contact, while it lasts, the accumulators of an OpenCollision; when it ends, a CollisionRecord.
// Fed after each step with the engine's contact samples (Engine::sample_contacts), in whatever
// order the engine and its threads produced them: the tracker sorts them by contact, so what it
// keeps and emits is the same for every engine and thread count.
#include <cstdint>
#include <vector>

#include "kiesel/core/collision.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/sim/contact_samples.hpp"

namespace kiesel::sim {

class CollisionTracker {
public:
    CollisionTracker(const CollisionRecording& recording, double dt);

    // The samples of the step after which `steps` steps are done (sorted in place). A contact
    // with a sample is continued or opened; an open contact without one ended in the step before
    // and becomes a record (if it passes the scene's thresholds).
    void record_step(std::uint64_t steps, ContactSamples& samples);

    // The contacts open now, sorted by (kind, i, j): saved with a frame's contact history.
    const std::vector<OpenCollision>& open() const { return open_; }
    // Continues from a saved frame's open contacts (a resume).
    void restore(const std::vector<OpenCollision>& open);
    // The records completed since the last call, in (end time, kind, i, j) order.
    std::vector<CollisionRecord> take_records();

    // The record of a finished contact.
    static CollisionRecord record_of(const OpenCollision& c, double dt);

private:
    bool passes(const OpenCollision& c) const;

    CollisionRecording recording_;
    double dt_;
    std::vector<OpenCollision> open_;
    std::vector<CollisionRecord> done_;
    std::vector<OpenCollision> next_;  // reused between steps
};

}  // namespace kiesel::sim
