#include "hocbf/io/run_output.hpp"

#include <cmath>

#include "hocbf/filter/filter_settings_check.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/io/yaml_format.hpp"

namespace hocbf::io {

TrajectoryColumns trajectory_columns(const config::Scenario& scenario) {
  TrajectoryColumns c;
  c.estimation = scenario.estimator.type != sensing::EstimatorType::kNone;
  c.attack = c.estimation && scenario.sensing.attack.enabled;
  return c;
}

std::string trajectory_header(const model::System& system, TrajectoryColumns columns) {
  std::string out = "t";
  for (const auto& s : system.states()) out += "," + s.name;
  for (const auto& s : system.states()) out += "," + s.name + "_hat";
  for (const auto& u : system.inputs()) out += ",u_perf_" + u.name;
  for (const auto& u : system.inputs()) out += ",u_" + u.name;
  out += ",h,h_hat,feasible,mpc_fallback";
  if (columns.estimation) out += ",nis,alarm,nees,cov_trace,eps";
  if (columns.estimation && columns.attack) out += ",attack_bias";
  return out;
}

int format_trajectory_row(char* out, const sim::StepRecord& r) {
  int n = 0;
  const auto cell = [&](double v) {
    // h and h_hat are +inf without barriers: an empty cell, not "inf".
    if (std::isfinite(v)) n += format_number_to(out + n, v);
    out[n++] = ',';
  };
  cell(r.t);
  for (Eigen::Index i = 0; i < r.x.size(); ++i) cell(r.x(i));
  for (Eigen::Index i = 0; i < r.x_hat.size(); ++i) cell(r.x_hat(i));
  for (Eigen::Index i = 0; i < r.u_perf.size(); ++i) cell(r.u_perf(i));
  for (Eigen::Index i = 0; i < r.u.size(); ++i) cell(r.u(i));
  cell(r.h);
  cell(r.h_hat);
  out[n++] = r.feasible ? '1' : '0';
  out[n++] = ',';
  out[n++] = r.mpc_fallback ? '1' : '0';
  if (r.estimated) {
    out[n++] = ',';
    cell(r.nis);  // empty at a step without a measurement
    out[n++] = r.alarm ? '1' : '0';
    out[n++] = ',';
    cell(r.nees);
    cell(r.cov_trace);
    if (std::isfinite(r.eps)) n += format_number_to(out + n, r.eps);
    if (r.attacked) {
      out[n++] = ',';
      if (std::isfinite(r.attack_bias)) n += format_number_to(out + n, r.attack_bias);
    }
  }
  out[n++] = '\n';
  return n;
}

std::string trajectory_csv(const sim::RunResult& result, const model::System& system,
                           TrajectoryColumns columns) {
  std::string out = trajectory_header(system, columns);
  out += '\n';
  out.reserve(out.size() + result.trajectory.size() * 200);
  char line[kTrajectoryRowBuffer];
  for (const auto& r : result.trajectory) {
    out.append(line, static_cast<std::size_t>(format_trajectory_row(line, r)));
  }
  return out;
}

void TrajectoryWriter::begin(int) {
  file_.write(header_);
  file_.write("\n");
}

void TrajectoryWriter::on_step(const sim::StepRecord& row) {
  char line[kTrajectoryRowBuffer];
  file_.write(std::string_view(line, static_cast<std::size_t>(format_trajectory_row(line, row))));
}

std::string summary_yaml(const sim::RunSummary& s, const config::Scenario& scenario) {
  std::string out;
  const auto number = [&](const char* key, double v, const char* indent = "") {
    out += std::string(indent) + key + ": " + format_yaml_number(v) + "\n";
  };
  const auto integer = [&](const char* key, long v) {
    out += std::string(key) + ": " + std::to_string(v) + "\n";
  };
  const auto boolean = [&](const char* key, bool v) {
    out += std::string(key) + ": " + (v ? "true" : "false") + "\n";
  };
  integer("steps", s.steps);
  number("min_h", s.min_h);
  number("min_h_hat", s.min_h_hat);
  number("min_distance", s.min_distance);
  number("min_distance_hat", s.min_distance_hat);
  boolean("collided", s.collided);
  number("collision_time", s.collision_time);
  integer("infeasible_steps", s.infeasible_steps);
  integer("filter_failed_steps", s.filter_failed_steps);
  integer("mpc_fallback_steps", s.mpc_fallback_steps);
  boolean("reached_goal", s.reached_goal);
  number("time_to_goal", s.time_to_goal);
  number("final_goal_distance", s.final_goal_distance);
  out += "final_state: [";
  for (Eigen::Index i = 0; i < s.final_state.size(); ++i) {
    out += (i ? ", " : "") + format_number(s.final_state(i));
  }
  out += "]\n";
  if (s.estimation.active) {
    const sim::EstimationSummary& e = s.estimation;
    out += "estimation:\n";
    out += std::string("  estimator: ") +
           (scenario.estimator.type == sensing::EstimatorType::kUkf ? "ukf" : "ekf") + "\n";
    out += "  alarms: " + std::to_string(e.alarms) + "\n";
    out += "  tested_steps: " + std::to_string(e.tested_steps) + "\n";
    number("false_alarm_rate", scenario.estimator.false_alarm_rate, "  ");
    number("mean_nis", e.mean_nis, "  ");
    number("mean_nees", e.mean_nees, "  ");
    number("min_eps", e.min_eps, "  ");
    number("max_eps", e.max_eps, "  ");
    if (e.attacked) {
      number("max_attack_bias", e.max_attack_bias, "  ");
      number("final_attack_bias", e.final_attack_bias, "  ");
    }
  }
  out += "timing:\n";
  number("filter_us_median", s.timing.filter_us_median, "  ");
  number("filter_us_p99", s.timing.filter_us_p99, "  ");
  number("mpc_us_median", s.timing.mpc_us_median, "  ");
  number("mpc_us_p99", s.timing.mpc_us_p99, "  ");
  number("wall_s", s.timing.wall_s, "  ");
  out += "scenario:\n";
  out += std::string("  model: ") + scenario.model + "\n";
  out += std::string("  filter: ") + filter::filter_type_name(scenario.filter.type) + "\n";
  number("epsilon", scenario.filter.epsilon, "  ");
  // A goal and circle obstacles are planar notions: a system without a plane
  // position (ACC) has neither, and its barriers are listed by kind instead.
  if (scenario.system_model().planar()) {
    out += "  goal: [" + format_number(scenario.controller.goal.x()) + ", " +
           format_number(scenario.controller.goal.y()) + "]\n";
    out += "  obstacles: " + yaml_obstacles(scenario.obstacles) + "\n";
  }
  if (!scenario.barriers.empty()) {
    out += "  barriers: " + yaml_barrier_kinds(scenario.barriers) + "\n";
  }
  return out;
}

}  // namespace hocbf::io
