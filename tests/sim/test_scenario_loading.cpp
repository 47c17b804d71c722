// sim::load_scenario_text: a scenario held in memory goes through the same
// reader, overrides and validation as a file, and is the same scenario.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hocbf/config/yaml_document.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

std::string paper(const std::string& name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/paper/" + name;
}

std::string load_text_error(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_text(text, name, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadScenarioText, TheFilesTextGivesTheFilesRunBitForBit) {
  const std::string file = paper("fig2_homrcbf.yaml");
  const std::vector<std::string> sets = {"simulation.duration=3", "filter.epsilon=0.5"};
  const LoadedScenario from_file = load_scenario(file, sets);
  const LoadedScenario from_text =
      load_scenario_text(config::read_text_file(file, "scenario file"), "<text>", sets);
  EXPECT_EQ(from_text.scenario.source, "<text>");
  EXPECT_EQ(from_file.scenario.source, file);
  EXPECT_EQ(from_text.scenario.filter.epsilon, 0.5);
  EXPECT_EQ(from_text.warnings, from_file.warnings);
  const RunResult a = ClosedLoop(from_file.scenario).run();
  const RunResult b = ClosedLoop(from_text.scenario).run();
  ASSERT_EQ(a.trajectory.size(), 60u);
  ASSERT_EQ(b.trajectory.size(), a.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    // Bit for bit: == on doubles, not a tolerance.
    ASSERT_TRUE(a.trajectory[k].x == b.trajectory[k].x) << "step " << k;
    ASSERT_TRUE(a.trajectory[k].u == b.trajectory[k].u) << "step " << k;
    ASSERT_EQ(a.trajectory[k].h, b.trajectory[k].h) << "step " << k;
  }
}

TEST(LoadScenarioText, ProblemsAreReportedAtTheNamesLineAndColumn) {
  EXPECT_EQ(load_text_error("filter:\n  epsilon: -1\n", "<dict>"),
            "<dict>:2:12: filter.epsilon: out of range, found '-1' (a finite number >= 0, or "
            "{from: covariance, sigma: S})");
  // An override's problem is the override's, as for a file.
  EXPECT_EQ(load_text_error("filter: {type: hocbf}\n", "<string>", {"filter.epsilon=-1"}),
            "--set:1:16: filter.epsilon: out of range, found '-1' (a finite number >= 0, or {from: "
            "covariance, sigma: S})");
  EXPECT_EQ(load_text_error("a: [1,\n", "<string>").rfind("<string>:", 0), 0u);
}

}  // namespace
}  // namespace hocbf::sim
