// hocbf.load_scenario, hocbf.Scenario and hocbf.run: a scenario validated
// exactly as the command line validates it, and one closed-loop run whose
// trajectory comes back as numpy arrays keyed by trajectory.csv's columns.
#include <pybind11/numpy.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/io/yaml_format.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "scenario_handle.hpp"

namespace hocbf::python {
namespace {

// How deep an override value may nest lists and dicts (docs/python.md): the
// deepest value a scenario takes is a few levels (a list of barriers, each a
// dict with lists); the limit keeps a self-referencing or absurdly deep value
// from recursing until the stack is gone.
constexpr std::size_t kMaxOverrideDepth = 64;

// How a Python value becomes YAML text: the rules an override value and a
// scenario dict share (numpy, bytes, numbers, depth, cycles), and the one
// they do not: a str is YAML text in an override (as --set reads VALUE) and
// a string in a dict (as json.load or yaml.safe_load made it).
struct ValueRules {
  bool str_is_yaml = true;
  const char* what = "an override value";  // for the depth limit's message
  /// 1e-08 written 1.0e-08: the same double for yaml-cpp, and a float rather
  /// than a str for a YAML 1.1 reader (PyYAML) reading Scenario.dict_to_yaml's text.
  bool dotted_exponent = false;
};

// numpy made plain: an array becomes its nested lists (a 0-d array its
// scalar), a numpy scalar (np.float64, np.int64, np.bool_) the Python scalar
// it holds.
py::object without_numpy(const py::handle& original) {
  py::object value = py::reinterpret_borrow<py::object>(original);
  if (auto entry = expression_object_dict(value)) return *entry;  // hocbf.System, hocbf.Barrier
  if (py::isinstance<py::array>(value)) return value.attr("tolist")();
  if (py::isinstance(value, py::module_::import("numpy").attr("generic"))) {
    return value.attr("item")();
  }
  return value;
}

bool is_container(const py::handle& value) {
  return py::isinstance<py::dict>(value) ||
         (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value) &&
          !PyBytes_Check(value.ptr()) && !PyByteArray_Check(value.ptr()));
}

// VALUE (without numpy) as one YAML scalar, or nothing when it is a list or
// dict. TypeError for what is neither; WHERE names the value in messages.
std::optional<std::string> scalar_text(const py::object& value, const std::string& where,
                                       const ValueRules& rules) {
  if (value.is_none()) return std::string("~");
  if (PyBool_Check(value.ptr())) return std::string(value.ptr() == Py_True ? "true" : "false");
  if (py::isinstance<py::str>(value)) {
    std::string text = text_without_nul(value, where);
    return rules.str_is_yaml ? text : io::yaml_quoted(text);
  }
  // bytes are no text and no list of numbers: say so rather than write their
  // bytes as a list of ints.
  if (PyBytes_Check(value.ptr()) || PyByteArray_Check(value.ptr()) ||
      PyMemoryView_Check(value.ptr())) {
    throw py::type_error(where + ": a " + type_name(value) +
                         " is not a scenario value (decode it to a str)");
  }
  if (PyLong_Check(value.ptr()) || (PyIndex_Check(value.ptr()) && !PyFloat_Check(value.ptr()))) {
    // The int itself (an IntEnum's number, not its name).
    PyObject* index = PyNumber_Index(value.ptr());
    if (index != nullptr) return std::string(py::str(py::reinterpret_steal<py::object>(index)));
    if (PyLong_Check(value.ptr())) throw py::error_already_set();
    PyErr_Clear();  // an __index__ that refuses: try it as a float, or refuse it below
  }
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__")) {
    PyObject* number = PyNumber_Float(value.ptr());
    if (number == nullptr) {
      PyErr_Clear();
      throw py::type_error(where + ": a " + type_name(value) + " is not a number");
    }
    const double v = PyFloat_AS_DOUBLE(number);
    Py_DECREF(number);
    if (std::isnan(v)) return std::string(".nan");
    if (std::isinf(v)) return std::string(v > 0 ? ".inf" : "-.inf");
    std::string text = py::repr(py::float_(v));  // the shortest text that reads back as v
    const std::size_t e = text.find('e');
    if (rules.dotted_exponent && e != std::string::npos && text.find('.') == std::string::npos) {
      text.insert(e, ".0");
    }
    return text;
  }
  if (!is_container(value)) {
    throw py::type_error(where + ": cannot write a " + type_name(value) +
                         " as a scenario value (a number, bool, str, None, list or dict)");
  }
  return std::nullopt;
}

// Refuses VALUE, a list or dict, when it is one of OPEN (the containers being
// written, outermost first: it would contain itself) or nests too deep.
void check_nesting(const py::object& value, const std::string& where,
                   const std::vector<PyObject*>& open, const ValueRules& rules) {
  if (std::find(open.begin(), open.end(), value.ptr()) != open.end()) {
    throw py::type_error(where + ": the value contains itself (a " + type_name(value) +
                         " that refers to itself cannot be written as a scenario value)");
  }
  if (open.size() >= kMaxOverrideDepth) {
    throw py::type_error(where + ": nested deeper than " + std::to_string(kMaxOverrideDepth) +
                         " levels of lists and dicts (the limit of " + rules.what + ")");
  }
}

// A Python value as the YAML text of a --set VALUE, in flow style. A str is
// taken as YAML text, exactly as the command line reads VALUE ("[5, 6]" is a
// list, "1" a number, "'1'" a string); numbers, bools, None, sequences and
// mappings are written out (ValueRules). KEY names the override in an error;
// OPEN holds the lists and dicts being written, outermost first (a value
// found among them refers to itself).
std::string yaml_text(const py::handle& original, const std::string& key,
                      std::vector<PyObject*>& open) {
  static const ValueRules kOverride{};
  const std::string where = "overrides['" + key + "']";
  const py::object value = without_numpy(original);
  if (auto scalar = scalar_text(value, where, kOverride)) return *scalar;
  check_nesting(value, where, open, kOverride);
  const bool mapping = py::isinstance<py::dict>(value);
  open.push_back(value.ptr());
  std::string out = mapping ? "{" : "[";
  bool first = true;
  if (mapping) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      // The dict lends its key and value (PyDict_Next): hold both, since
      // writing the key may run Python code (__float__) that empties the dict.
      const auto item_key = py::reinterpret_borrow<py::object>(item.first);
      const auto item_value = py::reinterpret_borrow<py::object>(item.second);
      out += (first ? "" : ", ") + yaml_text(item_key, key, open) + ": " +
             yaml_text(item_value, key, open);
      first = false;
    }
  } else {
    for (const auto& item : py::reinterpret_borrow<py::sequence>(value)) {
      out += (first ? "" : ", ") + yaml_text(item, key, open);
      first = false;
    }
  }
  open.pop_back();
  return out + (mapping ? "}" : "]");
}

// A scenario dict as a YAML document in block style, one key a line, so
// that a problem's LINE:COL points at its key's own line (Scenario.from_dict,
// Scenario.dict_to_yaml). A list of scalars is one flow line `[a, b]`; a list
// that holds lists or dicts has one `- ` item a line. Keys must be str.
class DocumentWriter {
 public:
  std::string document(const py::handle& scenario) {
    const py::object value = without_numpy(scenario);
    if (!py::isinstance<py::dict>(value)) {
      throw py::type_error("from_dict: the scenario is a " + type_name(value) +
                           ", not a dict (of the scenario file's keys)");
    }
    if (py::len(value) == 0) return "{}\n";
    mapping(py::reinterpret_borrow<py::dict>(value), 0, "");
    return std::move(out_);
  }

 private:
  static constexpr ValueRules kDocument{false, "a scenario value", true};

  static std::string where(const std::string& path) {
    return "from_dict: " + (path.empty() ? std::string("(document)") : path);
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  // A key as written: plain when that reads back as the same string, quoted otherwise.
  static std::string key_text(const std::string& key) {
    static const char* const kWords[] = {"true", "false", "yes", "no", "on", "off", "null"};
    bool plain =
        !key.empty() && (std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_');
    for (const char c : key) {
      plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    }
    std::string lower;
    for (const char c : key)
      lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* word : kWords) plain = plain && lower != word;
    return plain ? key : io::yaml_quoted(key);
  }

  void mapping(const py::dict& dict, int indent, const std::string& path) {
    const py::object held = dict;
    check_nesting(held, where(path), open_, kDocument);
    open_.push_back(held.ptr());
    // A snapshot of the items: writing a value may run Python code
    // (__float__) that changes the dict.
    const py::list items = py::reinterpret_steal<py::list>(PyDict_Items(dict.ptr()));
    if (!items) throw py::error_already_set();
    for (const auto& pair : items) {
      const auto key = py::reinterpret_borrow<py::object>(PyTuple_GET_ITEM(pair.ptr(), 0));
      const auto item = py::reinterpret_borrow<py::object>(PyTuple_GET_ITEM(pair.ptr(), 1));
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error(where(path) + ": a key is a " + type_name(key) +
                             ", not a str (the scenario's keys are names)");
      }
      const std::string name = text_without_nul(key, where(path) + ": a key");
      out_ += std::string(static_cast<std::size_t>(indent), ' ') + key_text(name) + ":";
      value(item, indent, join(path, name));
    }
    open_.pop_back();
  }

  // VALUE after `key:` or `-`, ending its last line.
  void value(const py::handle& original, int indent, const std::string& path) {
    const py::object v = without_numpy(original);
    if (auto scalar = scalar_text(v, where(path), kDocument)) {
      out_ += " " + *scalar + "\n";
      return;
    }
    if (py::len(v) == 0) {
      out_ += py::isinstance<py::dict>(v) ? " {}\n" : " []\n";
      return;
    }
    if (py::isinstance<py::dict>(v)) {
      out_ += "\n";
      mapping(py::reinterpret_borrow<py::dict>(v), indent + 2, path);
      return;
    }
    check_nesting(v, where(path), open_, kDocument);
    open_.push_back(v.ptr());
    // The items, held: a list of scalars is one flow line.
    std::vector<py::object> items;
    for (const auto& item : py::reinterpret_borrow<py::sequence>(v)) {
      items.push_back(without_numpy(item));
    }
    const bool flat = std::none_of(items.begin(), items.end(),
                                   [](const py::object& item) { return is_container(item); });
    if (flat) {
      std::string line = " [";
      for (std::size_t i = 0; i < items.size(); ++i) {
        auto scalar = scalar_text(items[i], where(join(path, std::to_string(i))), kDocument);
        line += (i == 0 ? "" : ", ") + *scalar;
      }
      out_ += line + "]\n";
    } else {
      out_ += "\n";
      const std::string dash = std::string(static_cast<std::size_t>(indent + 2), ' ') + "-";
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string item_path = join(path, std::to_string(i));
        if (py::isinstance<py::dict>(items[i]) && py::len(items[i]) != 0) {
          // `- key: value` with the dict's other keys under the first.
          const std::size_t start = out_.size();
          mapping(py::reinterpret_borrow<py::dict>(items[i]), indent + 4, item_path);
          out_.replace(start, static_cast<std::size_t>(indent + 4), dash + " ");
        } else {
          out_ += dash;
          value(items[i], indent + 2, item_path);
        }
      }
    }
    open_.pop_back();
  }

  std::string out_;
  std::vector<PyObject*> open_;  // the lists and dicts being written, outermost first
};

// OVERRIDES as --set assignments: a dict {KEY.PATH: value} (applied in its
// order) or a sequence of "KEY.PATH=VALUE" strings, or None.
std::vector<std::string> assignments(const py::object& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& borrowed : py::reinterpret_borrow<py::dict>(overrides)) {
      // Held, not lent (see yaml_text): a value's __float__ may empty the dict.
      const std::pair<py::object, py::object> item{
          py::reinterpret_borrow<py::object>(borrowed.first),
          py::reinterpret_borrow<py::object>(borrowed.second)};
      if (!py::isinstance<py::str>(item.first)) {
        throw py::type_error("overrides: a key is a " + type_name(item.first) +
                             ", not a str (a dotted key path such as 'filter.epsilon')");
      }
      const std::string key = text_without_nul(item.first, "overrides: a key");
      std::vector<PyObject*> open;
      out.push_back(key + "=" + yaml_text(item.second, key, open));
    }
    return out;
  }
  if (py::isinstance<py::sequence>(overrides) && !py::isinstance<py::str>(overrides) &&
      !PyBytes_Check(overrides.ptr()) && !PyByteArray_Check(overrides.ptr())) {
    for (const auto& item : py::reinterpret_borrow<py::sequence>(overrides)) {
      if (!py::isinstance<py::str>(item)) {
        throw py::type_error("overrides: each item of a list must be a str 'KEY.PATH=VALUE'");
      }
      out.push_back(text_without_nul(item, "overrides: an item"));
    }
    return out;
  }
  throw py::type_error(
      "overrides must be a dict {'key.path': value} or a list of 'KEY.PATH=VALUE' strings");
}

}  // namespace

std::string scenario_yaml(const py::handle& scenario) {
  return DocumentWriter().document(scenario);
}

std::string utf8_of(const py::handle& text) {
  PyObject* bytes = PyUnicode_AsEncodedString(text.ptr(), "utf-8", "surrogateescape");
  if (bytes == nullptr) throw py::error_already_set();  // UnicodeEncodeError: a lone surrogate
  std::string out(PyBytes_AS_STRING(bytes), static_cast<std::size_t>(PyBytes_GET_SIZE(bytes)));
  Py_DECREF(bytes);
  return out;
}

std::string type_name(const py::handle& value) {
  return py::str(value.get_type().attr("__name__"));
}

// A str as UTF-8, refused with ValueError when it holds a NUL: the command
// line cannot carry one, and the C++ side would cut the text there.
std::string text_without_nul(const py::handle& text, const std::string& what) {
  std::string out = utf8_of(text);
  if (out.find('\0') != std::string::npos) throw py::value_error(what + ": embedded null byte");
  return out;
}

py::str text_of(const std::string& bytes) {
  PyObject* text =
      PyUnicode_DecodeUTF8(bytes.data(), static_cast<Py_ssize_t>(bytes.size()), "surrogateescape");
  if (text == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(text);
}

std::string path_argument(const py::handle& path, const char* name) {
  const py::module_ os = py::module_::import("os");
  // os.fspath: a str or an os.PathLike (TypeError for anything else).
  const py::object text = os.attr("fspath")(path);
  if (!py::isinstance<py::str>(text)) {
    throw py::type_error(std::string(name) + ": a " + type_name(text) +
                         " path is not taken (a str or an os.PathLike of str; decode a bytes "
                         "path with os.fsdecode)");
  }
  // The file system's bytes of the name, as open() takes them (os.fsencode:
  // names that are not UTF-8 come back as they were).
  const std::string out = os.attr("fsencode")(text).cast<std::string>();
  if (out.find('\0') != std::string::npos) {
    throw py::value_error(std::string(name) + ": embedded null byte");
  }
  return out;
}

namespace {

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
      // summary.yaml writes a moving one as [xo, yo, D, vx, vy].
      if (o.moving()) d["velocity"] = py::make_tuple(o.velocity.x(), o.velocity.y());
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

// The loader's warnings as UserWarning (the command line prints them as
// "warning: ..." on stderr).
void warn_about(const ScenarioHandle& handle) {
  for (const auto& w : handle.loaded.warnings) {
    // (warnings.warn rather than PyErr_WarnEx, which takes UTF-8 only: a
    // warning may name a file whose name is not)
    py::module_::import("warnings").attr("warn")(text_of(w), py::handle(PyExc_UserWarning), 1);
  }
}

Scenario load(const py::object& path, const py::object& overrides) {
  if (py::isinstance<py::dict>(path)) {
    throw py::type_error(
        "path: a dict is no path (hocbf.Scenario.from_dict takes a scenario as a dict, "
        "from_yaml as YAML text)");
  }
  auto handle = std::make_shared<ScenarioHandle>();
  handle->file = path_argument(path, "path");
  handle->overrides = assignments(overrides);
  handle->loaded = sim::load_scenario(handle->file, handle->overrides);
  warn_about(*handle);
  return handle;
}

// TEXT read as the file NAME (from_yaml, from_dict).
Scenario load_text(std::string text, std::string name, const py::object& overrides) {
  auto handle = std::make_shared<ScenarioHandle>();
  handle->file = std::move(name);
  handle->overrides = assignments(overrides);
  handle->loaded = sim::load_scenario_text(text, handle->file, handle->overrides);
  handle->text = std::move(text);
  warn_about(*handle);
  return handle;
}

// The display name of from_yaml: it stands for a file in every message, so
// it must keep them one line a problem and "NAME:LINE:COL: " parsable.
std::string display_name(const py::handle& name) {
  if (!py::isinstance<py::str>(name)) {
    throw py::type_error("name: a " + type_name(name) + ", not a str");
  }
  const std::string out = text_without_nul(name, "name");
  if (out.empty()) throw py::value_error("name: empty (it stands for the file in messages)");
  if (out.find_first_of("\n\r") != std::string::npos) {
    throw py::value_error("name: a line break (each problem is one line 'NAME:LINE:COL: ...')");
  }
  return out;
}

Scenario from_yaml(const py::object& text, const py::object& overrides, const py::object& name) {
  if (!py::isinstance<py::str>(text)) {
    throw py::type_error("text: a " + type_name(text) +
                         " is not YAML text (a str; decode bytes, or use hocbf.load_scenario "
                         "for a file)");
  }
  return load_text(text_without_nul(text, "text"), display_name(name), overrides);
}

std::string dict_to_yaml(const py::object& scenario) { return scenario_yaml(scenario); }

Scenario from_dict(const py::object& scenario, const py::object& overrides) {
  return load_text(dict_to_yaml(scenario), "<dict>", overrides);
}

// A barrier's values as {field: value} in the kind's field order: a number
// as a float, a pair as a list, a state's name or an expression's text as a
// str, named numbers as a dict (in file order).
py::dict barrier_dict(const barrier::BarrierSpec& spec, const std::string& key) {
  py::dict out;
  out["type"] = spec.type;
  const barrier::KindInfo* kind = barrier::find_barrier_kind(spec.type);
  if (kind != nullptr) {
    for (const auto& field : kind->fields) {
      if (field.type == barrier::FieldType::kNamedNumbers) {
        const auto found = spec.values.tables.find(field.name);
        if (found == spec.values.tables.end()) continue;
        py::dict table;
        for (const auto& [name, value] : found->second) table[py::str(name)] = value;
        out[py::str(field.name)] = table;
        continue;
      }
      if (field.type == barrier::FieldType::kStateName ||
          field.type == barrier::FieldType::kExpression) {
        const auto found = spec.values.names.find(field.name);
        if (found != spec.values.names.end()) out[py::str(field.name)] = found->second;
        continue;
      }
      const auto found = spec.values.numbers.find(field.name);
      if (found == spec.values.numbers.end()) continue;
      if (field.type == barrier::FieldType::kNumber && found->second.size() == 1) {
        out[py::str(field.name)] = found->second[0];
      } else {
        py::list values;
        for (const double v : found->second) values.append(v);
        out[py::str(field.name)] = values;
      }
    }
  }
  out["key"] = key;
  return out;
}

// Every barrier the filter sees, in its order (the margins' order): the
// obstacles as circles, then the barriers list.
py::list barrier_list(const config::Scenario& s) {
  py::list out;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    barrier::BarrierSpec circle;
    circle.type = "circle";
    circle.values.numbers["center"] = {s.obstacles[i].center.x(), s.obstacles[i].center.y()};
    circle.values.numbers["radius"] = {s.obstacles[i].radius};
    // As the circle kind's own field: [0, 0] for a static obstacle.
    circle.values.numbers["velocity"] = {s.obstacles[i].velocity.x(), s.obstacles[i].velocity.y()};
    out.append(barrier_dict(circle, "obstacles." + std::to_string(i)));
  }
  for (std::size_t i = 0; i < s.barriers.size(); ++i) {
    out.append(barrier_dict(s.barriers[i], "barriers." + std::to_string(i)));
  }
  return out;
}

py::list units(const std::vector<model::VariableInfo>& vars) {
  py::list out;
  for (const auto& v : vars) out.append(v.unit);
  return out;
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
      .def_static("from_dict", &from_dict, py::arg("scenario"), py::arg("overrides") = py::none(),
                  "Validates SCENARIO, a dict of the scenario file's keys ({'filter': {'type': "
                  "'hocbf'}, 'obstacles': [{'center': [10, 12], 'radius': 2}], ...}), as "
                  "load_scenario validates a file: it is written as the YAML text "
                  "Scenario.dict_to_yaml(scenario) returns, one key a line, and read as the file "
                  "'<dict>' (problems are '<dict>:LINE:COL: KEY.PATH: ...', LINE:COL in that "
                  "text, KEY.PATH the dict's keys). Values as for overrides (numpy, no bytes, 64 "
                  "levels at most, no cycles), except that a str is a string, never YAML text.")
      .def_static("from_yaml", &from_yaml, py::arg("text"), py::arg("overrides") = py::none(),
                  py::arg("name") = "<string>",
                  "Validates TEXT, a scenario file's YAML as a str, as load_scenario validates a "
                  "file; NAME stands for the file in messages and in .file.")
      .def_static("dict_to_yaml", &dict_to_yaml, py::arg("scenario"),
                  "The YAML text from_dict reads for SCENARIO (its messages' LINE:COL are in it).")
      .def_property_readonly(
          "file", [](const ScenarioHandle& h) { return text_of(h.file); },
          "The file, or the name that stands for it ('<dict>', from_yaml's name)")
      .def_property_readonly(
          "text",
          [](const ScenarioHandle& h) -> py::object {
            if (!h.text) return py::none();
            return text_of(*h.text);
          },
          "The YAML text read (from_dict, from_yaml); None for a file")
      .def_property_readonly(
          "overrides",
          [](const ScenarioHandle& h) {
            py::list out;
            for (const auto& o : h.overrides) out.append(text_of(o));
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
          "state_units",
          [](const ScenarioHandle& h) { return units(h.loaded.scenario.system_model().states()); })
      .def_property_readonly(
          "input_units",
          [](const ScenarioHandle& h) { return units(h.loaded.scenario.system_model().inputs()); })
      .def_property_readonly(
          "system",
          [](const ScenarioHandle& h) { return system_object(h.loaded.scenario.system_model()); },
          "The expression system (model: {type: expression, ...}) as a hocbf.System, with its "
          "texts and parameter values as read (overrides applied); None for a compiled system")
      .def_property_readonly(
          "control_period",
          [](const ScenarioHandle& h) { return h.loaded.scenario.simulation.control_period; },
          "simulation.control_period (s)")
      .def_property_readonly(
          "duration", [](const ScenarioHandle& h) { return h.loaded.scenario.simulation.duration; },
          "simulation.duration (s)")
      .def_property_readonly(
          "barriers", [](const ScenarioHandle& h) { return barrier_list(h.loaded.scenario); },
          "Every barrier in the filter's order (its margins'): each obstacle as {'type': "
          "'circle', 'center': [xo, yo], 'radius': D, 'key': 'obstacles.I'}, then each entry "
          "of barriers: with its type, its fields (defaults filled in) and 'key': 'barriers.I'")
      .def_property_readonly(
          "goal",
          [](const ScenarioHandle& h) -> py::object {
            const config::Scenario& s = h.loaded.scenario;
            if (!s.system_model().planar()) return py::none();
            return to_array(s.controller.goal);
          },
          "controller.goal [x, y] (None for a system without a planar position)")
      .def_property_readonly(
          "goal_tolerance",
          [](const ScenarioHandle& h) -> py::object {
            const config::Scenario& s = h.loaded.scenario;
            if (!s.system_model().planar()) return py::none();
            return py::float_(s.controller.goal_tolerance);
          },
          "controller.goal_tolerance (m; None without a planar position)")
      .def_property_readonly(
          "epsilon",
          [](const ScenarioHandle& h) -> py::object {
            const filter::FilterSettings& f = h.loaded.scenario.filter;
            if (!f.epsilon_from_covariance) return py::float_(f.epsilon);
            py::dict out;
            out["from"] = "covariance";
            out["sigma"] = f.epsilon_sigma;
            return out;
          },
          "filter.epsilon: a float, or {'from': 'covariance', 'sigma': S}")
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
                               for (const auto& w : h.loaded.warnings) out.append(text_of(w));
                               return out;
                             })
      .def("__repr__", [](const ScenarioHandle& h) {
        return text_of("<hocbf.Scenario " + h.file + " (" + h.loaded.scenario.model + ", filter " +
                       filter::filter_type_name(h.loaded.scenario.filter.type) + ", " +
                       std::to_string(h.overrides.size()) + " overrides)>");
      });

  m.def("load_scenario", &load, py::arg("path"), py::arg("overrides") = py::none(),
        "Reads and validates a scenario file exactly as `hocbf-sim validate FILE --set ...` "
        "does (a dict or YAML text: hocbf.Scenario.from_dict, from_yaml). overrides: a dict "
        "{'key.path': value} (a str value is YAML text, as --set reads "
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
