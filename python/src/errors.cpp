// Kiesel's C++ errors as Python exceptions that keep what the C++ ones carry: an InputError's file,
// line, field and reason (the text `kiesel run` prints), a SetupError's problem and every message,
// a RunFailure's cause and what the results file holds after it.
#include <pybind11/stl.h>

#include <exception>
#include <string>

#include "bindings.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/run/run.hpp"
#include "kiesel/run/run_setup.hpp"

namespace kiesel::python {

namespace {

const char* problem_name(run::SetupProblem p) {
    switch (p) {
        case run::SetupProblem::Input:
            return "input";
        case run::SetupProblem::InitialState:
            return "initial_state";
        case run::SetupProblem::AlreadyDone:
            return "already_done";
        case run::SetupProblem::OutputIsInput:
            return "output_is_input";
        case run::SetupProblem::DiskSpace:
            return "disk_space";
        case run::SetupProblem::Memory:
            return "memory";
    }
    return "unknown";
}

const char* cause_name(run::RunFailure::Cause c) {
    switch (c) {
        case run::RunFailure::Cause::BlowUp:
            return "blow_up";
        case run::RunFailure::Cause::DeviceMemory:
            return "device_memory";
        case run::RunFailure::Cause::Other:
            return "other";
    }
    return "unknown";
}

void set_input_attributes(py::object& e, const InputError& error) {
    e.attr("file") = error.file();
    e.attr("line") = error.line();
    e.attr("field") = error.field();
    e.attr("why") = error.why();
}

// Raises an instance of `type` made from `what`, with the attributes `fill` sets.
template <class Fill>
void raise(const py::object& type, const char* what, Fill fill) {
    py::object e = type(what);
    fill(e);
    PyErr_SetObject(type.ptr(), e.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
    // Classes made here and kept by the module (the translator below runs after bind_errors returns).
    static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
    static py::exception<run::SetupError> setup_error(m, "SetupError", input_error.ptr());
    static py::exception<run::RunFailure> run_failure(m, "RunFailure", PyExc_RuntimeError);
    input_error.doc() =
        "Wrong input (scene file, results file, STL, CSV): str() is 'file:line: 'field': why' as kiesel run "
        "prints it; the attributes file, line (0 when unknown), field and why hold the parts.";
    setup_error.doc() =
        "A run that cannot start (an InputError): problem ('input', 'initial_state', 'already_done', "
        "'output_is_input', 'disk_space', 'memory'), errors (every message), warnings.";
    run_failure.doc() =
        "A run that failed while running: cause ('blow_up', 'device_memory', 'other'), output, frames_written, "
        "last_good_state ((time, step) or None), recovery_error, close_error.";

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const run::SetupError& e) {
            raise(setup_error, e.what(), [&](py::object& x) {
                set_input_attributes(x, e);
                x.attr("problem") = problem_name(e.problem());
                x.attr("errors") = e.errors();
                x.attr("warnings") = e.warnings();
            });
        } catch (const InputError& e) {
            raise(input_error, e.what(), [&](py::object& x) { set_input_attributes(x, e); });
        } catch (const run::RunFailure& e) {
            raise(run_failure, e.what(), [&](py::object& x) {
                const run::RunFailure::Outcome& o = e.outcome();
                x.attr("cause") = cause_name(e.cause());
                x.attr("output") = o.output;
                x.attr("frames_written") = o.frames_written;
                x.attr("last_good_state") =
                    o.last_good_state ? py::object(py::make_tuple(o.last_good_state->time, o.last_good_state->step))
                                      : py::object(py::none());
                x.attr("recovery_error") = o.recovery_error;
                x.attr("close_error") = o.close_error;
            });
        }
    });
}

}  // namespace kiesel::python
