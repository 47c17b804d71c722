#pragma once
// What a system tells the rest of the simulator about itself: the names and
// units of its states, inputs and parameters. The names become scenario keys
// (initial_state.<state>, input_bounds.<input>, model.<parameter>) and output
// columns (<state>, <state>_hat, u_perf_<input>, u_<input>).
#include <string>
#include <vector>

namespace hocbf::model {

struct VariableInfo {
  std::string name;     ///< scenario key and column name, e.g. "theta"
  std::string unit;     ///< SI unit, e.g. "rad"
  std::string meaning;  ///< one line for the README and --help
};

/// The domain a parameter must lie in.
enum class ParameterRule { kAny, kPositive, kNonNegative };

struct ParameterInfo {
  std::string name;  ///< key under model:, e.g. "mass"
  std::string unit;
  double default_value = 0.0;
  ParameterRule rule = ParameterRule::kAny;
  std::string meaning;
};

/// "a finite number > 0" and the like: the words for a rule in messages.
inline const char* describe(ParameterRule rule) {
  switch (rule) {
    case ParameterRule::kPositive:
      return "a finite number > 0";
    case ParameterRule::kNonNegative:
      return "a finite number >= 0";
    case ParameterRule::kAny:
      break;
  }
  return "a finite number";
}

inline bool satisfies(ParameterRule rule, double v) {
  switch (rule) {
    case ParameterRule::kPositive:
      return v > 0.0;
    case ParameterRule::kNonNegative:
      return v >= 0.0;
    case ParameterRule::kAny:
      break;
  }
  return true;
}

/// Index of NAME in VARIABLES, or -1.
inline int index_of(const std::vector<VariableInfo>& variables, const std::string& name) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (variables[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace hocbf::model
