#pragma once
#include <string>

#include "kiesel/geometry/triangle_mesh.hpp"

namespace kiesel::io {

// Writes `mesh` as an ASCII STL (one solid named `solid_name`). Coordinates are
// printed with 17 significant digits, so read_stl gives back the same doubles.
// Normals are the right-hand normals of the vertex order. Throws
// std::runtime_error naming the file when it cannot be written.
void write_stl_ascii(const std::string& path, const geometry::TriangleMesh& mesh,
                     const std::string& solid_name = "kiesel");

// Writes `mesh` as a binary STL (float32 coordinates: rounds doubles). `header`
// fills the 80-byte header (truncated, zero-padded).
void write_stl_binary(const std::string& path, const geometry::TriangleMesh& mesh, const std::string& header = "");

}  // namespace kiesel::io
