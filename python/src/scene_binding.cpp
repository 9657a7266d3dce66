// Scene: a scene read from YAML (io::read_scene; its errors are kiesel.InputError with file, line and
// field), its main fields read and changed, or one built in code. The arrays a Scene gives are
// the caller's own copies (a scene is the input of a run; assign a whole array to change it), checked as
// the scene reader checks them.
//
// A scene changed here no longer is what its YAML text says, so the first change drops the text:
// the results file of its run holds none (and cannot be resumed with `kiesel run --resume`, which
// re-reads that text).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "kiesel/catalog/catalog.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/scene_writer.hpp"
#include "numpy_views.hpp"
#include "scene_holder.hpp"

namespace kiesel::python {

py::dict bond_table(const std::vector<BondSpec>& bonds, py::handle base);  // results_binding.cpp

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

[[noreturn]] void bad(const std::string& field, const std::string& why) { throw InputError("<python>", 0, field, why); }

Vec3 vec3(const py::handle& v, const std::string& field) {
    const Array a = Array::ensure(v);
    if (!a || a.size() != 3) bad(field, "expected 3 numbers (x, y, z)");
    const Vec3 out{a.data()[0], a.data()[1], a.data()[2]};
    if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z)) bad(field, "expected finite numbers");
    return out;
}

py::array tuple3(const Vec3& v) { return read_only(py::array(py::dtype::of<double>(), {3}, {}, &v.x)); }

// An (n, columns) array of finite doubles (n = -1: any).
Array rows(const py::handle& v, py::ssize_t n, py::ssize_t columns, const std::string& field) {
    Array a = Array::ensure(v);
    if (!a) bad(field, "expected an array of numbers");
    if (columns == 1 && a.ndim() == 1) {
    } else if (a.ndim() != 2 || a.shape(1) != columns) {
        bad(field, "expected an array of shape (n, " + std::to_string(columns) + ")");
    }
    if (n >= 0 && a.shape(0) != n)
        bad(field, "expected " + std::to_string(n) + " rows (one per particle), got " + std::to_string(a.shape(0)));
    for (py::ssize_t i = 0; i < a.size(); ++i)
        if (!std::isfinite(a.data()[i])) bad(field, "expected finite numbers");
    return a;
}

// Per-particle copies and assignments of one ParticleInit member.
template <class M>
py::array particle_column(const Scene& s, M ParticleInit::*member) {
    const std::size_t n = s.particles.size();
    if constexpr (std::is_same_v<M, Vec3>) {
        std::vector<Vec3> out(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = s.particles[i].*member;
        return take(std::move(out), true);
    } else {
        std::vector<M> out(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = s.particles[i].*member;
        return take(std::move(out), true);
    }
}

void set_vectors(SceneHolder& h, Vec3 ParticleInit::*member, const py::handle& v, const char* field) {
    const Array a = rows(v, static_cast<py::ssize_t>(h.scene.particles.size()), 3, field);
    h.touch();
    for (std::size_t i = 0; i < h.scene.particles.size(); ++i)
        h.scene.particles[i].*member = {a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]};
}

int material_of(const SceneHolder& h, const py::handle& m) {
    int k = -1;
    if (py::isinstance<py::str>(m)) {
        k = h.scene.material_index(m.cast<std::string>());
        if (k < 0) bad("material", "no material named '" + m.cast<std::string>() + "'");
    } else {
        k = m.cast<int>();
    }
    if (k < 0 || static_cast<std::size_t>(k) >= h.scene.materials.size())
        bad("material", "material index " + std::to_string(k) + " of " + std::to_string(h.scene.materials.size()) +
                            " materials (add_material first)");
    return k;
}

// A model named in code with its parameters: every parameter gets its catalogue default, as the
// scene reader gives them (io/scene/model_specs.cpp); unknown names and parameters are refused.
ModelSpec model_spec(catalog::Family family, const py::handle& item) {
    ModelSpec spec;
    py::dict given;
    if (py::isinstance<py::str>(item)) {
        spec.name = item.cast<std::string>();
    } else {
        const auto t = item.cast<py::tuple>();
        spec.name = t[0].cast<std::string>();
        given = t[1].cast<py::dict>();
    }
    const std::string field = "models." + catalog::family_name(family);
    const catalog::ModelInfo* info = catalog::find_model(family, spec.name);
    if (!info) bad(field, "unknown model '" + spec.name + "' (kiesel models lists them)");
    for (const auto& p : info->parameters) spec.parameters[p.name] = p.default_value;
    for (auto [key, value] : given) {
        const std::string name = key.cast<std::string>();
        const catalog::ParameterInfo* p = nullptr;
        for (const auto& q : info->parameters)
            if (q.name == name) p = &q;
        if (!p) bad(field, "unknown parameter '" + name + "' of model '" + spec.name + "'");
        if (!p->choices.empty()) {
            const int k = catalog::choice_index(*p, value.cast<std::string>());
            if (k < 0) bad(field, "parameter '" + name + "' of model '" + spec.name + "': unknown option");
            spec.parameters[name] = k;
            continue;
        }
        const double x = value.cast<double>();
        if (!catalog::satisfies(p->constraint, x))
            bad(field, "parameter '" + name + "' of model '" + spec.name + "' must be " +
                           catalog::constraint_text(p->constraint));
        spec.parameters[name] = x;
    }
    return spec;
}

py::list model_list(const std::vector<ModelSpec>& models) {
    py::list out;
    for (const ModelSpec& m : models) out.append(py::make_tuple(m.name, m.parameters));
    return out;
}

std::vector<ModelSpec> models_from(catalog::Family family, const py::handle& list) {
    std::vector<ModelSpec> out;
    if (py::isinstance<py::str>(list) || py::isinstance<py::tuple>(list))
        out.push_back(model_spec(family, list));
    else
        for (const py::handle item : list) out.push_back(model_spec(family, item));
    return out;
}

py::tuple mesh_arrays(TriangleMesh mesh) {
    std::vector<std::uint32_t> flat;
    flat.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) flat.insert(flat.end(), t.begin(), t.end());
    py::array triangles = take(std::move(flat)).attr("reshape")(-1, 3);
    return py::make_tuple(take(std::move(mesh.vertices)), triangles);
}

// A SceneMaterial: one of a scene's materials, read and changed in place.
struct MaterialRef {
    std::shared_ptr<SceneHolder> holder;
    std::size_t index;
    Material& get() const { return holder->scene.materials.at(index); }
};

void check_material(const Material& m) {
    if (!(m.density > 0) || !std::isfinite(m.density)) bad("materials[" + m.name + "].density", "must be > 0");
    if (!(m.youngs_modulus > 0) || !std::isfinite(m.youngs_modulus))
        bad("materials[" + m.name + "].youngs_modulus", "must be > 0");
    if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
        bad("materials[" + m.name + "].poisson_ratio", "must be in (-1, 0.5)");
}

}  // namespace

void bind_scene(py::module_& m) {
    py::class_<MaterialRef>(m, "SceneMaterial", "A material of a Scene; setting an attribute changes the scene.")
        .def_property_readonly("name", [](const MaterialRef& r) { return r.get().name; })
        .def_property_readonly("index", [](const MaterialRef& r) { return r.index; })
        .def_property(
            "density", [](const MaterialRef& r) { return r.get().density; },
            [](MaterialRef& r, double v) {
                Material x = r.get();
                x.density = v;
                check_material(x);
                r.holder->touch();
                r.get() = x;
            },
            "kg/m^3")
        .def_property(
            "youngs_modulus", [](const MaterialRef& r) { return r.get().youngs_modulus; },
            [](MaterialRef& r, double v) {
                Material x = r.get();
                x.youngs_modulus = v;
                check_material(x);
                r.holder->touch();
                r.get() = x;
            },
            "Pa")
        .def_property(
            "poisson_ratio", [](const MaterialRef& r) { return r.get().poisson_ratio; },
            [](MaterialRef& r, double v) {
                Material x = r.get();
                x.poisson_ratio = v;
                check_material(x);
                r.holder->touch();
                r.get() = x;
            })
        .def_property_readonly(
            "properties", [](const MaterialRef& r) { return r.get().properties; },
            "further named properties (a copy; set_property changes one)")
        .def("set_property",
             [](MaterialRef& r, const std::string& name, double value) {
                 r.holder->touch();
                 r.get().properties[name] = value;
             })
        .def("__repr__", [](const MaterialRef& r) { return "<kiesel.SceneMaterial " + r.get().name + ">"; });

    auto scene = py::class_<SceneHolder, std::shared_ptr<SceneHolder>>(
        m, "Scene",
        "A scene (docs/scene.md): Scene.load('scene.yaml'), Scene.from_yaml(text), or Scene() to build one in code.");
    scene
        .def(py::init([] {
                 // The default models (core/scene.hpp) with every parameter, as the reader gives them.
                 auto h = std::make_shared<SceneHolder>();
                 const std::pair<std::vector<ModelSpec>*, catalog::Family> families[] = {
                     {&h->scene.particle_particle, catalog::Family::ParticleParticle},
                     {&h->scene.particle_wall, catalog::Family::ParticleWall},
                     {&h->scene.solid_bond, catalog::Family::SolidBond}};
                 for (auto [models, family] : families)
                     for (ModelSpec& spec : *models) spec = model_spec(family, py::str(spec.name));
                 h->changed = true;
                 return h;
             }),
             "An empty scene to build in code: no materials, particles or walls; time_step, end_time and "
             "save_interval must be set.")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                auto h = std::make_shared<SceneHolder>();
                h->scene = io::read_scene(path.string());
                return h;
            },
            py::arg("path"), "Reads a YAML scene file; an error is a kiesel.InputError (file, line, field, why).")
        .def_static(
            "from_yaml",
            [](const std::string& text, const std::string& name, const std::string& base_dir) {
                auto h = std::make_shared<SceneHolder>();
                h->scene = io::parse_scene(text, name, base_dir);
                return h;
            },
            py::arg("text"), py::arg("name") = "<string>", py::arg("base_dir") = "",
            "Reads a scene from YAML text; `name` names it in errors, relative files resolve against base_dir.")
        .def("copy", [](const SceneHolder& h) { return std::make_shared<SceneHolder>(h); })
        .def_property_readonly("source_file", [](const SceneHolder& h) { return h.scene.source_file; })
        .def_property_readonly(
            "text", [](const SceneHolder& h) { return h.scene.source_text; },
            "the YAML text read; '' once the scene was changed in code")
        .def_property_readonly("changed", [](const SceneHolder& h) { return h.changed; })
        .def(
            "to_yaml",
            [](const SceneHolder& h) {
                return io::write_scene_yaml(h.scene, {h.scene.source_text, {}});
            },
            "The scene as YAML that reads back to the same scene, every number to the bit (docs/scene.md, \"Saving "
            "scenes\"): expanded (particles, meshes and inflows written out), self-contained; the leading comments "
            "of the text it was read from are kept while it is unchanged.")
        .def(
            "save",
            [](const SceneHolder& h, const std::filesystem::path& path) {
                io::save_scene(h.scene, path.string(), {h.scene.source_text, {}});
            },
            py::arg("path"), "Writes to_yaml() to the file `path` (replaced).")
        .def_property_readonly("warnings", [](const SceneHolder& h) { return h.scene.warnings; })
        .def_property(
            "time_step", [](const SceneHolder& h) { return h.scene.time_step; },
            [](SceneHolder& h, double v) {
                if (!(v > 0) || !std::isfinite(v)) bad("simulation.time_step", "must be > 0");
                h.touch();
                h.scene.time_step = v;
            },
            "s")
        .def_property(
            "end_time", [](const SceneHolder& h) { return h.scene.end_time; },
            [](SceneHolder& h, double v) {
                if (!(v > 0) || !std::isfinite(v)) bad("simulation.end_time", "must be > 0");
                h.touch();
                h.scene.end_time = v;
            },
            "s (a run may also stop earlier: Run(..., until=t) leaves the scene as it is)")
        .def_property(
            "save_interval", [](const SceneHolder& h) { return h.scene.save_interval; },
            [](SceneHolder& h, double v) {
                if (!(v > 0) || !std::isfinite(v)) bad("simulation.save_interval", "must be > 0");
                h.touch();
                h.scene.save_interval = v;
            },
            "s")
        .def_property(
            "gravity", [](const SceneHolder& h) { return take(std::vector<Vec3>{h.scene.gravity}).attr("reshape")(3); },
            [](SceneHolder& h, const py::object& v) {
                const Vec3 g = vec3(v, "gravity");
                h.touch();
                h.scene.gravity = g;
            },
            "m/s^2")
        .def_property(
            "seed", [](const SceneHolder& h) { return h.scene.seed; },
            [](SceneHolder& h, std::uint64_t v) {
                h.touch();
                h.scene.seed = v;
            })
        .def_property(
            "device", [](const SceneHolder& h) { return h.scene.device; },
            [](SceneHolder& h, const std::string& v) {
                if (v != "cpu" && v != "gpu" && v != "device-host") bad("simulation.device", "cpu, gpu or device-host");
                h.touch();
                h.scene.device = v;
            })
        .def_property(
            "initial_temperature", [](const SceneHolder& h) { return h.scene.initial_temperature; },
            [](SceneHolder& h, double v) {
                if (!(v > 0)) bad("initial_temperature", "must be > 0");
                h.touch();
                h.scene.initial_temperature = v;
            },
            "K")
        // Materials and interactions.
        .def_property_readonly("materials",
                               [](const std::shared_ptr<SceneHolder>& h) {
                                   py::list out;
                                   for (std::size_t i = 0; i < h->scene.materials.size(); ++i)
                                       out.append(MaterialRef{h, i});
                                   return out;
                               })
        .def(
            "add_material",
            [](SceneHolder& h, const std::string& name, double density, double youngs_modulus, double poisson_ratio,
               const std::map<std::string, double>& properties) {
                if (name.empty() || h.scene.material_index(name) >= 0) bad("materials", "a new, non-empty name");
                Material mat{name, density, youngs_modulus, poisson_ratio, properties};
                check_material(mat);
                h.touch();
                h.scene.materials.push_back(mat);
                return h.scene.materials.size() - 1;
            },
            py::arg("name"), py::arg("density"), py::arg("youngs_modulus"), py::arg("poisson_ratio"),
            py::arg("properties") = std::map<std::string, double>{}, "Adds a material; returns its index.")
        .def("material_index",
             [](const SceneHolder& h, const std::string& name) { return h.scene.material_index(name); })
        .def(
            "interaction",
            [](const SceneHolder& h, const py::object& a, const py::object& b) {
                const Interaction& i = h.scene.interactions.get(material_of(h, a), material_of(h, b));
                py::dict d;
                d["restitution"] = i.restitution;
                d["sliding_friction"] = i.sliding_friction;
                d["rolling_friction"] = i.rolling_friction;
                return d;
            },
            py::arg("a"), py::arg("b"))
        .def(
            "set_interaction",
            [](SceneHolder& h, std::optional<double> restitution, std::optional<double> sliding,
               std::optional<double> rolling, const py::object& materials) {
                Interaction* target = &h.scene.interactions.fallback;
                Interaction pair;
                std::pair<int, int> key{-1, -1};
                if (!materials.is_none()) {
                    const auto t = materials.cast<py::tuple>();
                    const int a = material_of(h, t[0]), b = material_of(h, t[1]);
                    key = {std::min(a, b), std::max(a, b)};
                    pair = h.scene.interactions.get(a, b);
                    target = &pair;
                }
                Interaction x = *target;
                if (restitution) x.restitution = *restitution;
                if (sliding) x.sliding_friction = *sliding;
                if (rolling) x.rolling_friction = *rolling;
                if (!(x.restitution > 0 && x.restitution <= 1)) bad("interactions.restitution", "must be in (0, 1]");
                if (!(x.sliding_friction >= 0) || !(x.rolling_friction >= 0))
                    bad("interactions", "frictions must be >= 0");
                h.touch();
                if (key.first < 0)
                    h.scene.interactions.fallback = x;
                else
                    h.scene.interactions.pairs[key] = x;
            },
            py::arg("restitution") = py::none(), py::arg("sliding_friction") = py::none(),
            py::arg("rolling_friction") = py::none(), py::arg("materials") = py::none(),
            "Sets the default interaction, or that of the pair materials=(a, b) (names or indices).")
        // Models.
        .def_property_readonly("particle_particle",
                               [](const SceneHolder& h) { return model_list(h.scene.particle_particle); })
        .def_property_readonly("particle_wall", [](const SceneHolder& h) { return model_list(h.scene.particle_wall); })
        .def_property_readonly("external_fields",
                               [](const SceneHolder& h) { return model_list(h.scene.external_fields); })
        .def(
            "set_models",
            [](SceneHolder& h, const py::object& pp, const py::object& pw, const py::object& fields) {
                Scene s = h.scene;
                if (!pp.is_none()) s.particle_particle = models_from(catalog::Family::ParticleParticle, pp);
                if (!pw.is_none()) s.particle_wall = models_from(catalog::Family::ParticleWall, pw);
                if (!fields.is_none()) s.external_fields = models_from(catalog::Family::ExternalField, fields);
                h.touch();
                h.scene.particle_particle = std::move(s.particle_particle);
                h.scene.particle_wall = std::move(s.particle_wall);
                h.scene.external_fields = std::move(s.external_fields);
            },
            py::arg("particle_particle") = py::none(), py::arg("particle_wall") = py::none(),
            py::arg("external_fields") = py::none(),
            "Each a model name, a (name, {parameter: value}) pair, or a list of them (catalogue defaults for the "
            "rest).")
        // Particles.
        .def_property_readonly("particle_count", [](const SceneHolder& h) { return h.scene.particles.size(); })
        .def_property(
            "positions", [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::position); },
            [](SceneHolder& h, const py::object& v) {
                set_vectors(h, &ParticleInit::position, v, "particles.position");
            },
            "m, (N, 3)")
        .def_property(
            "velocities", [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::velocity); },
            [](SceneHolder& h, const py::object& v) {
                set_vectors(h, &ParticleInit::velocity, v, "particles.velocity");
            },
            "m/s, (N, 3)")
        .def_property(
            "angular_velocities",
            [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::angular_velocity); },
            [](SceneHolder& h, const py::object& v) {
                set_vectors(h, &ParticleInit::angular_velocity, v, "particles.angular_velocity");
            },
            "rad/s, (N, 3)")
        .def_property(
            "radii", [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::radius); },
            [](SceneHolder& h, const py::object& v) {
                const Array a = rows(v, static_cast<py::ssize_t>(h.scene.particles.size()), 1, "particles.radius");
                for (py::ssize_t i = 0; i < a.size(); ++i)
                    if (!(a.data()[i] > 0)) bad("particles.radius", "must be > 0");
                h.touch();
                for (std::size_t i = 0; i < h.scene.particles.size(); ++i)
                    h.scene.particles[i].radius = h.scene.particles[i].contact_radius = a.data()[i];
            },
            "m; setting them sets the contact radii too")
        .def_property(
            "contact_radii",
            [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::contact_radius); },
            [](SceneHolder& h, const py::object& v) {
                const Array a =
                    rows(v, static_cast<py::ssize_t>(h.scene.particles.size()), 1, "particles.contact_radius");
                for (std::size_t i = 0; i < h.scene.particles.size(); ++i)
                    if (!(a.data()[i] >= h.scene.particles[i].radius))
                        bad("particles.contact_radius", "must be >= the radius");
                h.touch();
                for (std::size_t i = 0; i < h.scene.particles.size(); ++i)
                    h.scene.particles[i].contact_radius = a.data()[i];
            },
            "m")
        .def_property(
            "particle_materials",
            [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::material); },
            [](SceneHolder& h, const py::object& v) {
                const auto a = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(v);
                if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.size()) != h.scene.particles.size())
                    bad("particles.material", "expected one material index per particle");
                for (py::ssize_t i = 0; i < a.size(); ++i) material_of(h, py::int_(a.data()[i]));
                h.touch();
                for (std::size_t i = 0; i < h.scene.particles.size(); ++i) h.scene.particles[i].material = a.data()[i];
            })
        .def_property_readonly(
            "temperatures", [](const SceneHolder& h) { return particle_column(h.scene, &ParticleInit::temperature); },
            "K; 0: the scene's initial_temperature")
        .def(
            "add_particles",
            [](SceneHolder& h, const py::object& positions, const py::object& radius, const py::object& material,
               const py::object& velocities, const py::object& angular_velocities) {
                const Array x = rows(positions, -1, 3, "particles.position");
                const auto n = static_cast<std::size_t>(x.shape(0));
                const Array r = Array::ensure(radius);
                if (!r || (r.size() != 1 && static_cast<std::size_t>(r.size()) != n))
                    bad("particles.radius", "one radius, or one per particle");
                const int mat = material_of(h, material);
                // Optional arrays: a default-made py::array_t is an empty array, not a null one, so the
                // flags below say whether each was given.
                const bool has_v = !velocities.is_none(), has_w = !angular_velocities.is_none();
                const Array v = has_v ? rows(velocities, static_cast<py::ssize_t>(n), 3, "particles.velocity") : x;
                const Array w =
                    has_w ? rows(angular_velocities, static_cast<py::ssize_t>(n), 3, "particles.angular_velocity") : x;
                std::vector<ParticleInit> added(n);
                for (std::size_t i = 0; i < n; ++i) {
                    ParticleInit& p = added[i];
                    p.radius = p.contact_radius = r.data()[r.size() == 1 ? 0 : i];
                    if (!(p.radius > 0) || !std::isfinite(p.radius)) bad("particles.radius", "must be > 0");
                    p.material = mat;
                    p.position = {x.data()[3 * i], x.data()[3 * i + 1], x.data()[3 * i + 2]};
                    if (has_v) p.velocity = {v.data()[3 * i], v.data()[3 * i + 1], v.data()[3 * i + 2]};
                    if (has_w) p.angular_velocity = {w.data()[3 * i], w.data()[3 * i + 1], w.data()[3 * i + 2]};
                }
                h.touch();
                const std::size_t first = h.scene.particles.size();
                h.scene.particles.insert(h.scene.particles.end(), added.begin(), added.end());
                return py::module_::import("builtins").attr("range")(first, first + n);
            },
            py::arg("positions"), py::arg("radius"), py::arg("material") = 0, py::arg("velocities") = py::none(),
            py::arg("angular_velocities") = py::none(),
            "Appends particles at positions (N, 3) m with one radius or one each (m) of one material (name or "
            "index); returns the range of their ids.")
        // Walls and the domain.
        .def_property_readonly("wall_count", [](const SceneHolder& h) { return h.scene.walls.size(); })
        .def_property_readonly(
            "walls",
            [](const SceneHolder& h) {
                py::list out;
                for (const WallSpec& w : h.scene.walls) {
                    py::dict d;
                    d["name"] = w.name;
                    d["material"] = w.material;
                    auto [vertices, triangles] = mesh_arrays(w.mesh).cast<std::pair<py::object, py::object>>();
                    d["vertices"] = vertices;
                    d["triangles"] = triangles;
                    d["velocity"] = tuple3(w.velocity);
                    d["angular_velocity"] = tuple3(w.angular_velocity);
                    d["rotation_center"] = tuple3(w.rotation_center);
                    d["motion"] = w.motion.kind == WallMotion::Kind::Constant ? "constant" : "program";
                    out.append(d);
                }
                return out;
            },
            "copies of the walls: name, material, vertices, triangles, velocity, angular_velocity, ...")
        .def(
            "add_wall",
            [](SceneHolder& h, const std::string& name, const py::object& vertices, const py::object& triangles,
               const py::object& material, const py::object& velocity, const py::object& angular_velocity,
               const py::object& rotation_center) {
                WallSpec w;
                w.name = name.empty() ? "wall[" + std::to_string(h.scene.walls.size()) + "]" : name;
                w.material = material_of(h, material);
                const Array v = rows(vertices, -1, 3, "walls.vertices");
                for (py::ssize_t i = 0; i < v.shape(0); ++i)
                    w.mesh.vertices.push_back({v.data()[3 * i], v.data()[3 * i + 1], v.data()[3 * i + 2]});
                const auto t = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(triangles);
                if (!t || t.ndim() != 2 || t.shape(1) != 3) bad("walls.triangles", "expected an array of shape (T, 3)");
                for (py::ssize_t i = 0; i < t.shape(0); ++i) {
                    std::array<std::uint32_t, 3> tri{};
                    for (int k = 0; k < 3; ++k) {
                        const std::int64_t id = t.data()[3 * i + k];
                        if (id < 0 || id >= v.shape(0)) bad("walls.triangles", "a vertex index out of range");
                        tri[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(id);
                    }
                    w.mesh.triangles.push_back(tri);
                }
                if (w.mesh.triangles.empty()) bad("walls.triangles", "a wall needs at least one triangle");
                w.velocity = vec3(velocity, "walls.velocity");
                w.angular_velocity = vec3(angular_velocity, "walls.angular_velocity");
                w.rotation_center = vec3(rotation_center, "walls.rotation_center");
                h.touch();
                h.scene.walls.push_back(std::move(w));
                return h.scene.walls.size() - 1;
            },
            py::arg("name"), py::arg("vertices"), py::arg("triangles"), py::arg("material") = 0,
            py::arg("velocity") = py::make_tuple(0, 0, 0), py::arg("angular_velocity") = py::make_tuple(0, 0, 0),
            py::arg("rotation_center") = py::make_tuple(0, 0, 0),
            "Adds a wall from a triangle mesh (vertices (V, 3) m, triangles (T, 3)) with a constant velocity and "
            "angular velocity about rotation_center; returns its index.")
        .def_property(
            "domain",
            [](const SceneHolder& h) -> py::object {
                if (!h.scene.domain.enabled) return py::none();
                return py::make_tuple(tuple3(h.scene.domain.min), tuple3(h.scene.domain.max));
            },
            [](SceneHolder& h, const py::object& v) {
                Domain d = h.scene.domain;
                if (v.is_none()) {
                    if (d.any_periodic()) bad("domain", "a periodic domain cannot be removed from Python");
                    d.enabled = false;
                } else {
                    const auto t = v.cast<py::tuple>();
                    d.enabled = true;
                    d.min = vec3(t[0], "domain.min");
                    d.max = vec3(t[1], "domain.max");
                    if (!(d.min.x < d.max.x && d.min.y < d.max.y && d.min.z < d.max.z))
                        bad("domain", "min must be below max on every axis");
                }
                h.touch();
                h.scene.domain = d;
            },
            "(min, max) m, particles leaving it are removed; None: no domain")
        .def_property_readonly("bond_count", [](const SceneHolder& h) { return h.scene.bonds.size(); })
        .def_property_readonly(
            "bonds",
            [](const SceneHolder& h) {
                auto* copy = new std::vector<BondSpec>(h.scene.bonds);
                py::capsule owner(copy, [](void* p) { delete static_cast<std::vector<BondSpec>*>(p); });
                return bond_table(*copy, owner);
            },
            "copies: dict of arrays i, j, diameter, initial_length, material")
        .def("__repr__", [](const SceneHolder& h) {
            return "<kiesel.Scene " +
                   (h.scene.source_file.empty() ? std::string("(built in code)") : h.scene.source_file) + ": " +
                   std::to_string(h.scene.particles.size()) + " particles, " + std::to_string(h.scene.walls.size()) +
                   " walls>";
        });

    m.def(
        "box_mesh",
        [](const py::object& lo, const py::object& hi, bool open_top) {
            return mesh_arrays(geometry::make_box(vec3(lo, "min"), vec3(hi, "max"), open_top));
        },
        py::arg("min"), py::arg("max"), py::arg("open_top") = false,
        "(vertices, triangles) of an axis-aligned box, normals inwards; open_top leaves out the +z face");
    m.def(
        "plane_mesh",
        [](const py::object& center, const py::object& normal, double size, int subdivisions) {
            return mesh_arrays(
                geometry::make_plane(vec3(center, "center"), vec3(normal, "normal"), size, subdivisions));
        },
        py::arg("center"), py::arg("normal"), py::arg("size"), py::arg("subdivisions") = 1,
        "(vertices, triangles) of a square plane of side size (m)");
    m.def(
        "cylinder_mesh",
        [](const py::object& base, const py::object& axis, double radius, double height, int segments, bool bottom_cap,
           bool top_cap) {
            return mesh_arrays(geometry::make_cylinder(vec3(base, "base"), vec3(axis, "axis"), radius, height, segments,
                                                       bottom_cap, top_cap));
        },
        py::arg("base"), py::arg("axis"), py::arg("radius"), py::arg("height"), py::arg("segments") = 32,
        py::arg("bottom_cap") = false, py::arg("top_cap") = false,
        "(vertices, triangles) of a cylinder's side (and caps), normals inwards");
}

}  // namespace kiesel::python
