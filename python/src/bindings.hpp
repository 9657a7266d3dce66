#pragma once
// The parts of the extension module `_kiesel`, one file each (docs/python.md shows them in use).
#include <pybind11/pybind11.h>

namespace kiesel::python {

namespace py = pybind11;

void bind_errors(py::module_& m);    // InputError, SetupError, RunFailure and their translation
void bind_frame(py::module_& m);     // Frame: one saved state, numpy views of its arrays
void bind_results(py::module_& m);   // Results: a results file, its static data, frames, interpolation
void bind_scene(py::module_& m);     // Scene: read from YAML, inspected, changed, built in code
void bind_run(py::module_& m);       // Run, RunControl, Progress: the run library
void bind_analysis(py::module_& m);  // the analysis library (src/kiesel/analysis), where it is built

}  // namespace kiesel::python
