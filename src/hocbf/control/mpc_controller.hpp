#pragma once
// The paper's performance controller: nonlinear MPC of the unicycle on the
// estimate, safety-agnostic on purpose (no obstacle term; the filter corrects
// it). Each compute() warm-starts NLopt from the previous plan shifted by the
// time elapsed (a cold start from a rollout of the go-to-goal law), and falls
// back to the previous plan, shifted, when the solve fails or hits a limit
// (controller.max_iterations caps NLopt's cost+gradient evaluations,
// controller.max_time its wall time); it never throws for a solver failure.
// docs/mpc.md.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/control/mpc_problem.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/types.hpp"

namespace hocbf::control {

/// What the last solve did (Ceres-style summary beside the status).
struct MpcSolveSummary {
  int nlopt_result = 0;       ///< the nlopt_result code of nlopt_optimize
  int evaluations = 0;        ///< cost/gradient evaluations
  double cost = 0.0;          ///< cost of the solution (when not a fallback)
  bool warm_started = false;  ///< the initial guess came from a previous solve
  bool fallback = false;      ///< the previous plan, shifted, was used
};

class MpcController final : public PerformanceController {
 public:
  /// config should have passed validate_controller; bounds lo <= hi. Throws
  /// InputError for a horizon < 1, a step <= 0 or an unsupported algorithm.
  /// approach_distance: see goal_approach.hpp (a scenario key is requested).
  MpcController(const config::ControllerConfig& config, const config::InputBounds& bounds,
                double approach_distance);
  ~MpcController() override;
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  ControllerOutput compute(double t, const Eigen::Ref<const State>& x_hat) override;
  void reset() override;

  const MpcSolveSummary& last_summary() const { return summary_; }
  /// False until the first successful solve (and after reset()).
  bool has_plan() const { return has_plan_; }
  /// The plan in use, [a_0, omega_0, a_1, ...], each input held for step seconds
  /// from plan_start_time(). Meaningful when has_plan().
  const std::vector<double>& plan() const { return plan_; }
  double plan_start_time() const { return plan_start_; }
  /// The states predicted by the last solve's final evaluation.
  const std::vector<State>& predicted_states() const { return problem_.predicted_states(); }

 private:
  struct Solver;  // the NLopt side, kept out of this header
  Input plan_input_at(double elapsed) const;
  void warm_start(double t, const State& x_hat);

  config::ControllerConfig config_;
  config::InputBounds bounds_;
  double approach_distance_;
  MpcProblem problem_;
  std::unique_ptr<Solver> solver_;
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
  Input u_prev_ = Input::Zero();
  MpcSolveSummary summary_;
};

}  // namespace hocbf::control
