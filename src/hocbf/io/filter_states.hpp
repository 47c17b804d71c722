#pragma once
// The `filter` command's --states input: a CSV with one row a call of the
// safety filter, the estimate and the performance input, in the columns that
// trajectory.csv names them (<state>_hat, u_perf_<input>, from the system's
// names). The columns may be in any order and others may be present; each
// named one must be there once.
#include <string>
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::io {

/// The names of a system's states and inputs, as its columns use them.
struct FilterStateNames {
  std::vector<std::string> states;
  std::vector<std::string> inputs;
  /// The paper's unicycle: x, y, v, theta and a, omega.
  static FilterStateNames unicycle();
};

/// The columns read, in the order the output repeats them: <state>_hat for
/// every state, then u_perf_<input> for every input.
std::vector<std::string> filter_state_columns(const FilterStateNames& names);

struct FilterStateRow {
  StateVector x_hat;
  InputVector u_perf;
};

/// Parses TEXT as the states file FILE; InputError (one line) otherwise.
std::vector<FilterStateRow> parse_filter_states(
    const std::string& text, const std::string& file,
    const FilterStateNames& names = FilterStateNames::unicycle());
/// Reads the states file FILE (a regular file).
std::vector<FilterStateRow> read_filter_states(
    const std::string& file, const FilterStateNames& names = FilterStateNames::unicycle());

}  // namespace hocbf::io
