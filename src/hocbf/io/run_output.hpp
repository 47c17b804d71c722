#pragma once
// trajectory.csv and summary.yaml of a run (DESIGN.md section 4).
#include <string>

#include "hocbf/config/scenario.hpp"
#include "hocbf/io/output_file.hpp"
#include "hocbf/sim/closed_loop.hpp"

namespace hocbf::io {

/// The header of trajectory.csv, without a newline.
const char* trajectory_header();
/// Room for one row of trajectory.csv.
constexpr int kTrajectoryRowBuffer = 17 * 32 + 2;
/// Writes ROW as one line of trajectory.csv (with newline) into OUT
/// (kTrajectoryRowBuffer chars) without allocating; returns its length.
int format_trajectory_row(char* out, const sim::StepRecord& row);
/// trajectory.csv: header, then one row per control step.
std::string trajectory_csv(const sim::RunResult& result);

/// Streams trajectory.csv into FILE as the run produces it: the header on
/// begin(), a line per step (no allocation per step).
class TrajectoryWriter : public sim::StepSink {
 public:
  explicit TrajectoryWriter(OutputFile& file) : file_(file) {}
  void begin(int steps) override;
  void on_step(const sim::StepRecord& row) override;

 private:
  OutputFile& file_;
};
/// summary.yaml of a run. SCENARIO adds a `scenario` block (filter, epsilon,
/// obstacles, goal) so that plots and readers need not re-read the scenario.
std::string summary_yaml(const sim::RunSummary& summary, const config::Scenario& scenario);

}  // namespace hocbf::io
