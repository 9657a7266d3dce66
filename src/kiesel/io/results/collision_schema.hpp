#pragma once
// Private to kiesel_results: the datasets of /collisions (docs/results-format.md), shared by the
// writer, the reader and the checker. Tables of rows like /history's (HistoryDataset, whose
// `member` is unused here: the values come from CollisionRecord and OpenCollision).
#include <array>
#include <cstdint>
#include <vector>

#include "kiesel/core/collision.hpp"
#include "kiesel/io/results/results_schema.hpp"

namespace kiesel::io::detail {

inline constexpr const char* kCollisionsGroup = "collisions";

// The records: one row per finished contact, in (end time, kind, i, j) order.
inline constexpr std::size_t kCollisionIds = 0, kCollisionKind = 1, kCollisionFirstValue = 2;
// The F64 columns of a record after ids and kind, in this order.
inline constexpr std::array kCollisionValues = {
    &CollisionRecord::start_time,
    &CollisionRecord::end_time,
    &CollisionRecord::max_normal_force,
    &CollisionRecord::max_force,
    &CollisionRecord::impact_normal_velocity,
    &CollisionRecord::impact_tangential_velocity,
    &CollisionRecord::rebound_normal_velocity,
    &CollisionRecord::rebound_tangential_velocity,
    &CollisionRecord::dissipated_energy,
};
inline constexpr std::array kCollisionDatasets = [] {
    using enum Element;
    constexpr auto unused = &ContactHistory::pair_aux;
    return std::array{
        HistoryDataset{"ids", U32, Contacts::Pair, 2, unused, nullptr, "",
                       "particle id i and, for kind 0, particle id j > i, for kind 1 the wall index"},
        HistoryDataset{"kind", U8, Contacts::Pair, 0, unused, nullptr, "-", "0 = particle-particle, 1 = particle-wall"},
        HistoryDataset{"start_time", F64, Contacts::Pair, 0, unused, nullptr, "s",
                       "start of the first step of contact"},
        HistoryDataset{"end_time", F64, Contacts::Pair, 0, unused, nullptr, "s", "end of the last step of contact"},
        HistoryDataset{"max_normal_force", F64, Contacts::Pair, 0, unused, nullptr, "N",
                       "largest normal component F · n of the contact force (n from j or the wall to i)"},
        HistoryDataset{"max_force", F64, Contacts::Pair, 0, unused, nullptr, "N", "largest |F|"},
        HistoryDataset{"impact_normal_velocity", F64, Contacts::Pair, 0, unused, nullptr, "m/s",
                       "approach speed −v_rel · n of the contact points after the first step of contact"},
        HistoryDataset{"impact_tangential_velocity", F64, Contacts::Pair, 0, unused, nullptr, "m/s",
                       "|v_rel − (v_rel · n) n| after the first step"},
        HistoryDataset{"rebound_normal_velocity", F64, Contacts::Pair, 0, unused, nullptr, "m/s",
                       "separation speed v_rel · n after the last step of contact"},
        HistoryDataset{"rebound_tangential_velocity", F64, Contacts::Pair, 0, unused, nullptr, "m/s",
                       "tangential speed after the last step"},
        HistoryDataset{"dissipated_energy", F64, Contacts::Pair, 0, unused, nullptr, "J",
                       "−Σ F · v_rel dt over the steps of contact"},
    };
}();
static_assert(kCollisionDatasets.size() == kCollisionFirstValue + kCollisionValues.size());

// The open contacts' accumulators (OpenCollision) of every frame, one after another, and per
// frame where its rows are and how many records the file held after it.
inline constexpr std::size_t kOpenValues = 10;  // OpenCollision's doubles, in declaration order
inline constexpr std::array kOpenDatasets = [] {
    using enum Element;
    constexpr auto unused = &ContactHistory::pair_aux;
    return std::array{
        HistoryDataset{"open_ids", U32, Contacts::Pair, 2, unused, nullptr, "", "i, j of each open contact"},
        HistoryDataset{"open_kind", U8, Contacts::Pair, 0, unused, nullptr, "-", "its kind"},
        HistoryDataset{"open_steps", U64, Contacts::Pair, 2, unused, nullptr, "",
                       "steps done before its first and after its last step of contact"},
        HistoryDataset{"open_values", F64, Contacts::Pair, kOpenValues, unused, nullptr,
                       "N, N, m/s, m/s, m/s, m/s, J, m/s",
                       "max_normal_force, max_force, impact and rebound velocities (normal, tangential), "
                       "dissipated_energy so far, and the relative velocity after the last step (x, y, z)"},
        HistoryDataset{"frame_records", U64, Contacts::Pair, 0, unused, nullptr, "",
                       "per frame: records in the file after that frame (the rows a reader of k frames takes)"},
        HistoryDataset{"frame_open_first", U64, Contacts::Pair, 0, unused, nullptr, "",
                       "per frame: its first row in `open_*`"},
        HistoryDataset{"frame_open_count", U64, Contacts::Pair, 0, unused, nullptr, "",
                       "per frame: its number of open contacts"},
    };
}();
inline constexpr std::size_t kFrameRecords = 4, kFrameOpenFirst = 5, kFrameOpenCount = 6;

inline void open_values(const OpenCollision& c, double* v) {
    v[0] = c.max_normal_force;
    v[1] = c.max_force;
    v[2] = c.impact_normal_velocity;
    v[3] = c.impact_tangential_velocity;
    v[4] = c.rebound_normal_velocity;
    v[5] = c.rebound_tangential_velocity;
    v[6] = c.dissipated_energy;
    v[7] = c.last_rel_velocity.x;
    v[8] = c.last_rel_velocity.y;
    v[9] = c.last_rel_velocity.z;
}
inline void set_open_values(OpenCollision& c, const double* v) {
    c.max_normal_force = v[0];
    c.max_force = v[1];
    c.impact_normal_velocity = v[2];
    c.impact_tangential_velocity = v[3];
    c.rebound_normal_velocity = v[4];
    c.rebound_tangential_velocity = v[5];
    c.dissipated_energy = v[6];
    c.last_rel_velocity = {v[7], v[8], v[9]};
}

}  // namespace kiesel::io::detail
