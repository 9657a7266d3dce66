#include "kiesel/analysis/static_data.hpp"

#include <filesystem>

#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"

namespace kiesel::analysis {

StaticData StaticData::of_file(const io::ResultsReader& r) {
    StaticData d;
    d.radius_ = r.radius();
    d.material_ = r.material();
    d.materials_ = r.materials();
    d.walls_ = r.walls();
    d.bonds_ = r.bonds();
    d.gravity_ = r.gravity();
    d.pp_model_ = r.pp_model();
    d.temperature_ = r.contents().temperature;
    d.collisions_ = r.contents().collisions;
    // The scene's CSV and STL files are looked for beside the scene file the run read (as `kiesel
    // run --resume` does).
    d.volumes_ = [text = r.scene_text(), file = r.source_file(), abs = r.source_file_absolute()] {
        const std::string dir = abs.empty() ? "" : std::filesystem::path(abs).parent_path().string();
        return io::parse_scene(text, file, dir).volumes;
    };
    return d;
}

StaticData StaticData::of_scene(const Scene& scene, bool temperature) {
    StaticData d;
    d.radius_.reserve(scene.particles.size());
    d.material_.reserve(scene.particles.size());
    for (const ParticleInit& p : scene.particles) {
        d.radius_.push_back(p.radius);
        d.material_.push_back(p.material);
    }
    d.materials_ = scene.materials;
    d.walls_ = scene.walls;
    d.bonds_ = scene.bonds;
    d.gravity_ = scene.gravity;
    d.pp_model_ = model_names(scene.particle_particle);
    d.temperature_ = temperature;
    d.volumes_ = [volumes = scene.volumes] { return volumes; };
    return d;
}

}  // namespace kiesel::analysis
