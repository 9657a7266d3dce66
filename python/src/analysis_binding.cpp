// The analysis library (src/kiesel/analysis/analysis.hpp) as it is: its request structs with their
// fields, analyze() and values_at() returning the table's columns as numpy arrays that take over
// the C++ vectors (no copy). Nothing is computed here or in Python (no analysis written twice);
// python/kiesel/_analysis.py only turns keyword arguments into a request.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

#include "bindings.hpp"
#include "kiesel/analysis/analysis.hpp"
#include "numpy_views.hpp"

namespace kiesel::python {

namespace {

// (names, units, columns): the package makes its kiesel.Table from them.
py::tuple columns(analysis::Table&& t) {
    py::list arrays;
    for (std::vector<double>& c : t.columns) arrays.append(take(std::move(c)));
    return py::make_tuple(t.names, t.units, arrays);
}

analysis::Statistic statistic(const std::string& name) {
    using S = analysis::Statistic;
    if (name == "mean") return S::mean;
    if (name == "min") return S::min;
    if (name == "max") return S::max;
    if (name == "sum") return S::sum;
    if (name == "count") return S::count;
    if (name == "distribution") return S::distribution;
    throw py::value_error("statistic '" + name + "': one of mean, min, max, sum, count, distribution");
}

}  // namespace

void bind_analysis(py::module_& m) {
    m.attr("HAVE_ANALYSIS") = true;
    using analysis::Point;
    py::class_<analysis::Region>(m, "Region",
                                 "An analysis volume: Region.box(min, max), sphere(center, radius), cylinder(base, "
                                 "axis, radius, height), or named(name) for a volume of the scene's `volumes`.")
        .def(py::init<>())
        .def_static("box", &analysis::Region::box, py::arg("min"), py::arg("max"))
        .def_static("sphere", &analysis::Region::sphere, py::arg("center"), py::arg("radius"))
        .def_static("cylinder", &analysis::Region::cylinder, py::arg("base"), py::arg("axis"), py::arg("radius"),
                    py::arg("height"))
        .def_static("named", &analysis::Region::named, py::arg("name"))
        .def_readwrite("shape", &analysis::Region::shape)
        .def_readwrite("name", &analysis::Region::name)
        .def_readwrite("min", &analysis::Region::min)
        .def_readwrite("max", &analysis::Region::max)
        .def_readwrite("base", &analysis::Region::base)
        .def_readwrite("axis", &analysis::Region::axis)
        .def_readwrite("center", &analysis::Region::center)
        .def_readwrite("radius", &analysis::Region::radius)
        .def_readwrite("height", &analysis::Region::height)
        .def("__repr__",
             [](const analysis::Region& r) { return "<kiesel.Region " + (r.empty() ? "everywhere" : r.shape) + ">"; });

    py::class_<analysis::Filter>(m, "AnalysisFilter")
        .def(py::init<>())
        .def_readwrite("materials", &analysis::Filter::materials)
        .def_readwrite("min_diameter", &analysis::Filter::min_diameter)
        .def_readwrite("max_diameter", &analysis::Filter::max_diameter)
        .def_readwrite("volume", &analysis::Filter::volume)
        .def_readwrite("t_begin", &analysis::Filter::t_begin)
        .def_readwrite("t_end", &analysis::Filter::t_end);

    py::class_<analysis::Request>(m, "AnalysisRequest",
                                  "One analysis (kiesel.analyze builds it from keyword arguments).")
        .def(py::init<>())
        .def_readwrite("target", &analysis::Request::target)
        .def_readwrite("quantity", &analysis::Request::quantity)
        .def_readwrite("component", &analysis::Request::component)
        .def_property(
            "statistics",
            [](const analysis::Request& r) {
                static const char* const kNames[] = {"mean", "min", "max", "sum", "count", "distribution"};
                std::vector<std::string> out;
                for (analysis::Statistic s : r.statistics) out.push_back(kNames[static_cast<int>(s)]);
                return out;
            },
            [](analysis::Request& r, const std::vector<std::string>& names) {
                r.statistics.clear();
                for (const std::string& n : names) r.statistics.push_back(statistic(n));
            })
        .def_property(
            "bins", [](const analysis::Request& r) { return py::make_tuple(r.bins.bins, r.bins.lo, r.bins.hi); },
            [](analysis::Request& r, const py::tuple& b) {
                r.bins.bins = b[0].cast<int>();
                r.bins.lo = b[1].cast<double>();
                r.bins.hi = b[2].cast<double>();
            },
            "(count, lo, hi); lo == hi: the range of the values over the whole analysis")
        .def_readwrite("filter", &analysis::Request::filter)
        .def_readwrite("times", &analysis::Request::times)
        .def_readwrite("wall", &analysis::Request::wall)
        .def_property(
            "species_by", [](const analysis::Request& r) { return r.species.by; },
            [](analysis::Request& r, const std::string& by) { r.species.by = by; })
        .def_property(
            "size_edges", [](const analysis::Request& r) { return r.species.size_edges; },
            [](analysis::Request& r, const std::vector<double>& e) { r.species.size_edges = e; })
        .def_readwrite("cell_size", &analysis::Request::cell_size)
        .def_readwrite("min_per_cell", &analysis::Request::min_per_cell);

    m.def(
        "_analyze",
        [](const std::filesystem::path& path, const analysis::Request& request) {
            analysis::Table t;
            {
                py::gil_scoped_release release;  // reads the file frame by frame
                t = analysis::analyze(path.string(), request);
            }
            return columns(std::move(t));
        },
        py::arg("path"), py::arg("request"));
    m.def(
        "_values_at",
        [](const std::filesystem::path& path, const analysis::Request& request, double time) {
            analysis::Table t;
            {
                py::gil_scoped_release release;
                t = analysis::values_at(path.string(), request, time);
            }
            return columns(std::move(t));
        },
        py::arg("path"), py::arg("request"), py::arg("time"));
    m.def("quantity_unit", &analysis::quantity_unit, py::arg("target"), py::arg("quantity"), py::arg("component") = "",
          "The SI unit of an analyser's values ('m/s' for particles velocity).");
    m.def("known_analysers", &analysis::known_analysers, "The analysers, as 'target quantity' lines.");
}

}  // namespace kiesel::python
