// Streaming trajectory.csv (the `run` command's TrajectoryWriter into an
// OutputFile) adds no allocation per step: a run of 400 steps makes as many
// C++ allocations as one of 40, like the in-memory run in
// test_closed_loop_allocation.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../support/counting_new.hpp"
#include "hocbf/io/run_output.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

long allocations_of_streamed_run(const std::string& duration) {
  const std::string file = std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml";
  const config::Scenario scenario =
      load_scenario(file, {"simulation.duration=" + duration}).scenario;
  ClosedLoop loop(scenario);
  const auto path = std::filesystem::temp_directory_path() /
                    ("hocbf-stream-alloc-" + std::to_string(::getpid()) + ".csv");
  std::filesystem::remove(path);
  io::OutputFile out = io::OutputFile::create(path.string());
  io::TrajectoryWriter writer(out, scenario.system_model());
  const long before = hocbf::testing::g_allocations.load();
  const RunSummary s = loop.run(writer);
  const long used = hocbf::testing::g_allocations.load() - before;
  out.close();
  std::filesystem::remove(path);
  EXPECT_GT(s.steps, 0);
  return used;
}

TEST(StreamingAllocation, DoesNotGrowWithTheNumberOfSteps) {
  HOCBF_SKIP_IF_SANITIZED();
  EXPECT_EQ(allocations_of_streamed_run("2"), allocations_of_streamed_run("20"));
}

}  // namespace
}  // namespace hocbf::sim
