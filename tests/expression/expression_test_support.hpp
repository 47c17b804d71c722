#pragma once
// Shared by the expression tests: one set of declarations and a compile helper.
#include <string>
#include <vector>

#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/parser.hpp"

namespace hocbf::expression::testing {

/// The unicycle's names, a parameter L and the time t.
inline const SymbolTable& unicycle_symbols() {
  static const SymbolTable table(
      Declarations{{"x", "y", "v", "theta"}, {"a", "omega"}, {"L"}, "t"});
  return table;
}

/// The text evaluated in double at state, input, parameters and time.
inline double value_at(const std::string& text, const std::vector<double>& state,
                       const std::vector<double>& input = {0.0, 0.0},
                       const std::vector<double>& parameters = {0.5}, double time = 0.0) {
  const Program program = parse(text, unicycle_symbols());
  return evaluate(program, Variables<double>{state.data(), input.data(), parameters.data(), time});
}

}  // namespace hocbf::expression::testing
