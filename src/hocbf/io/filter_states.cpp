#include "hocbf/io/filter_states.hpp"

#include "hocbf/io/csv_table.hpp"
#include "hocbf/io/input_file.hpp"

namespace hocbf::io {

FilterStateNames FilterStateNames::unicycle() { return {{"x", "y", "v", "theta"}, {"a", "omega"}}; }

std::vector<std::string> filter_state_columns(const FilterStateNames& names) {
  std::vector<std::string> columns;
  for (const auto& s : names.states) columns.push_back(s + "_hat");
  for (const auto& u : names.inputs) columns.push_back("u_perf_" + u);
  return columns;
}

std::vector<FilterStateRow> parse_filter_states(const std::string& text, const std::string& file,
                                                const FilterStateNames& names) {
  const CsvTable table = parse_csv(text, file);
  const std::vector<std::string> columns = filter_state_columns(names);
  require_columns(table, columns, file);
  std::vector<int> index;
  for (const auto& c : columns) index.push_back(table.column(c));
  const auto n = static_cast<int>(names.states.size());
  const auto m = static_cast<int>(names.inputs.size());
  std::vector<FilterStateRow> rows;
  rows.reserve(table.rows.size());
  for (const auto& r : table.rows) {
    FilterStateRow row{StateVector(n), InputVector(m)};
    for (int i = 0; i < n; ++i) row.x_hat(i) = r[static_cast<std::size_t>(index[i])];
    for (int j = 0; j < m; ++j) row.u_perf(j) = r[static_cast<std::size_t>(index[n + j])];
    rows.push_back(row);
  }
  return rows;
}

std::vector<FilterStateRow> read_filter_states(const std::string& file,
                                               const FilterStateNames& names) {
  return parse_filter_states(read_input_file(file, "states file"), file, names);
}

}  // namespace hocbf::io
