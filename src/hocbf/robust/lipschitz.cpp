#include "hocbf/robust/lipschitz.hpp"

#include <algorithm>
#include <cmath>

namespace hocbf::robust {

LipschitzInEps analytic_unicycle_circle_in_eps(const State& x_hat, const Vec2& center, double p1,
                                               double p2) {
  const double v = x_hat(2);
  const Vec2 n(std::cos(x_hat(3)), std::sin(x_hat(3)));
  const Vec2 d_hat = x_hat.head<2>() - center;
  LipschitzInEps out;
  // Lf^2 h = 2 v^2 does not depend on position.
  const double l_lf2h = 0.0;
  // Lf(alpha_1 o h) = 2 p1 v d.n: gradient 2 p1 v n in position.
  const double l_lf_alpha1_h = 2.0 * p1 * std::abs(v);
  out.fixed = l_lf2h + l_lf_alpha1_h;
  // alpha_2 o psi_1 = p2 (2 v d.n + p1 (|d|^2 - D^2)): gradient p2 (2 v n + 2 p1 d),
  // whose norm over |d - d_hat| <= eps is at most p2 ||2 v n + 2 p1 d_hat|| + 2 p1 p2 eps.
  out.grown = p2 * (2.0 * v * n + 2.0 * p1 * d_hat).norm();
  out.slope = 2.0 * p1 * p2;
  // Lg Lf h = [2 d.n, 2 v d.n_perp] is linear in d with Jacobian rows 2 n and
  // 2 v n_perp (orthogonal): spectral norm 2 max(1, |v|).
  out.l_g = 2.0 * std::max(1.0, std::abs(v));
  return out;
}

LipschitzInEps analytic_unicycle_moving_circle_in_eps(const State& x_hat, const Vec2& center,
                                                      const Vec2& obstacle_velocity, double p1,
                                                      double p2) {
  const double v = x_hat(2);
  const Vec2 n(std::cos(x_hat(3)), std::sin(x_hat(3)));
  const Vec2 q = v * n - obstacle_velocity;  // the velocity relative to the obstacle
  const Vec2 d_hat = x_hat.head<2>() - center;
  LipschitzInEps out;
  // Lf~^2 h = 2 |q|^2: no position. Lf~(alpha_1 o h) = 2 p1 d.q: gradient 2 p1 q.
  out.fixed = 2.0 * p1 * q.norm();
  // alpha_2 o psi_1 = p2 (2 d.q + p1 (|d|^2 - D^2)): gradient p2 (2 q + 2 p1 d).
  out.grown = p2 * (2.0 * q + 2.0 * p1 * d_hat).norm();
  out.slope = 2.0 * p1 * p2;
  out.l_g = 2.0 * std::max(1.0, std::abs(v));  // Lg Lf~ h = Lg Lf h: w drops out
  return out;
}

std::array<double, 2> analytic_unicycle_moving_circle_psi(const State& x_hat, const Vec2& center,
                                                          const Vec2& obstacle_velocity, double p1,
                                                          double eps) {
  const double v = x_hat(2);
  const Vec2 n(std::cos(x_hat(3)), std::sin(x_hat(3)));
  const Vec2 q = v * n - obstacle_velocity;
  const Vec2 d_hat = x_hat.head<2>() - center;
  return {2.0 * (d_hat.norm() + eps), (2.0 * q + 2.0 * p1 * d_hat).norm() + 2.0 * p1 * eps};
}

LipschitzBounds analytic_unicycle_circle(const State& x_hat, const Vec2& center, double p1,
                                         double p2, double eps) {
  return analytic_unicycle_circle_in_eps(x_hat, center, p1, p2).at(eps);
}

std::array<double, 2> analytic_unicycle_circle_psi(const State& x_hat, const Vec2& center,
                                                   double p1, double eps) {
  const double v = x_hat(2);
  const Vec2 n(std::cos(x_hat(3)), std::sin(x_hat(3)));
  const Vec2 d_hat = x_hat.head<2>() - center;
  return {2.0 * (d_hat.norm() + eps), (2.0 * v * n + 2.0 * p1 * d_hat).norm() + 2.0 * p1 * eps};
}

LipschitzInEps analytic_double_integrator_circle_in_eps(const Eigen::Vector4d& x_hat,
                                                        const Vec2& center, double p1, double p2) {
  const Vec2 w = x_hat.tail<2>();
  const Vec2 d_hat = x_hat.head<2>() - center;
  LipschitzInEps out;
  // Lf^2 h = 2 |w|^2: no position. Lf(alpha_1 o h) = 2 p1 d.w: gradient 2 p1 w.
  // alpha_2 o psi_1 = p2 (2 d.w + p1 (|d|^2 - D^2)): gradient p2 (2 w + 2 p1 d),
  // at most p2 ||2 w + 2 p1 d_hat|| + 2 p1 p2 eps over |d - d_hat| <= eps.
  // (Summed as (2 p1 |w| + p2 ||.||) + 2 p1 p2 eps: grown stays 0.)
  out.fixed = 2.0 * p1 * w.norm() + p2 * (2.0 * w + 2.0 * p1 * d_hat).norm();
  out.slope = 2.0 * p1 * p2;
  // Lg Lf h = 2 d: Jacobian 2 I, spectral norm 2.
  out.l_g = 2.0;
  return out;
}

LipschitzBounds analytic_double_integrator_circle(const Eigen::Vector4d& x_hat, const Vec2& center,
                                                  double p1, double p2, double eps) {
  return analytic_double_integrator_circle_in_eps(x_hat, center, p1, p2).at(eps);
}

std::array<double, 2> analytic_double_integrator_circle_psi(const Eigen::Vector4d& x_hat,
                                                            const Vec2& center, double p1,
                                                            double eps) {
  const Vec2 w = x_hat.tail<2>();
  const Vec2 d_hat = x_hat.head<2>() - center;
  return {2.0 * (d_hat.norm() + eps), (2.0 * w + 2.0 * p1 * d_hat).norm() + 2.0 * p1 * eps};
}

}  // namespace hocbf::robust
