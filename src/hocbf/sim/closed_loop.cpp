#include "hocbf/sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/sensing/estimator.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/timing_histogram.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::sim {
namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

void require_finite(const StateVector& x, const char* what, double t) {
  if (!x.allFinite()) {
    throw RuntimeFailure(std::string("non-finite ") + what + " at t = " + std::to_string(t) + " s");
  }
}

// Smallest h_i and smallest distance over the barriers at x (+inf without
// barriers); each kind's accurate value and distance (a circle's without
// cancellation, the distance with the sign of h).
double min_barrier(const std::vector<barrier::AnyBarrier>& barriers, const StateVector& x) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& b : barriers) h = std::min(h, b.value_at(x.data()));
  return h;
}
double min_distance(const std::vector<barrier::AnyBarrier>& barriers, const StateVector& x) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& b : barriers) d = std::min(d, b.distance(x.data()));
  return d;
}

}  // namespace

int step_count(const SimulationSettings& simulation) {
  return static_cast<int>(std::floor(simulation.duration / simulation.control_period + 1e-9));
}

struct ClosedLoop::Components {
  std::vector<barrier::AnyBarrier> barriers;
  std::unique_ptr<sensing::SensingModel> sensing;
  std::unique_ptr<sensing::Estimator> estimator;
  std::unique_ptr<control::PerformanceController> controller;
  std::unique_ptr<filter::SafetyFilter> safety_filter;
  std::unique_ptr<CvodeIntegrator> integrator;
};

// Built once per ClosedLoop, cleared per run: the per-step loop only counts.
struct ClosedLoop::Timers {
  TimingHistogram filter_us;
  TimingHistogram mpc_us;
};

ClosedLoop::ClosedLoop(const config::Scenario& scenario)
    : scenario_(scenario),
      components_(std::make_unique<Components>()),
      timers_(std::make_unique<Timers>()) {
  components_->barriers = systems::scenario_barriers(scenario_);
  components_->sensing = sensing::make_sensing_model(scenario_.sensing, components_->barriers);
  components_->estimator = std::make_unique<sensing::PassThroughEstimator>();
  components_->controller = systems::make_performance_controller(scenario_);
  components_->safety_filter = systems::make_safety_filter(scenario_);
  components_->integrator = std::make_unique<CvodeIntegrator>(
      scenario_.simulation, scenario_.system_model(), components_->barriers);
}

ClosedLoop::~ClosedLoop() = default;

RunResult ClosedLoop::run() {
  CollectingSink rows;
  RunResult result;
  result.summary = run(rows);
  result.trajectory = std::move(rows.rows);
  return result;
}

RunSummary ClosedLoop::run(StepSink& sink) {
  const auto wall_start = Clock::now();
  Components& c = *components_;
  c.sensing->reset();
  c.estimator->reset();
  c.controller->reset();
  c.safety_filter->reset();

  const int steps = step_count(scenario_.simulation);
  const double period = scenario_.simulation.control_period;
  const auto& barriers = c.barriers;
  const Vec2 goal = scenario_.controller.goal;
  const model::System& system = scenario_.system_model();
  const bool planar = system.planar();
  const int ix = system.position_x(), iy = system.position_y();
  const auto goal_distance = [&](const StateVector& x) {
    return (Vec2(x(ix), x(iy)) - goal).norm();
  };

  TimingHistogram& filter_us = timers_->filter_us;
  TimingHistogram& mpc_us = timers_->mpc_us;
  filter_us.clear();
  mpc_us.clear();
  sink.begin(steps);

  RunSummary s;
  const double inf = std::numeric_limits<double>::infinity();
  s.min_h = s.min_h_hat = s.min_distance = s.min_distance_hat = inf;

  StateVector x = scenario_.initial_state;
  for (int k = 0; k < steps; ++k) {
    if (stop_requested()) {
      throw Interrupted("run abandoned at step " + std::to_string(k) + " of " +
                        std::to_string(steps));
    }
    const double t = k * period;
    StepRecord row;
    row.t = t;
    row.x = x;
    const StateVector z = c.sensing->measure(x);
    row.x_hat = c.estimator->estimate(t, z);
    require_finite(row.x_hat, "state estimate", t);

    const auto t0 = Clock::now();
    const control::ControllerOutput perf = c.controller->compute(t, row.x_hat);
    const auto t1 = Clock::now();
    const filter::FilterResult& filtered = c.safety_filter->filter(row.x_hat, perf.u);
    const auto t2 = Clock::now();
    mpc_us.add(microseconds(t0, t1));
    filter_us.add(microseconds(t1, t2));

    row.u_perf = perf.u;
    row.u = filtered.u;
    row.mpc_fallback = perf.status == control::ControllerStatus::kFallback;
    row.feasible = filtered.status == filter::FilterStatus::kSolved;
    if (!row.u.allFinite() || !row.u_perf.allFinite()) {
      throw RuntimeFailure("non-finite control input at t = " + std::to_string(t) + " s");
    }
    row.h = min_barrier(barriers, x);
    row.h_hat = min_barrier(barriers, row.x_hat);

    s.min_h_hat = std::min(s.min_h_hat, row.h_hat);
    s.min_distance_hat = std::min(s.min_distance_hat, min_distance(barriers, row.x_hat));
    if (filtered.status == filter::FilterStatus::kInfeasible) ++s.infeasible_steps;
    if (filtered.status == filter::FilterStatus::kFailed) ++s.filter_failed_steps;
    if (row.mpc_fallback) ++s.mpc_fallback_steps;
    if (planar && s.time_to_goal < 0.0 && goal_distance(x) <= scenario_.controller.goal_tolerance) {
      s.time_to_goal = t;
    }

    const SegmentResult& segment = c.integrator->advance(t, t + period, x, row.u);
    s.min_h = std::min(s.min_h, segment.min_h);
    s.min_distance = std::min(s.min_distance, segment.min_distance);
    if (segment.entered && !s.collided) {
      s.collided = true;
      s.collision_time = segment.entry_time;
    }
    x = segment.x_end;
    require_finite(x, "true state", t + period);
    sink.on_step(row);
  }

  s.steps = steps;
  s.final_state = x;
  if (planar) {
    s.final_goal_distance = goal_distance(x);
    s.reached_goal = s.final_goal_distance <= scenario_.controller.goal_tolerance;
  }
  if (s.time_to_goal < 0.0 && s.reached_goal) s.time_to_goal = steps * period;
  s.timing.filter_us_median = filter_us.percentile(0.5);
  s.timing.filter_us_p99 = filter_us.percentile(0.99);
  s.timing.mpc_us_median = mpc_us.percentile(0.5);
  s.timing.mpc_us_p99 = mpc_us.percentile(0.99);
  s.timing.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return s;
}

}  // namespace hocbf::sim
