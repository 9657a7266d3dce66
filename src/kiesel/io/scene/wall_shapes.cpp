// The `walls` section: each wall's name, material and motion, and its shape, generated (plane,
// box, cylinder), read from an STL file or a library's mesh (library_files.cpp).
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "kiesel/geometry/shapes.hpp"
#include "kiesel/io/scene/scene_parser.hpp"
#include "kiesel/io/scene/stl_reader.hpp"

namespace kiesel::io::scene_detail {
namespace {

namespace fs = std::filesystem;

// Guards against input that would exhaust memory instead of failing cleanly.
constexpr std::int64_t kMaxPlaneSubdivisions = 1000;
constexpr std::int64_t kMaxCylinderSegments = 100'000;

}  // namespace

// A mesh written out in the scene (the scene writer's form of every wall and mesh volume, which keeps
// the mesh to the bit): taken as given, vertices as they are, no welding, no facet dropped.
TriangleMesh Parser::read_inline_mesh(const Field& f) const {
    const MapView m = map(f, {"vertices", "triangles"});
    TriangleMesh mesh;
    for (const Field& v : list(required(m, "vertices"))) mesh.vertices.push_back(vec3(v));
    const Field tf = required(m, "triangles");
    const auto n = static_cast<std::int64_t>(mesh.vertices.size());
    for (const Field& t : list(tf)) {
        if (!t.node.IsSequence() || t.node.size() != 3)
            fail(t, "expected a triangle [i, j, k] of 3 vertex indices, got " + describe(t.node));
        std::array<std::uint32_t, 3> tri{};
        const std::vector<Field> ijk = list(t);
        for (std::size_t k = 0; k < 3; ++k) {
            if (n == 0) fail(ijk[k], "the mesh has no vertices");
            tri[k] = static_cast<std::uint32_t>(integer(ijk[k], 0, n - 1));
        }
        mesh.triangles.push_back(tri);
    }
    if (mesh.triangles.empty()) fail(tf, "the mesh has no triangles");
    return mesh;
}

TriangleMesh Parser::read_wall_shape(const std::string& kind, const Field& f) {
    // The shape functions may reject arguments themselves: report that at the shape, not as a crash.
    auto guarded = [&](auto&& make) -> geometry::TriangleMesh {
        geometry::TriangleMesh mesh;
        try {
            mesh = make();
        } catch (const InputError&) {
            throw;
        } catch (const std::exception& e) {
            fail(f, std::string("cannot build the ") + kind + ": " + e.what());
        }
        if (mesh.triangles.empty()) fail(f, "the " + kind + " has no triangles");
        return mesh;
    };
    if (kind == "plane") {
        const MapView m = map(f, {"center", "normal", "size", "subdivisions"});
        const Vec3 center = vec3(required(m, "center"));
        const Field nf = required(m, "normal");
        const Vec3 normal = vec3(nf);
        if (norm2(normal) == 0) fail(nf, "the normal must not be zero");
        const double size = positive(required(m, "size"));
        const int n =
            m.has("subdivisions") ? static_cast<int>(integer(m.get("subdivisions"), 1, kMaxPlaneSubdivisions)) : 1;
        return guarded([&] { return geometry::make_plane(center, normal / norm(normal), size, n); });
    }
    if (kind == "box") {
        const MapView m = map(f, {"min", "max", "open_top"});
        const Vec3 lo = vec3(required(m, "min"));
        const Field max_f = required(m, "max");
        const Vec3 hi = vec3(max_f);
        for (int i = 0; i < 3; ++i)
            if (!(hi[i] > lo[i])) fail(max_f, fmt::format("max must exceed min in every component (component {})", i));
        const bool open_top = m.has("open_top") ? boolean(m.get("open_top")) : false;
        return guarded([&] { return geometry::make_box(lo, hi, open_top); });
    }
    if (kind == "cylinder") {
        const MapView m = map(f, {"base", "axis", "radius", "height", "segments", "bottom_cap", "top_cap"});
        const Vec3 base = vec3(required(m, "base"));
        const Field af = required(m, "axis");
        const Vec3 axis = vec3(af);
        if (norm2(axis) == 0) fail(af, "the axis must not be zero");
        const double radius = positive(required(m, "radius"));
        const double height = positive(required(m, "height"));
        const int segments =
            m.has("segments") ? static_cast<int>(integer(m.get("segments"), 3, kMaxCylinderSegments)) : 64;
        const bool bottom = m.has("bottom_cap") ? boolean(m.get("bottom_cap")) : false;
        const bool top = m.has("top_cap") ? boolean(m.get("top_cap")) : false;
        return guarded(
            [&] { return geometry::make_cylinder(base, axis / norm(axis), radius, height, segments, bottom, top); });
    }
    if (kind == "mesh") return read_inline_mesh(f);
    // stl
    const MapView m = map(f, {"file", "scale", "offset"});
    const Field file_f = required(m, "file");
    const std::string path = resolve(name(file_f));
    const double scale = m.has("scale") ? positive(m.get("scale")) : 1.0;
    const Vec3 offset = m.has("offset") ? vec3(m.get("offset")) : Vec3{};
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(file_f, "STL file '" + path + "' does not exist");
    if (!fs::is_regular_file(path, ec)) fail(file_f, "STL file '" + path + "' is not a regular file");
    if (!std::ifstream(path, std::ios::binary))
        fail(file_f, "cannot open STL file '" + path + "': " + std::strerror(errno));
    geometry::TriangleMesh mesh;
    try {
        mesh = read_stl(path, scale, &scene_.warnings);
    } catch (const InputError& e) {
        // Keep the STL file and line (where the problem is); the field says which wall refers to it,
        // or is its scale when the scaled vertices overflow.
        const std::string field = e.field() == "scale" ? m.get("scale").path : file_f.path;
        throw InputError(e.file(), e.line(), field,
                         e.why() + fmt::format(" (STL of {}, {}:{})", file_f.path, file_, file_f.line));
    } catch (const std::exception& e) {
        fail(file_f, "cannot read STL file '" + path + "': " + e.what());
    }
    for (auto& v : mesh.vertices) v += offset;
    return mesh;
}

void Parser::read_walls(const Field& f) {
    static const std::vector<std::string> shapes = {"plane", "box", "cylinder", "stl", "mesh", "library"};
    std::map<std::string, int> name_lines;
    std::size_t k = 0;
    for (const Field& item : list(f)) {
        const MapView m = map(item, {"name", "material", "plane", "box", "cylinder", "stl", "mesh", "library",
                                     "velocity", "angular_velocity", "rotation_center", "motion"});
        WallSpec w;
        const Field name_f = m.get("name");
        w.name = m.has("name") ? name(name_f) : fmt::format("wall{}", k);
        if (auto it = name_lines.find(w.name); it != name_lines.end())
            fail(m.has("name") ? name_f : item,
                 fmt::format("duplicate wall name '{}' (first used at line {})", w.name, it->second));
        name_lines[w.name] = m.has("name") ? name_f.line : item.line;
        w.material = material_ref(required(m, "material"));
        const Field* shape = nullptr;
        std::string kind;
        for (const auto& s : shapes) {
            if (!m.has(s)) continue;
            if (shape)
                fail(*m.find(s), "a wall has exactly one shape key (plane, box, cylinder, stl, mesh, library); '" +
                                     kind + "' is already given");
            shape = m.find(s);
            kind = s;
        }
        if (!shape)
            fail(item.line, item.path,
                 "missing shape: a wall needs one of the keys plane, box, cylinder, stl, mesh, library");
        w.mesh = kind == "library" ? library_mesh(*shape) : read_wall_shape(kind, *shape);
        if (m.has("velocity")) w.velocity = vec3(m.get("velocity"));
        if (m.has("angular_velocity")) w.angular_velocity = vec3(m.get("angular_velocity"));
        if (m.has("rotation_center")) w.rotation_center = wall_point(m.get("rotation_center"), w.mesh);
        if (m.has("motion")) {
            for (const char* key : {"velocity", "angular_velocity"})
                if (m.has(key))
                    fail(m.get(key), std::string("a wall with a motion program gives its ") + key +
                                         " in the program (motion.intervals)");
            read_wall_motion(m.get("motion"), w);
        }
        scene_.walls.push_back(std::move(w));
        wall_items_.push_back(item);
        ++k;
    }
}

}  // namespace kiesel::io::scene_detail
