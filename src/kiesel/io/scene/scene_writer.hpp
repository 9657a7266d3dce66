#pragma once
// The scene writer: a Scene as a YAML scene file (docs/scene.md, "Saving scenes") that read_scene
// reads back to the same Scene, every number to the bit. It writes what the Scene holds, which is
// the scene expanded: particles one by one, wall and volume meshes vertex by vertex, materials and
// mixtures of libraries as the scene's own, inflows as the insertions they reserved. The source
// references of the scene as first read (CSV and STL files, libraries, generators) are not kept
// by a Scene and are not written.
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"

namespace kiesel::io {

struct WriteOptions {
    // The text the scene was read from (Scene::source_text, or ""): its leading block of comment
    // lines (the header) is written first. yaml-cpp drops every other comment.
    std::string original_text;
    // Lines written as comments after that header (without the '#'): e.g. what wrote the file.
    std::vector<std::string> header;
};

// The scene as YAML text. Throws std::invalid_argument for a scene that no scene file can give
// (an inflow's reserved particles not at the end of the particles, say), naming what.
std::string write_scene_yaml(const Scene& scene, const WriteOptions& options = {});

// write_scene_yaml to the file `path` (replaced); an InputError naming the path when it cannot be
// written.
void save_scene(const Scene& scene, const std::string& path, const WriteOptions& options = {});

// The leading comment block of a scene's text: its first lines up to the first that is neither a
// comment nor blank, less trailing blank lines ("" when the text starts with YAML).
std::string leading_comments(const std::string& text);

}  // namespace kiesel::io
