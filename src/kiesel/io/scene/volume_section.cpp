// The `volumes` section: named regions (box, cylinder, sphere, closed STL mesh) that the packing
// generator fills and analysis counts over.
#include <fmt/format.h>

#include <stdexcept>

#include "kiesel/geometry/volume.hpp"
#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {

VolumeSpec Parser::read_volume(const Field& item) {
    static const std::vector<std::string> shapes = {"box", "cylinder", "sphere", "stl", "mesh"};
    const MapView m = map(item, {"name", "box", "cylinder", "sphere", "stl", "mesh"});
    VolumeSpec v;
    v.name = name(required(m, "name"));
    const Field* shape = nullptr;
    std::string kind;
    for (const auto& [k, body] : m.entries) {
        if (k == "name") continue;
        if (shape)
            fail(body.key_line, body.path,
                 "a volume has exactly one shape key (box, cylinder, sphere, stl, mesh); '" + kind +
                     "' is already given");
        shape = &body;
        kind = k;
    }
    if (!shape)
        fail(item.line, item.path, "missing shape: a volume needs one of the keys box, cylinder, sphere, stl, mesh");
    const Field& f = *shape;
    if (kind == "box") {
        const MapView b = map(f, {"min", "max"});
        v.shape = VolumeShape::box;
        v.min = vec3(required(b, "min"));
        const Field max_f = required(b, "max");
        v.max = vec3(max_f);
        for (int i = 0; i < 3; ++i)
            if (!(v.max[i] > v.min[i]))
                fail(max_f, fmt::format("max must exceed min in every component (component {})", i));
    } else if (kind == "cylinder") {
        const MapView c = map(f, {"base", "axis", "radius", "height"});
        v.shape = VolumeShape::cylinder;
        v.base = vec3(required(c, "base"));
        if (c.has("axis")) {
            const Field af = c.get("axis");
            v.axis = vec3(af);
            if (norm2(v.axis) == 0) fail(af, "the axis must not be zero");
            if (!unit_to_rounding(norm2(v.axis))) v.axis = v.axis / norm(v.axis);
        }
        v.radius = positive(required(c, "radius"));
        v.height = positive(required(c, "height"));
    } else if (kind == "sphere") {
        const MapView s = map(f, {"center", "radius"});
        v.shape = VolumeShape::sphere;
        v.center = vec3(required(s, "center"));
        v.radius = positive(required(s, "radius"));
    } else {
        v.shape = VolumeShape::mesh;
        v.mesh = kind == "mesh" ? read_inline_mesh(f) : read_wall_shape("stl", f);  // as a wall's STL or mesh
    }
    try {
        (void)geometry::Volume(v);  // refuses what encloses nothing, an open mesh first of all
    } catch (const std::invalid_argument& e) {
        fail(f, std::string("not a volume: ") + e.what());
    }
    return v;
}

void Parser::read_volumes(const Field& f) {
    std::vector<int> lines;
    for (const Field& item : list(f)) {
        VolumeSpec v = read_volume(item);
        if (const int existing = scene_.volume_index(v.name); existing >= 0)
            fail(mark_line(item.node["name"], item.line), item.path + ".name",
                 fmt::format("duplicate volume name '{}' (first defined at line {})", v.name,
                             lines[static_cast<std::size_t>(existing)]));
        lines.push_back(item.line);
        scene_.volumes.push_back(std::move(v));
    }
}

int Parser::volume_ref(const Field& f) const {
    const std::string n = name(f);
    const int index = scene_.volume_index(n);
    if (index < 0) {
        std::vector<std::string> known;
        for (const auto& v : scene_.volumes) known.push_back(v.name);
        fail(f, "unknown volume '" + n + "'; " +
                    (known.empty() ? std::string("the scene defines no volumes (section `volumes`)")
                                   : "known volumes: " + join(known)));
    }
    return index;
}

}  // namespace kiesel::io::scene_detail
