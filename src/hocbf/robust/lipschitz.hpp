#pragma once
// Lipschitz constants of the HO-MR-CBF condition's terms with respect to the
// state components the measurement error touches, valid over the eps-ball
// around the estimate (docs/math.md section 3, which derives the analytic
// ones):
//   L_sum = L[Lf^m h] + sum_{i=1}^{m-1} L[Lf^i(alpha_{m-i} o psi_{m-i-1})] + L[alpha_m o psi_{m-1}]
//   L_g   = L[Lg Lf^{m-1} h]   (spectral norm: it multiplies ||u||)
#include <algorithm>
#include <array>
#include <vector>

#include "hocbf/barrier/class_k.hpp"
#include "hocbf/robust/ball_samples.hpp"
#include "hocbf/types.hpp"

namespace hocbf::robust {

struct LipschitzBounds {
  double l_sum = 0.0;
  double l_g = 0.0;
};

/// The constants at one estimate as functions of eps, where only one term of
/// L_sum grows with eps, linearly (the analytic constants; manual ones do
/// not grow): the error-bound searches ask for many eps at one estimate and
/// evaluate only at() per eps, not the trigonometry and norms behind it.
/// at(eps) is the same double as the formula written out for that eps.
struct LipschitzInEps {
  double fixed = 0.0;  ///< the terms of L_sum that do not depend on eps
  double grown = 0.0;  ///< the eps-independent part of the term that grows with eps
  double slope = 0.0;  ///< its growth per metre of eps
  double l_g = 0.0;    ///< L[Lg Lf^{m-1} h] (does not depend on eps here)
  LipschitzBounds at(double eps) const { return {fixed + (grown + slope * eps), l_g}; }
};

/// Exact local bounds for the unicycle, one circle and linear class-K
/// (alpha_i(s) = p_i s), position-only error, over the eps-ball around x_hat:
///   L[Lf^2 h] = 0, L[Lf(alpha_1 o h)] = 2 p1 |v|,
///   L[alpha_2 o psi_1] = p2 ||2 v n + 2 p1 d_hat|| + 2 p1 p2 eps,
///   L[Lg Lf h] = 2 max(1, |v|).
LipschitzBounds analytic_unicycle_circle(const State& x_hat, const Vec2& center, double p1,
                                         double p2, double eps);
/// The same as a function of eps (analytic_unicycle_circle is its at(eps)).
LipschitzInEps analytic_unicycle_circle_in_eps(const State& x_hat, const Vec2& center, double p1,
                                               double p2);

/// Lipschitz constants of psi_0 = h and psi_1 over the same ball (for the
/// start check): L[h] = 2 (||d_hat|| + eps), L[psi_1] = ||2 v n + 2 p1 d_hat|| + 2 p1 eps.
/// The unicycle and a circle moving at OBSTACLE_VELOCITY, its centre CENTER
/// at the time of the solve: the static formulas with the robot's velocity
/// v n replaced by the relative velocity q = v n - w (docs/math.md,
/// "Time-varying barriers"); L_g does not change (Lg Lf h has no w).
LipschitzInEps analytic_unicycle_moving_circle_in_eps(const State& x_hat, const Vec2& center,
                                                      const Vec2& obstacle_velocity, double p1,
                                                      double p2);
std::array<double, 2> analytic_unicycle_moving_circle_psi(const State& x_hat, const Vec2& center,
                                                          const Vec2& obstacle_velocity, double p1,
                                                          double eps);
std::array<double, 2> analytic_unicycle_circle_psi(const State& x_hat, const Vec2& center,
                                                   double p1, double eps);

/// The double integrator [x, y, vx, vy] and one circle, linear class-K,
/// position-only error (docs/math.md): with d = p - c and velocity w,
///   L[Lf^2 h] = 0, L[Lf(alpha_1 o h)] = 2 p1 |w|,
///   L[alpha_2 o psi_1] = p2 ||2 w + 2 p1 d_hat|| + 2 p1 p2 eps,  L[Lg Lf h] = 2.
LipschitzBounds analytic_double_integrator_circle(const Eigen::Vector4d& x_hat, const Vec2& center,
                                                  double p1, double p2, double eps);
/// The same as a function of eps (analytic_double_integrator_circle is its at(eps)).
LipschitzInEps analytic_double_integrator_circle_in_eps(const Eigen::Vector4d& x_hat,
                                                        const Vec2& center, double p1, double p2);
/// L[h] = 2 (||d_hat|| + eps), L[psi_1] = ||2 w + 2 p1 d_hat|| + 2 p1 eps.
std::array<double, 2> analytic_double_integrator_circle_psi(const Eigen::Vector4d& x_hat,
                                                            const Vec2& center, double p1,
                                                            double eps);

/// The adaptive cruise control's headway barrier with an error on the gap z
/// only, linear class-K (relative degree 1): h is z minus a function of v, and
/// Lf h and Lg h do not depend on z, so L[Lf h] = 0, L[alpha_1 o h] = p1,
/// L[Lg h] = 0 (exact, global). L[h] = 1.
inline LipschitzBounds analytic_acc_headway_gap(double p1) { return {p1, 0.0}; }
inline LipschitzInEps analytic_acc_headway_gap_in_eps(double p1) { return {p1, 0.0, 0.0, 0.0}; }

/// x_hat + eps e for a unit-ball point e laid over the listed components.
template <class StateVec>
StateVec ball_point(const StateVec& x_hat, double eps, const std::vector<int>& components,
                    const Eigen::Vector4d& unit) {
  StateVec x = x_hat;
  for (std::size_t k = 0; k < components.size(); ++k) {
    x(components[k]) += eps * unit(static_cast<int>(k));
  }
  return x;
}

/// An ESTIMATE, not a bound: the largest gradient norm of each term over the
/// samples of the eps-ball, times safety_factor. Chain is a DerivativeChain.
/// The ball is in x only (a time-varying barrier's t is known exactly), at
/// time t.
template <class Chain>
LipschitzBounds sampled_lipschitz(const Chain& chain, const typename Chain::StateVec& x_hat,
                                  double eps, const std::vector<int>& components,
                                  const BallSamples& samples, double safety_factor,
                                  double t = 0.0) {
  const int m = chain.relative_degree();
  std::array<double, barrier::kMaxRelativeDegree + 1> worst{};
  double worst_g = 0.0;
  for (const Eigen::Vector4d& e : samples.points()) {
    const auto s = chain.sensitivity(ball_point(x_hat, eps, components, e), components, t);
    for (int i = 0; i <= m; ++i) worst[i] = std::max(worst[i], s.sum_term_gradient[i]);
    worst_g = std::max(worst_g, s.g_jacobian);
  }
  LipschitzBounds out;
  for (int i = 0; i <= m; ++i) out.l_sum += worst[i];
  out.l_sum *= safety_factor;
  out.l_g = safety_factor * worst_g;
  return out;
}

/// The same estimate for psi_0..psi_{m-1} (the start check with sampled or
/// manual constants).
template <class Chain>
std::array<double, barrier::kMaxRelativeDegree> sampled_psi_lipschitz(
    const Chain& chain, const typename Chain::StateVec& x_hat, double eps,
    const std::vector<int>& components, const BallSamples& samples, double safety_factor,
    double t = 0.0) {
  std::array<double, barrier::kMaxRelativeDegree> worst{};
  for (const Eigen::Vector4d& e : samples.points()) {
    const auto s = chain.sensitivity(ball_point(x_hat, eps, components, e), components, t);
    for (int i = 0; i < chain.relative_degree(); ++i) {
      worst[i] = std::max(worst[i], s.psi_gradient[i]);
    }
  }
  for (double& w : worst) w *= safety_factor;
  return worst;
}

}  // namespace hocbf::robust
