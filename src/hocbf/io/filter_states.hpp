#pragma once
// The `filter` command's --states input: a CSV with one row a call of the
// safety filter, the estimate and the performance input. The columns may be
// in any order and others may be present; each named one must be there once.
#include <string>
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::io {

/// The columns read, in the order the output repeats them.
const std::vector<std::string>& filter_state_columns();

struct FilterStateRow {
  State x_hat;
  Input u_perf;
};

/// Parses TEXT as the states file FILE; InputError (one line) otherwise.
std::vector<FilterStateRow> parse_filter_states(const std::string& text, const std::string& file);
/// Reads the states file FILE (a regular file).
std::vector<FilterStateRow> read_filter_states(const std::string& file);

}  // namespace hocbf::io
