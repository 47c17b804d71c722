#include "hocbf/io/filter_states.hpp"

#include "hocbf/io/csv_table.hpp"
#include "hocbf/io/input_file.hpp"

namespace hocbf::io {

const std::vector<std::string>& filter_state_columns() {
  static const std::vector<std::string> columns = {"x_hat",     "y_hat",    "v_hat",
                                                   "theta_hat", "u_perf_a", "u_perf_omega"};
  return columns;
}

std::vector<FilterStateRow> parse_filter_states(const std::string& text, const std::string& file) {
  const CsvTable table = parse_csv(text, file);
  const std::vector<std::string>& columns = filter_state_columns();
  require_columns(table, columns, file);
  int index[6];
  for (std::size_t i = 0; i < columns.size(); ++i) index[i] = table.column(columns[i]);
  std::vector<FilterStateRow> rows;
  rows.reserve(table.rows.size());
  for (const auto& r : table.rows) {
    FilterStateRow row;
    row.x_hat = State(r[index[0]], r[index[1]], r[index[2]], r[index[3]]);
    row.u_perf = Input(r[index[4]], r[index[5]]);
    rows.push_back(row);
  }
  return rows;
}

std::vector<FilterStateRow> read_filter_states(const std::string& file) {
  return parse_filter_states(read_input_file(file, "states file"), file);
}

}  // namespace hocbf::io
