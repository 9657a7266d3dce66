#pragma once
#include <string>

#include "kiesel/core/scene.hpp"

namespace kiesel::io {

// Reads a YAML scene file (format: docs/scene.md) into a fully resolved
// Scene: particle blocks expanded, wall meshes generated or loaded, defaults
// applied. Stores the path and the file's text in the Scene; relative CSV and
// STL paths are resolved against the scene file's directory.
// Every problem with the input is an InputError naming the file, the 1-based
// line, the dotted field path (e.g. "particles[2].lattice.radius") and why.
Scene read_scene(const std::string& path);

// Same, from text already in memory. `name` is the file name used in error
// messages (and stored as Scene::source_file); `base_dir` is the directory
// relative CSV/STL paths are resolved against ("" = current directory).
Scene parse_scene(const std::string& text, const std::string& name, const std::string& base_dir);

}  // namespace kiesel::io
