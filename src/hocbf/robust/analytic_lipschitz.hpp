#pragma once
// Which (system, barrier kind) pairs have analytic Lipschitz constants
// (lipschitz.hpp, derived in docs/math.md), and the dispatch to them. Every
// other pair uses filter.lipschitz.mode sampled or manual; asking for
// analytic there is refused with the reason (analytic_unavailable).
#include <algorithm>
#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/class_k.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/robust/lipschitz.hpp"

namespace hocbf::robust {

namespace detail {
inline bool same_components(std::vector<int> a, std::vector<int> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}
/// "a circle", "an ellipse", "an expression" (a kind's name in a message).
inline std::string with_article(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string("aeiou").find(kind[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + kind;
}
}  // namespace detail

/// Empty when analytic constants exist for barrier B of system Sys with
/// class-K type TYPE, error components COMPONENTS and relative degree M;
/// otherwise why not (one sentence, for the validation message).
template <class Sys>
std::string analytic_unavailable(const barrier::AnyBarrier& b, barrier::ClassKType type,
                                 const std::vector<int>& components, int m) {
  if (type != barrier::ClassKType::kLinear) {
    return "analytic Lipschitz constants are derived for linear class-K functions only, and "
           "filter.class_k.type is power";
  }
  const bool circle = b.get_if<barrier::CircleBarrier>() != nullptr;
  if constexpr (std::is_same_v<Sys, model::Unicycle> ||
                std::is_same_v<Sys, model::DoubleIntegrator>) {
    if (!circle) {
      return std::string("analytic Lipschitz constants are derived for circles only with ") +
             Sys::kType + ", and this barrier is " + detail::with_article(b.type());
    }
    if (!detail::same_components(components, {Sys::kPositionX, Sys::kPositionY})) {
      return "analytic Lipschitz constants are derived for a position-only error, and "
             "filter.error_components is not the position";
    }
    if (m != 2) return "analytic Lipschitz constants are derived for relative degree 2";
    return {};
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    if (b.get_if<barrier::AccHeadwayBarrier>() == nullptr) {
      return std::string(
                 "analytic Lipschitz constants of acc are derived for the acc_headway "
                 "barrier only, and this barrier is ") +
             detail::with_article(b.type());
    }
    if (components != std::vector<int>{2}) {
      return "analytic Lipschitz constants of acc are derived for an error on the gap z only";
    }
    if (m != 1) return "analytic Lipschitz constants of acc are derived for relative degree 1";
    return {};
  } else {
    return std::string("no analytic Lipschitz constants are derived for model ") + Sys::kType;
  }
}

/// L_sum and L_g over the eps-ball around x_hat as functions of eps (the pair
/// must be available), at time t. A moving circle (docs/math.md,
/// "Time-varying barriers"): its centre at t, and the velocity relative to
/// it where the static formulas have the robot's; a static one takes the
/// static formulas as they were (the same doubles).
template <class Sys>
LipschitzInEps analytic_bounds_in_eps(const barrier::AnyBarrier& b, const barrier::ClassK& k,
                                      const typename Sys::template StateT<double>& x_hat,
                                      double t = 0.0) {
  if constexpr (std::is_same_v<Sys, model::Unicycle>) {
    const auto* c = b.get_if<barrier::CircleBarrier>();
    if (c->time_varying()) {
      return analytic_unicycle_moving_circle_in_eps(x_hat, c->center_at(t), c->velocity,
                                                    k.penalty(1), k.penalty(2));
    }
    return analytic_unicycle_circle_in_eps(x_hat, c->center, k.penalty(1), k.penalty(2));
  } else if constexpr (std::is_same_v<Sys, model::DoubleIntegrator>) {
    const auto* c = b.get_if<barrier::CircleBarrier>();
    if (c->time_varying()) {
      // Galilean: the static circle at c(t) seen with the relative velocity
      Eigen::Vector4d relative = x_hat;
      relative.tail<2>() -= c->velocity;
      return analytic_double_integrator_circle_in_eps(relative, c->center_at(t), k.penalty(1),
                                                      k.penalty(2));
    }
    return analytic_double_integrator_circle_in_eps(x_hat, c->center, k.penalty(1), k.penalty(2));
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    (void)t;
    return analytic_acc_headway_gap_in_eps(k.penalty(1));
  } else {
    (void)b, (void)k, (void)x_hat, (void)t;
    return {};
  }
}

/// L_sum and L_g over the eps-ball around x_hat (the pair must be available).
template <class Sys>
LipschitzBounds analytic_bounds(const barrier::AnyBarrier& b, const barrier::ClassK& k,
                                const typename Sys::template StateT<double>& x_hat, double eps,
                                double t = 0.0) {
  return analytic_bounds_in_eps<Sys>(b, k, x_hat, t).at(eps);
}

/// Lipschitz constants of psi_0..psi_{m-1} over the eps-ball (same pairs), at time t.
template <class Sys>
std::array<double, barrier::kMaxRelativeDegree> analytic_psi_bounds(
    const barrier::AnyBarrier& b, const barrier::ClassK& k,
    const typename Sys::template StateT<double>& x_hat, double eps, double t = 0.0) {
  std::array<double, barrier::kMaxRelativeDegree> out{};
  if constexpr (std::is_same_v<Sys, model::Unicycle>) {
    const auto* c = b.get_if<barrier::CircleBarrier>();
    const auto a = c->time_varying()
                       ? analytic_unicycle_moving_circle_psi(x_hat, c->center_at(t), c->velocity,
                                                             k.penalty(1), eps)
                       : analytic_unicycle_circle_psi(x_hat, c->center, k.penalty(1), eps);
    out[0] = a[0];
    out[1] = a[1];
  } else if constexpr (std::is_same_v<Sys, model::DoubleIntegrator>) {
    const auto* c = b.get_if<barrier::CircleBarrier>();
    Eigen::Vector4d relative = x_hat;
    if (c->time_varying()) relative.tail<2>() -= c->velocity;
    const auto a =
        analytic_double_integrator_circle_psi(relative, c->center_at(t), k.penalty(1), eps);
    out[0] = a[0];
    out[1] = a[1];
  } else if constexpr (std::is_same_v<Sys, model::AdaptiveCruise>) {
    (void)t;
    out[0] = 1.0;  // dh/dz = 1
  } else {
    (void)b, (void)k, (void)x_hat, (void)eps, (void)t;
  }
  return out;
}

}  // namespace hocbf::robust
