#pragma once

namespace kiesel::io {

// The optional per-frame data of a results file (docs/results-format.md).
// In SWMR mode a writer can create datasets only before the first frame, so a
// run says up front which of these it saves; the file then holds a dataset for
// each (and none for the others), and a reader reports what the file holds.
// Each flag is the `optional` of its dataset's row in results_schema.hpp.
struct ResultsContents {
    bool temperature = false;   // /frames/temperature: Frame::temperature, K, one per particle
    bool pair_aux = false;      // /history/pair_aux: ContactHistory::pair_aux, one per pair contact
    bool wall_aux = false;      // /history/wall_aux: ContactHistory::wall_aux, one per wall contact
    bool pair_rolling = false;  // /history/pair_rolling: ContactHistory::pair_rolling, one per pair contact
    bool wall_rolling = false;  // /history/wall_rolling: ContactHistory::wall_rolling, one per wall contact
    // /bonds (the scene's bond table) and /frames/bond_*: Frame::bond_state, bond_force,
    // bond_strain, one per bond. Unlike the flags above, the writer sets it from the scene (a file
    // holds bonds exactly when its Scene::bonds is not empty), whatever the caller gives.
    bool bonds = false;
    // /frames/displacement: Frame::displacement, m, one per particle (runs with periodic faces).
    bool displacement = false;
    // /frames/wall_motion_*: WallState::motion_interval and motion_interval_start, one per wall.
    // The writer sets it for a scene in which some wall has a motion program (WallSpec::motion
    // beyond the constant motion), whatever the caller gives, and keeps it where the caller sets it
    // (the file tools, copying a file's frames); older files have none.
    bool wall_motion = false;
    // /collisions (docs/results-format.md): the collision records and the open contacts'
    // accumulators. The writer sets it for a scene with `collisions` (Scene::collisions.any()),
    // whatever the caller gives, and keeps it where the caller sets it (the file tools).
    bool collisions = false;

    bool operator==(const ResultsContents&) const = default;
};

}  // namespace kiesel::io
