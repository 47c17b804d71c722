#include "hocbf/model/expression_system_builder.hpp"

#include <algorithm>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/joint_program.hpp"
#include "hocbf/expression/parser.hpp"

namespace hocbf::model {
namespace {

std::string list_of(const std::vector<VariableInfo>& vars) {
  std::string out;
  for (const auto& v : vars) out += (out.empty() ? "" : ", ") + v.name;
  return out;
}

bool reads_states(const expression::Program& p) {
  return std::any_of(p.code.begin(), p.code.end(), [](const expression::Instruction& in) {
    return in.op == expression::Op::kState;
  });
}

// The column of the first instruction OP in the text (-1 when folded away),
// so that a refused name is pointed at inside the expression.
int first_column(const expression::Program& p, expression::Op op) {
  for (std::size_t i = 0; i < p.code.size() && i < p.columns.size(); ++i) {
    if (p.code[i].op == op) return p.columns[i];
  }
  return -1;
}

// One entry of f, g or the speed: compiled, then a constant when it reads no
// state (a number or a function of parameters, computed once).
std::optional<ExpressionSystemError> compile(const std::string& key, const std::string& text,
                                             const expression::SymbolTable& symbols,
                                             const std::vector<double>& parameters,
                                             const std::string& expected, ExpressionEntry& out) {
  out.text = text;
  try {
    out.program = expression::parse(text, symbols);
  } catch (const expression::ParseError& e) {
    return ExpressionSystemError{key, e.message(), expected, e.column()};
  }
  if (out.program.uses_time) {
    return ExpressionSystemError{key, "the dynamics cannot depend on the time t (a barrier can)",
                                 "an expression of the states and parameters",
                                 first_column(out.program, expression::Op::kTime)};
  }
  if (out.program.uses_inputs) {
    return ExpressionSystemError{
        key, "f and g cannot use the inputs (x' = f(x) + g(x) u: an input's coefficient goes in g)",
        "an expression of the states and parameters",
        first_column(out.program, expression::Op::kInput)};
  }
  out.constant = !reads_states(out.program);
  if (out.constant) {
    expression::Variables<double> v;
    v.parameters = parameters.data();
    out.value = expression::evaluate(out.program, v);
  }
  return std::nullopt;
}

}  // namespace

std::optional<ExpressionSystemError> build_expression_system(
    const ExpressionSystemSpec& spec, std::shared_ptr<const ExpressionSystemDefinition>& out) {
  auto d = std::make_shared<ExpressionSystemDefinition>();
  const int n = static_cast<int>(spec.states.size());
  const int m = static_cast<int>(spec.inputs.size());
  if (n < 1 || n > kMaxStateDim) {
    return ExpressionSystemError{
        "states",
        std::to_string(n) + " states, outside the limits 1.." + std::to_string(kMaxStateDim),
        "a list of 1 to " + std::to_string(kMaxStateDim) + " state names"};
  }
  if (m < 1 || m > kMaxInputDim) {
    return ExpressionSystemError{
        "inputs",
        std::to_string(m) + " inputs, outside the limits 1.." + std::to_string(kMaxInputDim),
        "a list of 1 to " + std::to_string(kMaxInputDim) + " input names"};
  }
  // The time is declared after the names (the symbol table would report a
  // state called t as a duplicate of the time, keyed by neither list).
  const auto time_clash = [](const std::string& list, int index) {
    return ExpressionSystemError{list + "." + std::to_string(index),
                                 "'t' clashes with the time t (usable in a barrier's h)",
                                 "a name distinct from the others, t, pi and the functions"};
  };
  for (int i = 0; i < n; ++i) {
    if (spec.states[static_cast<std::size_t>(i)].name == "t") return time_clash("states", i);
  }
  for (int j = 0; j < m; ++j) {
    if (spec.inputs[static_cast<std::size_t>(j)].name == "t") return time_clash("inputs", j);
  }
  for (const auto& [name, value] : spec.parameters) {
    if (name == "t") {
      return ExpressionSystemError{
          "parameters.t", "'t' clashes with the time t",
          "a name distinct from the states, inputs, t, pi and the functions"};
    }
  }
  expression::Declarations decl;
  for (const auto& s : spec.states) decl.states.push_back(s.name);
  for (const auto& u : spec.inputs) decl.inputs.push_back(u.name);
  for (const auto& [name, value] : spec.parameters) decl.parameters.push_back(name);
  decl.time = "t";
  std::unique_ptr<expression::SymbolTable> symbols;
  try {
    symbols = std::make_unique<expression::SymbolTable>(decl);
  } catch (const expression::NameError& e) {
    if (e.list() == "parameters") {
      return ExpressionSystemError{
          "parameters." + spec.parameters[static_cast<std::size_t>(e.index())].first, e.what(),
          "a name distinct from the states, inputs, t, pi and the functions"};
    }
    return ExpressionSystemError{e.list() + "." + std::to_string(e.index()), e.what(),
                                 "a name distinct from the others, t, pi and the functions"};
  }
  d->states = spec.states;
  d->inputs = spec.inputs;
  for (const auto& [name, value] : spec.parameters) {
    d->parameter_info.push_back({name, "", value, ParameterRule::kAny, "an expression parameter"});
    d->parameters.push_back(value);
  }

  const std::string of_states =
      "an expression of the states (" + list_of(spec.states) + "), the parameters and pi";
  if (static_cast<int>(spec.f.size()) != n) {
    return ExpressionSystemError{"f",
                                 "a list of " + std::to_string(spec.f.size()) +
                                     " expressions for " + std::to_string(n) + " states",
                                 "one expression a state, in the order of states"};
  }
  d->f.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (auto e = compile("f." + std::to_string(i), spec.f[static_cast<std::size_t>(i)], *symbols,
                         d->parameters, of_states, d->f[static_cast<std::size_t>(i)])) {
      return e;
    }
  }
  if (static_cast<int>(spec.g.size()) != n) {
    return ExpressionSystemError{
        "g",
        "a list of " + std::to_string(spec.g.size()) + " rows for " + std::to_string(n) + " states",
        "one row a state, each a list of one expression an input"};
  }
  d->g.resize(static_cast<std::size_t>(n * m));
  for (int i = 0; i < n; ++i) {
    const auto& row = spec.g[static_cast<std::size_t>(i)];
    if (static_cast<int>(row.size()) != m) {
      return ExpressionSystemError{"g." + std::to_string(i),
                                   "a row of " + std::to_string(row.size()) + " expressions for " +
                                       std::to_string(m) + " inputs",
                                   "one expression an input, in the order of inputs"};
    }
    for (int j = 0; j < m; ++j) {
      if (auto e = compile("g." + std::to_string(i) + "." + std::to_string(j),
                           row[static_cast<std::size_t>(j)], *symbols, d->parameters, of_states,
                           d->g[static_cast<std::size_t>(i * m + j)])) {
        return e;
      }
    }
  }

  if (!spec.position.empty()) {
    if (spec.position.size() != 2) {
      return ExpressionSystemError{
          "position", "a list of " + std::to_string(spec.position.size()) + " names",
          "[X, Y]: two distinct state names (" + list_of(spec.states) + ")"};
    }
    int idx[2] = {-1, -1};
    for (int k = 0; k < 2; ++k) {
      idx[k] = index_of(spec.states, spec.position[static_cast<std::size_t>(k)]);
      if (idx[k] < 0) {
        return ExpressionSystemError{
            "position." + std::to_string(k),
            "'" + spec.position[static_cast<std::size_t>(k)] + "' is not a state",
            "a state name (" + list_of(spec.states) + ")"};
      }
    }
    if (idx[0] == idx[1]) {
      return ExpressionSystemError{"position.1", "the same state as position.0",
                                   "two distinct state names"};
    }
    d->position_x = idx[0];
    d->position_y = idx[1];
  }
  if (!spec.speed.empty()) {
    if (auto e = compile("speed", spec.speed, *symbols, d->parameters, of_states, d->speed)) {
      return e;
    }
    d->has_speed = true;
  }

  // f's and g's entries that read a state, each as one joint program.
  auto join = [](const std::vector<ExpressionEntry>& entries, JointEntries& joint) {
    std::vector<const expression::Program*> programs;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (entries[k].constant) continue;
      programs.push_back(&entries[k].program);
      joint.entries.push_back(static_cast<std::int32_t>(k));
    }
    joint.program = expression::join_programs(programs);
    if (!joint.program) joint.entries.clear();
  };
  join(d->f, d->f_joint);
  join(d->g, d->g_joint);

  d->initial_state.assign(static_cast<std::size_t>(n), 0.0);
  if (d->position_x >= 0) {
    d->error_components = {d->position_x, d->position_y};
  } else {
    for (int i = 0; i < n; ++i) d->error_components.push_back(i);
  }
  // No default bounds: the scenario reader asks for input_bounds of every input.
  d->input_lower.assign(static_cast<std::size_t>(m), 0.0);
  d->input_upper.assign(static_cast<std::size_t>(m), 0.0);
  out = std::move(d);
  return std::nullopt;
}

}  // namespace hocbf::model
