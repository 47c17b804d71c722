#pragma once
// A barrier written as an expression of the system's states, the time t, pi
// and its own parameters: `barriers: [{type: expression, h: "(x - 10)^2 +
// (y - 12)^2 - 4"}]` (docs/extending.md, "Expression barriers"). The text is
// compiled once (expression/parser.hpp) and the program is evaluated for
// every scalar the chain uses (double, nested Dual, MultiDual) and in
// double-double for the accurate h of the outputs and the collision events
// (accurate_value.hpp: exact for + - * / sqrt abs hypot and integer powers,
// double for the other functions). An h that reads t is time-varying: the
// chain then carries dh/dt (time_dependence.hpp).
#include <cmath>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "hocbf/barrier/accurate_value.hpp"
#include "hocbf/barrier/barrier_fields.hpp"
#include "hocbf/barrier/raw_state.hpp"
#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/expression_limits.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/model/system.hpp"

namespace hocbf::barrier {

struct ExpressionBarrier {
  static constexpr const char* kType = "expression";
  /// Immutable and shared: AnyBarrier is a value type copied into every
  /// filter and integrator, and a copy only bumps the counts.
  std::shared_ptr<const expression::Program> program;
  std::shared_ptr<const std::vector<double>> parameters;  ///< by the program's slots
  std::shared_ptr<const std::string> text;                ///< h as written
  int state_dim = 0;

  bool time_varying() const { return program->uses_time; }

  /// h at t = 0 (for an h without t, h at every time).
  template <class S, class X>
  S value(const X& x) const {
    return value<S>(x, S(0.0));
  }
  template <class S, class X>
  S value(const X& x, const S& t) const {
    // Raw storage, as the evaluator's stack: an array of S would
    // value-initialize kMaxStates values (for a nested Dual, kilobytes) on
    // every call; only the system's state_dim are constructed.
    static_assert(std::is_trivially_destructible_v<S>, "the states are never destroyed");
    alignas(S) unsigned char storage[sizeof(S) * expression::kMaxStates];
    S* state = reinterpret_cast<S*>(storage);
    for (int i = 0; i < state_dim; ++i) new (state + i) S(x(i));
    expression::Variables<S> v;
    v.state = state;
    v.parameters = parameters->data();
    v.time = t;
    return expression::evaluate(*program, v);
  }

  /// The accurate h (double-double, rounded once); the double evaluation
  /// where that is not finite, whose inf or NaN the callers report.
  double value_at(const double* x, double t) const {
    const double v = value<DoubleDouble>(DoubleDoubleState{x}, DoubleDouble(t)).value();
    if (std::isfinite(v)) return v;
    return value<double>(RawState{x}, t);
  }
  /// An expression has no distance of its own: h itself (its sign is the
  /// distance's).
  double distance(const double* x, double t) const { return value_at(x, t); }
  double distance(const double* x) const { return value_at(x, 0.0); }

  /// The non-smooth site (abs, min, max, hypot at 0) the state x at time t
  /// hits exactly, if any: the chain's derivative there is one-sided.
  std::optional<expression::NonSmoothSite> non_smooth_point(const double* x, double t) const {
    if (program->smooth()) return std::nullopt;
    expression::Variables<double> v;
    v.state = x;
    v.parameters = parameters->data();
    v.time = t;
    return expression::find_non_smooth_point(*program, v);
  }

  static std::vector<FieldInfo> fields() {
    return {{"h",
             FieldType::kExpression,
             "",
             model::ParameterRule::kAny,
             true,
             {},
             "an expression of the system's states, t, pi and the parameters, safe where >= 0"},
            {"parameters",
             FieldType::kNamedNumbers,
             "",
             model::ParameterRule::kAny,
             false,
             {},
             "{name: number, ...} usable in h (beside the system's own parameters)"}};
  }

  static std::string parameter_names(const model::System& sys) {
    std::string names;
    for (const auto& p : sys.parameter_info()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
  }

  static std::optional<BuildError> make(const FieldValues& v, const model::System& sys,
                                        ExpressionBarrier& out) {
    // h reads the system's states and, by name, the barrier's own parameters
    // and then the system's (model.parameters of an expression system, the
    // physical parameters of a compiled one). The inputs are not declared: h
    // cannot read them, and a barrier's parameter may share an input's name
    // (the ellipse's semi-axis a beside the unicycle's acceleration a).
    expression::Declarations d;
    for (const auto& s : sys.states()) d.states.push_back(s.name);
    d.time = "t";
    std::vector<double> values;
    int index = 0;
    for (const auto& [name, value] : v.table("parameters")) {
      for (const auto& p : sys.parameter_info()) {
        if (p.name == name) {
          return BuildError{"parameters", "'" + name + "' is already a parameter of the system",
                            "a name distinct from the system's parameters (" +
                                parameter_names(sys) + "), which h reads as they are",
                            index};
        }
      }
      d.parameters.push_back(name);
      values.push_back(value);
      ++index;
    }
    for (std::size_t i = 0; i < sys.parameter_info().size(); ++i) {
      d.parameters.push_back(sys.parameter_info()[i].name);
      values.push_back(sys.parameters()[i]);
    }
    const std::string expected = "an expression of the system's states, t, pi and the parameters";
    try {
      const expression::SymbolTable symbols(d);
      const std::string& text = v.name("h");
      auto program = std::make_shared<const expression::Program>(expression::parse(text, symbols));
      if (program->uses_inputs) {
        return BuildError{"h", "a barrier cannot depend on the inputs", expected, 0};
      }
      out.program = std::move(program);
      out.parameters = std::make_shared<const std::vector<double>>(std::move(values));
      out.text = std::make_shared<const std::string>(text);
      out.state_dim = sys.state_dim();
      return std::nullopt;
    } catch (const expression::ParseError& e) {
      return BuildError{"h", e.message(), expected, e.column()};
    } catch (const expression::NameError& e) {
      if (e.list() == "parameters") {
        // An own parameter at its entry; the count of own and system
        // parameters together (kMaxParameters) at the key as a whole.
        return BuildError{"parameters", e.what(),
                          "names distinct from the states, t, pi and "
                          "the functions",
                          e.index() < index ? e.index() : -1};
      }
      return BuildError{"", e.what(), expected};
    }
  }
};

}  // namespace hocbf::barrier
