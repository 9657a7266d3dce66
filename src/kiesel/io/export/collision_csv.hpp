#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "kiesel/core/collision.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::io {

// The collision records of a results file (/collisions, docs/results-format.md) as CSV, one line
// per record in the file's order, after a header whose column names carry their units:
//   i,j,kind,start_time [s],end_time [s],duration [s],max_normal_force [N],max_force [N],
//   impact_normal_velocity [m/s],impact_tangential_velocity [m/s],rebound_normal_velocity [m/s],
//   rebound_tangential_velocity [m/s],dissipated_energy [J]
// kind is `pp` or `pw` (j is then the wall index). Values with 17 significant digits: a round
// trip gives the stored doubles.
void write_collisions_csv(const std::vector<CollisionRecord>& records, std::ostream& out);

// The file's records to `path`; throws InputError when the file holds no /collisions (a scene
// without a `collisions` section) or `path` cannot be written. Returns the number of records.
std::size_t export_collisions_csv(const ResultsReader& results, const std::string& path);

}  // namespace kiesel::io
