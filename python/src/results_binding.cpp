// Results: a results file (io::ResultsReader) with its static data as numpy views of the reader's
// own vectors, frames read on demand (the GIL released while HDF5 reads; Debian's HDF5 is built
// thread-safe), the state at any time by interpolation, and refresh() to follow a live run.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "kiesel/geometry/triangle_mesh.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "numpy_views.hpp"

namespace kiesel::python {

namespace {

// The reader, and a lock: refresh() changes it while another Python thread may read a frame.
struct ResultsFile {
    explicit ResultsFile(const std::string& path) : reader(path) {}
    io::ResultsReader reader;
    std::mutex mutex;
};

std::size_t frame_index(const ResultsFile& r, py::ssize_t k) {
    const auto n = static_cast<py::ssize_t>(r.reader.frame_count());
    if (k < 0) k += n;
    if (k < 0 || k >= n)
        throw py::index_error("frame " + std::to_string(k) + " of a file with " + std::to_string(n) + " frames");
    return static_cast<std::size_t>(k);
}

}  // namespace

py::dict bond_table(const std::vector<BondSpec>& bonds, py::handle base) {
    py::dict d;
    d["i"] = member_view(bonds, &BondSpec::i, base);
    d["j"] = member_view(bonds, &BondSpec::j, base);
    d["diameter"] = member_view(bonds, &BondSpec::diameter, base);
    d["initial_length"] = member_view(bonds, &BondSpec::initial_length, base);
    d["material"] = member_view(bonds, &BondSpec::material, base);
    return d;
}

void bind_results(py::module_& m) {
    py::class_<Material>(m, "Material", "A material as a results file stores it (name, density, E, nu).")
        .def_readonly("name", &Material::name)
        .def_readonly("density", &Material::density, "kg/m^3")
        .def_readonly("youngs_modulus", &Material::youngs_modulus, "Pa")
        .def_readonly("poisson_ratio", &Material::poisson_ratio)
        .def("__repr__", [](const Material& mat) { return "<kiesel.Material " + mat.name + ">"; });

    py::class_<WallSpec>(m, "Wall", "A wall's initial mesh as a results file stores it.")
        .def_readonly("name", &WallSpec::name)
        .def_readonly("material", &WallSpec::material, "index into Results.materials")
        .def_property_readonly("rotation_center",
                               [](const WallSpec& w) {
                                   return py::make_tuple(w.rotation_center.x, w.rotation_center.y, w.rotation_center.z);
                               })
        .def_property_readonly(
            "vertices", [](py::object self) { return view(self.cast<const WallSpec&>().mesh.vertices, self); },
            "m, (V, 3), at t = 0")
        .def_property_readonly(
            "triangles",
            [](py::object self) {
                const auto& t = self.cast<const WallSpec&>().mesh.triangles;
                return strided_view<std::uint32_t>(t.data(), t.size(), 3 * sizeof(std::uint32_t), 3, self);
            },
            "(T, 3) vertex indices; the contact history's triangle ids count the triangles of wall 0, then wall 1, ...")
        .def("__repr__", [](const WallSpec& w) {
            return "<kiesel.Wall " + w.name + ", " + std::to_string(w.mesh.size()) + " triangles>";
        });

    py::class_<ResultsFile, std::shared_ptr<ResultsFile>>(
        m, "Results",
        "A results file (docs/results-format.md), also one a run is still writing (refresh()). Static "
        "arrays are read-only views of the reader's memory; frames are read on demand.")
        .def(py::init([](const std::filesystem::path& path) { return std::make_shared<ResultsFile>(path.string()); }),
             py::arg("path"))
        .def_property_readonly("path", [](const ResultsFile& r) { return r.reader.path(); })
        .def(
            "refresh",
            [](ResultsFile& r) {
                std::lock_guard lock(r.mutex);
                r.reader.refresh();
                return r.reader.frame_count();
            },
            "Re-reads the frame count (follows a run that is still writing); returns it.")
        .def_property_readonly("frame_count", [](const ResultsFile& r) { return r.reader.frame_count(); })
        .def("__len__", [](const ResultsFile& r) { return r.reader.frame_count(); })
        .def_property_readonly(
            "times", [](const ResultsFile& r) { return take(r.reader.times()); }, "s, one per frame")
        .def(
            "frame",
            [](ResultsFile& r, py::ssize_t k, const std::optional<std::vector<std::string>>& datasets) {
                const std::size_t i = frame_index(r, k);
                py::gil_scoped_release release;
                std::lock_guard lock(r.mutex);
                return std::make_shared<Frame>(datasets ? r.reader.read_frame(i, *datasets) : r.reader.read_frame(i));
            },
            py::arg("k"), py::arg("datasets") = py::none(),
            "Frame k (negative: from the end), read from the file. datasets: read only these /frames datasets "
            "('position', 'velocity', 'wall_force', ...; 'history' for the contact history) besides time, step "
            "and the contact counts; the other arrays are then empty (the walls' and bonds' states zero).")
        .def(
            "__getitem__",
            [](ResultsFile& r, py::ssize_t k) {
                const std::size_t i = frame_index(r, k);
                py::gil_scoped_release release;
                std::lock_guard lock(r.mutex);
                return std::make_shared<Frame>(r.reader.read_frame(i));
            },
            py::arg("k"))
        .def(
            "at",
            [](ResultsFile& r, double t) {
                py::gil_scoped_release release;
                std::lock_guard lock(r.mutex);
                try {
                    return std::make_shared<Frame>(io::interpolate_frame(r.reader, t));
                } catch (const std::out_of_range& e) {
                    throw py::value_error(e.what());
                }
            },
            py::arg("t"),
            "The state at time t (s) by linear interpolation between the saved frames (exactly a saved frame at "
            "its time; no contact history): for display and analysis, not a simulated state.")
        // The file and the run that wrote it.
        .def_property_readonly("file_size_bytes", [](const ResultsFile& r) { return r.reader.file_size_bytes(); })
        .def_property_readonly("kiesel_version", [](const ResultsFile& r) { return r.reader.kiesel_version(); })
        .def_property_readonly("created", [](const ResultsFile& r) { return r.reader.created(); })
        .def_property_readonly("scene_text", [](const ResultsFile& r) { return r.reader.scene_text(); })
        .def_property_readonly("source_file", [](const ResultsFile& r) { return r.reader.source_file(); })
        .def_property_readonly("time_step", [](const ResultsFile& r) { return r.reader.time_step(); })
        .def_property_readonly("end_time", [](const ResultsFile& r) { return r.reader.end_time(); })
        .def_property_readonly("save_interval", [](const ResultsFile& r) { return r.reader.save_interval(); })
        .def_property_readonly(
            "gravity",
            [](const ResultsFile& r) { return take(std::vector<Vec3>{r.reader.gravity()}).attr("reshape")(3); })
        .def_property_readonly("seed", [](const ResultsFile& r) { return r.reader.seed(); })
        .def_property_readonly("pp_model", [](const ResultsFile& r) { return r.reader.pp_model(); })
        .def_property_readonly("pw_model", [](const ResultsFile& r) { return r.reader.pw_model(); })
        .def_property_readonly("bond_model", [](const ResultsFile& r) { return r.reader.bond_model(); })
        .def_property_readonly(
            "contents",
            [](const ResultsFile& r) {
                const io::ResultsContents& c = r.reader.contents();
                py::dict d;
                d["temperature"] = c.temperature;
                d["pair_aux"] = c.pair_aux;
                d["wall_aux"] = c.wall_aux;
                d["pair_rolling"] = c.pair_rolling;
                d["wall_rolling"] = c.wall_rolling;
                d["bonds"] = c.bonds;
                d["displacement"] = c.displacement;
                d["wall_motion"] = c.wall_motion;
                d["collisions"] = c.collisions;
                return d;
            },
            "Which optional datasets the file holds")
        .def_property_readonly(
            "collisions",
            [](ResultsFile& r) -> py::object {
                std::vector<CollisionRecord> c;
                bool held = false;
                {
                    py::gil_scoped_release release;
                    std::lock_guard<std::mutex> lock(r.mutex);
                    held = r.reader.contents().collisions;
                    if (held) c = r.reader.collisions();
                }
                if (!held) return py::none();
                std::vector<std::uint32_t> i, j;
                std::vector<std::uint8_t> kind;
                std::vector<double> start, end, duration, fn, f, vin, vin_t, vout, vout_t, energy;
                for (const CollisionRecord& x : c) {
                    i.push_back(x.i);
                    j.push_back(x.j);
                    kind.push_back(x.kind);
                    start.push_back(x.start_time);
                    end.push_back(x.end_time);
                    duration.push_back(x.duration());
                    fn.push_back(x.max_normal_force);
                    f.push_back(x.max_force);
                    vin.push_back(x.impact_normal_velocity);
                    vin_t.push_back(x.impact_tangential_velocity);
                    vout.push_back(x.rebound_normal_velocity);
                    vout_t.push_back(x.rebound_tangential_velocity);
                    energy.push_back(x.dissipated_energy);
                }
                py::dict d;
                d["i"] = take(std::move(i));
                d["j"] = take(std::move(j));
                d["kind"] = take(std::move(kind));
                d["start_time"] = take(std::move(start));
                d["end_time"] = take(std::move(end));
                d["duration"] = take(std::move(duration));
                d["max_normal_force"] = take(std::move(fn));
                d["max_force"] = take(std::move(f));
                d["impact_normal_velocity"] = take(std::move(vin));
                d["impact_tangential_velocity"] = take(std::move(vin_t));
                d["rebound_normal_velocity"] = take(std::move(vout));
                d["rebound_tangential_velocity"] = take(std::move(vout_t));
                d["dissipated_energy"] = take(std::move(energy));
                return d;
            },
            "The collision records (/collisions, docs/results-format.md) as a dict of numpy arrays, one entry "
            "per record in (end time, kind, i, j) order: i, j (particle id, or for kind 1 the wall index), kind "
            "(0 particle-particle, 1 particle-wall), start_time, end_time, duration (s), max_normal_force, "
            "max_force (N), impact_/rebound_normal_velocity, impact_/rebound_tangential_velocity (m/s), "
            "dissipated_energy (J); None for a file without them (a scene without `collisions`)")
        // Static data of the particles, indexed by particle id.
        .def_property_readonly("particle_count", [](const ResultsFile& r) { return r.reader.particle_count(); })
        .def_property_readonly(
            "particle_ids",
            [](const ResultsFile& r) {
                std::vector<std::uint32_t> ids(r.reader.particle_count());
                for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint32_t>(i);
                return take(std::move(ids));
            },
            "0 ... N-1: a particle's id is its index in every per-particle array")
        .def_property_readonly(
            "radii", [](py::object self) { return view(self.cast<const ResultsFile&>().reader.radius(), self); }, "m")
        .def_property_readonly(
            "contact_radii",
            [](py::object self) { return view(self.cast<const ResultsFile&>().reader.contact_radius(), self); }, "m")
        .def_property_readonly(
            "particle_materials",
            [](py::object self) { return view(self.cast<const ResultsFile&>().reader.material(), self); },
            "index into materials, per particle")
        .def_property_readonly(
            "insert_times",
            [](py::object self) -> py::object {
                const auto& t = self.cast<const ResultsFile&>().reader.insert_time();
                if (t.empty()) return py::none();
                return view(t, self);
            },
            "s, when each particle enters the run (scenes with inflows); None in files without it")
        .def_property_readonly(
            "masses",
            [](const ResultsFile& r) {
                // The engines' own expression (sim/particle_state.cpp), so the masses are theirs to the bit.
                const auto& radius = r.reader.radius();
                const auto& material = r.reader.material();
                const auto& materials = r.reader.materials();
                std::vector<double> mass(radius.size());
                for (std::size_t i = 0; i < mass.size(); ++i) {
                    const double rho = materials.at(static_cast<std::size_t>(material[i])).density;
                    mass[i] = rho * 4.0 / 3.0 * M_PI * radius[i] * radius[i] * radius[i];
                }
                return take(std::move(mass));
            },
            "kg, rho 4/3 pi r^3 as the engines compute it")
        .def_property_readonly("materials", [](const ResultsFile& r) { return r.reader.materials(); })
        .def_property_readonly("wall_count", [](const ResultsFile& r) { return r.reader.wall_count(); })
        .def_property_readonly("walls",
                               [](py::object self) {
                                   py::list walls;
                                   for (const WallSpec& w : self.cast<const ResultsFile&>().reader.walls())
                                       walls.append(py::cast(&w, py::return_value_policy::reference_internal, self));
                                   return walls;
                               })
        .def(
            "wall_vertices",
            [](const ResultsFile& r, std::size_t w, const Frame& frame) {
                const auto& walls = r.reader.walls();
                if (w >= walls.size() || w >= frame.walls.size())
                    throw py::index_error("wall " + std::to_string(w) + " of " + std::to_string(walls.size()));
                // The mesh at a saved time: rotated about the initial rotation centre, then shifted (core/frame.hpp).
                TriangleMesh mesh = walls[w].mesh;
                geometry::rotate(mesh, frame.walls[w].rotation, walls[w].rotation_center);
                geometry::translate(mesh, frame.walls[w].offset);
                return take(std::move(mesh.vertices));
            },
            py::arg("wall"), py::arg("frame"), "m, (V, 3): the wall's vertices at the frame's time")
        .def_property_readonly("bond_count", [](const ResultsFile& r) { return r.reader.bond_count(); })
        .def_property_readonly(
            "bonds", [](py::object self) { return bond_table(self.cast<const ResultsFile&>().reader.bonds(), self); },
            "The solid bonds: dict of arrays i, j (particle ids), diameter, initial_length (m), material")
        .def("__repr__", [](const ResultsFile& r) {
            return "<kiesel.Results " + r.reader.path() + ": " + std::to_string(r.reader.particle_count()) +
                   " particles, " + std::to_string(r.reader.frame_count()) + " frames>";
        });
}

}  // namespace kiesel::python
