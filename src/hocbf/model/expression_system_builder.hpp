#pragma once
// An expression system's definition (expression_system.hpp) from what a
// scenario or a Python caller wrote: names, parameters and the texts of f, g
// and the speed, each checked and compiled once. A fault is reported at its
// key under model: ("f.2", "g.1.0", "states.3", "parameters.L",
// "position.1", "speed") with the column inside the text where it has one.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hocbf/model/expression_system.hpp"
#include "hocbf/model/variable_info.hpp"

namespace hocbf::model {

struct ExpressionSystemSpec {
  std::vector<VariableInfo> states, inputs;
  std::vector<std::pair<std::string, double>> parameters;  ///< in the order written
  std::vector<std::string> f;                              ///< one a state
  std::vector<std::vector<std::string>> g;                 ///< one row a state, one entry an input
  std::vector<std::string> position;  ///< empty, or the two state names of the position
  std::string speed;                  ///< empty, or an expression of the states
};

struct ExpressionSystemError {
  std::string key;  ///< under model:, e.g. "f.2"; "" for model: itself
  std::string what;
  std::string expected;
  int column = -1;  ///< inside the text at key, or -1
};

/// The definition, or the first fault found (in the order of the keys:
/// states, inputs, parameters, f, g, position, speed).
std::optional<ExpressionSystemError> build_expression_system(
    const ExpressionSystemSpec& spec, std::shared_ptr<const ExpressionSystemDefinition>& out);

}  // namespace hocbf::model
