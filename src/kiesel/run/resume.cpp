#include "kiesel/run/resume.hpp"

#include <filesystem>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"

namespace kiesel::run {

ResumePoint load_resume_point(const std::string& results_path) {
    const io::ResultsReader results(results_path);
    ResumePoint r;
    std::size_t k = results.frame_count();
    while (k > 0) {
        Frame f = results.read_frame(k - 1);
        if (f.history.valid) {
            r.frame = std::move(f);
            r.frame_index = k - 1;
            break;
        }
        --k;
    }
    if (k == 0) throw InputError(results_path, 0, "/history", "no saved frame holds a contact history to resume from");

    // The scene is re-read from the text stored in the file; its relative
    // CSV and STL paths resolve against the original scene file's folder.
    const std::string base = std::filesystem::path(results.source_file()).parent_path().string();
    r.scene = io::parse_scene(results.scene_text(), results.source_file(), base);
    r.scene.source_file = results.source_file();
    r.scene.source_text = results.scene_text();
    const std::size_t n = r.scene.particles.size();
    if (n != results.particle_count())
        throw InputError(results_path, 0, "/particles",
                         "the stored scene now gives " + std::to_string(n) + " particles, the file has " +
                             std::to_string(results.particle_count()) + " (did its CSV file change?)");
    for (std::size_t i = 0; i < n; ++i)
        if (r.scene.particles[i].radius != results.radius()[i] ||
            r.scene.particles[i].material != results.material()[i])
            throw InputError(results_path, 0, "/particles/radius",
                             "particle " + std::to_string(i) + " differs between the stored scene and the file");
    if (r.scene.walls.size() != results.wall_count())
        throw InputError(results_path, 0, "/walls", "the stored scene's walls no longer match the file");
    return r;
}

}  // namespace kiesel::run
