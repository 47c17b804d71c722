#pragma once
// Box-constrained DDP (iLQR form) for the MPC's optimal control problem
// (mpc_problem.hpp): Tassa, Mansard and Todorov, "Control-limited
// differential dynamic programming", ICRA 2014. docs/mpc.md says why this
// solver and how it is set up.
//
// The rate terms couple u_k with u_{k-1}, so the recursion runs on the
// augmented state z_k = [x_k; u_{k-1}] with z_{k+1} = [RK4(x_k, u_k); u_k].
// Stage k costs dt effort(u_k) + rate(u_k - u_{k-1}) + dt l(x_k) (k >= 1), the
// end dt l(x_N) + Phi(x_N): the same J as MpcProblemT::evaluate. The
// dynamics enter to first order (Gauss-Newton, iLQR), the costs to second
// order (nested AD). When the Gauss-Newton model proves poor in a solve (a
// shortened step, or a full one that gained less than half the predicted
// decrease), the dynamics' curvature lambda' d2 x+/dw2 joins Q for the rest of
// it (full DDP), from forward differences of the exact AD step Jacobians: the
// Gauss-Newton model alone converges only linearly where the heading's
// curvature matters (22 sweeps in the paper's approach phase, against 2 with
// it). Each backward step solves its box QP exactly
// (box_qp.hpp) and gives feedback on the free inputs only; the forward pass
// clamps to the box, with a backtracking line search on the actual against
// the predicted decrease and a Levenberg-Marquardt schedule on Q_uu.
//
// One iteration costs O(N) (one backward and one or more forward sweeps);
// every buffer is sized in the constructor, so solve() never allocates.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "hocbf/control/box_qp.hpp"
#include "hocbf/control/mpc_problem.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/control/unread_states.hpp"

namespace hocbf::control {

enum class BoxDdpStatus {
  kConverged,      ///< predicted decrease of a full step below tolerance * |J|
  kMaxIterations,  ///< controller.max_iterations backward passes done
  kMaxTime,        ///< controller.max_time elapsed
  kStalled,        ///< no step decreased the cost, even at the largest regularisation
  kNonFinite,      ///< the cost or a derivative of the guess is NaN or infinite
};

inline const char* to_string(BoxDdpStatus s) {
  switch (s) {
    case BoxDdpStatus::kConverged:
      return "converged";
    case BoxDdpStatus::kMaxIterations:
      return "max_iterations";
    case BoxDdpStatus::kMaxTime:
      return "max_time";
    case BoxDdpStatus::kStalled:
      return "stalled";
    case BoxDdpStatus::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

struct BoxDdpSettings {
  int max_iterations = 200;  ///< backward passes
  double max_time = 1.0;     ///< s, wall clock, checked once an iteration
  double tolerance = 1e-6;   ///< relative, on the predicted decrease
  /// In the full-DDP regime, roll the line search's full step out with the
  /// AD step, so that once accepted the next sweep has its Jacobians. The
  /// iterates are the same either way (BoxDdp.FullStepJacobiansChangeNoBit
  /// solves with both); false is for that test.
  bool full_step_jacobians = true;
};

struct BoxDdpResult {
  BoxDdpStatus status = BoxDdpStatus::kNonFinite;
  int iterations = 0;                 ///< backward passes (the failed ones included)
  int rollouts = 0;                   ///< forward sweeps (cost evaluations)
  double cost = 0.0;                  ///< of the returned plan
  double regularisation = 0.0;        ///< mu at the end
  int full_steps_with_jacobians = 0;  ///< accepted steps rolled out with their Jacobians
};

namespace detail {
/// Eigen::LLT<H>(h).solve(rhs), the same doubles. For one input it is written
/// out: Eigen's 1 x 1 factor is L = sqrt(h) (h itself when h <= 0, where the
/// factorisation stops) and each of its two triangular solves multiplies by
/// 1 / L, but for a matrix right-hand side they go through Eigen's general
/// blocked solver, whose set-up is most of the time.
/// (tests/control/test_box_ddp.cpp compares the two bit for bit.)
template <class H, class R>
R llt_solve(const H& h, const R& rhs) {
  if constexpr (H::RowsAtCompileTime == 1) {
    const double h00 = h(0, 0);
    const double l = h00 <= 0.0 ? h00 : std::sqrt(h00);
    const double inv = 1.0 / l;
    return (rhs * inv) * inv;
  } else {
    return Eigen::LLT<H>(h).solve(rhs);
  }
}
}  // namespace detail

template <class Sys>
class BoxDdpT {
 public:
  static constexpr int kN = Sys::kStateDim;
  static constexpr int kU = Sys::kInputDim;
  static constexpr int kZ = kN + kU;
  using StateFixed = typename Sys::template StateT<double>;
  using InputFixed = typename Sys::template InputT<double>;
  using Z = Eigen::Matrix<double, kZ, 1>;
  using ZZ = Eigen::Matrix<double, kZ, kZ>;
  using UZ = Eigen::Matrix<double, kU, kZ>;
  using UU = Eigen::Matrix<double, kU, kU>;
  using StateMatrix = Eigen::Matrix<double, kN, kN>;

  explicit BoxDdpT(int horizon)
      : n_(horizon),
        x_(static_cast<std::size_t>(horizon) + 1),
        x_trial_(x_.size()),
        u_trial_(static_cast<std::size_t>(kU * horizon)),
        a_(static_cast<std::size_t>(horizon)),
        b_(static_cast<std::size_t>(horizon)),
        a_trial_(a_.size()),
        b_trial_(b_.size()),
        lx_(x_.size()),
        lxx_(x_.size()),
        k_(static_cast<std::size_t>(horizon)),
        gain_(static_cast<std::size_t>(horizon)) {}

  /// Minimises problem's cost over the box lo <= u_k <= hi from the plan u
  /// (kU * horizon values, inside the box), which it overwrites with the
  /// result. The problem's initial state and previous input must be set.
  BoxDdpResult solve(MpcProblemT<Sys>& problem, const InputFixed& lo, const InputFixed& hi,
                     double* u, const BoxDdpSettings& settings) noexcept;

 private:
  InputFixed knot(const double* u, int k) const { return Eigen::Map<const InputFixed>(u + kU * k); }
  // Rolls out u_trial_ = clamp(u + alpha k + K (z - z_bar)) into x_trial_ and
  // returns its cost (the same sums, in the same order, as evaluate()). With
  // with_jacobians, by the AD step (the same states), its Jacobians in
  // a_trial_, b_trial_.
  double forward(const MpcProblemT<Sys>& problem, const double* u, double alpha,
                 const InputFixed& lo, const InputFixed& hi, bool with_jacobians);
  // The cost of the plan u along the states x_ (already rolled out).
  double cost_of(const MpcProblemT<Sys>& problem, const double* u_flat,
                 const std::vector<StateFixed>& x) const;
  // Jacobians (unless a_, b_ already hold them for x_, u) and cost
  // derivatives along x_, u; false when one is not finite.
  bool linearise(const MpcProblemT<Sys>& problem, const double* u, bool have_jacobians);
  // The backward sweep with regularisation mu; false when a Q_uu + mu I is
  // not positive definite. Sets k_, gain_ and the predicted-decrease terms.
  bool backward(const MpcProblemT<Sys>& problem, const double* u, const InputFixed& lo,
                const InputFixed& hi, double mu);

  int n_;
  std::vector<StateFixed> x_, x_trial_;
  std::vector<double> u_trial_;  // the trial plan, flat like u
  std::vector<StepStateJacobianT<Sys>> a_;
  std::vector<StepInputJacobianT<Sys>> b_;
  std::vector<StepStateJacobianT<Sys>> a_trial_;  // along x_trial_, u_trial_ (see forward)
  std::vector<StepInputJacobianT<Sys>> b_trial_;
  std::vector<StateFixed> lx_;    // gradient of the state cost on x_k (k = 1..N; N: with Phi)
  std::vector<StateMatrix> lxx_;  // its Hessian
  std::vector<InputFixed> k_;     // feedforward steps
  std::vector<UZ> gain_;          // feedback gains on z_k - z_bar_k
  double dv1_ = 0.0, dv2_ = 0.0;  // predicted change: alpha dv1 + alpha^2 dv2
  bool second_order_ = false;     // the dynamics' curvature in Q (set during a solve)
};

template <class Sys>
double BoxDdpT<Sys>::cost_of(const MpcProblemT<Sys>& problem, const double* u_flat,
                             const std::vector<StateFixed>& x) const {
  const double dt = problem.step();
  double cost = problem.input_cost(u_flat);
  for (int k = 0; k < n_; ++k) {
    cost += dt * problem.template state_cost_rate<double>(x[k + 1]);
  }
  return cost + problem.template terminal_cost<double>(x[n_]);
}

// forward, linearise and backward are [[gnu::flatten]]: GCC left the small
// fixed-size Eigen kernels and AutoDiff operators they call out of line (the
// functions are large), and each call copied its operands. Inlining changes
// no floating-point operation, so no result moves by a bit; on the Dubins
// car a solve took 35 % less time (docs/performance.md).
template <class Sys>
[[gnu::flatten]] double BoxDdpT<Sys>::forward(const MpcProblemT<Sys>& problem, const double* u,
                                              double alpha, const InputFixed& lo,
                                              const InputFixed& hi, bool with_jacobians) {
  const Sys& sys = problem.system();
  const double dt = problem.step();
  x_trial_[0] = x_[0];
  InputFixed p_bar = problem.previous_input(), p_new = p_bar;
  for (int k = 0; k < n_; ++k) {
    const InputFixed u_bar = knot(u, k);
    Z dz;
    dz.template head<kN>() = x_trial_[k] - x_[k];
    dz.template tail<kU>() = p_new - p_bar;
    InputFixed uk = u_bar + alpha * k_[k] + gain_[k] * dz;
    uk = uk.cwiseMax(lo).cwiseMin(hi);
    for (int j = 0; j < kU; ++j) u_trial_[kU * k + j] = uk(j);
    x_trial_[k + 1] = with_jacobians
                          ? rk4_step_jacobian(sys, x_trial_[k], uk, dt, a_trial_[k], b_trial_[k])
                          : rk4_step<double>(sys, x_trial_[k], uk, dt);
    p_bar = u_bar;
    p_new = uk;
  }
  return cost_of(problem, u_trial_.data(), x_trial_);
}

template <class Sys>
[[gnu::flatten]] bool BoxDdpT<Sys>::linearise(const MpcProblemT<Sys>& problem, const double* u,
                                              bool have_jacobians) {
  const Sys& sys = problem.system();
  const double dt = problem.step();
  for (int k = 0; k < n_; ++k) {
    if (!have_jacobians) rk4_step_jacobian(sys, x_[k], knot(u, k), dt, a_[k], b_[k]);
    if (!a_[k].allFinite() || !b_[k].allFinite()) return false;
  }
  for (int k = 1; k <= n_; ++k) {
    problem.state_cost_rate_hessian(x_[k], lx_[k], lxx_[k]);
    lx_[k] *= dt;
    lxx_[k] *= dt;
  }
  StateFixed g;
  StateMatrix h;
  problem.terminal_cost_hessian(x_[n_], g, h);
  lx_[n_] += g;
  lxx_[n_] += h;
  for (int k = 1; k <= n_; ++k) {
    if (!lx_[k].allFinite() || !lxx_[k].allFinite()) return false;
  }
  return true;
}

template <class Sys>
[[gnu::flatten]] bool BoxDdpT<Sys>::backward(const MpcProblemT<Sys>& problem, const double* u,
                                             const InputFixed& lo, const InputFixed& hi,
                                             double mu) {
  const double dt = problem.step();
  const auto& effort = problem.effort_weights();
  const auto& rate_weight = problem.rate_weights();
  // V at z_N = [x_N; u_{N-1}]: the end cost depends on x_N only.
  Z vz = Z::Zero();
  ZZ vzz = ZZ::Zero();
  vz.template head<kN>() = lx_[n_];
  vzz.template topLeftCorner<kN, kN>() = lxx_[n_];
  dv1_ = 0.0;
  dv2_ = 0.0;
  for (int k = n_ - 1; k >= 0; --k) {
    const InputFixed uk = knot(u, k);
    const InputFixed pk = k == 0 ? problem.previous_input() : knot(u, k - 1);
    // Stage cost derivatives.
    Z cz = Z::Zero();
    ZZ czz = ZZ::Zero();
    InputFixed cu;
    UU cuu = UU::Zero();
    UZ cuz = UZ::Zero();
    if (k >= 1) {
      cz.template head<kN>() = lx_[k];
      czz.template topLeftCorner<kN, kN>() = lxx_[k];
    }
    for (int j = 0; j < kU; ++j) {
      const double r = 2.0 * rate_weight[j] / dt;
      const double du = uk(j) - pk(j);
      cu(j) = 2.0 * dt * effort[j] * uk(j) + r * du;
      cuu(j, j) = 2.0 * dt * effort[j] + r;
      cz(kN + j) = -r * du;
      czz(kN + j, kN + j) = r;
      cuz(j, kN + j) = -r;
    }
    // Q = c + V' o F, with F_z = [[A, 0], [0, 0]] and F_u = [[B], [I]].
    const auto& a = a_[k];
    const auto& b = b_[k];
    const auto vx = vz.template head<kN>();
    const auto vp = vz.template tail<kU>();
    const auto vxx = vzz.template topLeftCorner<kN, kN>();
    const auto vxp = vzz.template topRightCorner<kN, kU>();
    const auto vpp = vzz.template bottomRightCorner<kU, kU>();
    Z qz = cz;
    qz.template head<kN>() += a.transpose() * vx;
    const InputFixed qu = cu + b.transpose() * vx + vp;
    ZZ qzz = czz;
    qzz.template topLeftCorner<kN, kN>() += a.transpose() * vxx * a;
    const Eigen::Matrix<double, kN, kU> vxx_b_plus_vxp = vxx * b + vxp;
    UU quu = cuu + b.transpose() * vxx_b_plus_vxp + vxp.transpose() * b + vpp;
    quu = 0.5 * (quu + quu.transpose()).eval();
    UZ quz = cuz;
    quz.template leftCols<kN>() += vxx_b_plus_vxp.transpose() * a;

    if (second_order_) {
      // lambda' d2 x+/dw2 (w = (x_k, u_k), lambda = dV/dx_{k+1}): forward
      // differences of the exact (AD) step Jacobians, column by column.
      const StateFixed lambda = vz.template head<kN>();
      Eigen::Matrix<double, kN + kU, 1> g0;
      g0.template head<kN>() = a.transpose() * lambda;
      g0.template tail<kU>() = b.transpose() * lambda;
      StepHessianT<Sys> w;
      StepStateJacobianT<Sys> a2;
      StepInputJacobianT<Sys> b2;
      for (int c = 0; c < kN + kU; ++c) {
        if (c < kN && dynamics_ignore_state<Sys>(c)) {
          // The step Jacobians do not depend on this component: the same
          // doubles at xp as at x_k, so this column is exactly 0 (what the
          // difference below gives), without the RK4 Jacobian it costs.
          w.col(c).setZero();
          continue;
        }
        StateFixed xp = x_[k];
        InputFixed up = uk;
        double& wc = c < kN ? xp(c) : up(c - kN);
        const double step = 1e-7 * (1.0 + std::abs(wc));
        const double before = wc;
        wc += step;
        const double actual = wc - before;
        rk4_step_jacobian(problem.system(), xp, up, dt, a2, b2);
        w.col(c).template head<kN>() = (a2.transpose() * lambda - g0.template head<kN>()) / actual;
        w.col(c).template tail<kU>() = (b2.transpose() * lambda - g0.template tail<kU>()) / actual;
      }
      w = 0.5 * (w + w.transpose()).eval();
      qzz.template topLeftCorner<kN, kN>() += w.template topLeftCorner<kN, kN>();
      quu += w.template bottomRightCorner<kU, kU>();
      quz.template leftCols<kN>() += w.template bottomLeftCorner<kU, kN>();
    }
    UU h = quu;
    h.diagonal().array() += mu;
    const InputFixed lower = lo - uk, upper = hi - uk;
    const BoxQpSolution<kU> qp = solve_box_qp<kU>(h, qu, lower, upper);
    if (!qp.ok || !qp.d.allFinite()) return false;
    k_[k] = qp.d;
    // Feedback on the free inputs: K_F = -H_FF^-1 Q_uz,F (zero rows where clamped).
    UZ gain = UZ::Zero();
    {
      UU hf = h;
      UZ rhs = quz;
      for (int j = 0; j < kU; ++j) {
        if (!qp.free[j]) {
          hf.row(j).setZero();
          hf.col(j).setZero();
          hf(j, j) = 1.0;
          rhs.row(j).setZero();
        }
      }
      gain = -detail::llt_solve(hf, rhs);
      for (int j = 0; j < kU; ++j) {
        if (!qp.free[j]) gain.row(j).setZero();
      }
    }
    if (!gain.allFinite()) return false;
    gain_[k] = gain;
    const InputFixed& d = k_[k];
    dv1_ += d.dot(qu);
    dv2_ += 0.5 * d.dot(quu * d);
    vz = qz + gain.transpose() * (quu * d) + gain.transpose() * qu + quz.transpose() * d;
    vzz = qzz + gain.transpose() * quu * gain + gain.transpose() * quz + quz.transpose() * gain;
    vzz = 0.5 * (vzz + vzz.transpose()).eval();
  }
  return true;
}

template <class Sys>
BoxDdpResult BoxDdpT<Sys>::solve(MpcProblemT<Sys>& problem, const InputFixed& lo,
                                 const InputFixed& hi, double* u,
                                 const BoxDdpSettings& settings) noexcept {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  BoxDdpResult result;
  const Sys& sys = problem.system();
  const double dt = problem.step();
  x_[0] = problem.initial_state();
  // The first sweep linearises along this rollout: the AD step gives the
  // states (the same doubles as rk4_step<double>: its value part is that
  // arithmetic) with the Jacobians, so the heading's sin and cos and the rest
  // of each stage are computed once, not in a rollout and again in linearise.
  for (int k = 0; k < n_; ++k) {
    x_[k + 1] = rk4_step_jacobian(sys, x_[k], knot(u, k), dt, a_[k], b_[k]);
  }
  bool have_jacobians = true;  // a_, b_ are along x_ and u
  double cost = cost_of(problem, u, x_);
  result.rollouts = 1;
  result.cost = cost;
  if (!std::isfinite(cost)) return result;  // kNonFinite

  // Levenberg-Marquardt schedule of Tassa, Erez and Todorov (IROS 2012).
  constexpr double kMuMin = 1e-6, kMuMax = 1e10, kFactor = 1.6;
  constexpr double kAcceptRatio = 1e-4;  // actual / predicted decrease
  constexpr int kLineSearchSteps = 10;   // alpha = 1, 1/2, ..., 1/512
  double mu = 0.0, delta = 1.0;
  auto raise = [&] {
    delta = std::max(kFactor, delta * kFactor);
    mu = std::max(kMuMin, mu * delta);
  };
  auto lower = [&] {
    delta = std::min(1.0 / kFactor, delta / kFactor);
    mu = mu * delta > kMuMin ? mu * delta : 0.0;
  };

  bool linearised = false;
  second_order_ = false;
  while (true) {
    if (result.iterations >= settings.max_iterations) {
      result.status = BoxDdpStatus::kMaxIterations;
      break;
    }
    if (std::chrono::duration<double>(Clock::now() - start).count() > settings.max_time) {
      result.status = BoxDdpStatus::kMaxTime;
      break;
    }
    if (!linearised) {
      if (!linearise(problem, u, have_jacobians)) {
        result.status = BoxDdpStatus::kNonFinite;
        break;
      }
      linearised = true;
    }
    ++result.iterations;
    if (!backward(problem, u, lo, hi, mu)) {
      raise();
      if (mu > kMuMax) {
        result.status = BoxDdpStatus::kStalled;
        break;
      }
      continue;
    }
    const double predicted = -(dv1_ + dv2_);  // of the full step
    if (predicted <= settings.tolerance * std::abs(cost)) {
      result.status = BoxDdpStatus::kConverged;
      break;
    }
    bool accepted = false;
    bool accepted_with_jacobians = false;
    double alpha = 1.0;
    double ratio = 0.0;
    for (int i = 0; i < kLineSearchSteps; ++i, alpha *= 0.5) {
      // In the full-DDP regime a solve takes further sweeps, each of which
      // would compute the Jacobians along the accepted plan: the full step
      // (the one usually accepted) is rolled out with them. The AD step's
      // states are the double step's, and its Jacobians those linearise
      // would compute at the same (x_k, u_k), so nothing moves by a bit.
      const bool with_jacobians = settings.full_step_jacobians && second_order_ && i == 0;
      const double trial = forward(problem, u, alpha, lo, hi, with_jacobians);
      ++result.rollouts;
      const double expected = -(alpha * dv1_ + alpha * alpha * dv2_);
      ratio = (cost - trial) / expected;
      if (std::isfinite(trial) && trial < cost && ratio >= kAcceptRatio) {
        std::copy(u_trial_.begin(), u_trial_.end(), u);
        std::swap(x_, x_trial_);
        if (with_jacobians) {
          std::swap(a_, a_trial_);
          std::swap(b_, b_trial_);
        }
        accepted_with_jacobians = with_jacobians;
        result.full_steps_with_jacobians += with_jacobians ? 1 : 0;
        cost = trial;
        accepted = true;
        break;
      }
    }
    // Gauss-Newton first (cheap, enough for most warm starts); the dynamics'
    // curvature joins once its model proves poor: a shortened step, or a full
    // step that gave less than half the predicted decrease.
    if (!second_order_ && (alpha < 1.0 || !accepted || ratio < 0.5)) second_order_ = true;
    if (accepted) {
      linearised = false;
      have_jacobians = accepted_with_jacobians;
      lower();
      // A full step that was predicted to gain at most 10 tolerance * |J| and
      // did so to within 10 % leaves a gap of the order of the model's error,
      // |1 - ratio| * predicted <= tolerance * |J|: done without another sweep.
      if (alpha == 1.0 && predicted <= 10.0 * settings.tolerance * std::abs(cost) &&
          std::abs(1.0 - ratio) <= 0.1) {
        result.status = BoxDdpStatus::kConverged;
        break;
      }
    } else {
      raise();
      if (mu > kMuMax) {
        result.status = BoxDdpStatus::kStalled;
        break;
      }
    }
  }
  result.cost = cost;
  result.regularisation = mu;
  return result;
}

}  // namespace hocbf::control

// Instantiated once, in box_ddp.cpp, for every shipped system: the nested
// automatic differentiation of the cost makes each instantiation cost about
// 10 s of compile time, which every file using the MPC would otherwise pay.
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"

namespace hocbf::control {
extern template class MpcProblemT<model::Unicycle>;
extern template class MpcProblemT<model::DoubleIntegrator>;
extern template class MpcProblemT<model::DubinsCar>;
extern template class MpcProblemT<model::AdaptiveCruise>;
extern template class BoxDdpT<model::Unicycle>;
extern template class BoxDdpT<model::DoubleIntegrator>;
extern template class BoxDdpT<model::DubinsCar>;
extern template class BoxDdpT<model::AdaptiveCruise>;
}  // namespace hocbf::control
