#pragma once
// The closed loop of one run: each control period, measure the true state
// through the sensing error model, estimate, ask the performance controller,
// filter, hold the input for the period and integrate the true state with
// CVODE. Components are built once per ClosedLoop; each step's row goes to
// a StepSink as it is produced and the summary is computed on the fly, so a
// run's memory does not grow with its length and the per-step loop does not
// allocate.
#include <memory>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/sim/step_sink.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sim {

/// Per-step solve times (us) and the run's wall time. The percentiles are
/// nearest-rank, read from a TimingHistogram: within 0.5 % of the exact value.
struct Timing {
  double filter_us_median = 0.0;
  double filter_us_p99 = 0.0;
  double mpc_us_median = 0.0;
  double mpc_us_p99 = 0.0;
  double wall_s = 0.0;
};

/// The estimator's record of a run (RunSummary::estimation; summary.yaml's
/// `estimation` block, written only when an estimator ran).
struct EstimationSummary {
  bool active = false;
  bool attacked = false;
  int alarms = 0;                       ///< steps whose NIS exceeded the detector's threshold
  int tested_steps = 0;                 ///< steps with a measurement (the detector's tests)
  double mean_nis = 0.0;                ///< over the tested steps
  double mean_nees = 0.0;               ///< over every step
  double min_eps = 0.0, max_eps = 0.0;  ///< the eps the filter used
  double max_attack_bias = 0.0, final_attack_bias = 0.0;
};

struct RunSummary {
  int steps = 0;
  double min_h = 0.0;             ///< continuous time
  double min_h_hat = 0.0;         ///< at the control steps (the estimate exists only there)
  double min_distance = 0.0;      ///< continuous time; negative inside an obstacle
  double min_distance_hat = 0.0;  ///< m, at the control steps
  bool collided = false;
  double collision_time = -1.0;       ///< s, first entry into an unsafe set (-1 when none)
  int infeasible_steps = 0;           ///< steps whose filter problem had no solution
  int filter_failed_steps = 0;        ///< steps whose filter solver failed
  int mpc_fallback_steps = 0;         ///< steps where the MPC used its previous plan
  bool reached_goal = false;          ///< final true position within controller.goal_tolerance
  double time_to_goal = -1.0;         ///< s, first step within the tolerance (-1 when never)
  double final_goal_distance = -1.0;  ///< m (-1 for a system without a planar position)
  StateVector final_state;
  EstimationSummary estimation;
  Timing timing;
};

/// A run with its rows kept in memory (ClosedLoop::run() without a sink).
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

  /// One run from the scenario's initial state; each step's row goes to SINK
  /// as it is produced. Throws RuntimeFailure on an integrator failure or a
  /// non-finite state, and Interrupted ("run abandoned at step K of N") when
  /// a stop is requested (checked every step).
  RunSummary run(StepSink& sink);
  /// The same, keeping every row in memory.
  RunResult run();

 private:
  struct Components;
  struct Timers;
  config::Scenario scenario_;
  std::unique_ptr<Components> components_;
  std::unique_ptr<Timers> timers_;
};

}  // namespace hocbf::sim
