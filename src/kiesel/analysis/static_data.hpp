#pragma once
// What an analysis reads besides the frames: the particles' sizes and materials, the walls, the
// bonds, gravity, the contact model, the named volumes. From a results file (`kiesel analyze`) or
// from the scene of a run in progress (the monitors): the analysers are the same either way.
#include <functional>
#include <string>
#include <vector>

#include "kiesel/core/scene.hpp"

namespace kiesel::io {
class ResultsReader;
}

namespace kiesel::analysis {

class StaticData {
public:
    // The file's static data (checked with io::require_valid_static_data first). Its named volumes
    // come from the scene text it stores, read only when an analysis names one.
    static StaticData of_file(const io::ResultsReader& r);
    // A run's: `temperature` says whether its frames carry temperatures.
    static StaticData of_scene(const Scene& scene, bool temperature);

    std::size_t particle_count() const { return radius_.size(); }
    const std::vector<double>& radius() const { return radius_; }
    const std::vector<int>& material() const { return material_; }
    const std::vector<Material>& materials() const { return materials_; }
    std::size_t wall_count() const { return walls_.size(); }
    const std::vector<WallSpec>& walls() const { return walls_; }
    std::size_t bond_count() const { return bonds_.size(); }
    const std::vector<BondSpec>& bonds() const { return bonds_; }
    Vec3 gravity() const { return gravity_; }
    const std::string& pp_model() const { return pp_model_; }  // "hertz_mindlin+...": model_names
    bool has_temperature() const { return temperature_; }
    // Whether collision records exist (a file's /collisions; a run's frames carry none).
    bool has_collisions() const { return collisions_; }
    // The scene's `volumes`; throws InputError when they cannot be read (a file's stored scene).
    std::vector<VolumeSpec> volumes() const { return volumes_(); }

private:
    std::vector<double> radius_;
    std::vector<int> material_;
    std::vector<Material> materials_;
    std::vector<WallSpec> walls_;
    std::vector<BondSpec> bonds_;
    Vec3 gravity_{};
    std::string pp_model_;
    bool temperature_ = false;
    bool collisions_ = false;
    std::function<std::vector<VolumeSpec>()> volumes_;
};

}  // namespace kiesel::analysis
