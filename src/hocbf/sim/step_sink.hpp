#pragma once
// The rows of a run as they are produced: ClosedLoop::run hands each control
// step's record to a StepSink, so a run never holds its trajectory. The
// command line's sink writes trajectory.csv as it goes (io::TrajectoryWriter);
// tests and library users collect the rows in memory (CollectingSink).
#include <cstddef>
#include <limits>
#include <vector>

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
  /// With an estimator (estimator.type ekf or ukf) only: trajectory.csv has
  /// their columns when `estimated` is set (README, "Outputs").
  bool estimated = false;
  bool attacked = false;  ///< sensing.attack is configured (the attack_bias column)
  double nis = std::numeric_limits<double>::quiet_NaN();  ///< NaN when nothing was measured
  bool alarm = false;
  double nees = 0.0;
  double cov_trace = 0.0;  ///< of the covariance over filter.error_components
  double eps = 0.0;        ///< the eps the filter used
  double attack_bias = 0.0;
};

class StepSink {
 public:
  virtual ~StepSink() = default;
  /// Called once before the first step with the run's number of steps.
  virtual void begin(int steps) { (void)steps; }
  /// Called once per control step, in order. Called from the per-step loop,
  /// so it should not allocate (reserve in begin()).
  virtual void on_step(const StepRecord& row) = 0;
};

/// Keeps every row in memory (reserved up front in begin()).
class CollectingSink : public StepSink {
 public:
  void begin(int steps) override {
    rows.clear();
    rows.reserve(static_cast<std::size_t>(steps));
  }
  void on_step(const StepRecord& row) override { rows.push_back(row); }
  std::vector<StepRecord> rows;
};

}  // namespace hocbf::sim
