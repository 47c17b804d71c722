#pragma once
// The paper's performance controller: nonlinear MPC of the system on the
// estimate, safety-agnostic on purpose (no obstacle term; the filter corrects
// it). Each compute() warm-starts NLopt from the previous plan shifted by the
// time elapsed (a cold start from a rollout of the system's go-to-goal law, or
// from the input nearest zero), and falls back to the previous plan, shifted,
// when the solve fails or hits a limit (controller.max_iterations caps NLopt's
// cost+gradient evaluations, controller.max_time its wall time); it never
// throws for a solver failure. docs/mpc.md.
#include <nlopt.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "hocbf/control/box_ddp.hpp"
#include "hocbf/control/controller_settings.hpp"
#include "hocbf/control/go_to_goal_law.hpp"
#include "hocbf/control/mpc_algorithm.hpp"
#include "hocbf/control/mpc_problem.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/nlopt_handle.hpp"
#include "hocbf/types.hpp"
#include "hocbf/value_rules.hpp"

namespace hocbf::control {

/// What the last solve did (Ceres-style summary beside the status).
struct MpcSolveSummary {
  bool box_ddp = false;  ///< solved by box_ddp (else by NLopt)
  int nlopt_result = 0;  ///< the nlopt_result code of nlopt_optimize (NLopt)
  BoxDdpStatus ddp_status = BoxDdpStatus::kNonFinite;  ///< box_ddp's status
  int evaluations = 0;        ///< cost (and gradient) evaluations: NLopt's, or box_ddp's rollouts
  int iterations = 0;         ///< box_ddp's backward passes (NLopt: 0)
  double cost = 0.0;          ///< cost of the solution (when not a fallback)
  bool warm_started = false;  ///< the initial guess came from a previous solve
  bool fallback = false;      ///< the previous plan, shifted, was used
};

namespace detail {
// Results after which the returned plan is a converged solution. A limit
// (MAXEVAL, MAXTIME) or any error means it is not.
inline bool converged(nlopt_result r) {
  return r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED ||
         r == NLOPT_STOPVAL_REACHED;
}
inline bool limited(nlopt_result r) {
  return r == NLOPT_MAXEVAL_REACHED || r == NLOPT_MAXTIME_REACHED;
}
inline bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
// The constructor's preconditions (validate_controller reports them with key
// paths before a run; this guards direct construction).
inline const ControllerSettings& checked(const ControllerSettings& c, int inputs) {
  // The reader's rule (value_rules.hpp), so that a settings struct built in
  // C++ is held to what a scenario file is.
  if (!rules::kHorizon.accepts(c.horizon)) {
    throw InputError("controller.horizon: " + std::to_string(c.horizon) + " (" +
                     rules::kHorizon.expected() + ")");
  }
  if (!(c.step > 0.0) || !std::isfinite(c.step)) throw InputError("controller.step: must be > 0");
  if (!is_supported_mpc_algorithm(c.algorithm)) {
    throw InputError("controller.algorithm: '" + c.algorithm +
                     "' is not a supported gradient-based NLopt algorithm");
  }
  const std::string dense = dense_horizon_problem(c.algorithm, c.horizon, inputs);
  if (!dense.empty()) throw InputError("controller.horizon: " + dense);
  return c;
}
inline MpcCostParameters cost_parameters(const ControllerSettings& c, double approach_distance) {
  MpcCostParameters p;
  p.goal = c.goal;
  p.speed_ref = c.speed_ref;
  p.approach_distance = approach_distance;
  p.weights = c.weights;
  return p;
}
}  // namespace detail

template <class Sys>
class MpcControllerT final : public PerformanceController {
 public:
  static constexpr int kU = Sys::kInputDim;
  using InputFixed = typename Sys::template InputT<double>;
  using StateFixed = typename Sys::template StateT<double>;

  /// config should have passed validate_controller; bounds lo <= hi. Throws
  /// InputError for a horizon < 1, a step <= 0 or an unsupported algorithm.
  /// approach_distance: see goal_approach.hpp.
  MpcControllerT(const Sys& sys, const ControllerSettings& config, const model::InputBounds& bounds,
                 double approach_distance)
      : sys_(sys),
        config_(detail::checked(config, Sys::kInputDim)),
        lo_(bounds.lo),
        hi_(bounds.hi),
        approach_distance_(approach_distance),
        problem_(sys, config.horizon, config.step,
                 detail::cost_parameters(config, approach_distance)),
        plan_(static_cast<std::size_t>(problem_.num_variables()), 0.0),
        iterate_(plan_.size(), 0.0),
        guess_(plan_.size(), 0.0),
        start_(plan_.size(), 0.0) {
    if (is_box_ddp(config.algorithm)) {
      ddp_ = std::make_unique<BoxDdpT<Sys>>(config.horizon);
      ddp_settings_.max_iterations = config.max_iterations;
      ddp_settings_.max_time = config.max_time;
      ddp_settings_.tolerance = config.tolerance;
      return;
    }
    solver_ = std::make_unique<Solver>();
    const unsigned n = static_cast<unsigned>(problem_.num_variables());
    solver_->opt = make_nlopt(nlopt_algorithm_from_string(config.algorithm.c_str()), n, "MPC");
    solver_->problem = &problem_;
    std::vector<double> lo(n), hi(n);
    for (unsigned i = 0; i < n; ++i) {
      lo[i] = lo_(static_cast<int>(i % kU));
      hi[i] = hi_(static_cast<int>(i % kU));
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
  /// For systems without parameters.
  MpcControllerT(const ControllerSettings& config, const model::InputBounds& bounds,
                 double approach_distance)
      : MpcControllerT(Sys{}, config, bounds, approach_distance) {}
  MpcControllerT(const MpcControllerT&) = delete;
  MpcControllerT& operator=(const MpcControllerT&) = delete;

  ControllerOutput compute(double t, const StateVector& x_hat_in) override;
  void reset() override {
    has_plan_ = false;
    has_iterate_ = false;
    plan_start_ = 0.0;
    iterate_start_ = 0.0;
    u_prev_.setZero();
    summary_ = MpcSolveSummary{};
  }

  const MpcSolveSummary& last_summary() const { return summary_; }
  /// False until the first successful solve (and after reset()).
  bool has_plan() const { return has_plan_; }
  /// The plan in use, [u_0, u_1, ...], each input held for step seconds from
  /// plan_start_time(). Meaningful when has_plan().
  const std::vector<double>& plan() const { return plan_; }
  double plan_start_time() const { return plan_start_; }
  /// The initial guess of the last solve (the warm start), for diagnostics
  /// and for replaying a solve (tests/control/test_mpc_optimum.cpp).
  const std::vector<double>& last_initial_guess() const { return start_; }
  /// The states predicted by the last solve's final evaluation.
  const std::vector<StateFixed>& predicted_states() const { return problem_.predicted_states(); }

 private:
  // The NLopt side.
  struct Solver {
    NloptHandle opt;
    MpcProblemT<Sys>* problem = nullptr;
    bool bad_value = false;  // the cost came out NaN/inf (e.g. a NaN estimate)

    // The C callback. MpcProblemT::evaluate is noexcept, so no exception can
    // cross into NLopt; a non-finite cost stops the solve instead.
    static double objective(unsigned /*n*/, const double* u, double* gradient,
                            void* data) noexcept {
      auto* self = static_cast<Solver*>(data);
      const double cost = self->problem->evaluate(u, gradient);
      if (!std::isfinite(cost)) {
        self->bad_value = true;
        nlopt_force_stop(self->opt.get());
      }
      return cost;
    }
  };

  InputFixed clip(const InputFixed& u) const { return u.cwiseMax(lo_).cwiseMin(hi_); }
  InputFixed knot(const std::vector<double>& plan, int k) const {
    return Eigen::Map<const InputFixed>(plan.data() + kU * k);
  }
  InputFixed plan_input_at(double elapsed) const {
    // The plan holds each input for one step (zero-order hold); past its end
    // the last input is held.
    const int n = problem_.horizon();
    const int k =
        std::clamp(static_cast<int>(std::floor(elapsed / problem_.step() + 1e-9)), 0, n - 1);
    return knot(plan_, k);
  }
  InputFixed cold_start_input(const StateFixed& x) const {
    if constexpr (kHasGoToGoalLaw<Sys>) {
      return go_to_goal_law(sys_, config_, lo_, hi_, approach_distance_, x);
    } else {
      (void)x;
      return clip(InputFixed::Zero());
    }
  }
  void warm_start(double t, const StateFixed& x_hat);

  Sys sys_;
  ControllerSettings config_;
  InputFixed lo_, hi_;
  double approach_distance_;
  MpcProblemT<Sys> problem_;
  std::unique_ptr<Solver> solver_;     // NLopt algorithms
  std::unique_ptr<BoxDdpT<Sys>> ddp_;  // box_ddp
  BoxDdpSettings ddp_settings_;
  std::vector<double> plan_;  // accepted plan, sized once
  bool has_plan_ = false;
  double plan_start_ = 0.0;
  // The latest iterate: the plan, or the partial result of a solve that hit a
  // limit. The next solve starts from it, so a hard cold start that needs more
  // than max_iterations converges over a few periods instead of never.
  std::vector<double> iterate_;
  bool has_iterate_ = false;
  double iterate_start_ = 0.0;
  std::vector<double> guess_;  // initial guess, overwritten by the result
  std::vector<double> start_;  // a copy of the initial guess
  InputFixed u_prev_ = InputFixed::Zero();
  MpcSolveSummary summary_;
};

/// The paper's robot.
using MpcController = MpcControllerT<model::Unicycle>;

template <class Sys>
void MpcControllerT<Sys>::warm_start(double t, const StateFixed& x_hat) {
  const int n = problem_.horizon();
  const double elapsed = std::max(0.0, t - iterate_start_);
  StateFixed x = x_hat;  // cold start: roll the go-to-goal law out over the horizon
  for (int k = 0; k < n; ++k) {
    InputFixed u;
    if (!has_iterate_) {
      u = cold_start_input(x);
      x = rk4_step<double>(sys_, x, u, problem_.step());
    } else {
      // New knot k sits at elapsed + k * step on the iterate's time axis. When
      // the control period equals the step this is exactly the plan shifted
      // one step; otherwise the neighbouring knots are blended linearly.
      const double s = elapsed / problem_.step() + k;
      const int j = static_cast<int>(std::floor(s + 1e-9));
      if (j >= n - 1) {
        u = knot(iterate_, n - 1);
      } else {
        const double f = std::max(0.0, s - j);
        u = (1.0 - f) * knot(iterate_, j) + f * knot(iterate_, j + 1);
      }
    }
    u = clip(u);
    for (int i = 0; i < kU; ++i) guess_[kU * k + i] = u(i);
  }
}

template <class Sys>
ControllerOutput MpcControllerT<Sys>::compute(double t, const StateVector& x_hat_in) {
  const StateFixed x_hat = x_hat_in;
  summary_ = MpcSolveSummary{};
  bool solved = false;
  if (x_hat.allFinite() && std::isfinite(t)) {
    summary_.warm_started = has_iterate_;
    warm_start(t, x_hat);
    start_ = guess_;  // same size: no allocation
    problem_.set_initial_state(x_hat);
    problem_.set_previous_input(u_prev_);
    bool converged = false, limited = false, usable = false;
    double cost = 0.0;
    if (ddp_) {
      const BoxDdpResult r = ddp_->solve(problem_, lo_, hi_, guess_.data(), ddp_settings_);
      summary_.box_ddp = true;
      summary_.ddp_status = r.status;
      summary_.evaluations = r.rollouts;
      summary_.iterations = r.iterations;
      cost = r.cost;
      converged = r.status == BoxDdpStatus::kConverged;
      // A stalled solve still returns a plan no worse than its guess.
      limited = r.status == BoxDdpStatus::kMaxIterations || r.status == BoxDdpStatus::kMaxTime ||
                r.status == BoxDdpStatus::kStalled;
      usable =
          r.status != BoxDdpStatus::kNonFinite && std::isfinite(cost) && detail::all_finite(guess_);
    } else {
      solver_->bad_value = false;
      const nlopt_result r = nlopt_optimize(solver_->opt.get(), guess_.data(), &cost);
      summary_.nlopt_result = static_cast<int>(r);
      summary_.evaluations = nlopt_get_numevals(solver_->opt.get());
      converged = detail::converged(r);
      limited = detail::limited(r);
      usable = !solver_->bad_value && std::isfinite(cost) && detail::all_finite(guess_);
    }
    if (usable && (converged || limited)) {
      iterate_ = guess_;  // same size: no allocation
      iterate_start_ = t;
      has_iterate_ = true;
    }
    solved = usable && converged;
    if (solved) {
      plan_ = iterate_;  // same size: no allocation
      plan_start_ = t;
      has_plan_ = true;
      summary_.cost = cost;
    }
  }

  ControllerOutput out;
  out.iterations = summary_.evaluations;
  InputFixed u;
  if (solved) {
    u = knot(plan_, 0);
    out.status = ControllerStatus::kSolved;
  } else {
    // The previous plan, shifted to now; with none, the box point nearest zero.
    u = has_plan_ ? plan_input_at(std::max(0.0, t - plan_start_)) : InputFixed::Zero();
    out.status = ControllerStatus::kFallback;
    summary_.fallback = true;
  }
  u = clip(u);
  if (!u.allFinite()) u = clip(InputFixed::Zero());
  u_prev_ = u;
  out.u = u;
  return out;
}

}  // namespace hocbf::control
