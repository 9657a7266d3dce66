#pragma once
// The scene's frames of reference as line segments (3 floats per end, as view_data.hpp's
// box_lines): the domain box at the time shown, its periodic faces apart from its open ones, and
// the wireframes of the scene's named volumes (the `volumes` section, which analysis regions and
// inflows name).
#include <vector>

#include "kiesel/core/scene.hpp"
#include "kiesel/core/volume.hpp"

namespace kiesel::gui {

// The domain box at `time`, from sim::box_at (the engines' own closed form, so the drawn box is
// the one the run used: a periodic length L(t) = L(0) (1 + strain_rate t) about the centre).
// An edge that bounds a periodic face goes to `periodic`, cut into dashes (the view draws them in
// another colour); the edges between two open faces go to `solid`.
struct DomainLines {
    std::vector<float> solid;
    std::vector<float> periodic;
    Vec3 lo, hi;  // the box at `time` (m)
};
DomainLines domain_lines(const Domain& domain, double time);

// A volume's wireframe: a box's 12 edges; a cylinder's two end circles and four lines along its
// side; a sphere's three great circles in the coordinate planes through its centre; a mesh's
// triangle edges, each once. Circles have `segments` straight pieces.
std::vector<float> volume_lines(const VolumeSpec& volume, int segments = 48);
// All of them, one after the other.
std::vector<float> all_volume_lines(const std::vector<VolumeSpec>& volumes);

}  // namespace kiesel::gui
