#include "csv_compare.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace hocbf::csv_compare {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

/// Splits TEXT into records of raw cells. Quoted cells may hold commas,
/// doubled quotes and newlines; the line number of each record's start is
/// kept for messages.
struct Record {
  std::size_t line = 0;
  std::vector<std::string> cells;
};

std::vector<Record> split_records(std::string_view text, const std::string& name) {
  std::vector<Record> records;
  Record current;
  std::string cell;
  bool quoted = false;
  bool record_open = false;  // something seen since the last record ended
  std::size_t line = 1;
  current.line = 1;
  const auto end_record = [&] {
    current.cells.push_back(trim(cell));
    cell.clear();
    records.push_back(std::move(current));
    current = Record{};
    record_open = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (!record_open) current.line = line;
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;  // CRLF
    if (c == '\n') {
      ++line;
      end_record();
    } else if (c == ',') {
      record_open = true;
      current.cells.push_back(trim(cell));
      cell.clear();
    } else if (c == '"' && trim(cell).empty()) {
      record_open = true;
      quoted = true;
      cell.clear();
    } else {
      record_open = true;
      cell += c;
    }
  }
  if (quoted) throw InputError(name + ":" + std::to_string(current.line) + ": unterminated quote");
  if (record_open) end_record();  // last line without a newline
  return records;
}

bool is_integer_literal(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

/// The cell as a number when the whole cell is one ("nan", "inf" included).
bool parse_number(const std::string& s, double& value) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  // ERANGE on underflow still gives a usable (tiny) value; on overflow an
  // infinity, which is what the text means.
  return end == s.c_str() + s.size();
}

std::string format_double(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

CsvData parse_csv(std::string_view text, const std::string& name) {
  CsvData data;
  data.name = name;
  std::vector<Record> records = split_records(text, name);
  // Blank lines at the end are an editor's habit, not rows.
  while (!records.empty() && records.back().cells.size() == 1 && records.back().cells[0].empty()) {
    records.pop_back();
  }
  if (records.empty()) throw InputError(name + ": empty file (a header line was expected)");
  data.header = std::move(records.front().cells);
  std::set<std::string> seen;
  for (const auto& column : data.header) {
    if (!seen.insert(column).second) {
      throw InputError(name + ":1: column '" + column + "' appears twice in the header");
    }
  }
  for (std::size_t r = 1; r < records.size(); ++r) {
    Record& record = records[r];
    if (record.cells.size() != data.header.size()) {
      throw InputError(name + ":" + std::to_string(record.line) + ": " +
                       plural(record.cells.size(), "cell") + ", the header has " +
                       std::to_string(data.header.size()) + " (ragged row)");
    }
    data.rows.push_back(std::move(record.cells));
  }
  return data;
}

CsvData read_csv(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file + ": read error");
  return parse_csv(text.str(), file);
}

bool cell_matches(const std::string& golden, const std::string& actual, const Tolerance& tol,
                  bool integers_exact, std::string* allowed) {
  const auto set_allowed = [&](const std::string& text) {
    if (allowed) *allowed = text;
  };
  set_allowed("exact");
  if (golden == actual) return true;
  if (integers_exact && is_integer_literal(golden) && is_integer_literal(actual)) return false;
  double g = 0.0;
  double a = 0.0;
  if (!parse_number(golden, g) || !parse_number(actual, a)) return false;
  if (std::isnan(g) || std::isnan(a)) return std::isnan(g) && std::isnan(a);
  if (std::isinf(g) || std::isinf(a)) return g == a;
  const double bound = tol.abs + tol.rel * std::fabs(g);
  set_allowed(format_double(bound));
  return std::fabs(a - g) <= bound;
}

Report compare(const CsvData& golden, const CsvData& actual, const Options& options) {
  for (const auto& [column, tol] : options.per_column) {
    (void)tol;
    if (std::find(golden.header.begin(), golden.header.end(), column) == golden.header.end()) {
      throw InputError("--column " + column + ": " + golden.name + " has no such column");
    }
  }
  Report report;
  const auto index_in = [](const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };

  // Header: missing and extra columns by name first, then order.
  for (const auto& column : golden.header) {
    if (index_in(actual.header, column) < 0) {
      report.structural.push_back("header: column '" + column + "' is missing from " + actual.name);
    }
  }
  for (const auto& column : actual.header) {
    if (index_in(golden.header, column) < 0) {
      report.structural.push_back("header: extra column '" + column + "' in " + actual.name);
    }
  }
  if (report.structural.empty() && golden.header != actual.header) {
    for (std::size_t i = 0; i < golden.header.size(); ++i) {
      if (golden.header[i] != actual.header[i]) {
        report.structural.push_back("header: column order differs: column " +
                                    std::to_string(i + 1) + " is '" + golden.header[i] + "' in " +
                                    golden.name + " but '" + actual.header[i] + "' in " +
                                    actual.name);
        break;
      }
    }
  }
  if (golden.rows.size() != actual.rows.size()) {
    report.structural.push_back("rows: " + golden.name + " has " +
                                plural(golden.rows.size(), "data row") + ", " + actual.name +
                                " has " + std::to_string(actual.rows.size()));
  }

  // Cells, row by row, for the columns both files have.
  const std::size_t rows = std::min(golden.rows.size(), actual.rows.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t g = 0; g < golden.header.size(); ++g) {
      const std::string& column = golden.header[g];
      const int a = index_in(actual.header, column);
      if (a < 0) continue;
      const auto own = options.per_column.find(column);
      const bool has_own = own != options.per_column.end();
      const Tolerance& tol = has_own ? own->second : options.defaults;
      const std::string& gold_cell = golden.rows[r][g];
      const std::string& actual_cell = actual.rows[r][static_cast<std::size_t>(a)];
      std::string allowed;
      ++report.cells_compared;
      if (!cell_matches(gold_cell, actual_cell, tol, !has_own, &allowed)) {
        report.cells.push_back({r + 1, column, gold_cell, actual_cell, allowed});
      }
    }
  }
  return report;
}

std::string format_report(const Report& report, const CsvData& golden, const CsvData& actual,
                          std::size_t max_lines) {
  std::string out;
  std::size_t printed = 0;
  const auto quote = [](const std::string& cell) { return cell.empty() ? "(empty)" : cell; };
  for (const auto& line : report.structural) {
    if (printed++ < max_lines) out += line + "\n";
  }
  for (const auto& m : report.cells) {
    if (printed++ >= max_lines) continue;
    // Line numbers count the header as line 1, so an editor finds the row.
    out += "row " + std::to_string(m.row) + " (line " + std::to_string(m.row + 1) + "), column " +
           m.column + ": golden " + quote(m.golden) + ", actual " + quote(m.actual) + ", allowed " +
           (m.allowed == "exact" ? "exact" : "+-" + m.allowed) + "\n";
  }
  const std::size_t problems = report.structural.size() + report.cells.size();
  if (problems > max_lines) {
    out += "... " + std::to_string(problems - max_lines) + " more not shown\n";
  }
  if (report.ok()) {
    out += "csv_compare: match: " + plural(report.cells_compared, "cell") + " (" +
           plural(golden.header.size(), "column") + " x " + plural(golden.rows.size(), "row") +
           ") of " + actual.name + " within tolerance of " + golden.name + "\n";
    return out;
  }
  std::set<std::string> columns;
  for (const auto& m : report.cells) columns.insert(m.column);
  out += "csv_compare: MISMATCH: " + plural(report.cells.size(), "cell") + " of " +
         std::to_string(report.cells_compared) + " outside tolerance in " +
         plural(columns.size(), "column");
  if (!report.structural.empty()) {
    out += ", " + plural(report.structural.size(), "structural difference");
  }
  out += " (" + actual.name + " against " + golden.name + ")\n";
  return out;
}

double parse_tolerance(const std::string& text, const std::string& option) {
  double value = 0.0;
  if (!parse_number(trim(text), value) || !std::isfinite(value) || value < 0.0) {
    throw InputError(option + ": '" + text + "' is not a non-negative number");
  }
  return value;
}

std::pair<std::string, Tolerance> parse_column_tolerance(const std::string& spec) {
  const auto last = spec.rfind(':');
  const auto middle =
      last == std::string::npos || last == 0 ? std::string::npos : spec.rfind(':', last - 1);
  if (middle == std::string::npos || middle == 0) {
    throw InputError("--column '" + spec + "': expected NAME:ABS:REL");
  }
  const std::string name = spec.substr(0, middle);
  Tolerance tol;
  tol.abs =
      parse_tolerance(spec.substr(middle + 1, last - middle - 1), "--column " + name + " ABS");
  tol.rel = parse_tolerance(spec.substr(last + 1), "--column " + name + " REL");
  return {name, tol};
}

}  // namespace hocbf::csv_compare
