#pragma once
// trajectory.csv and summary.yaml of a run (README, "Outputs").
#include <string>

#include "hocbf/config/scenario.hpp"
#include "hocbf/io/output_file.hpp"
#include "hocbf/sim/closed_loop.hpp"

namespace hocbf::io {

/// The columns trajectory.csv adds after mpc_fallback: with an estimator
/// (estimator.type ekf or ukf) nis, alarm, nees, cov_trace, eps; with
/// sensing.attack also attack_bias. Without an estimator, none (the file
/// keeps its historical bytes).
struct TrajectoryColumns {
  bool estimation = false;
  bool attack = false;
};
TrajectoryColumns trajectory_columns(const config::Scenario& scenario);

/// The header of trajectory.csv for SYSTEM, without a newline: t, the states,
/// the states with _hat, u_perf_<input>, u_<input>, h, h_hat, feasible,
/// mpc_fallback (the unicycle: t,x,y,v,theta,x_hat,y_hat,v_hat,theta_hat,
/// u_perf_a,u_perf_omega,u_a,u_omega,h,h_hat,feasible,mpc_fallback), then COLUMNS.
std::string trajectory_header(const model::System& system, TrajectoryColumns columns = {});
/// Room for one row of trajectory.csv of any registered system.
constexpr int kTrajectoryRowBuffer = (1 + 2 * kMaxStateDim + 2 * kMaxInputDim + 2 + 6) * 32 + 8;
/// Writes ROW as one line of trajectory.csv (with newline) into OUT
/// (kTrajectoryRowBuffer chars) without allocating; returns its length. The
/// estimation columns follow ROW's own flags (estimated, attacked).
int format_trajectory_row(char* out, const sim::StepRecord& row);
/// trajectory.csv: header, then one row per control step.
std::string trajectory_csv(const sim::RunResult& result, const model::System& system,
                           TrajectoryColumns columns = {});

/// Streams trajectory.csv into FILE as the run produces it: the header on
/// begin(), a line per step (no allocation per step).
class TrajectoryWriter : public sim::StepSink {
 public:
  TrajectoryWriter(OutputFile& file, const model::System& system, TrajectoryColumns columns = {})
      : file_(file), header_(trajectory_header(system, columns)) {}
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
