#pragma once
// trajectory.csv and summary.yaml of a run (DESIGN.md section 4).
#include <string>

#include "hocbf/config/scenario.hpp"
#include "hocbf/sim/closed_loop.hpp"

namespace hocbf::io {

/// The header of trajectory.csv, without a newline.
const char* trajectory_header();
/// trajectory.csv: header, then one row per control step.
std::string trajectory_csv(const sim::RunResult& result);
/// summary.yaml of a run. SCENARIO adds a `scenario` block (filter, epsilon,
/// obstacles, goal) so that plots and readers need not re-read the scenario.
std::string summary_yaml(const sim::RunSummary& summary, const config::Scenario& scenario);

}  // namespace hocbf::io
