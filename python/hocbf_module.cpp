// The Python module `hocbf` (docs/python.md): its entry point, the version,
// and how the library's errors become Python exceptions. The bindings
// themselves are in scenario_run.cpp, safety_filter.cpp,
// sweep_bound_map.cpp and estimator.cpp.
#include <Python.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include "bindings.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/version.hpp"

namespace hocbf::python {
namespace {

PyObject* g_scenario_error = nullptr;

// One problem line of an InputError, "FILE:LINE:COL: KEY.PATH: what (expected)"
// (README, "Command line"), taken apart. The location is the first
// ":LINE:COL: " of the line, the key what follows up to the next ": ".
py::dict problem_of(const std::string& line) {
  py::dict problem;
  problem["file"] = py::none();
  problem["line"] = py::none();
  problem["column"] = py::none();
  problem["key"] = py::none();
  problem["message"] = text_of(line);
  // The first ":DIGITS:DIGITS: " ends the location.
  const auto digits = [&](std::size_t at, std::size_t& end) {
    end = at;
    while (end < line.size() && line[end] >= '0' && line[end] <= '9') ++end;
    return end > at;
  };
  for (std::size_t colon = line.find(':'); colon != std::string::npos;
       colon = line.find(':', colon + 1)) {
    std::size_t line_end = 0, column_end = 0;
    if (!digits(colon + 1, line_end) || line_end >= line.size() || line[line_end] != ':' ||
        !digits(line_end + 1, column_end) || line.compare(column_end, 2, ": ") != 0) {
      continue;
    }
    problem["file"] = text_of(line.substr(0, colon));
    problem["line"] = std::stoi(line.substr(colon + 1, line_end - colon - 1));
    problem["column"] = std::stoi(line.substr(line_end + 1, column_end - line_end - 1));
    const std::string rest = line.substr(column_end + 2);
    const auto key_end = rest.find(": ");
    if (key_end != std::string::npos) {
      problem["key"] = text_of(rest.substr(0, key_end));
      problem["message"] = text_of(rest.substr(key_end + 2));
    } else {
      problem["message"] = text_of(rest);
    }
    break;
  }
  return problem;
}

// Raises hocbf.ScenarioError for an InputError: str(e) is the command
// line's stderr (one line a problem), e.file/line/column/key/message those
// of the first problem, e.problems every problem as a dict.
void raise_scenario_error(const std::string& what) {
  py::list problems;
  std::istringstream lines(what);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) problems.append(problem_of(line));
  }
  if (problems.empty()) problems.append(problem_of(what));
  py::object error = py::reinterpret_borrow<py::object>(g_scenario_error)(text_of(what));
  const py::dict first = problems[0];
  for (const char* field : {"file", "line", "column", "key", "message"}) {
    error.attr(field) = first[field];
  }
  error.attr("problems") = problems;
  PyErr_SetObject(g_scenario_error, error.ptr());
}

}  // namespace

PyObject* scenario_error_type() { return g_scenario_error; }

void run_interruptible(const std::function<void()>& work) {
  std::mutex mutex;
  std::condition_variable done_changed;
  bool done = false;
  std::exception_ptr failure;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker;
    try {
      worker = std::thread([&] {
        try {
          work();
        } catch (...) {
          failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex);
        done = true;
        done_changed.notify_all();
      });
    } catch (const std::system_error& e) {
      // The work runs on a thread of its own so that this one can poll the
      // Python signal handlers; without it, it cannot run at all.
      throw RuntimeFailure(std::string("cannot start thread 1 of 1: ") + e.what());
    }
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      if (done_changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        // Runs the Python signal handlers (main thread only); a handler that
        // raised (KeyboardInterrupt) leaves its exception set.
        if (!interrupted && PyErr_CheckSignals() != 0) {
          interrupted = true;
          request_stop(SIGINT);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) {
    clear_stop();
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
}

void bind_errors(py::module_& m) {
  g_scenario_error = PyErr_NewExceptionWithDoc(
      "hocbf.ScenarioError",
      "Bad input (scenario, overrides, sweep file): the command line's exit 2. str(e) is the "
      "command line's message, one line a problem, FILE:LINE:COL: KEY.PATH: what (expected); "
      "e.file, e.line, e.column, e.key and e.message are those of the first problem, "
      "e.problems a list of every problem as a dict with those keys.",
      PyExc_ValueError, nullptr);
  if (g_scenario_error == nullptr) throw py::error_already_set();
  m.add_object("ScenarioError", py::handle(g_scenario_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const InputError& e) {
      raise_scenario_error(e.what());
    } catch (const RuntimeFailure& e) {
      PyErr_SetObject(PyExc_RuntimeError, text_of(e.what()).ptr());
    }
  });
}

}  // namespace hocbf::python

PYBIND11_MODULE(hocbf, m) {
  namespace hp = hocbf::python;
  m.doc() =
      "hocbf-sim from Python: scenarios, closed-loop runs, sweeps, bound maps and the safety "
      "filter as an object for your own loop (docs/python.md).";
  m.attr("__version__") = hocbf::version();
  hp::bind_errors(m);
  hp::bind_scenario_and_run(m);
  hp::bind_safety_filter(m);
  hp::bind_sweep_and_bound_map(m);
  hp::bind_estimator(m);
  hp::bind_expression_objects(m);
}
