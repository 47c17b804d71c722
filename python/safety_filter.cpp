// hocbf.SafetyFilter: the scenario's safety filter as an object for a
// user's own loop, u, info = f(x_hat, u_perf), and f.batch over N rows with
// the GIL released. One class for every filter type and system: it holds the
// registry's filter::SafetyFilter behind its interface.
#include "hocbf/filter/safety_filter.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "array_arguments.hpp"
#include "bindings.hpp"
#include "constructed_only.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "hocbf/worker_threads.hpp"
#include "scenario_handle.hpp"

namespace hocbf::python {
namespace {

// The status codes of f.batch's info["status"], in hocbf.FILTER_STATUS order.
int status_code(filter::FilterStatus s) {
  switch (s) {
    case filter::FilterStatus::kSolved:
      return 0;
    case filter::FilterStatus::kInfeasible:
      return 1;
    case filter::FilterStatus::kFailed:
      return 2;
  }
  return 2;
}
const char* const kStatusNames[] = {"solved", "infeasible", "failed"};

constexpr filter::FilterStage kStages[] = {
    filter::FilterStage::kPassThrough,     filter::FilterStage::kNotFinite,
    filter::FilterStage::kFastPath,        filter::FilterStage::kExactProjection,
    filter::FilterStage::kWarmProjection,  filter::FilterStage::kColdProjection,
    filter::FilterStage::kLeastViolation,  filter::FilterStage::kRetryFromLeastViolation,
    filter::FilterStage::kRepairedNearEnd, filter::FilterStage::kProvenInfeasible,
    filter::FilterStage::kInfeasible};
int stage_code(filter::FilterStage s) {
  for (int i = 0; i < static_cast<int>(std::size(kStages)); ++i)
    if (kStages[i] == s) return i;
  return -1;
}

std::string join(const std::vector<model::VariableInfo>& vars) {
  std::string out;
  for (const auto& v : vars) out += (out.empty() ? "" : ", ") + v.name;
  return out;
}

class PySafetyFilter {
 public:
  explicit PySafetyFilter(Scenario scenario) : scenario_(std::move(scenario)) {
    const config::Scenario& s = scenario_->loaded.scenario;
    if (!s.moving_barrier_key.empty()) {
      // x_hat has no time: a moving obstacle's h(x, t) cannot be evaluated
      // (hocbf.run evaluates it at each step's time).
      throw InputError(s.moving_barrier_location + ": " + s.moving_barrier_key +
                       ": SafetyFilter filters states without a time, and this barrier depends on "
                       "time (for SafetyFilter: obstacles without velocity, h without t)");
    }
    n_ = s.system_model().state_dim();
    m_ = s.system_model().input_dim();
    barriers_ = s.filter.type == filter::FilterType::kNone
                    ? 0
                    : static_cast<int>(s.obstacles.size() + s.barriers.size());
    filter_ = systems::make_safety_filter(s);
    x_.resize(n_);
    u_.resize(m_);
  }

  py::tuple call(const py::handle& x_hat, const py::handle& u_perf) {
    const Doubles x = numbers(x_hat, "x_hat", 1, n_, "(" + std::to_string(n_) + ",)", states());
    const Doubles u = numbers(u_perf, "u_perf", 1, m_, "(" + std::to_string(m_) + ",)", inputs());
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      // Another thread is inside this filter (a batch): wait without the GIL.
      py::gil_scoped_release release;
      lock.lock();
    }
    std::copy_n(x.data(), n_, x_.data());
    std::copy_n(u.data(), m_, u_.data());
    const filter::FilterResult& r = filter_->filter(x_, u_);
    py::array_t<double> u_safe(static_cast<py::ssize_t>(m_));
    std::copy_n(r.u.data(), m_, u_safe.mutable_data());
    py::array_t<double> margins(static_cast<py::ssize_t>(r.margins.size()));
    std::copy(r.margins.begin(), r.margins.end(), margins.mutable_data());
    py::dict info;
    info["feasible"] = r.status == filter::FilterStatus::kSolved;
    info["status"] = kStatusNames[status_code(r.status)];
    info["stage"] = filter::to_string(r.stage);
    info["iterations"] = r.iterations;
    info["margins"] = margins;
    return py::make_tuple(u_safe, info);
  }

  py::tuple batch(const py::handle& x_hat, const py::handle& u_perf, bool warm_start, int threads) {
    const Doubles x = numbers(x_hat, "x_hat", 2, n_, "(N, " + std::to_string(n_) + ")", states());
    const Doubles u = numbers(u_perf, "u_perf", 2, m_, "(N, " + std::to_string(m_) + ")", inputs());
    const py::ssize_t rows = x.shape(0);
    if (u.shape(0) != rows) {
      throw py::value_error("u_perf: shape " + shape_text(u) + ", expected (" +
                            std::to_string(rows) + ", " + std::to_string(m_) +
                            ") (one row per row of x_hat)");
    }
    if (threads < 1 || threads > kMaxWorkerThreads) {
      throw py::value_error("threads: " + std::to_string(threads) + ", expected 1.." +
                            std::to_string(kMaxWorkerThreads));
    }
    if (warm_start && threads > 1) {
      throw py::value_error(
          "threads > 1 needs warm_start=False (a warm-started row depends on the row before it)");
    }
    py::array_t<double> u_safe({rows, static_cast<py::ssize_t>(m_)});
    py::array_t<bool> feasible(rows);
    py::array_t<std::int8_t> status(rows), stage(rows);
    py::array_t<std::int32_t> iterations(rows);
    py::array_t<double> margins({rows, static_cast<py::ssize_t>(barriers_)});
    Out out{u_safe.mutable_data(), feasible.mutable_data(),   status.mutable_data(),
            stage.mutable_data(),  iterations.mutable_data(), margins.mutable_data()};
    const double* xs = x.data();
    const double* us = u.data();
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      if (warm_start) {
        solve_rows(*filter_, xs, us, 0, rows, true, out);
      } else {
        // Cold rows are independent: contiguous slices, each through a filter
        // of its own (never filter_, whose warm start the calls keep).
        const int workers =
            static_cast<int>(std::min<py::ssize_t>(threads, std::max<py::ssize_t>(rows, 1)));
        while (static_cast<int>(pool_.size()) < workers) {
          pool_.push_back(systems::make_safety_filter(scenario_->loaded.scenario));
        }
        run_on_threads(workers, [&](int w) {
          const py::ssize_t begin = rows * w / workers, end = rows * (w + 1) / workers;
          solve_rows(*pool_[static_cast<std::size_t>(w)], xs, us, begin, end, false, out);
        });
      }
    }
    py::dict info;
    info["feasible"] = feasible;
    info["status"] = status;
    info["stage"] = stage;
    info["iterations"] = iterations;
    info["margins"] = margins;
    return py::make_tuple(u_safe, info);
  }

  void reset() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    filter_->reset();
  }

  int state_dim() const { return n_; }
  int input_dim() const { return m_; }
  int barrier_count() const { return barriers_; }
  const Scenario& scenario() const { return scenario_; }
  std::string states() const { return join(scenario_->loaded.scenario.system_model().states()); }
  std::string inputs() const { return join(scenario_->loaded.scenario.system_model().inputs()); }

 private:
  struct Out {
    double* u;
    bool* feasible;
    std::int8_t* status;
    std::int8_t* stage;
    std::int32_t* iterations;
    double* margins;
  };

  // Rows [begin, end) through FILTER, without the GIL and without allocating
  // per row (the vectors have a fixed capacity).
  void solve_rows(filter::SafetyFilter& f, const double* xs, const double* us, py::ssize_t begin,
                  py::ssize_t end, bool warm_start, const Out& out) const {
    StateVector x(n_);
    InputVector u(m_);
    for (py::ssize_t i = begin; i < end; ++i) {
      std::copy_n(xs + i * n_, n_, x.data());
      std::copy_n(us + i * m_, m_, u.data());
      if (!warm_start) f.reset();
      const filter::FilterResult& r = f.filter(x, u);
      std::copy_n(r.u.data(), m_, out.u + i * m_);
      out.feasible[i] = r.status == filter::FilterStatus::kSolved;
      out.status[i] = static_cast<std::int8_t>(status_code(r.status));
      out.stage[i] = static_cast<std::int8_t>(stage_code(r.stage));
      out.iterations[i] = r.iterations;
      for (int b = 0; b < barriers_; ++b) {
        out.margins[i * barriers_ + b] = static_cast<std::size_t>(b) < r.margins.size()
                                             ? r.margins[static_cast<std::size_t>(b)]
                                             : std::nan("");
      }
    }
  }

  Scenario scenario_;
  int n_ = 0, m_ = 0, barriers_ = 0;
  // filter_ carries the warm start of f(x_hat, u_perf) (and of warm
  // batches); pool_ solves cold batches, one filter a thread.
  std::unique_ptr<filter::SafetyFilter> filter_;
  std::vector<std::unique_ptr<filter::SafetyFilter>> pool_;
  StateVector x_;
  InputVector u_;
  std::mutex mutex_;
};

}  // namespace
}  // namespace hocbf::python

HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::PySafetyFilter, "hocbf.SafetyFilter(scenario)");

namespace hocbf::python {

void bind_safety_filter(py::module_& m) {
  py::tuple status_names(std::size(kStatusNames));
  for (std::size_t i = 0; i < std::size(kStatusNames); ++i) status_names[i] = kStatusNames[i];
  m.attr("FILTER_STATUS") = status_names;
  py::tuple stage_names(std::size(kStages));
  for (std::size_t i = 0; i < std::size(kStages); ++i)
    stage_names[i] = filter::to_string(kStages[i]);
  m.attr("FILTER_STAGES") = stage_names;

  py::class_<PySafetyFilter>(
      m, "SafetyFilter",
      "The scenario's safety filter (filter.type, any system) for your own loop: "
      "u, info = f(x_hat, u_perf). Stateful: each call warm-starts from the previous one, as "
      "in a run; reset() forgets it. f.batch(X_hat, U_perf) filters N rows with the GIL "
      "released. Thread-safe (calls on one object are serialised).")
      .def(py::init<Scenario>(), py::arg("scenario").none(false))
      .def("__call__", &PySafetyFilter::call, py::arg("x_hat"), py::arg("u_perf"),
           "Filters u_perf (shape (m,)) at the estimate x_hat (shape (n,)). Returns (u, info): "
           "u the safe input (shape (m,), always in the input box), info a dict with feasible "
           "(bool: every barrier's condition holds at u), status ('solved', 'infeasible', "
           "'failed'), stage (which step of the solve produced u), iterations (SLSQP "
           "evaluations, 0 when none ran) and margins (one per barrier, shape (barriers,)).")
      .def("batch", &PySafetyFilter::batch, py::arg("x_hat"), py::arg("u_perf"),
           py::arg("warm_start") = false, py::arg("threads") = 1,
           "Filters N rows: x_hat of shape (N, n), u_perf of shape (N, m). Returns (U, info): U "
           "of shape (N, m), info of arrays: feasible (N,) bool, status (N,) int8 (index into "
           "hocbf.FILTER_STATUS), stage (N,) int8 (into hocbf.FILTER_STAGES), iterations (N,) "
           "int32, margins (N, barriers). Rows are solved cold (independent, as `hocbf-sim "
           "filter`) unless warm_start=True (each row from the one before, as `--warm-start`, "
           "continuing this object's warm start, as calls do); a cold batch leaves the object's "
           "warm "
           "start alone. threads > 1 splits cold rows over that many threads.")
      .def("reset", &PySafetyFilter::reset, "Forgets the warm start (a new run starts).")
      .def_property_readonly("state_dim", &PySafetyFilter::state_dim)
      .def_property_readonly("input_dim", &PySafetyFilter::input_dim)
      .def_property_readonly("barrier_count", &PySafetyFilter::barrier_count,
                             "Barriers the margins cover (0 with filter.type none)")
      .def_property_readonly("scenario", &PySafetyFilter::scenario);
}

}  // namespace hocbf::python
