#pragma once
// The closed loop of one run: each control period, measure the true state
// through the sensing error model, estimate, ask the performance controller,
// filter, hold the input for the period and integrate the true state with
// CVODE. Components are built once per ClosedLoop; run() allocates its
// output up front, so the per-step loop does not allocate.
#include <memory>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sim {

/// One row of trajectory.csv: the state at t and the input held over [t, t + period).
struct StepRecord {
  double t = 0.0;
  StateVector x;
  StateVector x_hat;
  InputVector u_perf;
  InputVector u;
  double h = 0.0;      ///< smallest barrier value over the barriers at x
  double h_hat = 0.0;  ///< the same at x_hat
  bool feasible = true;
  bool mpc_fallback = false;
};

struct Timing {
  double filter_us_median = 0.0;
  double filter_us_p99 = 0.0;
  double mpc_us_median = 0.0;
  double mpc_us_p99 = 0.0;
  double wall_s = 0.0;
};

struct RunSummary {
  int steps = 0;
  double min_h = 0.0;             ///< continuous time
  double min_h_hat = 0.0;         ///< at the control steps (the estimate exists only there)
  double min_distance = 0.0;      ///< continuous time; negative inside an obstacle
  double min_distance_hat = 0.0;  ///< m, at the control steps
  bool collided = false;
  double collision_time = -1.0;      ///< s, first entry into an unsafe set (-1 when none)
  int infeasible_steps = 0;          ///< steps whose filter problem had no solution
  int filter_failed_steps = 0;       ///< steps whose filter solver failed
  int mpc_fallback_steps = 0;        ///< steps where the MPC used its previous plan
  bool reached_goal = false;         ///< final true position within controller.goal_tolerance
  double time_to_goal = -1.0;        ///< s, first step within the tolerance (-1 when never)
  double final_goal_distance = -1.0;  ///< m (-1 for a system without a planar position)
  StateVector final_state;
  Timing timing;
};

struct RunResult {
  std::vector<StepRecord> trajectory;
  RunSummary summary;
};

/// Number of control steps of a scenario: floor(duration / control_period).
int step_count(const SimulationSettings& simulation);

class ClosedLoop {
 public:
  /// Builds every component of the scenario (which must be valid).
  explicit ClosedLoop(const config::Scenario& scenario);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// One run from the scenario's initial state. Throws RuntimeFailure on an
  /// integrator failure or a non-finite state.
  RunResult run();

 private:
  struct Components;
  config::Scenario scenario_;
  std::unique_ptr<Components> components_;
};

}  // namespace hocbf::sim
