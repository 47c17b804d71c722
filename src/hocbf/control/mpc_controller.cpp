#include "hocbf/control/mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hocbf/control/go_to_goal_controller.hpp"
#include "hocbf/control/mpc_algorithm.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/nlopt_handle.hpp"

namespace hocbf::control {

// The NLopt side.
struct MpcController::Solver {
  NloptHandle opt;
  MpcProblem* problem = nullptr;
  bool bad_value = false;  // the cost came out NaN/inf (e.g. a NaN estimate)

  // The C callback. MpcProblem::evaluate is noexcept, so no exception can
  // cross into NLopt; a non-finite cost stops the solve instead.
  static double objective(unsigned /*n*/, const double* u, double* gradient, void* data) noexcept {
    auto* self = static_cast<Solver*>(data);
    const double cost = self->problem->evaluate(u, gradient);
    if (!std::isfinite(cost)) {
      self->bad_value = true;
      nlopt_force_stop(self->opt.get());
    }
    return cost;
  }
};

namespace {
Input clip(const Input& u, const config::InputBounds& bounds) {
  return u.cwiseMax(bounds.lo).cwiseMin(bounds.hi);
}

MpcCostParameters cost_parameters(const config::ControllerConfig& c, double approach_distance) {
  MpcCostParameters p;
  p.goal = c.goal;
  p.speed_ref = c.speed_ref;
  p.approach_distance = approach_distance;
  p.weights = c.weights;
  return p;
}

// Results after which the returned plan is a converged solution. A limit
// (MAXEVAL, MAXTIME) or any error means it is not.
bool converged(nlopt_result r) {
  return r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED ||
         r == NLOPT_STOPVAL_REACHED;
}

bool limited(nlopt_result r) { return r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED; }

// The constructor's preconditions (validate_controller reports them with key
// paths before a run; this guards direct construction).
const config::ControllerConfig& checked(const config::ControllerConfig& c) {
  if (c.horizon < 1) throw InputError("controller.horizon: must be >= 1");
  if (!(c.step > 0.0) || !std::isfinite(c.step)) throw InputError("controller.step: must be > 0");
  if (!is_supported_mpc_algorithm(c.algorithm)) {
    throw InputError("controller.algorithm: '" + c.algorithm +
                     "' is not a supported gradient-based NLopt algorithm");
  }
  return c;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

MpcController::MpcController(const config::ControllerConfig& config,
                             const config::InputBounds& bounds, double approach_distance)
    : config_(checked(config)),
      bounds_(bounds),
      approach_distance_(approach_distance),
      problem_(config.horizon, config.step, cost_parameters(config, approach_distance)),
      solver_(std::make_unique<Solver>()),
      plan_(static_cast<std::size_t>(problem_.num_variables()), 0.0),
      iterate_(plan_.size(), 0.0),
      guess_(plan_.size(), 0.0) {
  const unsigned n = static_cast<unsigned>(problem_.num_variables());
  solver_->opt = make_nlopt(nlopt_algorithm_from_string(config.algorithm.c_str()), n, "MPC");
  solver_->problem = &problem_;
  std::vector<double> lo(n), hi(n);
  for (unsigned i = 0; i < n; ++i) {
    lo[i] = bounds.lo(static_cast<int>(i % kInputDim));
    hi[i] = bounds.hi(static_cast<int>(i % kInputDim));
  }
  nlopt_opt opt = solver_->opt.get();
  const bool ok =
      nlopt_set_lower_bounds(opt, lo.data()) == NLOPT_SUCCESS &&
      nlopt_set_upper_bounds(opt, hi.data()) == NLOPT_SUCCESS &&
      nlopt_set_min_objective(opt, &Solver::objective, solver_.get()) == NLOPT_SUCCESS &&
      nlopt_set_maxeval(opt, config.max_iterations) == NLOPT_SUCCESS &&
      nlopt_set_maxtime(opt, config.max_time) == NLOPT_SUCCESS &&
      nlopt_set_ftol_rel(opt, config.tolerance) == NLOPT_SUCCESS;
  if (!ok) throw RuntimeFailure("configuring NLopt for the MPC failed");
}

MpcController::~MpcController() = default;

void MpcController::reset() {
  has_plan_ = false;
  has_iterate_ = false;
  plan_start_ = 0.0;
  iterate_start_ = 0.0;
  u_prev_.setZero();
  summary_ = MpcSolveSummary{};
}

Input MpcController::plan_input_at(double elapsed) const {
  // The plan holds each input for one step (zero-order hold); past its end the
  // last input is held.
  const int n = problem_.horizon();
  const int k =
      std::clamp(static_cast<int>(std::floor(elapsed / problem_.step() + 1e-9)), 0, n - 1);
  return Input(plan_[2 * k], plan_[2 * k + 1]);
}

void MpcController::warm_start(double t, const State& x_hat) {
  const int n = problem_.horizon();
  const double elapsed = std::max(0.0, t - iterate_start_);
  State x = x_hat;  // cold start: roll the go-to-goal law out over the horizon
  for (int k = 0; k < n; ++k) {
    Input u;
    if (!has_iterate_) {
      u = go_to_goal_input(config_, bounds_, approach_distance_, x);
      x = rk4_step<double>(x, u, problem_.step());
    } else {
      // New knot k sits at elapsed + k * step on the iterate's time axis. When
      // the control period equals the step this is exactly the plan shifted
      // one step; otherwise the neighbouring knots are blended linearly.
      const double s = elapsed / problem_.step() + k;
      const int j = static_cast<int>(std::floor(s + 1e-9));
      if (j >= n - 1) {
        u = Input(iterate_[2 * (n - 1)], iterate_[2 * (n - 1) + 1]);
      } else {
        const double f = std::max(0.0, s - j);
        u = (1.0 - f) * Input(iterate_[2 * j], iterate_[2 * j + 1]) +
            f * Input(iterate_[2 * (j + 1)], iterate_[2 * (j + 1) + 1]);
      }
    }
    u = clip(u, bounds_);
    guess_[2 * k] = u(0);
    guess_[2 * k + 1] = u(1);
  }
}

ControllerOutput MpcController::compute(double t, const Eigen::Ref<const State>& x_hat) {
  summary_ = MpcSolveSummary{};
  bool solved = false;
  if (x_hat.allFinite() && std::isfinite(t)) {
    summary_.warm_started = has_iterate_;
    warm_start(t, x_hat);
    problem_.set_initial_state(x_hat);
    problem_.set_previous_input(u_prev_);
    solver_->bad_value = false;
    double cost = 0.0;
    const nlopt_result r = nlopt_optimize(solver_->opt.get(), guess_.data(), &cost);
    summary_.nlopt_result = static_cast<int>(r);
    summary_.evaluations = nlopt_get_numevals(solver_->opt.get());
    const bool usable = !solver_->bad_value && std::isfinite(cost) && all_finite(guess_);
    if (usable && (converged(r) || limited(r))) {
      iterate_ = guess_;  // same size: no allocation
      iterate_start_ = t;
      has_iterate_ = true;
    }
    solved = usable && converged(r);
    if (solved) {
      plan_ = iterate_;  // same size: no allocation
      plan_start_ = t;
      has_plan_ = true;
      summary_.cost = cost;
    }
  }

  ControllerOutput out;
  out.iterations = summary_.evaluations;
  if (solved) {
    out.u = Input(plan_[0], plan_[1]);
    out.status = ControllerStatus::kSolved;
  } else {
    // The previous plan, shifted to now; with none, the box point nearest zero.
    out.u = has_plan_ ? plan_input_at(std::max(0.0, t - plan_start_)) : Input::Zero();
    out.status = ControllerStatus::kFallback;
    summary_.fallback = true;
  }
  out.u = clip(out.u, bounds_);
  if (!out.u.allFinite()) out.u = clip(Input::Zero(), bounds_);
  u_prev_ = out.u;
  return out;
}

}  // namespace hocbf::control
