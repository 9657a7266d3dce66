// The analysis library (src/kiesel/analysis/analysis.hpp, issue 17) is bound here once it is on main:
// its analysers returning numpy columns. Nothing is computed in Python (no analysis written twice).
#include "bindings.hpp"

namespace kiesel::python {

void bind_analysis(py::module_& m) { m.attr("HAVE_ANALYSIS") = false; }

}  // namespace kiesel::python
