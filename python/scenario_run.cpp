// hocbf.load_scenario, hocbf.Scenario and hocbf.run: a scenario validated
// exactly as the command line validates it, and one closed-loop run whose
// trajectory comes back as numpy arrays keyed by trajectory.csv's columns.
#include <pybind11/numpy.h>

#include <cmath>

#include "bindings.hpp"
#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "scenario_handle.hpp"

namespace hocbf::python {
namespace {

// A Python value as the YAML text of a --set VALUE. A str is taken as YAML
// text, exactly as the command line reads VALUE ("[5, 6]" is a list, "1" a
// number, "'1'" a string); numbers, bools, None, sequences and mappings are
// written out. KEY names the override in a TypeError.
std::string yaml_text(const py::handle& value, const std::string& key) {
  if (value.is_none()) return "~";
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (PyLong_Check(value.ptr()) || (PyIndex_Check(value.ptr()) && !PyFloat_Check(value.ptr()))) {
    return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  }
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__")) {
    const double v = py::float_(py::reinterpret_borrow<py::object>(value));
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
    return py::repr(py::float_(v));  // the shortest text that reads back as v
  }
  if (py::isinstance<py::dict>(value)) {
    std::string out = "{";
    bool first = true;
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      out += (first ? "" : ", ") + yaml_text(item.first, key) + ": " + yaml_text(item.second, key);
      first = false;
    }
    return out + "}";
  }
  if (py::isinstance<py::sequence>(value)) {
    std::string out = "[";
    bool first = true;
    for (const auto& item : py::reinterpret_borrow<py::sequence>(value)) {
      out += (first ? "" : ", ") + yaml_text(item, key);
      first = false;
    }
    return out + "]";
  }
  throw py::type_error("overrides['" + key + "']: cannot write a " +
                       std::string(py::str(value.get_type().attr("__name__"))) +
                       " as a scenario value (a number, bool, str, None, list or dict)");
}

// OVERRIDES as --set assignments: a dict {KEY.PATH: value} (applied in its
// order) or a sequence of "KEY.PATH=VALUE" strings, or None.
std::vector<std::string> assignments(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(overrides)) {
      if (!py::isinstance<py::str>(item.first)) {
        throw py::type_error("overrides: a key is a " +
                             std::string(py::str(item.first.get_type().attr("__name__"))) +
                             ", not a str (a dotted key path such as 'filter.epsilon')");
      }
      const std::string key = item.first.cast<std::string>();
      out.push_back(key + "=" + yaml_text(item.second, key));
    }
    return out;
  }
  if (py::isinstance<py::sequence>(overrides) && !py::isinstance<py::str>(overrides)) {
    for (const auto& item : py::reinterpret_borrow<py::sequence>(overrides)) {
      if (!py::isinstance<py::str>(item)) {
        throw py::type_error("overrides: each item of a list must be a str 'KEY.PATH=VALUE'");
      }
      out.push_back(item.cast<std::string>());
    }
    return out;
  }
  throw py::type_error(
      "overrides must be a dict {'key.path': value} or a list of 'KEY.PATH=VALUE' strings");
}

std::string path_text(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

template <class Vector>
py::array_t<double> to_array(const Vector& v) {
  py::array_t<double> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = v(i);
  return out;
}

py::list names(const std::vector<model::VariableInfo>& vars) {
  py::list out;
  for (const auto& v : vars) out.append(v.name);
  return out;
}

// Collects the rows of a run straight into the numpy arrays (allocated in
// begin(), with the GIL; filled without it: plain stores into their buffers).
class ArraySink : public sim::StepSink {
 public:
  /// ESTIMATED, ATTACKED: the run has an estimator, a stealthy attacker
  /// (trajectory.csv's nis, alarm, nees, cov_trace, eps and attack_bias).
  ArraySink(int states, int inputs, int steps, bool estimated, bool attacked)
      : n_(states), m_(inputs), estimated_(estimated), attacked_(attacked) {
    // One column array each, in trajectory.csv's order.
    const auto add = [&](std::vector<py::array_t<double>>& into, int count) {
      for (int i = 0; i < count; ++i) into.emplace_back(static_cast<py::ssize_t>(steps));
    };
    add(t_, 1);
    add(x_, n_);
    add(x_hat_, n_);
    add(u_perf_, m_);
    add(u_, m_);
    add(h_, 2);
    if (estimated_) add(estimation_, attacked_ ? 5 : 4);  // nis, nees, cov_trace, eps, attack_bias
    alarm_ = py::array_t<bool>(static_cast<py::ssize_t>(estimated_ ? steps : 0));
    feasible_ = py::array_t<bool>(static_cast<py::ssize_t>(steps));
    mpc_fallback_ = py::array_t<bool>(static_cast<py::ssize_t>(steps));
    capacity_ = steps;
    for (auto* group : {&t_, &x_, &x_hat_, &u_perf_, &u_, &h_, &estimation_}) {
      for (auto& a : *group) pointers_.push_back(a.mutable_data());
    }
    alarm_data_ = alarm_.mutable_data();
    feasible_data_ = feasible_.mutable_data();
    mpc_fallback_data_ = mpc_fallback_.mutable_data();
  }

  void on_step(const sim::StepRecord& row) override {
    if (rows_ >= capacity_) return;  // never: begin() announced the count
    std::size_t c = 0;
    const auto put = [&](double v) { pointers_[c++][rows_] = v; };
    put(row.t);
    for (int i = 0; i < n_; ++i) put(row.x(i));
    for (int i = 0; i < n_; ++i) put(row.x_hat(i));
    for (int j = 0; j < m_; ++j) put(row.u_perf(j));
    for (int j = 0; j < m_; ++j) put(row.u(j));
    put(row.h);
    put(row.h_hat);
    if (estimated_) {
      put(row.nis);
      put(row.nees);
      put(row.cov_trace);
      put(row.eps);
      if (attacked_) put(row.attack_bias);
      alarm_data_[rows_] = row.alarm;
    }
    feasible_data_[rows_] = row.feasible;
    mpc_fallback_data_[rows_] = row.mpc_fallback;
    ++rows_;
  }

  /// {column name: array}, in trajectory.csv's order (with the GIL).
  py::dict columns(const model::System& system) const {
    py::dict out;
    std::vector<std::string> keys = {"t"};
    for (const auto& s : system.states()) keys.push_back(s.name);
    for (const auto& s : system.states()) keys.push_back(s.name + "_hat");
    for (const auto& u : system.inputs()) keys.push_back("u_perf_" + u.name);
    for (const auto& u : system.inputs()) keys.push_back("u_" + u.name);
    keys.push_back("h");
    keys.push_back("h_hat");
    std::size_t c = 0;
    for (auto* group : {&t_, &x_, &x_hat_, &u_perf_, &u_, &h_}) {
      for (const auto& a : *group) out[py::str(keys[c++])] = a;
    }
    out["feasible"] = feasible_;
    out["mpc_fallback"] = mpc_fallback_;
    if (estimated_) {
      out["nis"] = estimation_[0];
      out["alarm"] = alarm_;
      out["nees"] = estimation_[1];
      out["cov_trace"] = estimation_[2];
      out["eps"] = estimation_[3];
      if (attacked_) out["attack_bias"] = estimation_[4];
    }
    return out;
  }

 private:
  int n_, m_;
  bool estimated_, attacked_;
  int capacity_ = 0;
  int rows_ = 0;
  std::vector<py::array_t<double>> t_, x_, x_hat_, u_perf_, u_, h_, estimation_;
  py::array_t<bool> alarm_, feasible_, mpc_fallback_;
  bool* alarm_data_ = nullptr;
  std::vector<double*> pointers_;
  bool* feasible_data_ = nullptr;
  bool* mpc_fallback_data_ = nullptr;
};

// summary.yaml's keys as a dict (README, "Outputs").
py::dict summary_dict(const sim::RunSummary& s, const config::Scenario& scenario) {
  py::dict out;
  out["steps"] = s.steps;
  out["min_h"] = s.min_h;
  out["min_h_hat"] = s.min_h_hat;
  out["min_distance"] = s.min_distance;
  out["min_distance_hat"] = s.min_distance_hat;
  out["collided"] = s.collided;
  out["collision_time"] = s.collision_time;
  out["infeasible_steps"] = s.infeasible_steps;
  out["filter_failed_steps"] = s.filter_failed_steps;
  out["mpc_fallback_steps"] = s.mpc_fallback_steps;
  out["reached_goal"] = s.reached_goal;
  out["time_to_goal"] = s.time_to_goal;
  out["final_goal_distance"] = s.final_goal_distance;
  out["final_state"] = to_array(s.final_state);
  if (s.estimation.active) {
    const sim::EstimationSummary& e = s.estimation;
    py::dict estimation;
    estimation["estimator"] =
        scenario.estimator.type == sensing::EstimatorType::kUkf ? "ukf" : "ekf";
    estimation["alarms"] = e.alarms;
    estimation["tested_steps"] = e.tested_steps;
    estimation["false_alarm_rate"] = scenario.estimator.false_alarm_rate;
    estimation["mean_nis"] = e.mean_nis;
    estimation["mean_nees"] = e.mean_nees;
    estimation["min_eps"] = e.min_eps;
    estimation["max_eps"] = e.max_eps;
    if (e.attacked) {
      estimation["max_attack_bias"] = e.max_attack_bias;
      estimation["final_attack_bias"] = e.final_attack_bias;
    }
    out["estimation"] = estimation;
  }
  py::dict timing;
  timing["filter_us_median"] = s.timing.filter_us_median;
  timing["filter_us_p99"] = s.timing.filter_us_p99;
  timing["mpc_us_median"] = s.timing.mpc_us_median;
  timing["mpc_us_p99"] = s.timing.mpc_us_p99;
  timing["wall_s"] = s.timing.wall_s;
  out["timing"] = timing;
  py::dict block;
  block["model"] = scenario.model;
  block["filter"] = filter::filter_type_name(scenario.filter.type);
  block["epsilon"] = scenario.filter.epsilon;
  if (scenario.system_model().planar()) {
    block["goal"] = py::make_tuple(scenario.controller.goal.x(), scenario.controller.goal.y());
    py::list obstacles;
    for (const auto& o : scenario.obstacles) {
      py::dict d;
      d["center"] = py::make_tuple(o.center.x(), o.center.y());
      d["radius"] = o.radius;
      obstacles.append(d);
    }
    block["obstacles"] = obstacles;
  }
  if (!scenario.barriers.empty()) {
    py::list kinds;
    for (const auto& b : scenario.barriers) kinds.append(b.type);
    block["barriers"] = kinds;
  }
  out["scenario"] = block;
  return out;
}

Scenario load(const py::object& path, const py::object& overrides) {
  auto handle = std::make_shared<ScenarioHandle>();
  handle->file = path_text(path);
  handle->overrides = assignments(overrides);
  handle->loaded = sim::load_scenario(handle->file, handle->overrides);
  // The command line prints them as "warning: ..." on stderr.
  for (const auto& w : handle->loaded.warnings) {
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
  }
  return handle;
}

py::dict run(const Scenario& scenario) {
  const config::Scenario& s = scenario->loaded.scenario;
  const model::System& system = s.system_model();
  ArraySink sink(system.state_dim(), system.input_dim(), sim::step_count(s.simulation),
                 s.estimator.type != sensing::EstimatorType::kNone, s.sensing.attack.enabled);
  sim::RunSummary summary;
  run_interruptible([&] {
    sim::ClosedLoop loop(s);
    summary = loop.run(sink);
  });
  py::dict out;
  out["trajectory"] = sink.columns(system);
  out["summary"] = summary_dict(summary, s);
  return out;
}

}  // namespace

void bind_scenario_and_run(py::module_& m) {
  py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(
      m, "Scenario",
      "A validated scenario (from hocbf.load_scenario). Immutable; one object can feed runs, "
      "filters and bound maps at the same time.")
      .def_property_readonly("file", [](const ScenarioHandle& h) { return h.file; })
      .def_property_readonly(
          "overrides",
          [](const ScenarioHandle& h) {
            py::list out;
            for (const auto& o : h.overrides) out.append(o);
            return out;
          },
          "The overrides as the command line's --set KEY.PATH=VALUE")
      .def_property_readonly("model",
                             [](const ScenarioHandle& h) { return h.loaded.scenario.model; })
      .def_property_readonly(
          "states",
          [](const ScenarioHandle& h) { return names(h.loaded.scenario.system_model().states()); })
      .def_property_readonly(
          "inputs",
          [](const ScenarioHandle& h) { return names(h.loaded.scenario.system_model().inputs()); })
      .def_property_readonly(
          "filter_type",
          [](const ScenarioHandle& h) {
            return std::string(filter::filter_type_name(h.loaded.scenario.filter.type));
          })
      .def_property_readonly(
          "initial_state",
          [](const ScenarioHandle& h) { return to_array(h.loaded.scenario.initial_state); })
      .def_property_readonly(
          "input_lower",
          [](const ScenarioHandle& h) { return to_array(h.loaded.scenario.input_bounds.lo); })
      .def_property_readonly(
          "input_upper",
          [](const ScenarioHandle& h) { return to_array(h.loaded.scenario.input_bounds.hi); })
      .def_property_readonly(
          "steps",
          [](const ScenarioHandle& h) { return sim::step_count(h.loaded.scenario.simulation); })
      .def_property_readonly("warnings",
                             [](const ScenarioHandle& h) {
                               py::list out;
                               for (const auto& w : h.loaded.warnings) out.append(w);
                               return out;
                             })
      .def("__repr__", [](const ScenarioHandle& h) {
        return "<hocbf.Scenario " + h.file + " (" + h.loaded.scenario.model + ", filter " +
               filter::filter_type_name(h.loaded.scenario.filter.type) + ", " +
               std::to_string(h.overrides.size()) + " overrides)>";
      });

  m.def("load_scenario", &load, py::arg("path"), py::arg("overrides") = py::none(),
        "Reads and validates a scenario file exactly as `hocbf-sim validate FILE --set ...` "
        "does. overrides: a dict {'key.path': value} (a str value is YAML text, as --set reads "
        "it) or a list of 'KEY.PATH=VALUE' strings. Raises hocbf.ScenarioError with the command "
        "line's message; warnings become UserWarning.");
  m.def(
      "run", &run, py::arg("scenario").none(false),
      "One closed-loop run, as `hocbf-sim run`: returns {'trajectory': {column: numpy array}, "
      "'summary': dict}. The columns are trajectory.csv's (t, the states, <state>_hat, "
      "u_perf_<input>, u_<input>, h, h_hat as float64; feasible, mpc_fallback as bool; h and "
      "h_hat are inf without barriers, where the CSV cell is empty; with an estimator also "
      "nis (nan at a step without a measurement), alarm (bool), nees, cov_trace, eps and, with "
      "sensing.attack, attack_bias); the summary has summary.yaml's keys (its estimation block "
      "as a dict 'estimation'). The GIL is released while it runs; Ctrl-C stops it within a step.");
}

}  // namespace hocbf::python
