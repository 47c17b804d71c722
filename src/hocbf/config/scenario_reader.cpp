#include "hocbf/config/scenario_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "hocbf/config/value_rules.hpp"
#include "hocbf/control/controller_types.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/model/expression_system_builder.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::config {
namespace {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// A plain scalar is one written without quotes or a tag: only those are read
// as numbers and booleans. (yaml-cpp 0.7 tags a plain scalar "?" and a quoted
// or block one "!"; `'1'` is a string, whatever its characters.)
bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

// What NODE is, for "found ..." (a long scalar or tag cut to its first
// kMaxEchoedChars characters, printable_text.hpp).
std::string describe(const YAML::Node& node) {
  if (node.IsScalar()) {
    const std::string value = shortened(node.Scalar());
    if (node.Tag() == "!") return "the quoted string '" + value + "'";
    if (node.Tag() != "?") return "'" + value + "' tagged " + shortened(node.Tag());
    return "'" + value + "'";
  }
  if (node.IsSequence()) return node.size() == 0 ? "an empty list" : "a list";
  if (node.IsMap()) return "a map";
  return "nothing (null)";
}

using Rule = NumberRule;
constexpr const Rule& kAny = rules::kFinite;
constexpr const Rule& kPositive = rules::kPositive;
constexpr const Rule& kNonNegative = rules::kNonNegative;

// Reads one YAML map, remembering which keys were asked for, so that every
// other key is reported as unknown when the reader is done.
class MapReader {
 public:
  MapReader(YamlDocument& doc, Diagnostics& diag, const YAML::Node& node, std::string path)
      : doc_(doc), diag_(diag), node_(node), path_(std::move(path)) {
    doc_.record(path_.empty() ? std::string("(document)") : path_, node_);
    if (!node_.IsMap()) {
      diag_.error(path_.empty() ? "(document)" : path_, "expected a map, found " + describe(node_),
                  "a YAML mapping of keys");
      valid_ = false;
    }
  }
  MapReader(const MapReader&) = delete;

  bool valid() const { return valid_; }
  const std::string& path() const { return path_; }
  YamlDocument& doc() { return doc_; }
  Diagnostics& diag() { return diag_; }

  /// The node under KEY if present (and marks KEY as known).
  bool get(const std::string& key, YAML::Node& out) {
    known_.insert(key);
    if (!valid_) return false;
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return false;
    out.reset(child);
    doc_.record(join(path_, key), out);
    return true;
  }
  bool has(const std::string& key) const { return valid_ && node_[key].IsDefined(); }
  void allow(const std::string& key) { known_.insert(key); }

  void number(const std::string& key, double& out, const Rule& rule = kAny) {
    YAML::Node n;
    if (get(key, n)) read_number(n, join(path_, key), out, rule);
  }
  void integer(const std::string& key, int& out, const IntegerRule& rule) {
    YAML::Node n;
    if (get(key, n)) read_integer(n, join(path_, key), out, rule);
  }
  void seed(const std::string& key, std::uint64_t& out) {
    YAML::Node n;
    if (!get(key, n)) return;
    const std::string p = join(path_, key);
    try {
      if (!is_plain_scalar(n) || n.Scalar().empty() || n.Scalar()[0] == '-')
        throw YAML::Exception({}, "");
      out = n.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      diag_.error(p, "expected an integer, found " + describe(n), "an integer in [0, 2^64)");
    }
  }
  void boolean(const std::string& key, bool& out) {
    YAML::Node n;
    if (!get(key, n)) return;
    try {
      if (!is_plain_scalar(n)) throw YAML::Exception({}, "");
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      diag_.error(join(path_, key), "expected true or false, found " + describe(n),
                  "true or false");
    }
  }
  /// A string from a fixed set; returns the index of the choice or -1.
  int choice(const std::string& key, const std::vector<std::string>& choices) {
    YAML::Node n;
    if (!get(key, n)) return -1;
    std::string all;
    for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
    if (n.IsScalar()) {
      for (std::size_t i = 0; i < choices.size(); ++i)
        if (n.Scalar() == choices[i]) return static_cast<int>(i);
    }
    diag_.error(join(path_, key), "unknown value " + describe(n), "one of " + all);
    return -2;
  }
  void text(const std::string& key, std::string& out) {
    YAML::Node n;
    if (!get(key, n)) return;
    if (!n.IsScalar() || n.Scalar().empty()) {
      diag_.error(join(path_, key), "expected a string, found " + describe(n),
                  "a non-empty string");
      return;
    }
    out = n.Scalar();
  }
  /// A list of exactly N finite numbers, written [a, b, ...].
  bool numbers(const std::string& key, double* out, std::size_t count, const std::string& what) {
    YAML::Node n;
    if (!get(key, n)) return false;
    return read_numbers(n, join(path_, key), out, count, what);
  }
  bool read_numbers(const YAML::Node& n, const std::string& p, double* out, std::size_t count,
                    const std::string& what) {
    if (!n.IsSequence() || n.size() != count) {
      diag_.error(p,
                  "expected a list of " + std::to_string(count) + " numbers, found " + describe(n),
                  what);
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const std::string pi = p + "." + std::to_string(i);
      doc_.record(pi, n[i]);
      ok = read_number(n[i], pi, out[i], kAny) && ok;
    }
    return ok;
  }

  bool read_number(const YAML::Node& n, const std::string& p, double& out, const Rule& rule) {
    double v = 0.0;
    try {
      if (!is_plain_scalar(n)) throw YAML::Exception({}, "");
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      diag_.error(p, "expected a number, found " + describe(n), rule.expected);
      return false;
    }
    if (!std::isfinite(v)) {
      diag_.error(p, "NaN and infinity are not allowed, found " + describe(n), rule.expected);
      return false;
    }
    if (!rule.holds(v)) {
      diag_.error(p, "out of range, found " + describe(n), rule.expected);
      return false;
    }
    out = v;
    return true;
  }
  bool read_integer(const YAML::Node& n, const std::string& p, int& out, const IntegerRule& rule) {
    const std::string expected = rule.expected();
    long v = 0;
    try {
      if (!is_plain_scalar(n)) throw YAML::Exception({}, "");
      v = n.as<long>();
    } catch (const YAML::Exception&) {
      diag_.error(p, "expected an integer, found " + describe(n), expected);
      return false;
    }
    if (!rule.accepts(v)) {
      diag_.error(p, "out of range, found " + describe(n), expected);
      return false;
    }
    out = static_cast<int>(v);
    return true;
  }

  /// Reports every key of the map that no read asked for as unknown. Called
  /// once the map has been read (explicitly, so that no destructor does work
  /// that can throw).
  void finish() {
    if (!valid_) return;
    std::set<std::string> seen;
    std::string all;  // the known keys, built once (a map may hold 10^6 unknown ones)
    for (const auto& k : known_) all += (all.empty() ? "" : ", ") + k;
    for (const auto& kv : node_) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (!seen.insert(key).second) {
        // yaml-cpp keeps both pairs and lookups see the first: a silent loss.
        diag_.error(join(path_, key),
                    "duplicate key at " + doc_.file() + ":" +
                        std::to_string(kv.first.Mark().line + 1) + ":" +
                        std::to_string(kv.first.Mark().column + 1),
                    "each key once");
        continue;
      }
      if (known_.count(key)) continue;
      // Past the reported problems a key is only counted: no location kept.
      if (!diag_.errors_capped()) doc_.record(join(path_, key), kv.first);
      diag_.error(join(path_, key), "unknown key", "one of: " + all);
    }
  }

 private:
  YamlDocument& doc_;
  Diagnostics& diag_;
  YAML::Node node_;
  std::string path_;
  bool valid_ = true;
  std::set<std::string> known_;
};

// A sub-map under KEY, if present.
template <class Fn>
void sub_map(MapReader& parent, const std::string& key, Fn&& fn) {
  YAML::Node n;
  if (!parent.get(key, n)) return;
  MapReader child(parent.doc(), parent.diag(), n, join(parent.path(), key));
  if (child.valid()) fn(child);
  child.finish();
}

void read_bounds_pair(MapReader& r, const std::string& key, double& lo, double& hi,
                      const std::string& unit) {
  double pair[2] = {lo, hi};
  if (!r.numbers(key, pair, 2, "[lo, hi] in " + unit)) return;
  if (pair[0] > pair[1]) {
    r.diag().error(join(r.path(), key), "lo > hi", "[lo, hi] with lo <= hi");
    return;
  }
  lo = pair[0];
  hi = pair[1];
}

void read_grid_axis(MapReader& r, const std::string& key, GridAxis& axis) {
  YAML::Node n;
  if (!r.get(key, n)) return;
  const std::string p = join(r.path(), key);
  if (!n.IsSequence() || n.size() != 3) {
    r.diag().error(p, "expected [min, max, count], found " + describe(n),
                   "[min, max, count] with min < max and count >= 1");
    return;
  }
  double mn = 0, mx = 0;
  int count = 0;
  r.doc().record(p + ".0", n[0]);
  r.doc().record(p + ".1", n[1]);
  r.doc().record(p + ".2", n[2]);
  bool ok = r.read_number(n[0], p + ".0", mn, kAny);
  ok = r.read_number(n[1], p + ".1", mx, kAny) && ok;
  ok = r.read_integer(n[2], p + ".2", count, rules::kGridCount) && ok;
  if (!ok) return;
  if (count > 1 && !(mn < mx)) {
    r.diag().error(p, "min >= max", "[min, max, count] with min < max");
    return;
  }
  axis = GridAxis{mn, mx, count};
}

void read_simulation(MapReader& r, SimulationConfig& s) {
  r.number("duration", s.duration, kPositive);
  r.number("control_period", s.control_period, kPositive);
  r.number("rel_tol", s.rel_tol, kPositive);
  r.number("abs_tol", s.abs_tol, kPositive);
  r.integer("max_internal_steps", s.max_internal_steps, rules::kMaxInternalSteps);
  // The run keeps one row a step in memory: bound the count (10^7 rows, a
  // few GB) rather than fail on allocation after validation said yes.
  if (s.duration / s.control_period > 1e7) {
    r.diag().error(join(r.path(), "duration"),
                   "more than 10^7 control steps (duration / control_period = " +
                       io::format_number(s.duration / s.control_period) + ")",
                   "at most 10^7 steps");
  }
  if (s.duration < s.control_period) {
    r.diag().error(join(r.path(), "duration"),
                   "shorter than control_period (" + io::format_number(s.control_period) + " s)",
                   "duration >= control_period");
  }
}

Rule rule_of(model::ParameterRule rule) {
  switch (rule) {
    case model::ParameterRule::kPositive:
      return kPositive;
    case model::ParameterRule::kNonNegative:
      return kNonNegative;
    case model::ParameterRule::kAny:
      break;
  }
  return kAny;
}

std::string names_of(const std::vector<model::VariableInfo>& vars) {
  std::string all;
  for (const auto& v : vars) all += (all.empty() ? "" : ", ") + v.name;
  return all;
}

// model: {type: expression, states, inputs, parameters, f, g, position,
// speed} (docs/extending.md, "Your own system"): the definition, built once
// here, or null after reporting the first fault at its key (and at the column
// inside an expression's text).
std::shared_ptr<const model::System> read_expression_model(MapReader& m) {
  YamlDocument& doc = m.doc();
  Diagnostics& diag = m.diag();
  const std::string p = m.path();
  model::ExpressionSystemSpec spec;
  // Where each element was written, for the builder's error keys.
  std::vector<std::pair<std::string, YAML::Node>> texts;
  bool ok = true;
  const auto read_names = [&](const std::string& key, std::vector<model::VariableInfo>& out,
                              const std::string& what) {
    YAML::Node n;
    const std::string expected =
        "a non-empty list of " + what + ": names, or {name: N, unit: U, description: D} maps";
    if (!m.get(key, n)) {
      diag.error(join(p, key), "missing", expected);
      ok = false;
      return;
    }
    if (!n.IsSequence() || n.size() == 0) {
      diag.error(join(p, key), "expected a list, found " + describe(n), expected);
      ok = false;
      return;
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string ip = join(p, key) + "." + std::to_string(i);
      doc.record(ip, n[i]);
      model::VariableInfo v;
      if (n[i].IsScalar() && !n[i].Scalar().empty()) {
        v.name = n[i].Scalar();
      } else if (n[i].IsMap()) {
        MapReader e(doc, diag, n[i], ip);
        e.text("name", v.name);
        if (!e.has("name")) diag.error(ip + ".name", "missing", "the name");
        e.text("unit", v.unit);
        e.text("description", v.meaning);
        e.finish();
        if (v.name.empty()) ok = false;
      } else {
        diag.error(ip, "expected a name or a map, found " + describe(n[i]), expected);
        ok = false;
        continue;
      }
      out.push_back(v);
    }
  };
  read_names("states", spec.states, "state names");
  read_names("inputs", spec.inputs, "input names");
  YAML::Node n;
  if (m.get("parameters", n)) {
    if (!n.IsMap()) {
      diag.error(join(p, "parameters"), "expected a map, found " + describe(n),
                 "{name: number, ...}, usable in f, g and the speed");
      ok = false;
    } else {
      for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        const std::string kp = join(p, "parameters") + "." + key;
        doc.record(kp, kv.first);
        double v = 0.0;
        if (m.read_number(kv.second, kp, v, kAny)) {
          spec.parameters.emplace_back(key, v);
        } else {
          ok = false;
        }
      }
    }
  }
  const auto text_of = [&](const YAML::Node& node, const std::string& path, std::string& out) {
    doc.record(path, node);
    if (!node.IsScalar() || node.Scalar().empty()) {
      diag.error(path, "expected an expression, found " + describe(node),
                 "an expression of the states and parameters, as a string");
      ok = false;
      return;
    }
    out = node.Scalar();
    texts.emplace_back(path, node);
  };
  if (!m.get("f", n)) {
    diag.error(join(p, "f"), "missing", "the drift: a list of one expression a state");
    ok = false;
  } else if (!n.IsSequence()) {
    diag.error(join(p, "f"), "expected a list, found " + describe(n),
               "the drift: a list of one expression a state");
    ok = false;
  } else {
    spec.f.resize(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      text_of(n[i], join(p, "f") + "." + std::to_string(i), spec.f[i]);
    }
  }
  if (!m.get("g", n)) {
    diag.error(join(p, "g"), "missing",
               "the input matrix: a list of rows, one a state, of one expression an input");
    ok = false;
  } else if (!n.IsSequence()) {
    diag.error(join(p, "g"), "expected a list, found " + describe(n),
               "the input matrix: a list of rows, one a state, of one expression an input");
    ok = false;
  } else {
    spec.g.resize(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string rp = join(p, "g") + "." + std::to_string(i);
      doc.record(rp, n[i]);
      if (!n[i].IsSequence()) {
        diag.error(rp, "expected a list, found " + describe(n[i]),
                   "a row: one expression an input");
        ok = false;
        continue;
      }
      spec.g[i].resize(n[i].size());
      for (std::size_t j = 0; j < n[i].size(); ++j) {
        text_of(n[i][j], rp + "." + std::to_string(j), spec.g[i][j]);
      }
    }
  }
  if (m.get("position", n)) {
    if (!n.IsSequence()) {
      diag.error(join(p, "position"), "expected a list, found " + describe(n),
                 "[X, Y]: the two state names of the planar position");
      ok = false;
    } else {
      for (std::size_t i = 0; i < n.size(); ++i) {
        doc.record(join(p, "position") + "." + std::to_string(i), n[i]);
        spec.position.push_back(n[i].IsScalar() ? n[i].Scalar() : std::string("?"));
      }
    }
  }
  if (m.get("speed", n)) text_of(n, join(p, "speed"), spec.speed);
  if (!ok) return nullptr;

  std::shared_ptr<const model::ExpressionSystemDefinition> definition;
  if (auto e = model::build_expression_system(spec, definition)) {
    const std::string key = e->key.empty() ? p : join(p, e->key);
    if (e->column >= 0) {
      for (const auto& [path, node] : texts) {
        if (path == key) doc.record_inside(key, node, e->column);
      }
    }
    diag.error(key, e->what, e->expected);
    return nullptr;
  }
  return systems::make_expression_system(std::move(definition));
}

// f and g of an expression system finite at the initial state x0: a NaN or an
// infinity there (log(0), a division by a state that starts at 0) is reported
// at the entry's key, before any run.
void check_expression_model_at(Diagnostics& diag, const model::System& sys, const StateVector& x0) {
  const auto* e = dynamic_cast<const model::ExpressionSystemModel*>(&sys);
  if (e == nullptr || x0.size() != sys.state_dim()) return;
  const auto bad = e->definition().first_non_finite(x0.data(), nullptr, true);
  if (!bad) return;
  diag.error("model." + bad->key,
             "'" + shortened(bad->entry->text) + "' is " +
                 (std::isnan(bad->value) ? "NaN" : "not finite") + " at the initial state",
             "an expression finite at initial_state");
}

// model: {type, <parameters>}. Returns the entry of the system (null when the
// type is unknown: then nothing keyed by the system's names can be read).
const systems::SystemEntry* read_model(MapReader& root, Scenario& s) {
  std::vector<std::string> types;
  for (const auto& e : systems::system_entries()) types.push_back(e.type);
  types.push_back(systems::kExpressionSystemType);
  const systems::SystemEntry* entry = systems::find_system(s.model);
  YAML::Node n;
  if (!root.has("model")) {
    s.model_parameters.clear();
    for (const auto& p : entry->parameters) s.model_parameters.push_back(p.default_value);
    return entry;
  }
  sub_map(root, "model", [&](MapReader& m) {
    const int t = m.choice("type", types);
    if (t == -2) {
      entry = nullptr;
      for (const auto& e : systems::system_entries()) {
        for (const auto& p : e.parameters) m.allow(p.name);
      }
      for (const char* k : {"states", "inputs", "parameters", "f", "g", "position", "speed"}) {
        m.allow(k);
      }
      return;
    }
    if (t == static_cast<int>(types.size()) - 1) {
      s.model = systems::kExpressionSystemType;
      s.system = read_expression_model(m);
      entry = nullptr;
      if (s.system != nullptr) {
        s.model_parameters = s.system->parameters();
        entry = systems::find_expression_system(s.system->state_dim(), s.system->input_dim());
      }
      return;
    }
    if (t >= 0) entry = &systems::system_entries()[static_cast<std::size_t>(t)];
    s.model = entry->type;
    s.model_parameters.clear();
    for (const auto& p : entry->parameters) {
      double v = p.default_value;
      m.number(p.name, v, rule_of(p.rule));
      s.model_parameters.push_back(v);
    }
  });
  if (!root.valid()) return nullptr;
  return entry;
}

// The system's defaults for everything keyed by its names, when it is not the
// unicycle (whose defaults are the Scenario's own: the paper's set-up).
void apply_system_defaults(Scenario& s, const model::System& sys) {
  s.initial_state = sys.default_initial_state();
  s.input_bounds.lo = sys.default_input_lower();
  s.input_bounds.hi = sys.default_input_upper();
  const std::vector<int> components = sys.default_error_components();
  s.filter.error_components = components;
  s.sensing.components = components;
  s.sensing.bias.clear();
  for (int c : components) s.sensing.bias.emplace_back(c, 0.0);
  s.controller.weights.effort = sys.default_effort_weights();
  s.controller.weights.rate = sys.default_rate_weights();
  s.obstacles.clear();  // the paper's obstacle is the unicycle's default only
  s.bound_map.configured = false;
  s.bound_map.fixed = s.initial_state;
}

void read_state(MapReader& m, const model::System& sys, StateVector& x) {
  for (int i = 0; i < sys.state_dim(); ++i)
    m.number(sys.states()[static_cast<std::size_t>(i)].name, x(i));
}

void read_input_bounds(MapReader& m, const model::System& sys, InputBounds& b) {
  for (int j = 0; j < sys.input_dim(); ++j) {
    const auto& in = sys.inputs()[static_cast<std::size_t>(j)];
    read_bounds_pair(m, in.name, b.lo(j), b.hi(j), in.unit);
  }
}

void read_obstacles(MapReader& r, const model::System& sys, std::vector<Obstacle>& obstacles) {
  YAML::Node n;
  if (!r.get("obstacles", n)) return;
  if (!n.IsSequence()) {
    r.diag().error("obstacles", "expected a list, found " + describe(n),
                   "a list of {center: [x, y], radius: D, velocity: [vx, vy]}");
    return;
  }
  if (!sys.planar() && n.size() > 0) {
    r.diag().error(
        "obstacles",
        std::string("circles need a planar position, and model ") + sys.type() + " has none",
        "barriers: with a kind the system supports");
    return;
  }
  obstacles.clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = "obstacles." + std::to_string(i);
    MapReader o(r.doc(), r.diag(), n[i], p);
    Obstacle obstacle;
    if (o.valid()) {
      double c[2] = {obstacle.center.x(), obstacle.center.y()};
      if (o.numbers("center", c, 2, "[xo, yo] in m")) obstacle.center = Vec2(c[0], c[1]);
      if (!o.has("center")) r.diag().error(p + ".center", "missing", "[xo, yo] in m");
      o.number("radius", obstacle.radius, kPositive);
      if (!o.has("radius")) r.diag().error(p + ".radius", "missing", "a radius > 0 in m");
      double w[2] = {0.0, 0.0};  // optional: a static obstacle without it
      if (o.numbers("velocity", w, 2, "[vx, vy] in m/s")) obstacle.velocity = Vec2(w[0], w[1]);
    }
    o.finish();
    obstacles.push_back(obstacle);
  }
}

// barriers: [{type: KIND, <its fields>}], read as each kind's fields() say
// and built once here so that a kind's own refusal (a state it needs, a zero
// normal) is reported at its key.
// An expression barrier at the initial state x0 (t = 0): h finite there, and
// no kink of abs, min, max or hypot hit exactly (the chain's derivative there
// would be one-sided), reported at the column of the function in h.
void check_expression_barrier(MapReader& r, const barrier::ExpressionBarrier& e,
                              const std::string& p, const StateVector& x0) {
  if (x0.size() != e.state_dim) return;  // initial_state's own error
  const std::string hp = p + ".h";
  const double value = e.value_at(x0.data(), 0.0);
  if (!std::isfinite(value)) {
    r.diag().error(
        hp,
        "h is " + std::string(std::isnan(value) ? "NaN" : "not finite") + " at the initial state",
        "an h that is a finite number at initial_state");
    return;
  }
  if (const auto site = e.non_smooth_point(x0.data(), 0.0)) {
    if (const YAML::Node node = r.doc().root()["barriers"]; node.IsSequence()) {
      const std::size_t i = static_cast<std::size_t>(std::stoul(p.substr(p.rfind('.') + 1)));
      if (i < node.size() && node[i].IsMap() && node[i]["h"].IsDefined()) {
        r.doc().record_inside(hp, node[i]["h"], site->column);
      }
    }
    r.diag().error(hp,
                   site->function +
                       " is at its kink at the initial state: the chain's "
                       "derivative there is one-sided",
                   "an initial_state where every abs, min, max and hypot of h is smooth");
  }
}

void read_barriers(MapReader& r, const model::System& sys, const StateVector& x0,
                   std::vector<barrier::BarrierSpec>& barriers) {
  YAML::Node n;
  if (!r.get("barriers", n)) return;
  std::string kinds;
  for (const auto& k : barrier::barrier_kinds()) kinds += (kinds.empty() ? "" : ", ") + k.type;
  if (!n.IsSequence()) {
    r.diag().error("barriers", "expected a list, found " + describe(n),
                   "a list of {type: KIND, ...}, KIND one of " + kinds);
    return;
  }
  barriers.clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = "barriers." + std::to_string(i);
    MapReader b(r.doc(), r.diag(), n[i], p);
    barrier::BarrierSpec spec;
    bool ok = b.valid();
    const barrier::KindInfo* kind = nullptr;
    if (ok) {
      std::vector<std::string> types;
      for (const auto& k : barrier::barrier_kinds()) types.push_back(k.type);
      const int t = b.choice("type", types);
      if (t >= 0) {
        kind = &barrier::barrier_kinds()[static_cast<std::size_t>(t)];
        spec.type = kind->type;
      } else {
        if (t == -1) r.diag().error(p + ".type", "missing", "one of " + kinds);
        ok = false;
        for (const auto& k : barrier::barrier_kinds())
          for (const auto& f : k.fields) b.allow(f.name);
      }
    }
    if (kind != nullptr) {
      for (const auto& f : kind->fields) {
        const std::string fp = p + "." + f.name;
        const Rule rule = rule_of(f.rule);
        const std::string what = f.meaning + (f.unit.empty() ? "" : " in " + f.unit);
        if (!b.has(f.name)) {
          b.allow(f.name);
          if (f.required) {
            r.diag().error(fp, "missing", what);
            ok = false;
          } else if (!f.default_value.empty()) {
            spec.values.numbers[f.name] = f.default_value;
          }
          continue;
        }
        switch (f.type) {
          case barrier::FieldType::kNumber: {
            double v = 0.0;
            YAML::Node node;
            b.get(f.name, node);
            if (b.read_number(node, fp, v, rule)) {
              spec.values.numbers[f.name] = {v};
            } else {
              ok = false;
            }
            break;
          }
          case barrier::FieldType::kVector2: {
            double v[2] = {0.0, 0.0};
            if (b.numbers(f.name, v, 2, "[a, b]: " + what)) {
              for (int k = 0; k < 2; ++k) {
                if (!rule.holds(v[k])) {
                  r.diag().error(fp + "." + std::to_string(k), "out of range", rule.expected);
                  ok = false;
                }
              }
              spec.values.numbers[f.name] = {v[0], v[1]};
            } else {
              ok = false;
            }
            break;
          }
          case barrier::FieldType::kStateName:
          case barrier::FieldType::kExpression: {
            std::string name;
            b.text(f.name, name);
            if (name.empty()) {
              ok = false;
            } else {
              spec.values.names[f.name] = name;
            }
            break;
          }
          case barrier::FieldType::kNamedNumbers: {
            YAML::Node node;
            b.get(f.name, node);
            if (!node.IsMap()) {
              r.diag().error(fp, "expected a map, found " + describe(node),
                             "{name: number, ...}: " + what);
              ok = false;
              break;
            }
            auto& table = spec.values.tables[f.name];
            for (const auto& entry : node) {
              const std::string key = entry.first.Scalar();
              const std::string ep = fp + "." + key;
              r.doc().record(ep, entry.first);
              double v = 0.0;
              if (b.read_number(entry.second, ep, v, rule)) {
                table.emplace_back(key, v);
              } else {
                ok = false;
              }
            }
            break;
          }
        }
      }
    }
    b.finish();
    if (ok && kind != nullptr) {
      barrier::AnyBarrier built;
      if (auto error = barrier::make_barrier(spec, sys, built)) {
        std::string ep = error->field.empty() ? p : p + "." + error->field;
        const barrier::FieldInfo* field = nullptr;
        for (const auto& f : kind->fields)
          if (f.name == error->field) field = &f;
        YAML::Node node;
        if (field != nullptr && error->column >= 0 && b.get(error->field, node)) {
          if (field->type == barrier::FieldType::kExpression) {
            // The column inside the expression's text.
            r.doc().record_inside(ep, node, error->column);
          } else if (field->type == barrier::FieldType::kNamedNumbers &&
                     error->column < static_cast<int>(spec.values.table(error->field).size())) {
            ep += "." +
                  spec.values.table(error->field)[static_cast<std::size_t>(error->column)].first;
          }
        }
        r.diag().error(ep, error->what, error->expected);
      } else if (const auto* e = built.get_if<barrier::ExpressionBarrier>()) {
        check_expression_barrier(r, *e, p, x0);
      }
    }
    barriers.push_back(spec);
  }
}

// A list of state names (or, for the unicycle's historical form, indices).
bool read_components(MapReader& r, const std::string& key, const model::System& sys,
                     std::vector<int>& out) {
  YAML::Node comps;
  if (!r.get(key, comps)) return false;
  const std::string path = join(r.path(), key);
  const std::string expected = "a non-empty list of distinct state names (" +
                               names_of(sys.states()) + ") or indices 0.." +
                               std::to_string(sys.state_dim() - 1);
  if (!comps.IsSequence() || comps.size() == 0) {
    r.diag().error(path, "expected a list, found " + describe(comps), expected);
    return false;
  }
  std::vector<int> values;
  bool ok = true;
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const std::string pi = path + "." + std::to_string(i);
    r.doc().record(pi, comps[i]);
    int v = -1;
    if (comps[i].IsScalar() && sys.state_index(comps[i].Scalar()) >= 0) {
      v = sys.state_index(comps[i].Scalar());
    } else if (!r.read_integer(comps[i], pi, v, IntegerRule{0, sys.state_dim() - 1})) {
      ok = false;
      continue;
    }
    for (int w : values)
      if (w == v) {
        r.diag().error(path,
                       "component " + sys.states()[static_cast<std::size_t>(v)].name + " repeated",
                       expected);
        ok = false;
      }
    values.push_back(v);
  }
  if (ok) out = values;
  return ok;
}

// The measurement kinds (sensing.measurements[i].type), in the README's order.
struct MeasurementKindInfo {
  sensing::MeasurementKind kind;
  const char* name;
  const char* noise;  ///< what noise_std holds, for messages
};
const std::vector<MeasurementKindInfo>& measurement_kinds() {
  using K = sensing::MeasurementKind;
  static const std::vector<MeasurementKindInfo> kinds = {
      {K::kFullState, "full_state", "one per state"},
      {K::kPosition, "position", "[x, y] in m"},
      {K::kSpeed, "speed", "m/s"},
      {K::kHeading, "heading", "rad"},
      {K::kGap, "gap", "m"},
      {K::kRangeBearing, "range_bearing", "[range in m, bearing in rad]"},
  };
  return kinds;
}

// The states a kind reads for SYS, or an empty list with WHY set when SYS
// has none to offer.
std::vector<int> measured_states(sensing::MeasurementKind kind, const model::System& sys,
                                 std::string& why) {
  using K = sensing::MeasurementKind;
  const std::string model = sys.type();
  switch (kind) {
    case K::kFullState: {
      std::vector<int> all;
      for (int i = 0; i < sys.state_dim(); ++i) all.push_back(i);
      return all;
    }
    case K::kPosition:
    case K::kRangeBearing:
      if (!sys.planar()) {
        why = "needs a planar position, and model " + model + " has none";
        return {};
      }
      if (kind == K::kPosition) return {sys.position_x(), sys.position_y()};
      return {sys.position_x(), sys.position_y(), sys.state_index("theta")};
    case K::kSpeed:
      if (sys.state_index("v") < 0) {
        why = "needs a speed state v, and model " + model + " has none";
        return {};
      }
      return {sys.state_index("v")};
    case K::kHeading:
      if (sys.state_index("theta") < 0) {
        why = "needs a heading state theta, and model " + model + " has none";
        return {};
      }
      return {sys.state_index("theta")};
    case K::kGap:
      if (sys.state_index("z") < 0) {
        why = "needs a gap state z (acc), and model " + model + " has none";
        return {};
      }
      return {sys.state_index("z")};
  }
  return {};
}

// sensing.measurements: [{type, every, noise_std, landmarks}].
void read_measurements(MapReader& r, const model::System& sys,
                       std::vector<sensing::MeasurementSpec>& out) {
  YAML::Node n;
  if (!r.get("measurements", n)) return;
  const std::string path = join(r.path(), "measurements");
  std::string kinds;
  for (const auto& k : measurement_kinds())
    kinds += (kinds.empty() ? "" : ", ") + std::string(k.name);
  if (!n.IsSequence() || n.size() == 0) {
    r.diag().error(path, "expected a non-empty list, found " + describe(n),
                   "a list of {type: KIND, noise_std: ...}, KIND one of " + kinds);
    return;
  }
  out.clear();
  int total = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = path + "." + std::to_string(i);
    MapReader m(r.doc(), r.diag(), n[i], p);
    sensing::MeasurementSpec spec;
    bool ok = m.valid();
    if (ok) {
      std::vector<std::string> names;
      for (const auto& k : measurement_kinds()) names.push_back(k.name);
      const int t = m.choice("type", names);
      if (t < 0) {
        if (t == -1) r.diag().error(p + ".type", "missing", "one of " + kinds);
        ok = false;
        for (const char* key : {"every", "noise_std", "landmarks"}) m.allow(key);
      } else {
        const MeasurementKindInfo& kind = measurement_kinds()[static_cast<std::size_t>(t)];
        spec.kind = kind.kind;
        std::string why;
        spec.states = measured_states(spec.kind, sys, why);
        if (spec.states.empty()) {
          r.diag().error(p + ".type", std::string(kind.name) + " " + why,
                         "a kind the system supports (full_state always)");
          ok = false;
        }
        m.integer("every", spec.every, rules::kMeasurementEvery);
        const bool landmarks = spec.kind == sensing::MeasurementKind::kRangeBearing;
        if (landmarks) {
          YAML::Node l;
          const std::string lp = p + ".landmarks";
          const std::string expected =
              "a list of 1 to " + std::to_string(sensing::kMaxLandmarks) + " [x, y] in m";
          if (!m.get("landmarks", l)) {
            r.diag().error(lp, "missing for range_bearing", expected);
            ok = false;
          } else if (!l.IsSequence() || l.size() == 0 ||
                     l.size() > static_cast<std::size_t>(sensing::kMaxLandmarks)) {
            r.diag().error(lp, "expected " + expected + ", found " + describe(l), expected);
            ok = false;
          } else {
            for (std::size_t j = 0; j < l.size(); ++j) {
              double xy[2] = {0.0, 0.0};
              const std::string pj = lp + "." + std::to_string(j);
              r.doc().record(pj, l[j]);
              if (m.read_numbers(l[j], pj, xy, 2, "[x, y] in m")) {
                spec.landmarks.emplace_back(xy[0], xy[1]);
              } else {
                ok = false;
              }
            }
          }
        } else if (m.has("landmarks")) {
          YAML::Node l;
          m.get("landmarks", l);
          r.diag().error(p + ".landmarks", std::string("does not apply to type ") + kind.name,
                         "landmarks only with type range_bearing");
          ok = false;
        }
        // noise_std: one number for every component, or one per component of
        // the block (range_bearing: [range, bearing], repeated per landmark).
        const int per = landmarks ? 2 : static_cast<int>(spec.states.size());
        YAML::Node noise;
        const std::string np = p + ".noise_std";
        const std::string expected = "a number in [1e-9, 1e6], or a list of " +
                                     std::to_string(per) + " of them (" + kind.noise + ")";
        if (!m.get("noise_std", noise)) {
          r.diag().error(np, "missing", expected);
          ok = false;
        } else if (noise.IsSequence()) {
          std::vector<double> values(static_cast<std::size_t>(per), 0.0);
          if (spec.states.empty() || noise.size() != static_cast<std::size_t>(per)) {
            r.diag().error(np,
                           "expected a list of " + std::to_string(per) + " numbers, found " +
                               describe(noise) + " of " + std::to_string(noise.size()),
                           expected);
            ok = false;
          } else {
            for (int j = 0; j < per; ++j) {
              const std::string pj = np + "." + std::to_string(j);
              r.doc().record(pj, noise[static_cast<std::size_t>(j)]);
              ok = m.read_number(noise[static_cast<std::size_t>(j)], pj,
                                 values[static_cast<std::size_t>(j)], rules::kStandardDeviation) &&
                   ok;
            }
            spec.noise_std = values;
          }
        } else {
          double v = 0.0;
          if (m.read_number(noise, np, v, rules::kStandardDeviation)) {
            spec.noise_std.assign(static_cast<std::size_t>(std::max(per, 1)), v);
          } else {
            ok = false;
          }
        }
        if (ok && landmarks) {
          // expanded to every landmark's pair
          std::vector<double> expanded;
          for (std::size_t j = 0; j < spec.landmarks.size(); ++j) {
            expanded.insert(expanded.end(), spec.noise_std.begin(), spec.noise_std.end());
          }
          spec.noise_std = expanded;
        }
      }
    }
    m.finish();
    // kept when refused too, so that no later check reports it missing
    if (ok) total += sensing::measurement_dim(spec);
    out.push_back(spec);
  }
  if (total > sensing::kMaxMeasurementDim) {
    r.diag().error(path, "the measurements stack to " + std::to_string(total) + " components",
                   "at most " + std::to_string(sensing::kMaxMeasurementDim) + " components in all");
  }
}

// sensing.attack: {measurement, direction, magnitude, false_alarm_rate, start}.
void read_attack(MapReader& a, const std::vector<sensing::MeasurementSpec>& measurements,
                 sensing::AttackSettings& attack) {
  attack.enabled = true;
  a.integer("measurement", attack.measurement, IntegerRule{0, 1000});
  const int count = static_cast<int>(measurements.size());
  const bool known = attack.measurement < count;
  if (!known && count > 0) {
    a.diag().error(join(a.path(), "measurement"),
                   "no measurement " + std::to_string(attack.measurement),
                   "an index into sensing.measurements, 0.." + std::to_string(count - 1));
  }
  const int dim =
      known ? sensing::measurement_dim(measurements[static_cast<std::size_t>(attack.measurement)])
            : 0;
  YAML::Node d;
  const std::string dp = join(a.path(), "direction");
  const std::string expected = "a non-zero list of " + std::to_string(dim) +
                               " numbers (the attacked measurement's components)";
  if (!a.get("direction", d)) {
    a.diag().error(dp, "missing", expected);
  } else if (known) {
    std::vector<double> v(static_cast<std::size_t>(dim), 0.0);
    if (a.read_numbers(d, dp, v.data(), v.size(), expected)) {
      double norm_sq = 0.0;
      for (double c : v) norm_sq += c * c;
      if (!(norm_sq > 0.0) || !std::isfinite(norm_sq)) {
        a.diag().error(dp, "zero (or overflowing) direction", expected);
      } else {
        attack.direction = v;
      }
    }
  }
  a.number("magnitude", attack.magnitude, kNonNegative);
  if (!a.has("magnitude")) {
    a.diag().error(join(a.path(), "magnitude"), "missing",
                   "the largest norm of the bias, >= 0, in the measurement's units");
  }
  a.number("false_alarm_rate", attack.false_alarm_rate, rules::kProbability);
  a.number("start", attack.start, kNonNegative);
}

// estimator: {type, initial_mean, initial_std, draw_initial_error,
// process_noise_std, false_alarm_rate, ukf}.
void read_estimator(MapReader& r, const model::System& sys, sensing::EstimatorSettings& e) {
  const int t = r.choice("type", {"none", "ekf", "ukf"});
  if (t >= 0) e.type = static_cast<sensing::EstimatorType>(t);
  const int n = sys.state_dim();
  const auto per_state = [&](const char* key, std::vector<double>& values, double fallback,
                             const Rule& rule) {
    sub_map(r, key, [&](MapReader& m) {
      if (values.empty()) values.assign(static_cast<std::size_t>(n), fallback);
      for (int i = 0; i < n; ++i) {
        m.number(sys.states()[static_cast<std::size_t>(i)].name,
                 values[static_cast<std::size_t>(i)], rule);
      }
    });
  };
  if (r.has("initial_mean")) {
    // defaults: the scenario's initial_state, filled in by read_scenario
    e.initial_mean.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  }
  per_state("initial_mean", e.initial_mean, 0.0, kAny);
  per_state("initial_std", e.initial_std, 0.1, rules::kStandardDeviation);
  r.boolean("draw_initial_error", e.draw_initial_error);
  per_state("process_noise_std", e.process_noise_std, 0.0, rules::kProcessNoiseStd);
  r.number("false_alarm_rate", e.false_alarm_rate, rules::kProbability);
  sub_map(r, "ukf", [&](MapReader& u) {
    u.number("alpha", e.ukf_alpha, kPositive);
    u.number("beta", e.ukf_beta, rules::kUkfBeta);
    u.number("kappa", e.ukf_kappa, kAny);
    if (!(e.ukf_alpha * e.ukf_alpha * (n + e.ukf_kappa) > 0.0)) {
      u.diag().error(join(u.path(), "kappa"),
                     "alpha^2 (n + kappa) is not > 0 (n = " + std::to_string(n) + ")",
                     "kappa > -" + std::to_string(n));
    }
  });
}

void read_sensing(MapReader& r, const model::System& sys, SensingConfig& s) {
  r.seed("seed", s.seed);
  read_measurements(r, sys, s.measurements);
  sub_map(r, "attack", [&](MapReader& a) { read_attack(a, s.measurements, s.attack); });
  sub_map(r, "error", [&](MapReader& e) {
    std::vector<std::string> names;
    for (const auto& m : sensing::error_models()) names.push_back(m.name);
    const int t = e.choice("type", names);
    if (t >= 0) s.type = sensing::error_models()[static_cast<std::size_t>(t)].type;
    if (t == -2) {
      e.allow("bias");
      e.allow("magnitude");
      e.allow("components");
      return;
    }
    const sensing::ErrorModelInfo& model = sensing::error_model_info(s.type);
    const bool is_bias = model.bias;
    const bool has_magnitude = model.magnitude;
    if (is_bias) {
      sub_map(e, "bias", [&](MapReader& b) {
        // Every state may carry a bias; the defaults (0 on the system's error
        // components) stay for the ones not given.
        for (int i = 0; i < sys.state_dim(); ++i) {
          const std::string& name = sys.states()[static_cast<std::size_t>(i)].name;
          if (!b.has(name)) {
            b.allow(name);
            continue;
          }
          double v = 0.0;
          b.number(name, v);
          bool found = false;
          for (auto& [c, value] : s.bias) {
            if (c == i) {
              value = v;
              found = true;
            }
          }
          if (!found) s.bias.emplace_back(i, v);
        }
      });
      if (!e.has("bias"))
        e.diag().error(join(e.path(), "bias"), "missing for constant_bias",
                       "bias: {<state>: value, ...} with states of " + names_of(sys.states()));
    } else if (e.has("bias")) {
      e.allow("bias");
      YAML::Node n;
      e.get("bias", n);
      e.diag().error(join(e.path(), "bias"),
                     std::string("does not apply to type ") + to_string(s.type),
                     "bias only with type constant_bias");
    }
    if (has_magnitude) {
      e.number("magnitude", s.magnitude, kNonNegative);
      if (!e.has("magnitude"))
        e.diag().error(join(e.path(), "magnitude"), std::string("missing for ") + to_string(s.type),
                       "a magnitude >= 0 in the units of the error components");
      std::vector<int> comps;
      if (read_components(e, "components", sys, comps)) {
        if (comps.size() > 4) {
          e.diag().error(join(e.path(), "components"), "more than 4 components",
                         "1 to 4 state names");
        } else {
          s.components = comps;
        }
      }
    } else {
      for (const char* key : {"magnitude", "components"}) {
        if (!e.has(key)) continue;
        YAML::Node n;
        e.get(key, n);
        e.diag().error(join(e.path(), key),
                       std::string("does not apply to type ") + to_string(s.type),
                       std::string(key) + " only with random_bias, uniform_ball or worst_case");
      }
    }
  });
}

void read_controller(MapReader& r, const model::System& sys, ControllerConfig& c) {
  std::vector<std::string> types;
  for (const auto& info : control::controller_types()) types.push_back(info.name);
  const int t = r.choice("type", types);
  if (t >= 0) c.type = control::controller_types()[static_cast<std::size_t>(t)].type;
  double goal[2] = {c.goal.x(), c.goal.y()};
  if (r.numbers("goal", goal, 2, "[x, y] in m")) c.goal = Vec2(goal[0], goal[1]);
  r.number("goal_tolerance", c.goal_tolerance, kPositive);
  r.number("speed_ref", c.speed_ref, kNonNegative);
  r.number("approach_distance", c.approach_distance, kPositive);
  r.number("k_speed", c.k_speed, kPositive);
  r.number("k_heading", c.k_heading, kPositive);
  r.integer("horizon", c.horizon, rules::kHorizon);
  r.number("step", c.step, kPositive);
  sub_map(r, "weights", [&](MapReader& w) {
    w.number("goal", c.weights.goal, kNonNegative);
    w.number("speed", c.weights.speed, kNonNegative);
    for (int j = 0; j < sys.input_dim(); ++j) {
      const std::string& name = sys.inputs()[static_cast<std::size_t>(j)].name;
      w.number("effort_" + name, c.weights.effort[static_cast<std::size_t>(j)], kNonNegative);
      w.number("rate_" + name, c.weights.rate[static_cast<std::size_t>(j)], kNonNegative);
    }
    w.number("terminal", c.weights.terminal, kNonNegative);
  });
  sub_map(r, "clf_qp", [&](MapReader& q) {
    q.number("rate", c.clf_qp.rate, kPositive);
    q.number("input_weight", c.clf_qp.input_weight, kPositive);
    q.number("slack_weight", c.clf_qp.slack_weight, kPositive);
  });
  r.text("algorithm", c.algorithm);
  r.integer("max_iterations", c.max_iterations, rules::kSolverIterations);
  r.number("max_time", c.max_time, kPositive);
  r.number("tolerance", c.tolerance, kPositive);
}

void read_filter(MapReader& r, const model::System& sys, FilterConfig& f) {
  std::vector<std::string> types;
  for (const auto& info : filter::filter_types()) types.push_back(info.name);
  const int t = r.choice("type", types);
  if (t >= 0) f.type = filter::filter_types()[static_cast<std::size_t>(t)].type;
  r.allow("epsilon");  // known whether or not this file sets it
  if (r.has("epsilon")) {
    YAML::Node eps;
    r.get("epsilon", eps);
    if (eps.IsMap()) {
      // {from: covariance, sigma: S}: from the estimator's covariance each step
      sub_map(r, "epsilon", [&](MapReader& m) {
        const int from = m.choice("from", {"covariance"});
        if (from == -1) {
          m.diag().error(join(m.path(), "from"), "missing", "from: covariance");
        }
        m.number("sigma", f.epsilon_sigma, kPositive);
        f.epsilon_from_covariance = from == 0;
      });
    } else {
      static constexpr Rule kEpsilon{[](double v) { return v >= 0.0; },
                                     "a finite number >= 0, or {from: covariance, sigma: S}"};
      r.number("epsilon", f.epsilon, kEpsilon);
    }
  }
  r.boolean("allow_unsafe_start", f.allow_unsafe_start);
  const int solver = r.choice("solver", {"slsqp", "exact"});
  if (solver >= 0) f.solver = static_cast<filter::FilterSolver>(solver);
  r.number("tolerance", f.tolerance, kPositive);
  r.integer("max_iterations", f.max_iterations, rules::kSolverIterations);
  const int inf = r.choice("on_infeasible", {"least_violation", "performance", "brake"});
  if (inf >= 0) f.on_infeasible = static_cast<OnInfeasible>(inf);
  sub_map(r, "class_k", [&](MapReader& k) {
    const int kt = k.choice("type", {"linear", "power"});
    if (kt >= 0) f.class_k.type = static_cast<ClassKType>(kt);
    YAML::Node p;
    if (k.get("penalty", p)) {
      const std::string path = join(k.path(), "penalty");
      const Rule& rule = rules::kPenalty;
      if (p.IsSequence()) {
        if (p.size() == 0) {
          k.diag().error(path, "empty list", rule.expected);
        } else {
          std::vector<double> values(p.size());
          bool ok = true;
          for (std::size_t i = 0; i < p.size(); ++i) {
            k.doc().record(path + "." + std::to_string(i), p[i]);
            ok = k.read_number(p[i], path + "." + std::to_string(i), values[i], rule) && ok;
          }
          if (ok) f.class_k.penalty = values;
        }
      } else {
        double v = 0.0;
        if (k.read_number(p, path, v, rule)) f.class_k.penalty = {v};
      }
    }
    k.number("exponent", f.class_k.exponent, rules::kClassKExponent);
  });
  read_components(r, "error_components", sys, f.error_components);
  // The baselines' parameters (docs/baselines.md); read whatever the type,
  // so a bad value is an error even in a block the type does not use.
  sub_map(r, "issf", [&](MapReader& m) { m.number("epsilon", f.issf.epsilon, kPositive); });
  sub_map(r, "tissf", [&](MapReader& m) {
    m.number("eps0", f.tissf.eps0, kPositive);
    m.number("beta", f.tissf.beta, kNonNegative);
  });
  sub_map(r, "rcbf", [&](MapReader& m) {
    m.number("k1", f.rcbf.k1, kNonNegative);
    m.number("k2", f.rcbf.k2, kNonNegative);
  });
  sub_map(r, "trcbf", [&](MapReader& m) {
    m.number("k1", f.trcbf.k1, kNonNegative);
    m.number("k2", f.trcbf.k2, kNonNegative);
    m.number("eps0", f.trcbf.eps0, kPositive);
    m.number("beta", f.trcbf.beta, kNonNegative);
  });
  sub_map(r, "lipschitz", [&](MapReader& l) {
    const int m = l.choice("mode", {"analytic", "manual", "sampled"});
    if (m >= 0) f.lipschitz.mode = static_cast<LipschitzMode>(m);
    l.number("l_sum", f.lipschitz.l_sum, kNonNegative);
    l.number("l_g", f.lipschitz.l_g, kNonNegative);
    l.integer("samples", f.lipschitz.samples, rules::kBallSamples);
    l.number("safety_factor", f.lipschitz.safety_factor, rules::kAtLeastOne);
    if (f.lipschitz.mode == LipschitzMode::kManual && !(l.has("l_sum") && l.has("l_g"))) {
      l.diag().error(join(l.path(), "mode"), "manual needs both l_sum and l_g",
                     "filter.lipschitz.l_sum and filter.lipschitz.l_g");
    }
  });
}

// bound_map: a state key with [min, max, count] is an axis, one with a number
// is held at that value. The unicycle's axes default to x and y; every other
// system names its two axes.
void read_bound_map(MapReader& r, const model::System& sys, BoundMapConfig& b) {
  std::vector<int> list_keys, number_keys;
  for (int i = 0; i < sys.state_dim(); ++i) {
    const std::string& name = sys.states()[static_cast<std::size_t>(i)].name;
    if (!r.has(name)) {
      r.allow(name);
      continue;
    }
    YAML::Node n;
    r.get(name, n);
    if (n.IsSequence()) {
      list_keys.push_back(i);
    } else {
      number_keys.push_back(i);
      double v = 0.0;
      if (r.read_number(n, join(r.path(), name), v, kAny)) b.fixed(i) = v;
    }
  }
  // The axes: the list keys, plus the default axes not held at a number.
  std::vector<int> axes = list_keys;
  if (b.configured) {
    for (int c : b.components) {
      const bool listed = std::find(list_keys.begin(), list_keys.end(), c) != list_keys.end();
      const bool held = std::find(number_keys.begin(), number_keys.end(), c) != number_keys.end();
      if (!listed && !held) axes.push_back(c);
    }
  }
  std::sort(axes.begin(), axes.end());
  const std::string expected = "two state keys with [min, max, count] (of " +
                               names_of(sys.states()) + "), the others held at a number";
  if (axes.size() != 2) {
    if (!list_keys.empty() || b.configured) {
      r.diag().error(r.path(),
                     "the map needs exactly two axes, found " + std::to_string(axes.size()),
                     expected);
    }
  } else {
    std::array<GridAxis, 2> grids = b.axes;
    for (int k = 0; k < 2; ++k) {
      const int c = axes[static_cast<std::size_t>(k)];
      // a default axis keeps its default grid when not given
      GridAxis axis = (b.configured && b.components[static_cast<std::size_t>(k)] == c)
                          ? b.axes[static_cast<std::size_t>(k)]
                          : GridAxis{};
      if (std::find(list_keys.begin(), list_keys.end(), c) != list_keys.end()) {
        read_grid_axis(r, sys.states()[static_cast<std::size_t>(c)].name, axis);
      }
      grids[static_cast<std::size_t>(k)] = axis;
    }
    b.components = {axes[0], axes[1]};
    b.axes = grids;
    b.configured = true;
    if (static_cast<double>(b.axes[0].count) * b.axes[1].count > 1e7) {
      r.diag().error(join(r.path(), sys.states()[static_cast<std::size_t>(axes[0])].name),
                     "more than 10^7 cells (" + std::to_string(b.axes[0].count) + " x " +
                         std::to_string(b.axes[1].count) + ")",
                     "the two axes' counts multiplied at most 10^7");
    }
  }
  r.number("eps_max", b.eps_max, kPositive);
  r.number("eps_tolerance", b.eps_tolerance, kPositive);
  // The bisection halves a bracket inside [0, eps_max]; near eps_max doubles
  // are up to eps_max * DBL_EPSILON apart, so a narrower bracket may not exist.
  const double finest = b.eps_max * std::numeric_limits<double>::epsilon();
  if (b.eps_tolerance < finest) {
    r.diag().error(join(r.path(), "eps_tolerance"),
                   "below the spacing of doubles near eps_max (eps_max * 2^-52 = " +
                       io::format_number(finest) + "): no bracket can be that narrow",
                   "eps_tolerance >= eps_max * 2^-52");
  }
}

// The keys of estimation that depend on one another (docs/estimation.md).
void check_estimation(Scenario& s, Diagnostics& d) {
  const bool estimating = s.estimator.type != sensing::EstimatorType::kNone;
  const int n = s.system_model().state_dim();
  if (!estimating) {
    if (!s.sensing.measurements.empty()) {
      d.error("sensing.measurements", "needs an estimator (estimator.type is none)",
              "estimator.type: ekf or ukf, or no sensing.measurements");
    }
    if (s.sensing.attack.enabled) {
      d.error("sensing.attack", "needs an estimator (estimator.type is none)",
              "estimator.type: ekf or ukf, or no sensing.attack");
    }
    if (s.filter.epsilon_from_covariance) {
      d.error("filter.epsilon", "from: covariance needs an estimator (estimator.type is none)",
              "estimator.type: ekf or ukf, or a number");
    }
    return;
  }
  if (s.sensing.measurements.empty()) {
    d.error("estimator.type", "an estimator needs sensing.measurements",
            "a sensing.measurements list, or estimator.type: none");
  }
  // The prior: the scenario's initial_state where no initial_mean is given.
  std::vector<double>& mean = s.estimator.initial_mean;
  if (mean.empty())
    mean.assign(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < n; ++i) {
    if (std::isnan(mean[static_cast<std::size_t>(i)]))
      mean[static_cast<std::size_t>(i)] = s.initial_state(i);
  }
  if (s.estimator.initial_std.empty())
    s.estimator.initial_std.assign(static_cast<std::size_t>(n), 0.1);
  if (s.estimator.process_noise_std.empty()) {
    s.estimator.process_noise_std.assign(static_cast<std::size_t>(n), 0.0);
  }
  if (s.filter.epsilon_from_covariance) {
    if (!filter::filter_type_info(s.filter.type).robust) {
      d.error("filter.epsilon",
              std::string("from: covariance applies to the robust filters, and filter.type is ") +
                  to_string(s.filter.type),
              "filter.type mr-cbf or ho-mr-cbf, or a number");
    }
    // The prior's eps: the start checks and summary.yaml's scenario.epsilon.
    double largest = 0.0;
    for (int c : s.filter.error_components) {
      largest = std::max(largest, s.estimator.initial_std[static_cast<std::size_t>(c)]);
    }
    s.filter.epsilon = s.filter.epsilon_sigma * largest;
  }
}

}  // namespace

const char* to_string(FilterType type) { return filter::filter_type_name(type); }

const char* to_string(SensingErrorType type) { return sensing::error_model_info(type).name; }

const char* to_string(ControllerType type) { return control::controller_type_info(type).name; }

Scenario read_scenario(YamlDocument& document, Diagnostics& diagnostics) {
  Scenario s;
  s.source = document.file();
  MapReader root(document, diagnostics, document.root(), "");
  if (!root.valid()) return s;

  // The model first: every other section is keyed by its states' and inputs' names.
  const systems::SystemEntry* entry = read_model(root, s);
  if (entry == nullptr) {
    // An unknown model: nothing else can be read meaningfully.
    for (const char* key : {"initial_state", "input_bounds", "simulation", "obstacles", "barriers",
                            "sensing", "estimator", "controller", "filter", "bound_map"}) {
      root.allow(key);
    }
    root.finish();
    return s;
  }
  if (s.model != systems::kExpressionSystemType) s.system = entry->make_model(s.model_parameters);
  const model::System& sys = *s.system;
  if (s.model != "unicycle") apply_system_defaults(s, sys);

  sub_map(root, "initial_state", [&](MapReader& m) { read_state(m, sys, s.initial_state); });
  sub_map(root, "input_bounds", [&](MapReader& m) { read_input_bounds(m, sys, s.input_bounds); });
  if (s.model == systems::kExpressionSystemType) {
    check_expression_model_at(diagnostics, sys, s.initial_state);
    // An expression system has no default bounds: every input needs its own.
    YAML::Node bounds = root.has("input_bounds") ? document.root()["input_bounds"] : YAML::Node();
    for (const auto& in : sys.inputs()) {
      if (!bounds.IsMap() || !bounds[in.name].IsDefined()) {
        diagnostics.error("input_bounds." + in.name, "missing",
                          "[lo, hi] in " + (in.unit.empty() ? std::string("its unit") : in.unit) +
                              " (an expression system has no default bounds)");
      }
    }
  }
  sub_map(root, "simulation", [&](MapReader& m) { read_simulation(m, s.simulation); });
  read_obstacles(root, sys, s.obstacles);
  read_barriers(root, sys, s.initial_state, s.barriers);
  sub_map(root, "sensing", [&](MapReader& m) { read_sensing(m, sys, s.sensing); });
  sub_map(root, "estimator", [&](MapReader& m) { read_estimator(m, sys, s.estimator); });
  sub_map(root, "controller", [&](MapReader& m) { read_controller(m, sys, s.controller); });
  sub_map(root, "filter", [&](MapReader& m) { read_filter(m, sys, s.filter); });
  if (s.model != "unicycle" && !root.has("bound_map")) s.bound_map.fixed = s.initial_state;
  sub_map(root, "bound_map", [&](MapReader& m) { read_bound_map(m, sys, s.bound_map); });

  root.finish();

  // Cross-key checks.
  const std::size_t n_barriers = s.obstacles.size() + s.barriers.size();
  if (filter::filter_type_info(s.filter.type).barriers && n_barriers == 0) {
    diagnostics.error(s.barriers.empty() && sys.planar() ? "obstacles" : "barriers",
                      "empty, so the safety filter has no barrier",
                      "at least one obstacle or barrier, or filter.type: none");
  }
  if (sensing::error_model_info(s.sensing.type).needs_barriers && n_barriers == 0) {
    diagnostics.error("sensing.error.type",
                      std::string(to_string(s.sensing.type)) + " needs at least one barrier",
                      "an obstacles or barriers list that is not empty, or another error type");
  }
  check_estimation(s, diagnostics);
  if (!diagnostics.ok()) return s;  // the barriers below need every spec valid
  const auto barriers = systems::named_barriers(s);
  for (const auto& nb : barriers) {
    if (!nb.barrier.time_varying()) continue;
    // An obstacle moves by its velocity, an expression barrier by its h's t.
    s.moving_barrier_key =
        nb.path + (nb.barrier.get_if<barrier::ExpressionBarrier>() != nullptr ? ".h" : ".velocity");
    s.moving_barrier_location = document.locate(s.moving_barrier_key);
    break;
  }
  if (s.sensing.type == sensing::SensingErrorType::kWorstCase) {
    // worst_case follows the nearest barrier's gradient at the state alone,
    // with no time: it would aim at where a moving obstacle was at t = 0.
    for (const auto& nb : barriers) {
      if (!nb.barrier.time_varying()) continue;
      diagnostics.error("sensing.error.type",
                        "worst_case is defined for static barriers, and " + nb.path + " moves",
                        "an obstacle without velocity, or another error type");
      break;
    }
  }
  for (const auto& nb : barriers) {
    // the run starts at t = 0 (simulation.t0 is not a key): h at the start
    const double h = nb.barrier.value_at(s.initial_state.data(), 0.0);
    if (nb.barrier.get_if<barrier::CircleBarrier>() != nullptr) {
      const double distance = nb.barrier.distance(s.initial_state.data(), 0.0);
      if (distance >= 0.0) continue;
      diagnostics.error("initial_state",
                        "the start lies inside " + nb.label + " (" + io::format_number(-distance) +
                            " m inside its boundary)",
                        "a start outside every obstacle");
    } else if (h < 0.0) {
      diagnostics.error("initial_state",
                        "the start violates " + nb.label + " (h = " + io::format_number(h) + ")",
                        "a start where every barrier is >= 0");
    }
  }
  return s;
}

}  // namespace hocbf::config
