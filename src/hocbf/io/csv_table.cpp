#include "hocbf/io/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hocbf/errors.hpp"

namespace hocbf::io {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    // Trim blanks and a trailing carriage return.
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable parse_csv(const std::string& text, const std::string& file, bool allow_non_finite) {
  CsvTable table;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string> cells = split(line);
    if (table.header.empty()) {
      table.header = cells;
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw InputError(file + ":" + std::to_string(line_number) +
                       ":1: (row): " + std::to_string(cells.size()) + " cells (" +
                       std::to_string(table.header.size()) + ", one per header column)");
    }
    std::vector<double> row(cells.size());
    std::size_t col = 1;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      char* end = nullptr;
      errno = 0;
      const double v = c.empty() ? std::nan("") : std::strtod(c.c_str(), &end);
      const bool parsed = !c.empty() && end && *end == '\0' && errno != ERANGE;
      if (!parsed && !(allow_non_finite && c.empty())) {
        throw InputError(file + ":" + std::to_string(line_number) + ":" + std::to_string(col) +
                         ": " + table.header[i] + ": '" + c +
                         "' is not a number (a decimal number)");
      }
      if (!allow_non_finite && !std::isfinite(v)) {
        throw InputError(file + ":" + std::to_string(line_number) + ":" + std::to_string(col) +
                         ": " + table.header[i] +
                         ": NaN and infinity are not allowed (a finite number)");
      }
      row[i] = v;
      col += c.size() + 1;
    }
    table.rows.push_back(std::move(row));
  }
  if (table.header.empty()) {
    throw InputError(file + ":1:1: (header): the file is empty (a header line naming the columns)");
  }
  return table;
}

CsvTable read_csv(const std::string& file, bool allow_non_finite) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file + ":1:1: (file): cannot open the CSV file (an existing, readable file)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), file, allow_non_finite);
}

void require_columns(const CsvTable& table, const std::vector<std::string>& required,
                     const std::string& file) {
  std::string all;
  for (const auto& r : required) all += (all.empty() ? "" : ",") + r;
  for (const auto& r : required) {
    if (table.column(r) < 0) {
      throw InputError(file + ":1:1: " + r + ": missing column (a header with " + all + ")");
    }
  }
}

}  // namespace hocbf::io
