#pragma once
#include <string>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"

namespace kiesel::run {

// What a resumed run (`kiesel run --resume FILE`, setup_resume) continues from: the scene stored in the
// results file and its last frame that carries a contact history.
struct ResumePoint {
    Scene scene;
    Frame frame;
    std::size_t frame_index = 0;
};

// The scene's relative CSV and STL paths resolve against the folder the scene file was in when the
// run started (/scene/source_file_absolute; in older files the stored path, from the current
// directory), else the same relative path from the results file's folder, else that folder. The
// scene's source_file becomes the absolute path where its files were found.
//
// Throws InputError (file, field, why) when the file cannot be resumed: not a results file, no
// complete frame or none with a contact history, the scene's files found in none of those folders
// (the message lists them), or a scene that no longer gives what the run used: the particles'
// count, radius, contact radius and material, and each wall's name, material, rotation center,
// vertices (bit for bit) and triangles (the message says what differs, e.g. which vertex moved),
// and the bonds' count and each bond's particles, diameter, initial length (bit for bit) and
// material (a file without a bond table has no bonds). The frame carries the bond states
// (Frame::bond_state) the run continues from.
ResumePoint load_resume_point(const std::string& results_path);

}  // namespace kiesel::run
