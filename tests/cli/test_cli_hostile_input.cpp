// The command line against inputs a hostile or careless user gives: each
// command ends (under a timeout, so a hang fails the test instead of blocking
// the suite), exits 2 with one line a problem, or 1 with the OS's reason.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_runner.hpp"

namespace hocbf::testing {
namespace {

const char* kHostileScenario = R"(initial_state: {x: 0, y: 10, v: 2, theta: 0}
simulation: {duration: 1, control_period: 0.05}
obstacles:
  - {center: [10, 12], radius: 2}
controller: {type: go_to_goal, goal: [20, 10]}
filter: {type: hocbf}
)";
const char* kStatesHeader = "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega\n";

class CliHostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "s.yaml", kHostileScenario);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // `hocbf-sim ARGS` under `timeout`: exit code 124 means it hung.
  CliResult run(const std::string& args, const std::string& prefix = "") {
    return run_cli_command(prefix + "timeout -k 2 20 '" + std::string(HOCBF_CLI) + "' " + args);
  }
  CliResult run_cli_command(const std::string& command) {
    const auto out = dir_ / "cli.stdout";
    const auto err = dir_ / "cli.stderr";
    const std::string full = "cd '" + dir_.string() + "' && " + command + " >'" + out.string() +
                             "' 2>'" + err.string() + "'";
    const int status = std::system(full.c_str());
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
  }
  // Bad input: exit 2 (not 124, a hang), exactly one line, nothing on stdout.
  std::string expect_one_line(const std::string& args) {
    const CliResult r = run(args);
    EXPECT_NE(r.exit_code, 124) << "hocbf-sim " << args << " hung";
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    return r.err;
  }
  std::filesystem::path dir_;
};

TEST_F(CliHostileInput, AOneByteCommaDoesNotHangAnyYamlRead) {
  write_text(dir_ / "c.yaml", ",");
  EXPECT_EQ(expect_one_line("validate c.yaml"),
            "c.yaml:1:1: (document): malformed YAML: unexpected ',' (a YAML mapping)\n");
  EXPECT_NE(expect_one_line("validate s.yaml --set 'filter.epsilon=,'")
                .find("--set:1:16: filter.epsilon: the value ',' is not valid YAML"),
            std::string::npos);
  EXPECT_NE(expect_one_line("validate s.yaml --set 'filter.epsilon=[1],'")
                .find("--set:1:16: filter.epsilon: the value '[1],' is not valid YAML"),
            std::string::npos);
  write_text(dir_ / "sweep.yaml", ",");
  EXPECT_EQ(expect_one_line("sweep sweep.yaml -o out"),
            "sweep.yaml:1:1: (document): malformed YAML: unexpected ',' (a YAML mapping)\n");
  // A comma as a grid value becomes an override of each run.
  write_text(dir_ / "grid.yaml", "base: s.yaml\ngrid:\n  filter.epsilon: [\",\"]\n");
  EXPECT_NE(expect_one_line("sweep grid.yaml -o out").find("grid.yaml:3:3: filter.epsilon"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(CliHostileInput, QuotedNewlinesAndControlBytesAreEscaped) {
  write_text(dir_ / "n.yaml", "filter: {type: \"ho\\ncbf\"}\n");
  EXPECT_EQ(
      expect_one_line("validate n.yaml"),
      "n.yaml:1:16: filter.type: unknown value the quoted string 'ho\\ncbf' (one of none, cbf, "
      "hocbf, mr-cbf, ho-mr-cbf, inflated, issf, tissf, rcbf, trcbf)\n");
  // So may an override's value, and its key (a real newline in the argument).
  const std::string set = expect_one_line("validate s.yaml --set 'filter.type=\"a\\nb\"'");
  EXPECT_NE(set.find("unknown value the quoted string 'a\\nb'"), std::string::npos) << set;
  const std::string key = expect_one_line("validate s.yaml --set \"$(printf 'filter.ty\\npe=1')\"");
  EXPECT_NE(key.find("filter.ty\\npe: unknown key"), std::string::npos) << key;
  // A terminal escape in a --states cell is not sent to the terminal.
  write_text(dir_ / "in.csv", std::string(kStatesHeader) + "0,10,2,0,1,\x1b[2J\n");
  const std::string cell = expect_one_line("filter s.yaml --states in.csv -o out.csv");
  EXPECT_EQ(cell.find('\x1b'), std::string::npos) << cell;
  EXPECT_NE(cell.find("'\\x1B[2J' is not a number"), std::string::npos) << cell;
  // A file name with a newline.
  EXPECT_EQ(expect_one_line("validate \"$(printf 'no\\nsuch.yaml')\"").find("no\\nsuch.yaml:1:1: "),
            0u);
}

TEST_F(CliHostileInput, StatesFromASpreadsheet) {
  // A UTF-8 byte order mark and a subnormal number are read as written.
  write_text(dir_ / "bom.csv", "\xEF\xBB\xBF" + std::string(kStatesHeader) + "4e-320,10,2,0,1,0\n");
  write_text(dir_ / "plain.csv", std::string(kStatesHeader) + "4e-320,10,2,0,1,0\n");
  const CliResult bom = run("filter s.yaml --states bom.csv -o bom-out.csv");
  ASSERT_EQ(bom.exit_code, 0) << bom.err;
  const CliResult plain = run("filter s.yaml --states plain.csv -o plain-out.csv");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::string out = read_text(dir_ / "bom-out.csv");
  EXPECT_EQ(out, read_text(dir_ / "plain-out.csv"));
  EXPECT_EQ(out.find("\n3.99995546873e-320,10,2,0,1,0,"), out.find('\n')) << out;
  // A duplicate column is refused by name; a directory is called one.
  write_text(dir_ / "dup.csv",
             "x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega,y_hat\n"
             "0,10,2,0,1,0,5\n");
  EXPECT_EQ(expect_one_line("filter s.yaml --states dup.csv -o out.csv"),
            "dup.csv:1:51: y_hat: duplicate column, the same name as column 2 (each column name "
            "once)\n");
  std::filesystem::create_directories(dir_ / "states.csv");
  EXPECT_EQ(expect_one_line("filter s.yaml --states states.csv -o out.csv"),
            "states.csv:1:1: (file): is a directory, not a states file (an existing, readable "
            "file)\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out.csv"));
}

TEST_F(CliHostileInput, WriteFailuresNameTheOsReason) {
  // The output file is an existing folder: the final rename fails.
  std::filesystem::create_directories(dir_ / "taken" / "inside");
  write_text(dir_ / "in.csv", std::string(kStatesHeader) + "0,10,2,0,1,0\n");
  CliResult r = run("filter s.yaml --states in.csv -o taken");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("hocbf-sim: failure: cannot rename"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("taken: Is a directory"), std::string::npos) << r.err;
  // A file size limit of one block (with SIGXFSZ ignored, so write() fails
  // with EFBIG instead of killing the process): the outputs do not fit.
  r = run("run s.yaml -q -o out", "ulimit -f 1; trap '' XFSZ; ");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // The outputs are written in a staging folder beside out (committed as a unit).
  EXPECT_NE(r.err.find("hocbf-sim: failure: cannot write ./.out.hocbf-staging-"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(": File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "trajectory.csv"));
}

}  // namespace
}  // namespace hocbf::testing
