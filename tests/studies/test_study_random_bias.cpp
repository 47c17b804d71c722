// A small version of the random_bias study (configs/studies/random_bias.yaml:
// Fig. 2 with a constant bias of norm 1 m in a random direction, hocbf and
// ho-mr-cbf) with 20 seeds instead of 500, run through `hocbf-sim sweep`,
// checking the expectation of issue 6: the HO-MR-CBF, whose eps = 1 covers the
// error, never collides; the plain HOCBF does in some runs.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"

namespace hocbf::testing {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

struct Tally {
  int runs = 0, collisions = 0, failed = 0;
};

TEST(StudyRandomBias, HoMrCbfNeverCollidesHocbfDoes) {
  const auto dir = fresh_dir("study-random-bias");
  // The committed study file, with fewer seeds and its base made absolute.
  std::string sweep =
      read_text(std::string(HOCBF_SOURCE_DIR) + "/configs/studies/random_bias.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = sweep.find(from);
    ASSERT_NE(at, std::string::npos) << "configs/studies/random_bias.yaml has no '" << from << "'";
    sweep.replace(at, from.size(), to);
  };
  replace("seeds: 500", "seeds: 20");
  replace("base: ../paper/", std::string("base: ") + HOCBF_SOURCE_DIR + "/configs/paper/");
  write_text(dir / "study.yaml", sweep);

  const CliResult r = run_cli("sweep study.yaml -o out -j 2 -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream csv(read_text(dir / "out/sweep.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = static_cast<int>(i);
  ASSERT_TRUE(col.count("filter.type") && col.count("collided") && col.count("error")) << line;

  std::map<std::string, Tally> by_filter;
  while (std::getline(csv, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    Tally& t = by_filter[cells[static_cast<std::size_t>(col["filter.type"])]];
    ++t.runs;
    t.collisions += cells[static_cast<std::size_t>(col["collided"])] == "1";
    t.failed += !cells[static_cast<std::size_t>(col["error"])].empty();
  }
  ASSERT_EQ(by_filter.size(), 2u);
  const Tally robust = by_filter["ho-mr-cbf"], nominal = by_filter["hocbf"];
  EXPECT_EQ(robust.runs, 20);
  EXPECT_EQ(nominal.runs, 20);
  EXPECT_EQ(robust.failed + nominal.failed, 0);
  EXPECT_EQ(robust.collisions, 0) << "the HO-MR-CBF collided with an error within its eps";
  EXPECT_GT(nominal.collisions, 0) << "the plain HOCBF never collided under a 1 m bias";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::testing
