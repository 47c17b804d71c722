// Reading input files: the --states CSV of the `filter` command (what a
// spreadsheet writes, every number a double can hold, one line a problem)
// and the messages for files that cannot be read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/io/csv_table.hpp"
#include "hocbf/io/filter_states.hpp"
#include "hocbf/io/input_file.hpp"

namespace hocbf::io {
namespace {

const std::string kHeader = "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n";

std::string states_error(const std::string& text) {
  try {
    parse_filter_states(text, "states.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FilterStates, ReadsColumnsByNameInAnyOrder) {
  const auto rows = parse_filter_states(
      "u_perf_omega,theta_hat,x_hat,extra,y_hat,v_hat,u_perf_a\n0.5,0.25,1,99,10,2,-1\n",
      "states.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].x_hat, State(1, 10, 2, 0.25));
  EXPECT_EQ(rows[0].u_perf, Input(-1, 0.5));
}

TEST(FilterStates, AUtf8ByteOrderMarkIsSkipped) {
  const auto rows = parse_filter_states("\xEF\xBB\xBF" + kHeader + "1,2,3,4,5,6\n", "states.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].x_hat(0), 1.0);
  const CsvTable table = parse_csv(
      "\xEF\xBB\xBF"
      "a,b\n1,2\n",
      "t.csv");
  EXPECT_EQ(table.header[0], "a");
}

TEST(FilterStates, SubnormalNumbersAreNumbers) {
  // strtod flags them with ERANGE, but they are the nearest doubles (the
  // YAML reader accepts them too).
  const auto rows = parse_filter_states(kHeader + "4e-320,-4e-320,1e-310,0,1,0\n", "states.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].x_hat(0), std::strtod("4e-320", nullptr));
  EXPECT_GT(rows[0].x_hat(0), 0.0);
  EXPECT_LT(rows[0].x_hat(1), 0.0);
  EXPECT_EQ(std::fpclassify(rows[0].x_hat(2)), FP_SUBNORMAL);
}

TEST(FilterStates, NumbersBeyondTheRangeOfDoublesAreRefused) {
  EXPECT_EQ(states_error(kHeader + "1,2,1e400,0,1,0\n"),
            "states.csv:2:5: v_hat: '1e400' is out of the range of doubles (a finite number)");
  EXPECT_EQ(states_error(kHeader + "1,2,3,nan,1,0\n"),
            "states.csv:2:7: theta_hat: NaN and infinity are not allowed (a finite number)");
}

TEST(FilterStates, ADuplicateColumnIsNamed) {
  EXPECT_EQ(states_error("x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega,x_hat\n"
                         "1,2,3,4,5,6,7\n"),
            "states.csv:1:51: x_hat: duplicate column, the same name as column 1 (each column "
            "name once)");
}

TEST(FilterStates, ColumnsCountBytesOfTheLineAsWritten) {
  // Blanks around a cell are not part of it, but they are part of the line.
  EXPECT_EQ(states_error(kHeader + "1,  2, abc ,0,1,0\n"),
            "states.csv:2:8: v_hat: 'abc' is not a number (a decimal number)");
  // A NUL byte inside a cell is not the end of the number.
  EXPECT_EQ(states_error(kHeader + std::string("1,2\0x,3,0,1,0\n", 14)),
            "states.csv:2:3: y_hat: '2\\x00x' is not a number (a decimal number)");
}

TEST(FilterStates, ControlBytesInTheFileAreEscapedInMessages) {
  const std::string cell = states_error(kHeader + "1,2,3,4,5,\x1b[2J\n");
  EXPECT_EQ(cell, "states.csv:2:11: u_perf_omega: '\\x1B[2J' is not a number (a decimal number)");
  const std::string header = states_error("a,\x1b[1m,\x1b[1m\n");
  EXPECT_EQ(header.find('\x1b'), std::string::npos) << header;
  EXPECT_NE(header.find("\\x1B[1m: duplicate column"), std::string::npos) << header;
}

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("hocbf-input-file-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

std::string read_error(const std::string& file) {
  try {
    read_filter_states(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(InputFile, ADirectoryIsNamedAsOne) {
  EXPECT_EQ(read_error(dir_.string()),
            dir_.string() +
                ":1:1: (file): is a directory, not a states file (an existing, readable file)");
}

TEST_F(InputFile, AMissingFileGivesTheReason) {
  const std::string missing = (dir_ / "missing.csv").string();
  EXPECT_EQ(read_error(missing), missing +
                                     ":1:1: (file): cannot open the states file: No such file or "
                                     "directory (an existing, readable file)");
}

TEST_F(InputFile, AFifoIsRefusedWithoutOpeningIt) {
  // Opening a FIFO with no writer would block forever.
  const std::string fifo = (dir_ / "fifo.csv").string();
  ASSERT_EQ(std::system(("mkfifo '" + fifo + "'").c_str()), 0);
  EXPECT_EQ(read_error(fifo),
            fifo +
                ":1:1: (file): the states file is not a regular file (an existing, readable "
                "file)");
}

}  // namespace
}  // namespace hocbf::io
