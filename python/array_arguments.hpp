#pragma once
// How the bindings take numpy arguments: as C-contiguous float64 arrays of
// the shape expected, with a TypeError for what is not real numbers and a
// ValueError naming the shape expected (shared by hocbf.SafetyFilter,
// hocbf.Estimator and hocbf.Sensors).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace hocbf::python {

namespace py = pybind11;

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    out += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
    if (i + 1 < a.ndim()) out += " ";
  }
  return out + ")";
}

// VALUE as a C-contiguous float64 array of real numbers: TypeError for what
// is not numbers (strings, objects, complex), ValueError when it is not NDIM
// dimensional with COLS in its last dimension, naming the shape EXPECTED
// (the caller's text, e.g. "(4,)" or "(N, 4)") and what the COMPONENTS are.
inline Doubles numbers(const py::handle& value, const char* name, int ndim, py::ssize_t cols,
                       const std::string& expected, const std::string& components) {
  py::array a = py::array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(
        std::string(name) + ": a " + std::string(py::str(value.get_type().attr("__name__"))) +
        " is not an array of numbers (expected shape " + expected + ": " + components + ")");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    throw py::type_error(std::string(name) + ": dtype " + std::string(py::str(a.dtype())) +
                         " is not real numbers (expected shape " + expected + ": " + components +
                         ")");
  }
  if (a.ndim() != ndim || a.shape(ndim - 1) != cols) {
    throw py::value_error(std::string(name) + ": shape " + shape_text(a) + ", expected " +
                          expected + " (" + components + ")");
  }
  return Doubles::ensure(a);
}

}  // namespace hocbf::python
