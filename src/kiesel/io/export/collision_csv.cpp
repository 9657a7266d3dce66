#include "kiesel/io/export/collision_csv.hpp"

#include <fmt/format.h>

#include <fstream>

#include "kiesel/core/error.hpp"

namespace kiesel::io {

void write_collisions_csv(const std::vector<CollisionRecord>& records, std::ostream& out) {
    out << "i,j,kind,start_time [s],end_time [s],duration [s],max_normal_force [N],max_force [N],"
           "impact_normal_velocity [m/s],impact_tangential_velocity [m/s],rebound_normal_velocity [m/s],"
           "rebound_tangential_velocity [m/s],dissipated_energy [J]\n";
    for (const CollisionRecord& r : records)
        out << fmt::format("{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                           r.i, r.j, r.kind == 0 ? "pp" : "pw", r.start_time, r.end_time, r.duration(),
                           r.max_normal_force, r.max_force, r.impact_normal_velocity, r.impact_tangential_velocity,
                           r.rebound_normal_velocity, r.rebound_tangential_velocity, r.dissipated_energy);
}

std::size_t export_collisions_csv(const ResultsReader& results, const std::string& path) {
    if (!results.contents().collisions)
        throw InputError(results.path(), 0, "/collisions",
                         "the file holds no collision records (its scene has no `collisions` section)");
    const std::vector<CollisionRecord> records = results.collisions();
    std::ofstream out(path);
    if (!out) throw InputError(path, 0, "", "cannot write the file");
    write_collisions_csv(records, out);
    out.close();
    if (!out) throw InputError(path, 0, "", "cannot write the file");
    return records.size();
}

}  // namespace kiesel::io
