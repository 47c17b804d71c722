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
//
// FilterProblem is the runtime interface, with states and inputs of the
// system's size; SystemFilterProblem<Sys> (system_filter_problem.hpp)
// implements it once for every registered system, and the registry's
// make_filter_problem builds the one a scenario needs.
#include <array>
#include <optional>
#include <vector>

#include "hocbf/barrier/class_k.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/robust/lipschitz.hpp"
#include "hocbf/types.hpp"

namespace hocbf::filter {

/// One barrier at one estimate.
struct BarrierTerms {
  int relative_degree = 0;
  std::array<double, barrier::kMaxRelativeDegree> psi{};  ///< psi_0..psi_{m-1}
  double lf_m_h = 0.0;                                    ///< Lf^m h
  InputVector lg_lf_m1_h;                                 ///< Lg Lf^{m-1} h  (G)
  double o_h = 0.0;                                       ///< O(h)
  double alpha_m_psi = 0.0;                               ///< alpha_m(psi_{m-1})
  double F = 0.0;                                         ///< Lf^m h + O(h) + alpha_m(psi_{m-1})
  double l_sum = 0.0;                                     ///< L_sum for the eps asked for
  double l_g = 0.0;                                       ///< L[Lg Lf^{m-1} h] for that eps
};

/// The condition c(x, u) = F + G u of one barrier at one state.
struct ConditionValue {
  double F = 0.0;
  InputVector G;
};

struct Feasibility {
  bool feasible = false;  ///< some u in the box has every margin >= -tolerance
  InputVector u;          ///< the input in the box with the largest smallest margin
  double max_min_margin = 0.0;
};

class FilterProblem {
 public:
  virtual ~FilterProblem() = default;

  virtual int barrier_count() const = 0;
  virtual int state_dim() const = 0;
  virtual int input_dim() const = 0;
  /// The relative degree of barrier i.
  virtual int relative_degree(int i) const = 0;
  /// mr-cbf or ho-mr-cbf.
  virtual bool robust() const = 0;
  /// The eps the filter uses: filter.epsilon for the robust types, 0 otherwise.
  virtual double filter_epsilon() const = 0;
  virtual const model::InputBounds& input_bounds() const = 0;

  /// h_i(x).
  virtual double barrier_value(int i, const StateVector& x) const = 0;
  /// F_i and G_i at x.
  virtual ConditionValue condition(int i, const StateVector& x) const = 0;
  /// L_sum and L_g of barrier i over the eps-ball around x_hat (filter.lipschitz.mode).
  virtual robust::LipschitzBounds lipschitz(int i, const StateVector& x_hat, double eps) const = 0;
  /// The same constants as functions of eps, where the mode gives them so
  /// (analytic, manual): at(eps) is lipschitz(i, x_hat, eps), the same double.
  /// Empty in sampled mode (the samples move with eps).
  virtual std::optional<robust::LipschitzInEps> lipschitz_in_eps(
      int i, const StateVector& x_hat) const = 0;
  /// Lipschitz constants of psi_0..psi_{m-1} of barrier i over the eps-ball
  /// (analytic where derived, else sampled).
  virtual std::array<double, barrier::kMaxRelativeDegree> psi_lipschitz(int i,
                                                                        const StateVector& x_hat,
                                                                        double eps) const = 0;
  /// Every term of barrier i at x_hat, with the constants for eps.
  virtual BarrierTerms terms(int i, const StateVector& x_hat, double eps) const = 0;
  /// Is there an input in the box with every margin >= 0 at x_hat for eps
  /// (constants for that eps)? Uses the problem's own solver scratch: one
  /// FilterProblem per thread.
  virtual Feasibility feasibility(const StateVector& x_hat, double eps) = 0;

  /// The time every evaluation above is made at (s; 0 until set): a barrier
  /// that depends on time (a moving obstacle) is evaluated at it, the others
  /// do not read it. The closed loop sets the control instant before each
  /// solve; the error-bound maps refuse moving obstacles.
  void set_time(double t) { time_ = t; }
  double time() const { return time_; }

 protected:
  double time_ = 0.0;
};

}  // namespace hocbf::filter
