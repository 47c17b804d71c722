#pragma once
// The filter's problem at an estimate, as a public API (for the filter itself,
// the `filter` command and the error-bound map): every barrier's chain terms,
// its Lipschitz constants for a given eps, the conditions, the margins, and
// whether any input in the box satisfies them all.
//
//   margin_i(u) = F_i + G_i u - eps (L_sum_i(eps) + L_g_i(eps) ||u||)
//
// The constants depend on eps in analytic and sampled mode (the eps-ball they
// hold over grows with it); manual constants do not.
#include <array>
#include <memory>
#include <vector>

#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/config/scenario.hpp"
#include "hocbf/filter/barrier_condition.hpp"
#include "hocbf/filter/condition_solver.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/robust/ball_samples.hpp"
#include "hocbf/robust/lipschitz.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

using UnicycleCircleChain = barrier::DerivativeChain<model::Unicycle, barrier::CircleBarrier>;

/// One barrier at one estimate.
struct BarrierTerms {
  int relative_degree = 0;
  std::array<double, barrier::kMaxRelativeDegree> psi{};  ///< psi_0..psi_{m-1}
  double lf_m_h = 0.0;                                    ///< Lf^m h
  Input lg_lf_m1_h = Input::Zero();                       ///< Lg Lf^{m-1} h  (G)
  double o_h = 0.0;                                       ///< O(h)
  double alpha_m_psi = 0.0;                               ///< alpha_m(psi_{m-1})
  double F = 0.0;                                         ///< Lf^m h + O(h) + alpha_m(psi_{m-1})
  double l_sum = 0.0;                                     ///< L_sum for the eps asked for
  double l_g = 0.0;                                       ///< L[Lg Lf^{m-1} h] for that eps
};

struct Feasibility {
  bool feasible = false;    ///< some u in the box has every margin >= -tolerance
  Input u = Input::Zero();  ///< the input in the box with the largest smallest margin
  double max_min_margin = 0.0;
};

class FilterProblem {
 public:
  /// The scenario must have passed validate_filter (any filter.type; for
  /// `none` the chain is still built, with eps taken as asked).
  explicit FilterProblem(const config::Scenario& scenario);

  int barrier_count() const { return static_cast<int>(chains_.size()); }
  /// The relative degree of barrier i.
  int relative_degree(int i) const { return chains_[static_cast<size_t>(i)].relative_degree(); }
  /// mr-cbf or ho-mr-cbf.
  bool robust() const { return robust_; }
  /// The eps the filter uses: filter.epsilon for the robust types, 0 otherwise.
  double filter_epsilon() const { return filter_eps_; }
  const config::InputBounds& input_bounds() const { return bounds_; }
  const UnicycleCircleChain& chain(int i) const { return chains_[static_cast<size_t>(i)]; }

  /// L_sum and L_g of barrier i over the eps-ball around x_hat (filter.lipschitz.mode).
  robust::LipschitzBounds lipschitz(int i, const State& x_hat, double eps) const;
  /// Lipschitz constants of psi_0..psi_{m-1} of barrier i over the eps-ball
  /// (analytic for the unicycle circle with linear class-K, else sampled).
  std::array<double, barrier::kMaxRelativeDegree> psi_lipschitz(int i, const State& x_hat,
                                                                double eps) const;
  /// Every term of barrier i at x_hat, with the constants for eps.
  BarrierTerms terms(int i, const State& x_hat, double eps) const;
  /// The conditions of every barrier (out: barrier_count() entries). With
  /// eps = 0 the constants are not computed (they would be multiplied by 0).
  void conditions(const State& x_hat, double eps, BarrierCondition* out) const;
  /// margin_i(u) of one condition.
  static double margin(const BarrierCondition& c, double eps, const Input& u) {
    return condition_margin(c, eps, u);
  }
  /// Is there an input in the box with every margin >= 0 at x_hat for eps
  /// (constants for that eps)? Uses the problem's own solver scratch: one
  /// FilterProblem per thread.
  Feasibility feasibility(const State& x_hat, double eps);

 private:
  std::vector<UnicycleCircleChain> chains_;
  config::InputBounds bounds_;
  config::LipschitzConfig lipschitz_;
  std::vector<int> error_components_;
  std::unique_ptr<robust::BallSamples> samples_;
  std::vector<Vec2> centers_;
  bool robust_ = false;
  bool analytic_ok_ =
      false;  ///< the analytic formulas apply (unicycle, circle, linear, m=2, position)
  double filter_eps_ = 0.0;
  std::unique_ptr<ConditionSolver> solver_;
  std::vector<BarrierCondition> scratch_;
};

/// The relative degree of obstacle i's barrier with the scenario's model, found
/// at probes around the initial state (degree 0 if not found up to
/// kMaxRelativeDegree, or if the chain overflowed there: not_finite).
barrier::RelativeDegree barrier_relative_degree(const config::Scenario& scenario, int obstacle);

}  // namespace hocbf::filter
