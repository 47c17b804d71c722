// The factory, the go-to-goal law and the controller config checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "closed_loop.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/control/go_to_goal_controller.hpp"
#include "hocbf/control/mpc_algorithm.hpp"
#include "hocbf/control/mpc_controller.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/sim/scenario_loading.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "recommended_weights.hpp"

namespace hocbf::control {
namespace {

TEST(MakePerformanceController, SelectsByType) {
  config::Scenario scenario = testing::paper_scenario();
  auto mpc = hocbf::systems::make_performance_controller(scenario);
  EXPECT_NE(dynamic_cast<MpcController*>(mpc.get()), nullptr);
  scenario.controller.type = config::ControllerType::kGoToGoal;
  auto simple = hocbf::systems::make_performance_controller(scenario);
  EXPECT_NE(dynamic_cast<GoToGoalController*>(simple.get()), nullptr);
}

TEST(GoToGoal, ReachesTheGoalWithInputsInTheBox) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.type = config::ControllerType::kGoToGoal;
  for (const State& start :
       {State(0.0, 0.0, 2.0, M_PI / 4), State(0.0, 0.0, 0.0, -2.0), State(30.0, 0.0, 3.0, 7.0)}) {
    auto controller = hocbf::systems::make_performance_controller(scenario);
    const auto samples = testing::run_closed_loop(*controller, start, 40.0);
    for (const auto& s : samples) {
      EXPECT_TRUE((s.u.array() >= scenario.input_bounds.lo.array()).all());
      EXPECT_TRUE((s.u.array() <= scenario.input_bounds.hi.array()).all());
    }
    EXPECT_LT((samples.back().x.head<2>() - scenario.controller.goal).norm(), 0.5)
        << "start " << start.transpose();
    EXPECT_LT(std::abs(samples.back().x(2)), 0.1);
  }
}

TEST(GoToGoal, HeadingErrorIsWrapped) {
  config::Scenario scenario = testing::paper_scenario();
  scenario.controller.type = config::ControllerType::kGoToGoal;
  auto controller = hocbf::systems::make_performance_controller(scenario);
  // Goal straight ahead at theta = pi/4 and at pi/4 + 10 pi: no turn either way.
  const Input a = controller->compute(0.0, State(0.0, 0.0, 1.0, M_PI / 4)).u;
  const Input b = controller->compute(0.0, State(0.0, 0.0, 1.0, M_PI / 4 + 10 * M_PI)).u;
  EXPECT_NEAR(a(1), 0.0, 1e-9);
  EXPECT_NEAR(b(1), 0.0, 1e-9);
  // Heading just below -pi, goal just above +pi: 0.015 rad clockwise, not the
  // 2 pi - 0.015 rad long way round (which would saturate omega at +1).
  scenario.controller.goal = Vec2(-20.0, 0.1);
  auto seam = hocbf::systems::make_performance_controller(scenario);
  const double omega = seam->compute(0.0, State(0.0, 0.0, 1.0, -M_PI + 0.01)).u(1);
  EXPECT_LT(omega, 0.0);
  EXPECT_GT(omega, -0.05);
}

TEST(MpcAlgorithmNames, OnlyLocalGradientAlgorithmsWithBounds) {
  for (const char* ok :
       {"LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LD_LBFGS", "LD_TNEWTON_PRECOND_RESTART", "LD_VAR2"}) {
    EXPECT_TRUE(is_supported_mpc_algorithm(ok)) << ok;
  }
  for (const char* bad : {"LN_COBYLA", "LN_BOBYQA", "GN_DIRECT", "GD_STOGO", "LD_AUGLAG",
                          "G_MLSL_LDS", "ld_slsqp", "", "SLSQP"}) {
    EXPECT_FALSE(is_supported_mpc_algorithm(bad)) << bad;
  }
}

TEST(ValidateController, NamesTheOffendingKeys) {
  config::Scenario scenario = testing::paper_scenario();
  config::Diagnostics ok;
  hocbf::systems::validate_controller(scenario, ok);
  EXPECT_TRUE(ok.ok());

  scenario.controller.algorithm = "LN_NELDERMEAD";
  scenario.controller.horizon = 0;
  scenario.controller.weights.rate[0] = -1.0;
  scenario.controller.max_time = 0.0;
  config::Diagnostics d;
  hocbf::systems::validate_controller(scenario, d);
  std::vector<std::string> paths;
  for (const auto& e : d.errors()) paths.push_back(e.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"controller.algorithm", "controller.horizon",
                                             "controller.max_time", "controller.weights.rate_a"}));
}

// Issue 22, A5: LD_SLSQP at horizon 1000 (2,000 variables) ran one solve for
// 19 s with max_time 1 s. A dense algorithm's horizon x inputs is bounded
// (kDenseMpcMaxVariables = 400), at controller.horizon, where validation
// happens; the limited-memory algorithms and box_ddp keep 1..1000.
TEST(ValidateController, BoundsTheDenseAlgorithmsHorizon) {
  const auto errors = [](const std::string& algorithm, int horizon) {
    config::Scenario scenario = testing::paper_scenario();  // the unicycle: 2 inputs
    scenario.controller.algorithm = algorithm;
    scenario.controller.horizon = horizon;
    config::Diagnostics d;
    hocbf::systems::validate_controller(scenario, d);
    std::vector<std::string> out;
    for (const auto& e : d.errors()) out.push_back(e.path + ": " + e.what);
    return out;
  };
  EXPECT_TRUE(errors("LD_SLSQP", 200).empty());
  const auto refused = errors("LD_SLSQP", 201);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind("controller.horizon: horizon 201 x 2 inputs = 402 variables", 0), 0u)
      << refused[0];
  EXPECT_EQ(errors("LD_SLSQP", 1000).size(), 1u);
  for (const char* limited_memory : {"box_ddp", "LD_LBFGS", "LD_MMA", "LD_VAR2", "LD_TNEWTON"}) {
    EXPECT_TRUE(errors(limited_memory, 1000).empty()) << limited_memory;
  }
  EXPECT_TRUE(is_dense_mpc_algorithm("LD_SLSQP"));
  EXPECT_FALSE(is_dense_mpc_algorithm("LD_LBFGS"));
  // One input (acc): 400 steps.
  EXPECT_EQ(dense_horizon_problem("LD_SLSQP", 400, 1), "");
  EXPECT_NE(dense_horizon_problem("LD_SLSQP", 401, 1), "");
  // The command, through the scenario's validation: exit 2 at the key.
  try {
    sim::load_scenario(
        std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml",
        {"controller.horizon=1000", "controller.algorithm=LD_SLSQP", "simulation.duration=0.05"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set:1:20: controller.horizon: horizon 1000 x 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hocbf::control
