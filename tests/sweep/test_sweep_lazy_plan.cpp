// Lazy planning (issue 9, finding 7): each distinct grid point is validated
// once whatever the seeds, runs are expanded on demand with the seeds and
// values the documented order gives, the first bad point is reported
// whatever the thread count, and a size over the cap is refused at its key.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "hocbf/errors.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sweep/sweep_plan.hpp"

namespace hocbf::sweep {
namespace {

class LazyPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hocbf-lazy-plan-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    write("base.yaml",
          "initial_state: {x: 0, y: 10, v: 2, theta: 0}\n"
          "simulation: {duration: 1, control_period: 0.05}\n"
          "obstacles:\n  - {center: [10, 12], radius: 2}\n"
          "sensing: {error: {type: random_bias, magnitude: 1}}\n"
          "controller: {type: go_to_goal, goal: [20, 10]}\n"
          "filter: {type: hocbf}\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

struct Counted {
  std::mutex mutex;
  std::size_t calls = 0, last_done = 0, total = 0;
  PlanOptions options(int threads) {
    PlanOptions o;
    o.threads = threads;
    o.progress = [this](std::size_t done, std::size_t all) {
      std::lock_guard<std::mutex> lock(mutex);
      ++calls;
      last_done = std::max(last_done, done);
      total = all;
    };
    return o;
  }
};

TEST_F(LazyPlanTest, TenMillionRunsOfOnePointAreOneCheck) {
  Counted counted;
  const SweepPlan plan =
      plan_sweep(read_sweep_file(write("s.yaml", "base: base.yaml\nseeds: 10000000\nseed: 3\n")),
                 counted.options(2));
  EXPECT_EQ(counted.calls, 1u);
  EXPECT_EQ(counted.total, 1u);
  ASSERT_EQ(plan.runs.size(), 10000000u);
  const PlannedRun last = plan.runs[9999999];
  EXPECT_EQ(last.index, 9999999);
  EXPECT_EQ(last.seed, run_seed(3, 9999999));
  EXPECT_EQ(last.scenario.sensing.seed, last.seed);
}

TEST_F(LazyPlanTest, EachDistinctGridPointIsCheckedOnce) {
  Counted counted;
  const SweepPlan plan = plan_sweep(
      read_sweep_file(write("s.yaml",
                            "base: base.yaml\ngrid:\n  filter.class_k.penalty: [1, 2, 3]\n"
                            "  obstacles.0.radius: [1.5, 2.5]\nseeds: 50\n")),
      counted.options(3));
  EXPECT_EQ(plan.points, 6u);
  EXPECT_EQ(plan.runs.size(), 300u);
  EXPECT_EQ(counted.calls, 6u);
  EXPECT_EQ(counted.last_done, 6u);
  // Run r is point r / 50, the last key fastest: run 199 is point 3 = (2, 2.5).
  EXPECT_EQ(plan.runs.values(199), (std::vector<std::string>{"2", "2.5"}));
  EXPECT_EQ(plan.runs[199].scenario.obstacles[0].radius, 2.5);
}

TEST_F(LazyPlanTest, ASensingSeedGridKeyMakesEachValueItsOwnPoint) {
  Counted counted;
  const SweepPlan plan =
      plan_sweep(read_sweep_file(write("s.yaml",
                                       "base: base.yaml\ngrid: {sensing.seed: [11, 12, 13]}\n"
                                       "seeds: 2\n")),
                 counted.options(1));
  EXPECT_EQ(counted.calls, 3u);
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    EXPECT_EQ(plan.runs[r].seed, 11 + r / 2) << r;
    // The fast path of a worker (same point as its previous run) agrees.
    if (r > 0) {
      const PlannedRun previous = plan.runs[r - 1];
      EXPECT_EQ(plan.runs.at(r, &previous).seed, plan.runs[r].seed) << r;
    }
  }
}

TEST_F(LazyPlanTest, AWorkersShortcutGivesTheFullExpansionsRun) {
  const SweepPlan plan = plan_sweep(read_sweep_file(
      write("s.yaml", "base: base.yaml\ngrid: {filter.epsilon: [0.5, 1]}\nseeds: 4\nseed: 8\n")));
  for (std::size_t r = 1; r < plan.runs.size(); ++r) {
    const PlannedRun previous = plan.runs[r - 1];
    const PlannedRun fast = plan.runs.at(r, &previous);
    const PlannedRun full = plan.runs[r];
    EXPECT_EQ(fast.index, full.index);
    EXPECT_EQ(fast.seed, full.seed);
    EXPECT_EQ(fast.values, full.values);
    EXPECT_EQ(fast.scenario.sensing.seed, full.scenario.sensing.seed);
    EXPECT_EQ(fast.scenario.filter.epsilon, full.scenario.filter.epsilon);
    // The same run: the same summary to the bit.
    sim::ClosedLoop a(fast.scenario), b(full.scenario);
    const sim::RunSummary sa = a.run().summary, sb = b.run().summary;
    EXPECT_EQ(sa.min_h, sb.min_h) << r;
    EXPECT_EQ(sa.min_distance_hat, sb.min_distance_hat) << r;
    EXPECT_EQ(sa.final_state, sb.final_state) << r;
  }
}

TEST_F(LazyPlanTest, FirstBadPointInRunOrderWhateverTheThreads) {
  const std::string file =
      write("s.yaml", "base: base.yaml\ngrid:\n  obstacles.0.radius: [1, 2, 3, -1, 4, -2, 5]\n");
  std::string messages[2];
  int i = 0;
  for (int threads : {1, 4}) {
    try {
      Counted counted;
      plan_sweep(read_sweep_file(file), counted.options(threads));
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      messages[i++] = e.what();
    }
  }
  EXPECT_EQ(messages[0], messages[1]);
  EXPECT_NE(messages[0].find(file + ":3:3: obstacles.0.radius: out of range, found '-1'"),
            std::string::npos)
      << messages[0];
}

TEST_F(LazyPlanTest, ASizeOverTheCapIsRefusedWhereItPassesIt) {
  std::string grid = "base: base.yaml\ngrid:\n";
  for (int k = 0; k < 64; ++k) grid += "  key" + std::to_string(k) + ": [1, 2]\n";
  try {
    plan_sweep(read_sweep_file(write("wide.yaml", grid)));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "wide.yaml").string() +
                  ":26:3: grid.key23: with this key the grid has more than 10^7 points (a sweep "
                  "has at most 10^7 runs, grid points x seeds)");
  }
}

TEST_F(LazyPlanTest, AStopRequestAbandonsPlanning) {
  const std::string file =
      write("s.yaml", "base: base.yaml\ngrid:\n  obstacles.0.radius: [1, 2, 3]\n");
  request_stop(SIGINT);
  EXPECT_THROW(plan_sweep(read_sweep_file(file)), Interrupted);
  clear_stop();
  EXPECT_EQ(plan_sweep(read_sweep_file(file)).runs.size(), 3u);
}

}  // namespace
}  // namespace hocbf::sweep
