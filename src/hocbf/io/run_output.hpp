#pragma once
// trajectory.csv and summary.yaml of a run (DESIGN.md section 4).
#include <string>

#include "hocbf/config/scenario.hpp"
#include "hocbf/sim/closed_loop.hpp"

namespace hocbf::io {

/// The header of trajectory.csv for SYSTEM, without a newline: t, the states,
/// the states with _hat, u_perf_<input>, u_<input>, h, h_hat, feasible,
/// mpc_fallback (for the unicycle: t,x,y,v,theta,x_hat,...).
std::string trajectory_header(const model::System& system);
/// One row of trajectory.csv (with its newline) appended to OUT.
void append_trajectory_row(const sim::StepRecord& row, std::string& out);
/// trajectory.csv: header, then one row per control step.
std::string trajectory_csv(const sim::RunResult& result, const model::System& system);
/// summary.yaml of a run. SCENARIO adds a `scenario` block (filter, epsilon,
/// obstacles, goal) so that plots and readers need not re-read the scenario.
std::string summary_yaml(const sim::RunSummary& summary, const config::Scenario& scenario);

}  // namespace hocbf::io
