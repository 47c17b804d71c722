#pragma once
// A numeric CSV file with a header: the `filter` command's input and the
// golden-file comparisons. Bad input (missing file, missing column, a cell
// that is not a finite number, a ragged row) is an InputError with
// FILE:LINE:COL: column: what is wrong.
#include <string>
#include <vector>

namespace hocbf::io {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  /// Index of COLUMN in the header, or -1.
  int column(const std::string& name) const;
};

/// Reads FILE. Every cell must be a number ("nan"/"inf" allowed only when
/// ALLOW_NON_FINITE).
CsvTable read_csv(const std::string& file, bool allow_non_finite = false);
/// Parses TEXT as if it were FILE.
CsvTable parse_csv(const std::string& text, const std::string& file, bool allow_non_finite = false);

/// Checks that TABLE has every column of REQUIRED; throws InputError naming the first missing.
void require_columns(const CsvTable& table, const std::vector<std::string>& required,
                     const std::string& file);

}  // namespace hocbf::io
