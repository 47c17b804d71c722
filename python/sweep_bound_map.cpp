// hocbf.sweep and hocbf.bound_map: the command line's sweep (its rows, in
// run order, and sweep.csv's exact text) and the error-bound map, on the
// library's own thread pools with the GIL released.
#include <pybind11/numpy.h>

#include <cmath>
#include <mutex>
#include <thread>

#include "bindings.hpp"
#include "constructed_only.hpp"
#include "hocbf/analysis/bound_map.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/io/atomic_output.hpp"
#include "hocbf/sweep/sweep_plan.hpp"
#include "hocbf/sweep/sweep_runner.hpp"
#include "hocbf/sweep/sweep_table.hpp"
#include "hocbf/worker_threads.hpp"
#include "scenario_handle.hpp"

namespace hocbf::python {
namespace {

int default_jobs(const py::object& jobs) {
  if (jobs.is_none()) return default_worker_threads();
  const int j = jobs.cast<int>();
  if (j < 1 || j > kMaxWorkerThreads) {
    throw py::value_error("jobs: " + std::to_string(j) + ", expected 1.." +
                          std::to_string(kMaxWorkerThreads) + " (threads)");
  }
  return j;
}

// shard as "I/N" or (I, N), 0 <= I < N, as --shard.
std::pair<int, int> shard_of(const py::object& shard) {
  if (shard.is_none()) return {0, 1};
  int i = 0, n = 0;
  if (py::isinstance<py::str>(shard)) {
    const std::string text = shard.cast<std::string>();
    const auto slash = text.find('/');
    try {
      std::size_t used = 0;
      if (slash == std::string::npos) throw std::invalid_argument("");
      i = std::stoi(text.substr(0, slash), &used);
      if (used != slash) throw std::invalid_argument("");
      n = std::stoi(text.substr(slash + 1), &used);
      if (used != text.size() - slash - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw py::value_error("shard: '" + text + "' is not I/N (e.g. '0/4': the first of 4 slices)");
    }
  } else {
    if (!py::isinstance<py::sequence>(shard) || py::len(shard) != 2) {
      throw py::type_error("shard: expected 'I/N' or a pair (I, N)");
    }
    const auto pair = py::reinterpret_borrow<py::sequence>(shard);
    i = pair[0].cast<int>();
    n = pair[1].cast<int>();
  }
  if (n < 1 || i < 0 || i >= n) {
    throw py::value_error("shard: " + std::to_string(i) + "/" + std::to_string(n) +
                          " out of range (I/N with 0 <= I < N)");
  }
  return {i, n};
}

// What the Python sweep keeps of each run: its sweep.csv row and the values
// the columns are made of.
struct RunRow {
  std::string row;
  std::vector<std::string> values;
  std::uint64_t seed = 0;
  bool ok = false;
  std::string error;
  sim::RunSummary summary;
};

class CollectingObserver : public sweep::RunObserver {
 public:
  CollectingObserver(int begin, int end)
      : begin_(begin), rows_(static_cast<std::size_t>(end - begin)) {}
  void finished(const sweep::PlannedRun& run, const sweep::RunOutcome& outcome,
                std::unique_ptr<sim::StepSink>) override {
    RunRow r{sweep::sweep_row(run, outcome),
             run.values,
             run.seed,
             outcome.ok,
             outcome.error,
             outcome.summary};
    std::lock_guard<std::mutex> lock(mutex_);
    rows_[static_cast<std::size_t>(run.index - begin_)] = std::move(r);
  }
  std::vector<RunRow>& rows() { return rows_; }

 private:
  int begin_;
  std::vector<RunRow> rows_;
  std::mutex mutex_;
};

class SweepResult {
 public:
  std::string csv;
  std::vector<std::string> header;
  py::dict columns;
  int failed = 0;
  int begin = 0, end = 0, total = 0;

  void write(const py::object& path) const {
    const std::string file = path_argument(path, "path");
    py::gil_scoped_release release;
    io::write_file_atomically(file, csv);
  }
};

SweepResult sweep_of(const py::object& path, const py::object& jobs, const py::object& shard) {
  const std::string file = path_argument(path, "path");
  const int threads = default_jobs(jobs);
  // Not a structured binding: the lambda below captures them (C++20; clang 14 refuses).
  const std::pair<int, int> shard_pair = shard_of(shard);
  const int shard_index = shard_pair.first, shards = shard_pair.second;
  SweepResult result;
  std::unique_ptr<CollectingObserver> observer;
  sweep::SweepFile sweep_file;
  run_interruptible([&] {
    sweep_file = sweep::read_sweep_file(file);
    sweep::PlanOptions options;
    options.threads = threads;
    const sweep::SweepPlan plan = sweep::plan_sweep(sweep_file, options);
    const auto [begin, end] =
        sweep::shard_range(static_cast<int>(plan.runs.size()), shard_index, shards);
    result.begin = begin;
    result.end = end;
    result.total = static_cast<int>(plan.runs.size());
    observer = std::make_unique<CollectingObserver>(begin, end);
    sweep::run_sweep(plan, begin, end, threads, *observer);
  });
  // sweep.csv as the command line writes it: the header, then the rows in run order.
  const std::string header = sweep::sweep_header(sweep_file);
  result.csv = header + "\n";
  for (const auto& r : observer->rows()) result.csv += r.row;
  for (std::size_t start = 0;;) {
    const auto comma = header.find(',', start);
    result.header.push_back(header.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }

  const auto& rows = observer->rows();
  const auto count = static_cast<py::ssize_t>(rows.size());
  py::array_t<std::int64_t> run(count);
  py::array_t<std::uint64_t> seed(count);
  for (py::ssize_t i = 0; i < count; ++i) {
    run.mutable_at(i) = result.begin + i;
    seed.mutable_at(i) = rows[static_cast<std::size_t>(i)].seed;
  }
  result.columns["run"] = run;
  for (std::size_t k = 0; k < sweep_file.grid.size(); ++k) {
    py::list values;
    for (const auto& r : rows) values.append(r.values[k]);
    result.columns[py::str(sweep_file.grid[k].path)] = values;
  }
  result.columns["seed"] = seed;
  // The metrics as float64 (NaN where a failed run's cell is empty).
  const std::vector<std::pair<const char*, double (*)(const sim::RunSummary&)>> metrics = {
      {"steps", [](const sim::RunSummary& s) { return double(s.steps); }},
      {"min_h", [](const sim::RunSummary& s) { return s.min_h; }},
      {"min_h_hat", [](const sim::RunSummary& s) { return s.min_h_hat; }},
      {"min_distance", [](const sim::RunSummary& s) { return s.min_distance; }},
      {"min_distance_hat", [](const sim::RunSummary& s) { return s.min_distance_hat; }},
      {"collided", [](const sim::RunSummary& s) { return s.collided ? 1.0 : 0.0; }},
      {"collision_time", [](const sim::RunSummary& s) { return s.collision_time; }},
      {"infeasible_steps", [](const sim::RunSummary& s) { return double(s.infeasible_steps); }},
      {"filter_failed_steps",
       [](const sim::RunSummary& s) { return double(s.filter_failed_steps); }},
      {"mpc_fallback_steps", [](const sim::RunSummary& s) { return double(s.mpc_fallback_steps); }},
      {"reached_goal", [](const sim::RunSummary& s) { return s.reached_goal ? 1.0 : 0.0; }},
      {"time_to_goal", [](const sim::RunSummary& s) { return s.time_to_goal; }},
      {"final_goal_distance", [](const sim::RunSummary& s) { return s.final_goal_distance; }},
  };
  for (const auto& [name, get] : metrics) {
    py::array_t<double> column(count);
    for (py::ssize_t i = 0; i < count; ++i) {
      const RunRow& r = rows[static_cast<std::size_t>(i)];
      column.mutable_at(i) = r.ok ? get(r.summary) : std::nan("");
    }
    result.columns[name] = column;
  }
  py::list errors;
  for (const auto& r : rows) {
    errors.append(r.ok ? std::string() : r.error);
    if (!r.ok) ++result.failed;
  }
  result.columns["error"] = errors;
  return result;
}

py::dict bound_map_of(const Scenario& scenario, const py::object& jobs) {
  const config::Scenario& s = scenario->loaded.scenario;
  if (!s.bound_map.configured) {
    throw InputError(scenario->file + ":1:1: bound_map: model " + s.model +
                     " has no default axes (two state keys with [min, max, count], the others "
                     "held at a number)");
  }
  const int threads = default_jobs(jobs);
  analysis::BoundMap map;
  run_interruptible([&] { map = analysis::compute_bound_map(s, threads); });
  const auto count = static_cast<py::ssize_t>(map.cells.size());
  py::array_t<double> a(count), b(count), prop2(count), feasible(count);
  for (py::ssize_t i = 0; i < count; ++i) {
    const auto& c = map.cells[static_cast<std::size_t>(i)];
    a.mutable_at(i) = c.x;
    b.mutable_at(i) = c.y;
    prop2.mutable_at(i) = c.eps_prop2 ? *c.eps_prop2 : std::nan("");
    feasible.mutable_at(i) = c.eps_feasible ? *c.eps_feasible : std::nan("");
  }
  const auto& states = s.system_model().states();
  py::dict out;
  out[py::str(states[static_cast<std::size_t>(s.bound_map.components[0])].name)] = a;
  out[py::str(states[static_cast<std::size_t>(s.bound_map.components[1])].name)] = b;
  out["eps_prop2"] = prop2;
  out["eps_feasible"] = feasible;
  return out;
}

}  // namespace
}  // namespace hocbf::python

HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::SweepResult, "hocbf.sweep(path)");

namespace hocbf::python {

void bind_sweep_and_bound_map(py::module_& m) {
  py::class_<SweepResult>(m, "SweepResult", "The rows of a sweep (or of one shard), in run order.")
      .def_readonly("csv", &SweepResult::csv,
                    "sweep.csv's text, byte for byte what `hocbf-sim sweep` writes")
      .def_property_readonly("header",
                             [](const SweepResult& r) {
                               py::list out;
                               for (const auto& h : r.header) out.append(h);
                               return out;
                             })
      .def_readonly("columns", &SweepResult::columns,
                    "{column: values}: run (int64), each grid key (list of str, as written), "
                    "seed (uint64), the metrics (float64, NaN for a failed run), error (list of "
                    "str, empty when the run succeeded)")
      .def_readonly("failed", &SweepResult::failed, "Runs that failed (their error is set)")
      .def_readonly("begin", &SweepResult::begin, "First run of the shard")
      .def_readonly("end", &SweepResult::end, "One past the last run of the shard")
      .def_readonly("total", &SweepResult::total, "Runs of the whole sweep")
      .def("__len__", [](const SweepResult& r) { return r.end - r.begin; })
      .def("write", &SweepResult::write, py::arg("path"),
           "Writes csv to PATH (a temporary file beside it, renamed when complete)");

  m.def("sweep", &sweep_of, py::arg("path"), py::arg("jobs") = py::none(),
        py::arg("shard") = py::none(),
        "Runs a sweep file as `hocbf-sim sweep PATH -j JOBS --shard I/N` does (validated up "
        "front: hocbf.ScenarioError), and returns a hocbf.SweepResult. Nothing is written "
        "(result.write(path) writes sweep.csv; keep_trajectories is not applied). A run that "
        "fails is a row with its error, as in sweep.csv. The GIL is released; Ctrl-C stops it.");
  m.def("bound_map", &bound_map_of, py::arg("scenario").none(false), py::arg("jobs") = py::none(),
        "The error-bound map of `hocbf-sim bound-map`: {column: float64 array} keyed by "
        "bound_map.csv's columns (the two axes' state names, eps_prop2, eps_feasible; NaN "
        "where the CSV cell is empty, inside an obstacle).");
}

}  // namespace hocbf::python
