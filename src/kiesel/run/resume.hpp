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

// Throws InputError (file, field, why) when the file cannot be resumed:
// not a results file, no frame with history, or a scene that no longer
// matches the file (its CSV or STL files changed or moved).
ResumePoint load_resume_point(const std::string& results_path);

}  // namespace kiesel::run
