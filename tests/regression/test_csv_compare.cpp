// The golden-file comparison: its cell rule and report directly, and the
// hocbf-csv-compare binary's exit codes and messages as ctest sees them.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "csv_compare.hpp"
#include "gtest/gtest.h"

namespace {

using hocbf::csv_compare::compare;
using hocbf::csv_compare::CsvData;
using hocbf::csv_compare::InputError;
using hocbf::csv_compare::Options;
using hocbf::csv_compare::parse_csv;
using hocbf::csv_compare::Tolerance;

const char* kGolden =
    "t,x,h,feasible\n"
    "0,1.5,10,1\n"
    "0.1,1.75,9.5,1\n"
    "0.2,2,9,0\n";

CsvData golden() { return parse_csv(kGolden, "golden.csv"); }
CsvData actual(const std::string& text) { return parse_csv(text, "actual.csv"); }

Options tolerances(double abs, double rel) {
  Options o;
  o.defaults = {abs, rel};
  return o;
}

// ---- the cell rule -------------------------------------------------------

TEST(CsvCompareCell, AbsoluteAndRelativeToleranceAdd) {
  const Tolerance tol{0.01, 0.1};  // allowed around 10: 0.01 + 1 = 1.01
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("10", "11.0", tol, true));
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("10", "8.995", tol, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("10", "11.02", tol, true));
  // Relative to the golden value, not the actual one.
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("0", "0.02", tol, true));
}

TEST(CsvCompareCell, EmptyNanAndInfinityMatchOnlyThemselves) {
  const Tolerance loose{1e6, 1.0};
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("", "", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("", "0", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("0", "", loose, true));
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("nan", "NaN", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("nan", "1", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("1", "nan", loose, true));
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("inf", "inf", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("inf", "-inf", loose, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("inf", "1e300", loose, true));
}

TEST(CsvCompareCell, IntegerLiteralsAreExactUnlessTheColumnHasItsOwnTolerance) {
  const Tolerance loose{2.0, 0.0};
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("0", "1", loose, true));
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("0", "1", loose, false));
  // A float printed as "0" still gets the tolerance against a tiny float.
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("0", "-2e-17", Tolerance{1e-9, 0}, true));
}

TEST(CsvCompareCell, TextMatchesOnlyTheSameText) {
  EXPECT_TRUE(hocbf::csv_compare::cell_matches("ok", "ok", Tolerance{}, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("ok", "failed", Tolerance{1, 1}, true));
  EXPECT_FALSE(hocbf::csv_compare::cell_matches("1", "1x", Tolerance{1, 1}, true));
}

// ---- whole files ---------------------------------------------------------

TEST(CsvCompareFiles, IdenticalFilesMatch) {
  const auto report = compare(golden(), golden(), Options{});
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(report.cells_compared, 12u);
}

TEST(CsvCompareFiles, ChangeInsideToleranceMatches) {
  // x in row 2 is 1.75; allowed 1e-3 + 1e-3 * 1.75 = 2.75e-3.
  const auto a = actual("t,x,h,feasible\n0,1.5,10,1\n0.1,1.7527,9.5,1\n0.2,2,9,0\n");
  EXPECT_TRUE(compare(golden(), a, tolerances(1e-3, 1e-3)).ok());
}

TEST(CsvCompareFiles, ChangeJustOutsideToleranceNamesRowAndColumn) {
  const auto a = actual("t,x,h,feasible\n0,1.5,10,1\n0.1,1.7528,9.5,1\n0.2,2,9,0\n");
  const auto report = compare(golden(), a, tolerances(1e-3, 1e-3));
  ASSERT_EQ(report.cells.size(), 1u);
  EXPECT_TRUE(report.structural.empty());
  EXPECT_EQ(report.cells[0].row, 2u);
  EXPECT_EQ(report.cells[0].column, "x");
  EXPECT_EQ(report.cells[0].golden, "1.75");
  EXPECT_EQ(report.cells[0].actual, "1.7528");
  EXPECT_EQ(report.cells[0].allowed, "0.00275");
}

TEST(CsvCompareFiles, FlagColumnIsExactWhateverTheDefaultTolerance) {
  const auto a = actual("t,x,h,feasible\n0,1.5,10,1\n0.1,1.75,9.5,0\n0.2,2,9,0\n");
  const auto report = compare(golden(), a, tolerances(10, 10));
  ASSERT_EQ(report.cells.size(), 1u);
  EXPECT_EQ(report.cells[0].column, "feasible");
  EXPECT_EQ(report.cells[0].allowed, "exact");
}

TEST(CsvCompareFiles, MissingColumnIsNamed) {
  const auto a = actual("t,x,feasible\n0,1.5,1\n0.1,1.75,1\n0.2,2,0\n");
  const auto report = compare(golden(), a, Options{});
  ASSERT_EQ(report.structural.size(), 1u);
  EXPECT_NE(report.structural[0].find("'h' is missing"), std::string::npos) << report.structural[0];
  EXPECT_TRUE(report.cells.empty());  // the shared columns still agree
  EXPECT_FALSE(report.ok());
}

TEST(CsvCompareFiles, ExtraColumnIsNamed) {
  const auto a = actual("t,x,h,feasible,h_hat\n0,1.5,10,1,3\n0.1,1.75,9.5,1,3\n0.2,2,9,0,3\n");
  const auto report = compare(golden(), a, Options{});
  ASSERT_EQ(report.structural.size(), 1u);
  EXPECT_NE(report.structural[0].find("extra column 'h_hat'"), std::string::npos);
}

TEST(CsvCompareFiles, ReorderedHeaderFailsEvenWhenValuesFollowTheirColumns) {
  const auto a = actual("x,t,h,feasible\n1.5,0,10,1\n1.75,0.1,9.5,1\n2,0.2,9,0\n");
  const auto report = compare(golden(), a, Options{});
  ASSERT_EQ(report.structural.size(), 1u);
  EXPECT_NE(report.structural[0].find("order differs: column 1 is 't'"), std::string::npos)
      << report.structural[0];
  EXPECT_TRUE(report.cells.empty());  // compared by name, so the values agree
}

TEST(CsvCompareFiles, RowCountDifferenceFails) {
  const auto a = actual("t,x,h,feasible\n0,1.5,10,1\n0.1,1.75,9.5,1\n");
  const auto report = compare(golden(), a, Options{});
  ASSERT_EQ(report.structural.size(), 1u);
  EXPECT_NE(report.structural[0].find("3 data rows"), std::string::npos);
  EXPECT_EQ(report.cells_compared, 8u);
}

TEST(CsvCompareFiles, PerColumnToleranceOverridesDefaults) {
  const auto a = actual("t,x,h,feasible\n0,1.5,10.4,1\n0.1,1.75,9.5,1\n0.2,2.01,9,0\n");
  Options o = tolerances(1e-9, 0);
  o.per_column["h"] = {0.5, 0};
  const auto report = compare(golden(), a, o);
  ASSERT_EQ(report.cells.size(), 1u);  // h's 0.4 is allowed, x's 0.01 is not
  EXPECT_EQ(report.cells[0].column, "x");
  EXPECT_EQ(report.cells[0].row, 3u);
  // ...and a tighter per-column tolerance is stricter than the default.
  Options tight = tolerances(1.0, 0);
  tight.per_column["h"] = {0.1, 0};
  const auto strict = compare(golden(), a, tight);
  ASSERT_EQ(strict.cells.size(), 1u);
  EXPECT_EQ(strict.cells[0].column, "h");
}

TEST(CsvCompareFiles, PerColumnToleranceForAnUnknownColumnIsBadInput) {
  Options o;
  o.per_column["hh"] = {1, 1};
  EXPECT_THROW(compare(golden(), golden(), o), InputError);
}

// ---- parsing -------------------------------------------------------------

TEST(CsvCompareParse, QuotedCellsCrlfAndTrailingBlankLines) {
  const auto d = parse_csv("run,error\r\n1,\"a, \"\"quoted\"\" text\"\r\n2,\r\n\n", "q.csv");
  ASSERT_EQ(d.rows.size(), 2u);
  EXPECT_EQ(d.rows[0][1], "a, \"quoted\" text");
  EXPECT_EQ(d.rows[1][1], "");
}

TEST(CsvCompareParse, RaggedRowIsBadInputNamingTheLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "r.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.csv:3:"), std::string::npos) << e.what();
  }
}

TEST(CsvCompareParse, EmptyFileAndDuplicateColumnAreBadInput) {
  EXPECT_THROW(parse_csv("", "e.csv"), InputError);
  EXPECT_THROW(parse_csv("a,b,a\n1,2,3\n", "d.csv"), InputError);
}

TEST(CsvCompareParse, ColumnToleranceSpec) {
  const auto [name, tol] = hocbf::csv_compare::parse_column_tolerance("h_hat:0.5:1e-3");
  EXPECT_EQ(name, "h_hat");
  EXPECT_DOUBLE_EQ(tol.abs, 0.5);
  EXPECT_DOUBLE_EQ(tol.rel, 1e-3);
  EXPECT_THROW(hocbf::csv_compare::parse_column_tolerance("h:0.5"), InputError);
  EXPECT_THROW(hocbf::csv_compare::parse_column_tolerance("h:-1:0"), InputError);
  EXPECT_THROW(hocbf::csv_compare::parse_column_tolerance("h:x:0"), InputError);
}

// ---- the binary ----------------------------------------------------------

struct ToolResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CsvCompareTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hocbf-csv-compare-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    write("golden.csv", kGolden);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }

  ToolResult run(const std::string& args) {
    const auto out = dir_ / "stdout";
    const auto err = dir_ / "stderr";
    const std::string command = "cd '" + dir_.string() + "' && '" HOCBF_CSV_COMPARE "' " + args +
                                " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    ToolResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::filesystem::path dir_;
};

TEST_F(CsvCompareTool, IdenticalFilesExitZero) {
  const auto r = run("golden.csv golden.csv");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("match: 12 cells"), std::string::npos) << r.out;
}

TEST_F(CsvCompareTool, InsideToleranceExitsZeroJustOutsideExitsOneNamingRowAndColumn) {
  write("inside.csv", "t,x,h,feasible\n0,1.5,10,1\n0.1,1.7527,9.5,1\n0.2,2,9,0\n");
  write("outside.csv", "t,x,h,feasible\n0,1.5,10,1\n0.1,1.7528,9.5,1\n0.2,2,9,0\n");
  EXPECT_EQ(run("golden.csv inside.csv --abs 1e-3 --rel 1e-3").exit_code, 0);
  const auto r = run("golden.csv outside.csv --abs=1e-3 --rel=1e-3");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("row 2 (line 3), column x: golden 1.75, actual 1.7528, allowed +-0.00275"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("MISMATCH: 1 cell of 12"), std::string::npos) << r.out;
}

TEST_F(CsvCompareTool, PerColumnOptionOverridesDefaults) {
  write("a.csv", "t,x,h,feasible\n0,1.5,10.4,1\n0.1,1.75,9.5,1\n0.2,2,9,0\n");
  EXPECT_EQ(run("golden.csv a.csv").exit_code, 1);
  EXPECT_EQ(run("golden.csv a.csv --column h:0.5:0").exit_code, 0);
  EXPECT_EQ(run("golden.csv a.csv --abs 1 --column h:0.1:0").exit_code, 1);
}

TEST_F(CsvCompareTool, StructuralDifferencesExitOne) {
  write("missing.csv", "t,x,feasible\n0,1.5,1\n0.1,1.75,1\n0.2,2,0\n");
  write("reordered.csv", "x,t,h,feasible\n1.5,0,10,1\n1.75,0.1,9.5,1\n2,0.2,9,0\n");
  write("short.csv", "t,x,h,feasible\n0,1.5,10,1\n");
  const auto missing = run("golden.csv missing.csv");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("column 'h' is missing"), std::string::npos) << missing.out;
  EXPECT_EQ(run("golden.csv reordered.csv").exit_code, 1);
  EXPECT_EQ(run("golden.csv short.csv").exit_code, 1);
}

TEST_F(CsvCompareTool, AtMostTwentyMismatchLines) {
  std::string many = "t,x,h,feasible\n";
  std::string gold = many;
  for (int i = 0; i < 30; ++i) {
    gold += std::to_string(i) + ",1,1,1\n";
    many += std::to_string(i) + ",2,1,1\n";
  }
  write("g30.csv", gold);
  write("a30.csv", many);
  const auto r = run("g30.csv a30.csv");
  EXPECT_EQ(r.exit_code, 1);
  std::size_t row_lines = 0;
  for (std::size_t p = r.out.find("row "); p != std::string::npos; p = r.out.find("\nrow ", p + 1))
    ++row_lines;
  EXPECT_EQ(row_lines, 20u) << r.out;
  EXPECT_NE(r.out.find("10 more not shown"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MISMATCH: 30 cells"), std::string::npos) << r.out;
}

TEST_F(CsvCompareTool, BadInputExitsTwo) {
  write("ragged.csv", "t,x,h,feasible\n0,1.5,10\n");
  EXPECT_EQ(run("golden.csv no-such-file.csv").exit_code, 2);
  const auto ragged = run("golden.csv ragged.csv");
  EXPECT_EQ(ragged.exit_code, 2);
  EXPECT_NE(ragged.err.find("ragged.csv:2:"), std::string::npos) << ragged.err;
  EXPECT_EQ(run("golden.csv").exit_code, 2);
  EXPECT_EQ(run("golden.csv golden.csv --abs -1").exit_code, 2);
  EXPECT_EQ(run("golden.csv golden.csv --bogus").exit_code, 2);
  EXPECT_EQ(run("golden.csv golden.csv --column nosuch:1:1").exit_code, 2);
}

}  // namespace
