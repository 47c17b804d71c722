#pragma once
// What the translation units of the Python module `hocbf` share: the
// scenario object, the error translation, and how long work runs with the
// GIL released and stays interruptible by Ctrl-C. Each .cpp binds one
// concern (scenario and run, the safety filter, sweep and bound map), so
// that no single file carries the whole of pybind11's template weight.
#include <pybind11/pybind11.h>

#include <functional>
#include <optional>
#include <string>

namespace hocbf::model {
class System;
}

namespace hocbf::python {

namespace py = pybind11;

/// The module's exception type hocbf.ScenarioError (set by bind_errors).
PyObject* scenario_error_type();

/// PATH (a str or os.PathLike of str) as the file system's bytes of the name
/// (os.fsencode). TypeError for bytes and what is no path, ValueError for an
/// embedded NUL (as open() says); NAME is the argument's name in the message.
std::string path_argument(const py::handle& path, const char* name);

/// TEXT, a str, as the bytes the command line would get: UTF-8, a name that
/// os.fsdecode made of bytes that are not UTF-8 back to those bytes
/// (surrogateescape). text_of is the way back: the library's bytes (a file
/// name in a message) as a str that os.fsencode turns into the same bytes,
/// never a UnicodeDecodeError in place of the message.
std::string utf8_of(const py::handle& text);
/// TEXT (a str) as UTF-8, a ValueError "WHAT: embedded null byte" when it
/// holds a NUL (the command line cannot carry one).
std::string text_without_nul(const py::handle& text, const std::string& what);
/// The name of VALUE's type, for messages ("a dict is not ...").
std::string type_name(const py::handle& value);
py::str text_of(const std::string& bytes);

/// Runs WORK with the GIL released, on a thread of its own, while the
/// calling thread waits with the GIL and checks for signals every 50 ms: on
/// Ctrl-C (a pending KeyboardInterrupt) the library's stop request is made,
/// WORK ends at its next check (a step, a run, a row of cells) and the
/// Python exception is raised. Exceptions of WORK are rethrown here.
void run_interruptible(const std::function<void()>& work);

/// SCENARIO, a dict of the scenario file's keys, as the YAML text
/// Scenario.from_dict reads (Scenario.dict_to_yaml).
std::string scenario_yaml(const py::handle& scenario);

/// A hocbf.System or hocbf.Barrier as the scenario entry it stands for (its
/// to_dict()), so that a scenario dict or an override may hold the object;
/// nothing for any other value.
std::optional<py::object> expression_object_dict(const py::handle& value);

/// The scenario's expression system as a hocbf.System (its texts and
/// values as read, overrides applied); None for a compiled system.
py::object system_object(const model::System& system);

void bind_errors(py::module_& m);
void bind_scenario_and_run(py::module_& m);
void bind_safety_filter(py::module_& m);
void bind_sweep_and_bound_map(py::module_& m);
void bind_estimator(py::module_& m);
void bind_expression_objects(py::module_& m);

}  // namespace hocbf::python
