// Closed-loop behaviour of the whole pipeline (sensing, MPC, filter, CVODE):
// the safety guarantee with perfect sensing, the MPC's own behaviour, the
// input box, and the MPC's prediction model against CVODE.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf {
namespace {

std::string paper(const std::string& name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/paper/" + name;
}

sim::RunResult run(const std::vector<std::string>& sets) {
  const sim::LoadedScenario loaded = sim::load_scenario(paper("fig2_homrcbf.yaml"), sets);
  sim::ClosedLoop loop(loaded.scenario);
  return loop.run();
}

// Starts and goals that make the MPC's path cross the obstacle in different ways,
// including head-on.
const std::vector<std::vector<std::string>> kEncounters = {
    {},
    {"controller.goal=[20, 12]", "initial_state.y=12"},  // head-on
    {"controller.goal=[20, 14]", "initial_state={x: 0, y: 14, v: 3, theta: 0}"},
    {"controller.goal=[10, 25]", "initial_state={x: 9, y: 0, v: 2, theta: 1.5}"},
};

TEST(ClosedLoopSafety, HocbfAndHoMrCbfKeepHNonNegativeAtAndBetweenStepsWithPerfectSensing) {
  for (const char* type : {"hocbf", "ho-mr-cbf"}) {
    for (auto sets : kEncounters) {
      sets.push_back("sensing.error={type: none}");
      sets.push_back(std::string("filter.type=") + type);
      const sim::RunResult r = run(sets);
      // min_h is over continuous time (CVODE root finding on dh/dt).
      EXPECT_GE(r.summary.min_h, 0.0) << type << " " << sets[0];
      EXPECT_FALSE(r.summary.collided) << type << " " << sets[0];
      for (const auto& row : r.trajectory) ASSERT_GE(row.h, 0.0) << type << " t=" << row.t;
      EXPECT_EQ(r.summary.infeasible_steps, 0) << type << " " << sets[0];
    }
  }
}

TEST(ClosedLoopSafety, TwoObstaclesOneBarrierEach) {
  const std::string file = std::string(HOCBF_SOURCE_DIR) + "/configs/examples/two_obstacles.yaml";
  const auto summary = [&](const std::vector<std::string>& sets) {
    sim::ClosedLoop loop(sim::load_scenario(file, sets).scenario);
    return loop.run().summary;
  };
  // The bias (norm 0.5) is within the eps = 0.5 the HO-MR-CBF assumes.
  const sim::RunSummary robust = summary({});
  EXPECT_FALSE(robust.collided);
  EXPECT_GE(robust.min_distance_hat, 0.5);
  EXPECT_EQ(robust.infeasible_steps, 0);
  EXPECT_TRUE(summary({"filter.type=hocbf"}).collided);
  const sim::RunSummary perfect = summary({"filter.type=hocbf", "sensing.error={type: none}"});
  EXPECT_GE(perfect.min_h, 0.0);
  EXPECT_TRUE(summary({"filter.type=none"}).collided);
}

TEST(ClosedLoopMpc, WithoutObstacleOrFilterReachesTheGoalAndSettles) {
  const sim::RunResult r = run(
      {"obstacles=[]", "filter.type=none", "sensing.error={type: none}", "simulation.duration=25"});
  EXPECT_TRUE(r.summary.reached_goal);
  EXPECT_LT(r.summary.final_goal_distance, 0.05);
  ASSERT_GE(r.summary.time_to_goal, 0.0);
  // Once within 0.5 m it stays there, and the speed dies out without reversing sign twice.
  const Vec2 goal(20.0, 13.0);
  int sign_changes = 0;
  double last_v = 0.0;
  for (const auto& row : r.trajectory) {
    if (row.t >= r.summary.time_to_goal) {
      EXPECT_LE((row.x.head<2>() - goal).norm(), 0.5) << "t=" << row.t;
      if (last_v != 0.0 && row.x(2) * last_v < 0.0) ++sign_changes;
      if (row.x(2) != 0.0) last_v = row.x(2);
    }
  }
  EXPECT_LE(sign_changes, 1);
  EXPECT_LT(std::abs(r.summary.final_state(2)), 0.05);
  EXPECT_EQ(r.summary.mpc_fallback_steps, 0);
}

TEST(ClosedLoopMpc, IsSafetyAgnosticWithoutAFilter) {
  const sim::RunResult r = run({"filter.type=none", "sensing.error={type: none}"});
  EXPECT_TRUE(r.summary.collided);
  EXPECT_LT(r.summary.min_distance, -0.3);
}

TEST(ClosedLoopMpc, InputsStayInTheBox) {
  for (const char* type : {"none", "hocbf", "ho-mr-cbf"}) {
    const sim::RunResult r =
        run({std::string("filter.type=") + type, "input_bounds={a: [-2, 1], omega: [-0.4, 0.6]}"});
    for (const auto& row : r.trajectory) {
      for (const hocbf::InputVector* u : {&row.u, &row.u_perf}) {
        ASSERT_GE((*u)(0), -2.0) << type << " t=" << row.t;
        ASSERT_LE((*u)(0), 1.0) << type << " t=" << row.t;
        ASSERT_GE((*u)(1), -0.4) << type << " t=" << row.t;
        ASSERT_LE((*u)(1), 0.6) << type << " t=" << row.t;
      }
    }
  }
}

TEST(MpcModel, Rk4PredictionAgreesWithCvode) {
  // The MPC's discretisation (RK4, 0.1 s steps) against CVODE on the same
  // piecewise-constant inputs: the error of a fourth-order method with
  // h = 0.1 s over 2 s is well below a millimetre here.
  config::SimulationConfig sim;
  sim.rel_tol = 1e-11;
  sim.abs_tol = 1e-12;
  sim::CvodeIntegrator cvode(sim, hocbf::testing::unicycle(), {});
  State x_rk4(0.0, 0.0, 2.0, 0.3);
  State x_cvode = x_rk4;
  const double dt = 0.1;
  for (int k = 0; k < 20; ++k) {
    const Input u(std::sin(0.7 * k) * 3.0, std::cos(0.4 * k) * 0.9);
    x_rk4 = control::rk4_step<double>(x_rk4, u, dt);
    x_cvode = cvode.advance(k * dt, (k + 1) * dt, x_cvode, u).x_end;
  }
  EXPECT_LT((x_rk4 - x_cvode).norm(), 1e-4) << (x_rk4 - x_cvode).transpose();
  EXPECT_GT((x_rk4 - State(0.0, 0.0, 2.0, 0.3)).norm(), 1.0);  // it did move
}

}  // namespace
}  // namespace hocbf
