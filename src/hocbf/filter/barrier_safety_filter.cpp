#include "hocbf/filter/barrier_safety_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hocbf::filter {

BarrierSafetyFilter::BarrierSafetyFilter(const config::Scenario& scenario)
    : problem_(scenario),
      solver_(problem_.barrier_count(), scenario.input_bounds.lo, scenario.input_bounds.hi,
              scenario.filter.tolerance, scenario.filter.max_iterations),
      conditions_(static_cast<size_t>(problem_.barrier_count())),
      eps_(problem_.filter_epsilon()),
      on_infeasible_(scenario.filter.on_infeasible),
      control_period_(scenario.simulation.control_period) {
  result_.margins.assign(conditions_.size(), 0.0);
}

Input BarrierSafetyFilter::fallback(const State& x_hat, const Input& u_box,
                                    const Input& least_violation) const {
  switch (on_infeasible_) {
    case config::OnInfeasible::kPerformance:
      return u_box;
    case config::OnInfeasible::kBrake: {
      // Decelerate towards v = 0 within one control period, hold the heading.
      const double v = std::isfinite(x_hat(2)) ? x_hat(2) : 0.0;
      const double period = control_period_ > 0.0 ? control_period_ : 1.0;
      return solver_.clip(Input(-v / period, 0.0));
    }
    case config::OnInfeasible::kLeastViolation:
      break;
  }
  return least_violation;
}

const FilterResult& BarrierSafetyFilter::filter(const Eigen::Ref<const State>& x_hat_in,
                                                const Eigen::Ref<const Input>& u_perf_in) {
  const State x_hat = x_hat_in;
  const Input u_perf = u_perf_in;
  constexpr double kTol = ConditionSolver::kFeasibilityTolerance;
  FilterResult& r = result_;
  r.iterations = 0;
  const Input u_box = solver_.clip(u_perf);

  bool finite = x_hat.allFinite() && u_box.allFinite();
  if (finite) {
    problem_.conditions(x_hat, eps_, conditions_.data());
    for (const BarrierCondition& c : conditions_) {
      finite = finite && std::isfinite(c.F) && c.G.allFinite() && std::isfinite(c.l_sum) &&
               std::isfinite(c.l_g);
    }
  }
  const BarrierCondition* c = conditions_.data();
  if (!finite) {
    // Nothing sensible can be solved; stay in the box with the mildest input.
    r.status = FilterStatus::kFailed;
    r.u = u_box.allFinite() ? fallback(x_hat, u_box, solver_.clip(Input::Zero()))
                            : solver_.clip(Input::Zero());
    std::fill(r.margins.begin(), r.margins.end(), std::numeric_limits<double>::quiet_NaN());
    return r;
  }

  if (solver_.min_margin(c, eps_, u_box) >= 0.0) {
    r.status = FilterStatus::kSolved;  // the clipped u_perf is the optimum
    r.u = u_box;
  } else if (solver_.certainly_infeasible(c, eps_)) {
    // Some barrier cannot be satisfied anywhere in the box (exact per barrier):
    // no SLSQP run can succeed, go straight to the fallback.
    const SolverRun least = solver_.maximize_min_margin(c, eps_, u_box);
    r.iterations = least.evaluations;
    r.status = least.solver_error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
    r.u = fallback(x_hat, u_box, least.u);
  } else {
    // SLSQP from the previous solution; if that does not end at a certified
    // minimiser (SLSQP can stop early from a warm start), from the clipped
    // u_perf, then from the least-violation point. Among feasible ends the
    // lowest objective wins, so the answer is feasible whenever one was found.
    bool found = false, certified = false, error = false;
    double best_objective = std::numeric_limits<double>::infinity();
    // A certified end (KKT holds) beats an uncertified one; then the lower
    // objective wins. Each end is first polished by Newton on its active set.
    auto offer = [&](const Input& raw) {
      const Input u = solver_.polish(c, eps_, u_perf, raw);
      if (solver_.min_margin(c, eps_, u) < -kTol) return;
      const double objective = 0.5 * (u - u_perf).squaredNorm();
      const bool cert = solver_.satisfies_kkt(c, eps_, u_perf, u);
      if ((cert && !certified) || (cert == certified && objective < best_objective)) {
        best_objective = objective;
        r.u = u;
        found = true;
        certified = cert;
      }
    };
    // SLSQP may end a hair outside (ROUNDOFF_LIMITED); such ends are kept and
    // repaired once a strictly feasible point is known.
    constexpr double kNearlyFeasible = 1e-4;
    std::array<Input, 2> near_ends;
    int n_near = 0;
    auto consider = [&](const SolverRun& run) {
      r.iterations += run.evaluations;
      error = error || run.solver_error;
      if (run.solver_error) return;
      if (run.min_margin < -kTol && run.min_margin >= -kNearlyFeasible && n_near < 2) {
        near_ends[n_near++] = run.u;
      }
      offer(run.u);
    };
    const SolverRun warm = solver_.project(c, eps_, u_perf, has_previous_ ? previous_ : u_box);
    consider(warm);
    // A cold restart helps when the warm run stopped early at a feasible point;
    // when it ended infeasible the least-violation problem decides first.
    if (!certified && has_previous_ && found) consider(solver_.project(c, eps_, u_perf, u_box));
    if (!certified) {
      const SolverRun least = solver_.maximize_min_margin(c, eps_, found ? r.u : u_box);
      r.iterations += least.evaluations;
      error = error || least.solver_error;
      if (least.min_margin >= -kTol) {
        offer(least.u);
        for (int k = 0; k < n_near && !certified; ++k) {
          offer(solver_.repair(c, eps_, near_ends[k], least.u));
        }
        if (!certified) {
          const SolverRun retry = solver_.project(c, eps_, u_perf, least.u);
          consider(retry);
          if (!certified && retry.min_margin < -kTol)
            offer(solver_.repair(c, eps_, retry.u, least.u));
        }
      } else if (!found) {
        r.status = error ? FilterStatus::kFailed : FilterStatus::kInfeasible;
        r.u = fallback(x_hat, u_box, least.u);
      }
    }
    if (found) r.status = FilterStatus::kSolved;
  }
  for (size_t i = 0; i < conditions_.size(); ++i) {
    r.margins[i] = condition_margin(conditions_[i], eps_, r.u);
  }
  previous_ = r.u;
  has_previous_ = true;
  return r;
}

}  // namespace hocbf::filter
