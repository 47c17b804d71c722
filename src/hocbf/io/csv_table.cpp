#include "hocbf/io/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "hocbf/errors.hpp"
#include "hocbf/io/input_file.hpp"
#include "hocbf/printable_text.hpp"

namespace hocbf::io {
namespace {

struct Cell {
  std::string text;    // without surrounding blanks
  std::size_t column;  // 1-based byte column of its first non-blank (of the cell if empty)
};

std::vector<Cell> split(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    const std::size_t b = line.find_first_not_of(" \t\r", start);
    if (b == std::string::npos || b >= end) {
      cells.push_back({std::string(), start + 1});
    } else {
      const std::size_t e = line.find_last_not_of(" \t\r", end - 1);
      cells.push_back({line.substr(b, e - b + 1), b + 1});
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// "FILE:LINE:COL: " (the file name may hold anything).
std::string at(const std::string& file, int line, std::size_t column) {
  return printable(file) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable parse_csv(const std::string& text, const std::string& file, bool allow_non_finite) {
  CsvTable table;
  // A UTF-8 byte order mark (spreadsheet programs write one) is not part of
  // the first column's name.
  const std::string bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<Cell> cells = split(line);
    if (table.header.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (cells[j].text == cells[i].text) {
            // Only one of the two could be read: refuse rather than pick one.
            throw InputError(printable(at(file, line_number, cells[i].column) + cells[i].text +
                                       ": duplicate column, the same name as column " +
                                       std::to_string(j + 1) + " (each column name once)"));
          }
        }
        table.header.push_back(cells[i].text);
      }
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw InputError(at(file, line_number, 1) + "(row): " + std::to_string(cells.size()) +
                       " cells (" + std::to_string(table.header.size()) +
                       ", one per header column)");
    }
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i].text;
      const std::string where = at(file, line_number, cells[i].column) + table.header[i] + ": ";
      if (c.empty()) {
        if (!allow_non_finite) {
          throw InputError(printable(where + "'' is not a number (a decimal number)"));
        }
        row[i] = std::nan("");
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      // The whole cell (a NUL byte inside it too) must be the number.
      if (end != c.c_str() + c.size()) {
        throw InputError(printable(where + "'" + c + "' is not a number (a decimal number)"));
      }
      // ERANGE also flags a result below the smallest normal double, which
      // is still the nearest double (4e-320 is a fine subnormal); only an
      // overflow to infinity is out of range.
      if (errno == ERANGE && std::isinf(v)) {
        throw InputError(
            printable(where + "'" + c + "' is out of the range of doubles (a finite number)"));
      }
      if (!allow_non_finite && !std::isfinite(v)) {
        throw InputError(printable(where + "NaN and infinity are not allowed (a finite number)"));
      }
      row[i] = v;
    }
    table.rows.push_back(std::move(row));
  }
  if (table.header.empty()) {
    throw InputError(at(file, 1, 1) +
                     "(header): the file is empty (a header line naming the columns)");
  }
  return table;
}

CsvTable read_csv(const std::string& file, bool allow_non_finite) {
  return parse_csv(read_input_file(file, "CSV file"), file, allow_non_finite);
}

void require_columns(const CsvTable& table, const std::vector<std::string>& required,
                     const std::string& file) {
  std::string all;
  for (const auto& r : required) all += (all.empty() ? "" : ",") + r;
  for (const auto& r : required) {
    if (table.column(r) < 0) {
      throw InputError(at(file, 1, 1) + printable(r) + ": missing column (a header with " + all +
                       ")");
    }
  }
}

}  // namespace hocbf::io
