#pragma once
// The CLF-QP performance controller (controller.type: clf_qp), as in Ames et
// al. (CDC 2014) and the CBF-CLF-Helper ACC demo, for any system with a speed:
//   V(x) = (speed(x) - speed_ref)^2,
//   min_{u in box, d} 1/2 w |u - u_ref(x)|^2 + 1/2 p d^2
//   s.t.  LfV(x) + LgV(x) u + rate V(x) <= d,
// with u_ref the least-norm input that holds the speed (Lf s + Lg s u_ref = 0;
// for acc that is F = Fr(v), the demo's reference). For a given u the best
// slack is d = max(0, LfV + LgV u + rate V), so the QP is the minimisation of
// the convex piecewise quadratic
//   phi(u) = 1/2 w |u - u_ref|^2 + 1/2 p max(0, a.u - b)^2,  a = LgV, b = -LfV - rate V,
// over the box, solved exactly: the minimiser is the stationary point of phi
// restricted to one face of the box (each input free, at its lower or at its
// upper bound) on one branch of the max, so the best of those 2 * 3^m
// candidates that lies in the box is it. No solver, no iteration, no failure.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "hocbf/control/controller_settings.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/math/dual.hpp"
#include "hocbf/model/input_bounds.hpp"
#include "hocbf/model/system_traits.hpp"

namespace hocbf::control {

template <class Sys, class = void>
struct HasClfInputWeight : std::false_type {};
template <class Sys>
struct HasClfInputWeight<
    Sys, std::void_t<decltype(std::declval<const Sys&>().default_clf_input_weight())>>
    : std::true_type {};

/// The input weight w when controller.clf_qp.input_weight is not given: the
/// system's default_clf_input_weight() (acc: 2 / m^2, the demo's choice), else 1.
template <class Sys>
double default_clf_input_weight(const Sys& sys) {
  if constexpr (HasClfInputWeight<Sys>::value) {
    return sys.default_clf_input_weight();
  } else {
    (void)sys;
    return 1.0;
  }
}

template <class Sys>
class ClfQpControllerT final : public PerformanceController {
  static_assert(model::kHasSpeed<Sys>, "clf_qp needs a system with a speed");

 public:
  static constexpr int kN = Sys::kStateDim;
  static constexpr int kU = Sys::kInputDim;
  using StateFixed = typename Sys::template StateT<double>;
  using InputFixed = typename Sys::template InputT<double>;

  ClfQpControllerT(const Sys& sys, const ControllerSettings& config,
                   const model::InputBounds& bounds)
      : sys_(sys),
        speed_ref_(config.speed_ref),
        rate_(config.clf_qp.rate),
        w_(config.clf_qp.input_weight >= 0.0 ? config.clf_qp.input_weight
                                             : default_clf_input_weight(sys)),
        p_(config.clf_qp.slack_weight),
        lo_(bounds.lo),
        hi_(bounds.hi) {}

  /// What the last compute() found (for tests and the docs).
  struct Terms {
    double V = 0.0, LfV = 0.0, slack = 0.0;
    InputFixed LgV = InputFixed::Zero(), u_ref = InputFixed::Zero();
  };
  const Terms& last_terms() const { return terms_; }

  ControllerOutput compute(double /*t*/, const StateVector& x_hat) override {
    ControllerOutput out;
    const StateFixed x = x_hat;
    InputFixed u = InputFixed::Zero().cwiseMax(lo_).cwiseMin(hi_);
    if (!x.allFinite()) {
      out.status = ControllerStatus::kFallback;
      out.u = u;
      return out;
    }
    // Speed s and its Lie derivatives along f and the columns of g.
    const auto f = sys_.template drift<double>(x);
    const auto g = sys_.template input_matrix<double>(x);
    const double s = sys_.template speed<double>(x);
    const double lf_s = directional(x, f);
    InputFixed lg_s;
    for (int j = 0; j < kU; ++j) lg_s(j) = directional(x, StateFixed(g.col(j)));
    const double e = s - speed_ref_;
    Terms& t = terms_;
    t.V = e * e;
    t.LfV = 2.0 * e * lf_s;
    t.LgV = 2.0 * e * lg_s;
    const double lg_norm2 = lg_s.squaredNorm();
    t.u_ref = lg_norm2 > 0.0 ? InputFixed(-lg_s * (lf_s / lg_norm2)) : InputFixed::Zero();
    const InputFixed a = t.LgV;
    const double b = -t.LfV - rate_ * t.V;
    u = minimize(a, b, t.u_ref);
    t.slack = std::max(0.0, a.dot(u) - b);
    if (!u.allFinite()) {
      u = InputFixed::Zero().cwiseMax(lo_).cwiseMin(hi_);
      out.status = ControllerStatus::kFallback;
    }
    out.u = u;
    return out;
  }
  void reset() override {}

  /// phi(u) of the header, for tests.
  double objective(const InputFixed& a, double b, const InputFixed& u_ref,
                   const InputFixed& u) const {
    const double viol = std::max(0.0, a.dot(u) - b);
    return 0.5 * w_ * (u - u_ref).squaredNorm() + 0.5 * p_ * viol * viol;
  }

  /// The exact minimiser of phi over the box (see the header).
  InputFixed minimize(const InputFixed& a, double b, const InputFixed& u_ref) const {
    InputFixed best = u_ref.cwiseMax(lo_).cwiseMin(hi_);
    double best_phi = objective(a, b, u_ref, best);
    int faces = 1;
    for (int j = 0; j < kU; ++j) faces *= 3;
    for (int face = 0; face < faces; ++face) {
      // state of input j: 0 free, 1 at lo, 2 at hi
      std::array<int, kU> where{};
      for (int j = 0, code = face; j < kU; ++j, code /= 3) where[j] = code % 3;
      for (int branch = 0; branch < 2; ++branch) {
        // stationary() sets every entry before reading it; the zero only spares
        // gcc's -Wmaybe-uninitialized, which cannot see that through Eigen.
        InputFixed u = InputFixed::Zero();
        if (!stationary(a, b, u_ref, where, branch == 1, u)) continue;
        if ((u.array() < lo_.array()).any() || (u.array() > hi_.array()).any()) continue;
        const double phi = objective(a, b, u_ref, u);
        if (phi < best_phi) {
          best_phi = phi;
          best = u;
        }
      }
    }
    return best;
  }

 private:
  double directional(const StateFixed& x, const StateFixed& dir) const {
    using D = barrier::Dual<double>;
    typename Sys::template StateT<D> xd;
    for (int i = 0; i < kN; ++i) xd(i) = D(x(i), dir(i));
    return sys_.template speed<D>(xd).d;
  }

  // Stationary point of phi on the face WHERE with the max's branch ACTIVE
  // (phi's quadratic piece w/2 |u - ur|^2 + p/2 (a.u - b)^2) or not. The free
  // inputs F solve (w I + p a_F a_F^T) u_F = w ur_F - p a_F (a_B . u_B - b).
  bool stationary(const InputFixed& a, double b, const InputFixed& ur,
                  const std::array<int, kU>& where, bool active, InputFixed& u) const {
    Eigen::Matrix<double, kU, kU> m = Eigen::Matrix<double, kU, kU>::Identity() * w_;
    InputFixed rhs = w_ * ur;
    double fixed_part = -b;
    for (int j = 0; j < kU; ++j) {
      if (where[j] == 1) u(j) = lo_(j);
      if (where[j] == 2) u(j) = hi_(j);
      if (where[j] != 0) fixed_part += a(j) * u(j);
    }
    if (active) {
      m += p_ * a * a.transpose();
      rhs -= p_ * a * fixed_part;
    }
    // Keep only the free rows and columns: fixed ones become identity rows.
    for (int j = 0; j < kU; ++j) {
      if (where[j] == 0) continue;
      m.row(j).setZero();
      m.col(j).setZero();
      m(j, j) = 1.0;
      rhs(j) = u(j);
    }
    if (active) {
      // The fixed inputs' coupling was moved to rhs through fixed_part; the
      // free rows must not see them again (their columns are zero now).
    }
    const InputFixed sol = m.ldlt().solve(rhs);
    if (!sol.allFinite()) return false;
    u = sol;
    const double g = a.dot(u) - b;
    return active ? g >= 0.0 : g <= 0.0;
  }

  Sys sys_;
  double speed_ref_, rate_, w_, p_;
  InputFixed lo_, hi_;
  Terms terms_;
};

}  // namespace hocbf::control
