#pragma once
// trajectory.csv and summary.yaml of a run (README, "Outputs").
#include <string>

#include "hocbf/config/scenario.hpp"
#include "hocbf/io/output_file.hpp"
#include "hocbf/sim/closed_loop.hpp"

namespace hocbf::io {

/// The header of trajectory.csv for SYSTEM, without a newline: t, the states,
/// the states with _hat, u_perf_<input>, u_<input>, h, h_hat, feasible,
/// mpc_fallback (the unicycle: t,x,y,v,theta,x_hat,y_hat,v_hat,theta_hat,
/// u_perf_a,u_perf_omega,u_a,u_omega,h,h_hat,feasible,mpc_fallback).
std::string trajectory_header(const model::System& system);
/// Room for one row of trajectory.csv of any registered system.
constexpr int kTrajectoryRowBuffer = (1 + 2 * kMaxStateDim + 2 * kMaxInputDim + 2) * 32 + 4;
/// Writes ROW as one line of trajectory.csv (with newline) into OUT
/// (kTrajectoryRowBuffer chars) without allocating; returns its length.
int format_trajectory_row(char* out, const sim::StepRecord& row);
/// trajectory.csv: header, then one row per control step.
std::string trajectory_csv(const sim::RunResult& result, const model::System& system);

/// Streams trajectory.csv into FILE as the run produces it: the header on
/// begin(), a line per step (no allocation per step).
class TrajectoryWriter : public sim::StepSink {
 public:
  TrajectoryWriter(OutputFile& file, const model::System& system)
      : file_(file), header_(trajectory_header(system)) {}
  void begin(int steps) override;
  void on_step(const sim::StepRecord& row) override;

 private:
  OutputFile& file_;
  std::string header_;
};
/// summary.yaml of a run. SCENARIO adds a `scenario` block (filter, epsilon,
/// obstacles, goal) so that plots and readers need not re-read the scenario.
std::string summary_yaml(const sim::RunSummary& summary, const config::Scenario& scenario);

}  // namespace hocbf::io
