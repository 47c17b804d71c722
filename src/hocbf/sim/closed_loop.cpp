#include "hocbf/sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/interrupt.hpp"
#include "hocbf/sensing/estimation_pipeline.hpp"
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

// Smallest h_i and smallest distance over the barriers at (x, t) (+inf without
// barriers); each kind's accurate value and distance (a circle's without
// cancellation, the distance with the sign of h; a moving one's at time t).
double min_barrier(const std::vector<barrier::AnyBarrier>& barriers, const StateVector& x,
                   double t) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto& b : barriers) h = std::min(h, b.value_at(x.data(), t));
  return h;
}
double min_distance(const std::vector<barrier::AnyBarrier>& barriers, const StateVector& x,
                    double t) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& b : barriers) d = std::min(d, b.distance(x.data(), t));
  return d;
}

}  // namespace

int step_count(const SimulationSettings& simulation) {
  return static_cast<int>(std::floor(simulation.duration / simulation.control_period + 1e-9));
}

struct ClosedLoop::Components {
  std::vector<barrier::AnyBarrier> barriers;
  std::unique_ptr<sensing::EstimationPipeline> estimation;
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
  sensing::EstimationSetup setup;
  setup.sensing = scenario_.sensing;
  setup.estimator = scenario_.estimator;
  setup.barriers = components_->barriers;
  setup.initial_state = scenario_.initial_state;
  setup.error_components = scenario_.filter.error_components;
  setup.eps_sigma = scenario_.filter.epsilon_from_covariance ? scenario_.filter.epsilon_sigma : 0.0;
  components_->estimation =
      std::make_unique<sensing::EstimationPipeline>(scenario_.system_model(), std::move(setup));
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
  c.estimation->reset();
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

  // The eps the filter uses: the constant one, or the covariance's each step.
  const filter::FilterTypeInfo& filter_info = filter::filter_type_info(scenario_.filter.type);
  const bool uses_eps = filter_info.uses_epsilon();
  const bool eps_from_covariance = scenario_.filter.epsilon_from_covariance;
  const double fixed_eps = uses_eps ? scenario_.filter.epsilon : 0.0;
  sensing::EstimationPipeline& estimation = *c.estimation;
  EstimationSummary& e = s.estimation;
  e.active = estimation.active();
  e.attacked = estimation.attacked();
  e.min_eps = inf;
  e.max_eps = -inf;
  double nis_sum = 0.0, nees_sum = 0.0;

  StateVector x = scenario_.initial_state;
  InputVector u_applied = InputVector::Zero(system.input_dim());
  for (int k = 0; k < steps; ++k) {
    if (stop_requested()) {
      throw Interrupted("run abandoned at step " + std::to_string(k) + " of " +
                        std::to_string(steps));
    }
    const double t = k * period;
    StepRecord row;
    row.t = t;
    row.x = x;
    const sensing::EstimationStep& estimate = estimation.step(k, t, x, u_applied, period);
    row.x_hat = estimate.x_hat;
    require_finite(row.x_hat, "state estimate", t);
    if (e.active) {
      row.estimated = true;
      row.attacked = e.attacked;
      row.nis = estimate.nis;
      row.alarm = estimate.alarm;
      row.nees = estimate.nees;
      row.cov_trace = estimate.cov_trace;
      row.eps = eps_from_covariance ? estimate.eps : fixed_eps;
      row.attack_bias = estimate.attack_bias;
      if (eps_from_covariance) c.safety_filter->set_epsilon(estimate.eps);
      if (estimate.measured) {
        ++e.tested_steps;
        nis_sum += estimate.nis;
        if (estimate.alarm) ++e.alarms;
      }
      nees_sum += estimate.nees;
      e.min_eps = std::min(e.min_eps, row.eps);
      e.max_eps = std::max(e.max_eps, row.eps);
      e.max_attack_bias = std::max(e.max_attack_bias, estimate.attack_bias);
      e.final_attack_bias = estimate.attack_bias;
    }

    const auto t0 = Clock::now();
    const control::ControllerOutput perf = c.controller->compute(t, row.x_hat);
    const auto t1 = Clock::now();
    c.safety_filter->set_time(t);  // a moving obstacle's barrier is h(x, t)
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
    row.h = min_barrier(barriers, x, t);
    row.h_hat = min_barrier(barriers, row.x_hat, t);

    s.min_h_hat = std::min(s.min_h_hat, row.h_hat);
    s.min_distance_hat = std::min(s.min_distance_hat, min_distance(barriers, row.x_hat, t));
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
    u_applied = row.u;
    require_finite(x, "true state", t + period);
    sink.on_step(row);
  }

  s.steps = steps;
  s.final_state = x;
  if (e.active) {
    e.mean_nis = e.tested_steps > 0 ? nis_sum / e.tested_steps : 0.0;
    e.mean_nees = steps > 0 ? nees_sum / steps : 0.0;
    if (steps == 0) e.min_eps = e.max_eps = 0.0;
  }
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
