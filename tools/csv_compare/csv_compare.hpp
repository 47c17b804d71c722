#pragma once
// Column-by-column comparison of a golden CSV with an actual one, with
// absolute and relative tolerances: the check behind the golden regression
// tests. Standard library only, so the tool builds without the simulator.
//
// A cell matches when
//   - both cells are the same text (so empty == empty, "nan" == "nan"), or
//   - both are numbers and |actual - golden| <= abs + rel * |golden|
//     (NaN matches only NaN, an infinity only the same infinity), except that
//   - two integer literals ("0", "-3", no '.' or exponent) must be equal when
//     the column has no --column tolerance of its own: flag and count columns
//     (feasible, mpc_fallback, seed) are never "close enough". A float the
//     writer printed as "0" still gets the tolerance against "1e-17".
// Anything else (text against a different text, empty against a value) is a
// mismatch.
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hocbf::csv_compare {

/// Bad input: a missing file, a ragged row, a bad option. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
};

struct Options {
  /// Strict enough to catch any real change, loose enough for the last
  /// printed digit of "%.12g" (the writer's format) on values of order 1e3.
  Tolerance defaults{1e-9, 1e-9};
  /// Column name -> its own tolerance; such a column also drops the
  /// integer-literal exactness rule.
  std::map<std::string, Tolerance> per_column;
};

struct CsvData {
  std::string name;  ///< file name, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< every row has header.size() cells
};

/// Parses TEXT (RFC 4180 quoting, LF or CRLF). Throws InputError on an empty
/// file, an unterminated quote or a row whose cell count differs from the header's.
CsvData parse_csv(std::string_view text, const std::string& name);
/// Reads and parses FILE; throws InputError when it cannot be read.
CsvData read_csv(const std::string& file);

struct CellMismatch {
  std::size_t row = 0;  ///< 1-based data row (the header is not a row)
  std::string column;
  std::string golden;
  std::string actual;
  std::string allowed;  ///< "exact" or the absolute bound the difference broke
};

struct Report {
  /// Header and row-count differences, each one sentence naming what differs.
  std::vector<std::string> structural;
  std::vector<CellMismatch> cells;
  std::size_t cells_compared = 0;
  bool ok() const { return structural.empty() && cells.empty(); }
};

/// Whether one cell matches; ALLOWED receives "exact" or the bound used.
bool cell_matches(const std::string& golden, const std::string& actual, const Tolerance& tol,
                  bool integers_exact, std::string* allowed = nullptr);

/// Compares ACTUAL against GOLDEN. Cells are still compared, by column name
/// over the rows both have, when the structure differs, so one report shows
/// everything. Throws InputError when OPTIONS names a column GOLDEN lacks
/// (a misspelt --column would otherwise silently do nothing).
Report compare(const CsvData& golden, const CsvData& actual, const Options& options);

/// The tool's output: up to MAX_LINES lines of problems, then one summary line.
std::string format_report(const Report& report, const CsvData& golden, const CsvData& actual,
                          std::size_t max_lines = 20);

/// Parses "NAME:ABS:REL" (NAME may itself contain ':'); throws InputError.
std::pair<std::string, Tolerance> parse_column_tolerance(const std::string& spec);
/// Parses a non-negative finite number given to OPTION; throws InputError.
double parse_tolerance(const std::string& text, const std::string& option);

}  // namespace hocbf::csv_compare
