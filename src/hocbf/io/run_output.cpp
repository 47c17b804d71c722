#include "hocbf/io/run_output.hpp"

#include <cmath>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/io/number_format.hpp"
#include "hocbf/io/yaml_format.hpp"

namespace hocbf::io {

const char* trajectory_header() {
  return "t,x,y,v,theta,x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega,u_a,u_omega,h,h_hat,"
         "feasible,mpc_fallback";
}

int format_trajectory_row(char* out, const sim::StepRecord& r) {
  const double values[] = {r.t,         r.x(0),     r.x(1),     r.x(2),     r.x(3),
                           r.x_hat(0),  r.x_hat(1), r.x_hat(2), r.x_hat(3), r.u_perf(0),
                           r.u_perf(1), r.u(0),     r.u(1),     r.h,        r.h_hat};
  int n = 0;
  for (double v : values) {
    // h and h_hat are +inf without obstacles: an empty cell, not "inf".
    if (std::isfinite(v)) n += format_number_to(out + n, v);
    out[n++] = ',';
  }
  out[n++] = r.feasible ? '1' : '0';
  out[n++] = ',';
  out[n++] = r.mpc_fallback ? '1' : '0';
  out[n++] = '\n';
  return n;
}

std::string trajectory_csv(const sim::RunResult& result) {
  std::string out = trajectory_header();
  out += '\n';
  out.reserve(out.size() + result.trajectory.size() * 200);
  char line[kTrajectoryRowBuffer];
  for (const auto& r : result.trajectory) {
    out.append(line, static_cast<std::size_t>(format_trajectory_row(line, r)));
  }
  return out;
}

void TrajectoryWriter::begin(int) {
  file_.write(trajectory_header());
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
  out += "final_state: [" + format_number(s.final_state(0)) + ", " +
         format_number(s.final_state(1)) + ", " + format_number(s.final_state(2)) + ", " +
         format_number(s.final_state(3)) + "]\n";
  out += "timing:\n";
  number("filter_us_median", s.timing.filter_us_median, "  ");
  number("filter_us_p99", s.timing.filter_us_p99, "  ");
  number("mpc_us_median", s.timing.mpc_us_median, "  ");
  number("mpc_us_p99", s.timing.mpc_us_p99, "  ");
  number("wall_s", s.timing.wall_s, "  ");
  out += "scenario:\n";
  out += std::string("  filter: ") + config::to_string(scenario.filter.type) + "\n";
  number("epsilon", scenario.filter.epsilon, "  ");
  out += "  goal: [" + format_number(scenario.controller.goal.x()) + ", " +
         format_number(scenario.controller.goal.y()) + "]\n";
  out += "  obstacles: " + yaml_obstacles(scenario.obstacles) + "\n";
  return out;
}

}  // namespace hocbf::io
