// Sweep planning: grid order, seeds from the run index, shards, and
// validation of every run before any starts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "hocbf/errors.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace hocbf::sweep {
namespace {

class SweepPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hocbf-sweep-plan-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "scenarios");
    write("scenarios/base.yaml",
          "initial_state: {x: 0, y: 10, v: 2, theta: 0}\n"
          "simulation: {duration: 1, control_period: 0.05}\n"
          "obstacles:\n  - {center: [10, 12], radius: 2}\n"
          "controller: {type: go_to_goal, goal: [20, 10]}\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(SweepPlanTest, CartesianProductLastKeyFastestTimesSeeds) {
  const std::string file = write("s.yaml",
                                 "base: scenarios/base.yaml\n"
                                 "grid:\n  filter.class_k.penalty: [1, 2, 3]\n"
                                 "  obstacles.0.radius: [1.5, 2.5]\n"
                                 "seeds: 2\nseed: 7\n");
  const SweepPlan plan = plan_sweep(read_sweep_file(file));
  ASSERT_EQ(plan.runs.size(), 12u);
  // run r: point r / 2, the last key varying fastest.
  EXPECT_EQ(plan.runs[0].values, (std::vector<std::string>{"1", "1.5"}));
  EXPECT_EQ(plan.runs[1].values, (std::vector<std::string>{"1", "1.5"}));
  EXPECT_EQ(plan.runs[2].values, (std::vector<std::string>{"1", "2.5"}));
  EXPECT_EQ(plan.runs[11].values, (std::vector<std::string>{"3", "2.5"}));
  EXPECT_EQ(plan.runs[5].scenario.filter.class_k.penalty, std::vector<double>{2.0});
  EXPECT_EQ(plan.runs[5].scenario.obstacles[0].radius, 1.5);  // point 2 = (2, 1.5)
  std::set<std::uint64_t> seeds;
  for (const auto& r : plan.runs) {
    EXPECT_EQ(r.seed, run_seed(7, r.index));
    EXPECT_EQ(r.scenario.sensing.seed, r.seed);
    seeds.insert(r.seed);
  }
  EXPECT_EQ(seeds.size(), plan.runs.size()) << "replicates must differ in seed";
}

TEST_F(SweepPlanTest, SeedDependsOnlyOnMasterSeedAndIndex) {
  EXPECT_EQ(run_seed(1, 5), run_seed(1, 5));
  EXPECT_NE(run_seed(1, 5), run_seed(1, 6));
  EXPECT_NE(run_seed(1, 5), run_seed(2, 5));
}

TEST_F(SweepPlanTest, ShardsAreContiguousAndCoverEveryRunOnce) {
  for (int total : {0, 1, 7, 100, 501}) {
    for (int shards : {1, 2, 3, 8}) {
      int expected = 0;
      for (int i = 0; i < shards; ++i) {
        const auto [b, e] = shard_range(total, i, shards);
        EXPECT_EQ(b, expected);
        EXPECT_LE(b, e);
        expected = e;
      }
      EXPECT_EQ(expected, total);
    }
  }
}

TEST_F(SweepPlanTest, BadGridValueFailsUpFrontAtTheGridKey) {
  const std::string file = write("s.yaml",
                                 "base: scenarios/base.yaml\n"
                                 "grid:\n  obstacles.0.radius: [1, -1]\n");
  try {
    plan_sweep(read_sweep_file(file));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file + ":3:3: obstacles.0.radius: out of range"), std::string::npos) << m;
  }
}

TEST_F(SweepPlanTest, BadGridKeyFailsUpFront) {
  const std::string file =
      write("s.yaml", "base: scenarios/base.yaml\ngrid:\n  filter.epsilno: [1]\n");
  try {
    plan_sweep(read_sweep_file(file));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("filter.epsilno: unknown key"), std::string::npos)
        << e.what();
  }
}

TEST_F(SweepPlanTest, SweepFileErrorsNameTheKey) {
  EXPECT_THROW(read_sweep_file(write("a.yaml", "grid: {}\n")), InputError);  // no base
  try {
    read_sweep_file(write("b.yaml", "base: scenarios/base.yaml\nseedz: 3\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.yaml:2:1: seedz: unknown key"), std::string::npos)
        << e.what();
  }
  try {
    read_sweep_file(write("c.yaml", "base: scenarios/base.yaml\ngrid:\n  filter.epsilon: 3\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid.filter.epsilon: expected a non-empty list"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_sweep_file(write("d.yaml", "base: scenarios/base.yaml\nseeds: 0\n")),
               InputError);
  EXPECT_THROW(plan_sweep(read_sweep_file(write("e.yaml", "base: nowhere.yaml\n"))), InputError);
}

TEST_F(SweepPlanTest, FixedSetAppliesToEveryRun) {
  const std::string file = write("s.yaml",
                                 "base: scenarios/base.yaml\n"
                                 "set: {sensing.error: {type: random_bias, magnitude: 1}}\n"
                                 "seeds: 3\n");
  const SweepPlan plan = plan_sweep(read_sweep_file(file));
  ASSERT_EQ(plan.runs.size(), 3u);
  for (const auto& r : plan.runs) {
    EXPECT_EQ(r.scenario.sensing.type, config::SensingErrorType::kRandomBias);
    EXPECT_EQ(r.scenario.sensing.magnitude, 1.0);
  }
}

}  // namespace
}  // namespace hocbf::sweep
