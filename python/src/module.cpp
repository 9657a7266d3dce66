// The extension module `_kiesel`. The package `kiesel` (python/kiesel/__init__.py) imports it after
// choosing the OpenMP wait policy, which libgomp reads once when it is loaded with this module.
#include "bindings.hpp"

PYBIND11_MODULE(_kiesel, m) {
    m.doc() = "Kiesel DEM: results files, scenes and runs (use the package `kiesel`, not this module)";
    kiesel::python::bind_errors(m);
    kiesel::python::bind_frame(m);
    kiesel::python::bind_results(m);
    kiesel::python::bind_scene(m);
    kiesel::python::bind_run(m);
    kiesel::python::bind_analysis(m);
}
