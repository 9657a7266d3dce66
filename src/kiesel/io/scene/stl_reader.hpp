#pragma once
#include <string>
#include <vector>

#include "kiesel/geometry/triangle_mesh.hpp"

namespace kiesel::io {

// Reads an ASCII or binary STL file (detected from content, not the name)
// into a welded mesh, multiplied by `scale` (e.g. 1e-3 for files in mm).
// Throws InputError naming the file, line (ASCII) or byte offset (binary)
// and the reason for a missing, unreadable, truncated or malformed file,
// non-finite coordinates, or a file with no (non-degenerate) triangles.
// Facets of zero area (after scaling) are dropped; with `warnings`, a line
// saying how many is added to it ("funnel.stl: 3 of 120 facets have zero
// area and were dropped").
geometry::TriangleMesh read_stl(const std::string& path, real scale = 1.0,
                                std::vector<std::string>* warnings = nullptr);

}  // namespace kiesel::io
