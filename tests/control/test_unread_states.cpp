// The bit-for-bit claims box_ddp and rk4_step rely on to skip work:
// - the state components that dynamics_ignore_state (control/unread_states.hpp)
//   says a system's dynamics do not read change no bit of the dynamics, of
//   their AD derivatives, or of the RK4 step Jacobians, so the curvature
//   column box_ddp skips for each is exactly the 0 its forward difference
//   gives; and the claim is not vacuous (a read component changes them);
// - rk4_step, which takes k3 = k2 where it can prove them equal, is the
//   four-evaluation RK4 step;
// - the AD step's states (box_ddp's first rollout) are the double step's.
// - rk4_step_jacobian, whose AD carries only the read components, and the
//   MPC cost's Hessians, taken over the components the cost reads
//   (mpc_cost_ignore_state), are the all-components AD's.
// One file, so that the AD RK4 steps of the four systems are compiled once.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstring>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "hocbf/control/mpc_problem.hpp"
#include "hocbf/control/rk4.hpp"
#include "hocbf/control/unread_states.hpp"

namespace hocbf::control {
namespace {

bool identical_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

template <class M>
bool identical_bits(const M& a, const M& b) {
  for (int i = 0; i < a.size(); ++i) {
    if (!identical_bits(a.data()[i], b.data()[i])) return false;
  }
  return true;
}

template <class Sys>
struct Probe {
  typename Sys::template StateT<double> x;
  typename Sys::template InputT<double> u;
};

template <class Sys>
Probe<Sys> random_probe(std::mt19937& rng, double state_scale, double input_scale) {
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  Probe<Sys> p;
  for (int i = 0; i < Sys::kStateDim; ++i) p.x(i) = state_scale * r(rng);
  for (int j = 0; j < Sys::kInputDim; ++j) p.u(j) = input_scale * r(rng);
  return p;
}

// The step Jacobians at x and at x with component c moved by `delta`, and
// the forward-difference curvature column box_ddp would compute for c.
template <class Sys>
struct Moved {
  bool jacobians_equal = false;
  bool column_zero = false;
};

template <class Sys>
Moved<Sys> move_component(const Sys& sys, const Probe<Sys>& p, int c, double delta,
                          const typename Sys::template StateT<double>& lambda) {
  constexpr double dt = 0.1;
  StepStateJacobianT<Sys> a, a2;
  StepInputJacobianT<Sys> b, b2;
  // The all-components AD: rk4_step_jacobian itself sets unread columns.
  rk4_step_jacobian_all_components(sys, p.x, p.u, dt, a, b);
  auto xp = p.x;
  const double before = xp(c);
  xp(c) += delta;
  const double actual = xp(c) - before;
  rk4_step_jacobian_all_components(sys, xp, p.u, dt, a2, b2);
  Moved<Sys> out;
  out.jacobians_equal = identical_bits(a, a2) && identical_bits(b, b2);
  // box_ddp's column: (A2' lambda - A' lambda) / actual, and the same for B.
  const auto col_x = ((a2.transpose() * lambda - a.transpose() * lambda) / actual).eval();
  const auto col_u = ((b2.transpose() * lambda - b.transpose() * lambda) / actual).eval();
  out.column_zero = true;
  for (int i = 0; i < col_x.size(); ++i)
    out.column_zero = out.column_zero && identical_bits(col_x(i), 0.0);
  for (int i = 0; i < col_u.size(); ++i)
    out.column_zero = out.column_zero && identical_bits(col_u(i), 0.0);
  return out;
}

template <class Sys>
void check_system(const Sys& sys, double state_scale, double input_scale) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, Sys::kStateDim + Sys::kInputDim, 1>>;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  int ignored = 0, read_changed = 0, read = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Probe<Sys> p = random_probe<Sys>(rng, state_scale, input_scale);
    typename Sys::template StateT<double> lambda;
    for (int i = 0; i < Sys::kStateDim; ++i) lambda(i) = r(rng);
    for (int c = 0; c < Sys::kStateDim; ++c) {
      const double delta = 1e-7 * (1.0 + std::abs(p.x(c))) * (trial % 3 == 0 ? 1e6 : 1.0);
      const Moved<Sys> m = move_component(sys, p, c, delta, lambda);
      if (dynamics_ignore_state<Sys>(c)) {
        ++ignored;
        EXPECT_TRUE(m.jacobians_equal) << Sys::kType << " component " << c;
        EXPECT_TRUE(m.column_zero) << Sys::kType << " component " << c;
        // The dynamics themselves, in doubles and in AD.
        auto xp = p.x;
        xp(c) += delta;
        EXPECT_TRUE(identical_bits(sys.template dynamics<double>(p.x, p.u),
                                   sys.template dynamics<double>(xp, p.u)));
        typename Sys::template StateT<Ad> xa, xpa;
        typename Sys::template InputT<Ad> ua;
        constexpr int kVars = Sys::kStateDim + Sys::kInputDim;
        for (int i = 0; i < Sys::kStateDim; ++i) {
          xa(i) = Ad(p.x(i), kVars, i);
          xpa(i) = Ad(xp(i), kVars, i);
        }
        for (int j = 0; j < Sys::kInputDim; ++j) ua(j) = Ad(p.u(j), kVars, Sys::kStateDim + j);
        const auto fa = sys.template dynamics<Ad>(xa, ua);
        const auto fpa = sys.template dynamics<Ad>(xpa, ua);
        for (int i = 0; i < Sys::kStateDim; ++i) {
          EXPECT_TRUE(identical_bits(fa(i).value(), fpa(i).value()));
          EXPECT_TRUE(identical_bits(fa(i).derivatives(), fpa(i).derivatives()));
        }
      } else {
        ++read;
        read_changed += !m.jacobians_equal;
      }
    }
  }
  EXPECT_GT(ignored, 0) << Sys::kType;
  // Every read component moves the Jacobians somewhere (the test would see a
  // wrong claim), except where the dynamics are linear in it.
  EXPECT_GT(read_changed, 0) << Sys::kType;
  EXPECT_GT(read, 0) << Sys::kType;
}

TEST(UnreadStates, UnicyclePositionChangesNoBitOfTheStepJacobians) {
  check_system(model::Unicycle{}, 5.0, 2.0);
}

TEST(UnreadStates, DubinsCarPositionChangesNoBitOfTheStepJacobians) {
  check_system(model::DubinsCar(std::vector<double>{1.3}), 5.0, 3.0);
}

TEST(UnreadStates, AccPositionAndGapChangeNoBitOfTheStepJacobians) {
  // speeds of 0..40 m/s, forces of a few kN
  check_system(model::AdaptiveCruise{}, 40.0, 4000.0);
}

TEST(UnreadStates, DoubleIntegratorPositionChangesNoBitOfTheStepJacobians) {
  // Linear dynamics: the Jacobians do not depend on any component, so only
  // the ignored ones are checked (read_changed would be 0).
  const model::DoubleIntegrator sys{};
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Probe<model::DoubleIntegrator> p = random_probe<model::DoubleIntegrator>(rng, 5.0, 2.0);
    const Eigen::Vector4d lambda = Eigen::Vector4d::Random();
    for (int c = 0; c < 4; ++c) {
      if (!dynamics_ignore_state<model::DoubleIntegrator>(c)) continue;
      const Moved<model::DoubleIntegrator> m = move_component(sys, p, c, 1e-3, lambda);
      EXPECT_TRUE(m.jacobians_equal && m.column_zero) << "component " << c;
    }
  }
}

TEST(UnreadStates, AClaimOnAReadComponentIsCaught) {
  // The Dubins car's heading is read: moving it changes the Jacobians, which
  // is what check_system would report for a wrong entry.
  const model::DubinsCar sys(std::vector<double>{1.0});
  std::mt19937 rng(3);
  const Probe<model::DubinsCar> p = random_probe<model::DubinsCar>(rng, 5.0, 3.0);
  const Moved<model::DubinsCar> m =
      move_component(sys, p, 2, 1e-7, Eigen::Vector3d(0.3, -0.7, 0.2));
  EXPECT_FALSE(m.jacobians_equal);
  EXPECT_FALSE(m.column_zero);
  EXPECT_FALSE(dynamics_ignore_state<model::DubinsCar>(2));
}

// RK4 with all four evaluations, as rk4_step was before it reused k2 for k3.
template <class S, class Sys>
typename Sys::template StateT<S> rk4_four_evaluations(const Sys& sys,
                                                      const typename Sys::template StateT<S>& x,
                                                      const typename Sys::template InputT<S>& u,
                                                      double dt) {
  using StateS = typename Sys::template StateT<S>;
  const StateS k1 = sys.template dynamics<S>(x, u);
  const StateS x2 = x + k1 * (0.5 * dt);
  const StateS k2 = sys.template dynamics<S>(x2, u);
  const StateS x3 = x + k2 * (0.5 * dt);
  const StateS k3 = sys.template dynamics<S>(x3, u);
  const StateS x4 = x + k3 * dt;
  const StateS k4 = sys.template dynamics<S>(x4, u);
  return x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
}

// rk4_step (which skips k3 where it equals k2) against the four evaluations:
// the same doubles, states and AD Jacobians, on every shipped system.
template <class Sys>
void check_rk4_skip(const Sys& sys, double state_scale, double input_scale) {
  constexpr int kN = Sys::kStateDim, kU = Sys::kInputDim;
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, kN + kU, 1>>;
  std::mt19937 rng(29);
  for (int trial = 0; trial < 500; ++trial) {
    const Probe<Sys> p = random_probe<Sys>(rng, state_scale, input_scale);
    const double dt = trial % 2 == 0 ? 0.1 : 0.02;
    EXPECT_TRUE(identical_bits(rk4_step<double>(sys, p.x, p.u, dt),
                               rk4_four_evaluations<double>(sys, p.x, p.u, dt)))
        << Sys::kType;
    typename Sys::template StateT<Ad> xa;
    typename Sys::template InputT<Ad> ua;
    for (int i = 0; i < kN; ++i) xa(i) = Ad(p.x(i), kN + kU, i);
    for (int j = 0; j < kU; ++j) ua(j) = Ad(p.u(j), kN + kU, kN + j);
    const auto fast = rk4_step<Ad>(sys, xa, ua, dt);
    const auto four = rk4_four_evaluations<Ad>(sys, xa, ua, dt);
    for (int i = 0; i < kN; ++i) {
      EXPECT_TRUE(identical_bits(fast(i).value(), four(i).value())) << Sys::kType;
      EXPECT_TRUE(identical_bits(fast(i).derivatives(), four(i).derivatives())) << Sys::kType;
    }
  }
}

TEST(UnreadStates, Rk4ReusingK2IsTheFourEvaluationStepBitForBit) {
  check_rk4_skip(model::Unicycle{}, 10.0, 3.0);
  check_rk4_skip(model::DoubleIntegrator{}, 10.0, 3.0);
  check_rk4_skip(model::DubinsCar(std::vector<double>{1.2}), 10.0, 3.0);
  check_rk4_skip(model::AdaptiveCruise{}, 40.0, 5000.0);
}

// box_ddp rolls its guess out with the AD step (rk4_step_jacobian) to get the
// first sweep's Jacobians with the states: its states must be the double
// step's, bit for bit.
template <class Sys>
void check_jacobian_step_value(const Sys& sys, double state_scale, double input_scale) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    typename Sys::template StateT<double> x;
    typename Sys::template InputT<double> u;
    for (int i = 0; i < Sys::kStateDim; ++i) x(i) = state_scale * r(rng);
    for (int j = 0; j < Sys::kInputDim; ++j) u(j) = input_scale * r(rng);
    const double dt = trial % 2 == 0 ? 0.1 : 0.037;
    StepStateJacobianT<Sys> a;
    StepInputJacobianT<Sys> b;
    const auto with_jacobians = rk4_step_jacobian(sys, x, u, dt, a, b);
    const auto plain = rk4_step<double>(sys, x, u, dt);
    for (int i = 0; i < Sys::kStateDim; ++i) {
      ASSERT_TRUE(identical_bits(with_jacobians(i), plain(i))) << Sys::kType << " trial " << trial;
    }
  }
}

TEST(BoxDdp, JacobianStepStatesAreTheDoubleStepsBitForBit) {
  check_jacobian_step_value(model::Unicycle{}, 10.0, 3.0);
  check_jacobian_step_value(model::DoubleIntegrator{}, 10.0, 3.0);
  check_jacobian_step_value(model::DubinsCar(std::vector<double>{1.2}), 10.0, 3.0);
  check_jacobian_step_value(model::AdaptiveCruise{}, 40.0, 5000.0);
}

// rk4_step_jacobian (AD over the read components, unit columns for the
// others) against the AD over every component: the same bits of x+, A and B.
template <class Sys>
void check_read_component_jacobian(const Sys& sys, double state_scale, double input_scale) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Probe<Sys> p = random_probe<Sys>(rng, state_scale, input_scale);
    const double dt = trial % 3 == 0 ? 0.1 : 0.02 * (1.0 + r(rng));
    StepStateJacobianT<Sys> a, a_all;
    StepInputJacobianT<Sys> b, b_all;
    a.setConstant(7.0);  // every entry must be written
    b.setConstant(7.0);
    const auto next = rk4_step_jacobian(sys, p.x, p.u, dt, a, b);
    const auto next_all = rk4_step_jacobian_all_components(sys, p.x, p.u, dt, a_all, b_all);
    ASSERT_TRUE(identical_bits(next, next_all)) << Sys::kType << " trial " << trial;
    ASSERT_TRUE(identical_bits(a, a_all)) << Sys::kType << " trial " << trial << "\n"
                                          << a << "\n\n"
                                          << a_all;
    ASSERT_TRUE(identical_bits(b, b_all)) << Sys::kType << " trial " << trial;
  }
}

TEST(UnreadStates, StepJacobianOnReadComponentsIsTheFullAdBitForBit) {
  check_read_component_jacobian(model::Unicycle{}, 10.0, 3.0);
  check_read_component_jacobian(model::DoubleIntegrator{}, 10.0, 3.0);
  check_read_component_jacobian(model::DubinsCar(std::vector<double>{1.2}), 10.0, 3.0);
  check_read_component_jacobian(model::AdaptiveCruise{}, 40.0, 5000.0);
}

template <class Sys>
MpcProblemT<Sys> cost_problem(const Sys& sys) {
  MpcCostParameters parameters;
  parameters.goal = Vec2(3.0, -2.0);
  parameters.speed_ref = 1.5;
  parameters.weights.effort.assign(Sys::kInputDim, 0.1);
  parameters.weights.rate.assign(Sys::kInputDim, 0.2);
  parameters.weights.terminal = 2.0;
  return MpcProblemT<Sys>(sys, 10, 0.1, parameters);
}

// The cost's gradient and Hessian over the read components against the AD
// over every component: the same bits where a component is read, and 0 (the
// full AD's +-0) where it is not.
template <class Sys>
void check_cost_hessian(const Sys& sys, double state_scale) {
  constexpr int kN = Sys::kStateDim;
  const MpcProblemT<Sys> problem = cost_problem(sys);
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  int unread = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    typename Sys::template StateT<double> x;
    for (int i = 0; i < kN; ++i) x(i) = state_scale * r(rng);
    if (trial == 0) x.setZero();
    for (const bool terminal : {false, true}) {
      typename Sys::template StateT<double> g, g_all;
      Eigen::Matrix<double, kN, kN> h, h_all;
      g.setConstant(7.0);
      h.setConstant(7.0);
      const double l = terminal ? problem.terminal_cost_hessian(x, g, h)
                                : problem.state_cost_rate_hessian(x, g, h);
      const double l_all = terminal
                               ? problem.terminal_cost_hessian_all_components(x, g_all, h_all)
                               : problem.state_cost_rate_hessian_all_components(x, g_all, h_all);
      ASSERT_TRUE(identical_bits(l, l_all)) << Sys::kType;
      for (int i = 0; i < kN; ++i) {
        const bool read_i = !mpc_cost_ignore_state<Sys>(i);
        if (read_i) {
          ASSERT_TRUE(identical_bits(g(i), g_all(i))) << Sys::kType << " g " << i;
        } else {
          ASSERT_TRUE(identical_bits(g(i), 0.0)) << Sys::kType;
          ASSERT_EQ(g_all(i), 0.0) << Sys::kType << " the claim: component " << i;
          ++unread;
        }
        for (int j = 0; j < kN; ++j) {
          if (read_i && !mpc_cost_ignore_state<Sys>(j)) {
            ASSERT_TRUE(identical_bits(h(i, j), h_all(i, j))) << Sys::kType << " h " << i << j;
          } else {
            ASSERT_TRUE(identical_bits(h(i, j), 0.0)) << Sys::kType;
            ASSERT_EQ(h_all(i, j), 0.0) << Sys::kType << " the claim: entry " << i << j;
          }
        }
      }
    }
  }
  if (read_count<Sys, mpc_cost_ignore_state<Sys>>() < kN) {
    EXPECT_GT(unread, 0) << Sys::kType;
  }
}

TEST(UnreadStates, CostHessianOnReadComponentsIsTheFullAd) {
  check_cost_hessian(model::Unicycle{}, 10.0);
  check_cost_hessian(model::DoubleIntegrator{}, 10.0);
  check_cost_hessian(model::DubinsCar(std::vector<double>{1.2}), 10.0);
  check_cost_hessian(model::AdaptiveCruise{}, 40.0);
}

// The claims of mpc_cost_ignore_state, directly: moving an ignored component
// changes no bit of the stage or terminal cost, and moving a read one does.
template <class Sys>
void check_cost_claim(const Sys& sys, double state_scale) {
  const MpcProblemT<Sys> problem = cost_problem(sys);
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  int read_changed = 0;
  for (int trial = 0; trial < 500; ++trial) {
    typename Sys::template StateT<double> x;
    for (int i = 0; i < Sys::kStateDim; ++i) x(i) = state_scale * r(rng);
    for (int c = 0; c < Sys::kStateDim; ++c) {
      auto xp = x;
      xp(c) += 0.1 * (1.0 + std::abs(x(c)));
      const bool same = identical_bits(problem.template state_cost_rate<double>(x),
                                       problem.template state_cost_rate<double>(xp)) &&
                        identical_bits(problem.template terminal_cost<double>(x),
                                       problem.template terminal_cost<double>(xp));
      if (mpc_cost_ignore_state<Sys>(c)) {
        ASSERT_TRUE(same) << Sys::kType << " component " << c;
      } else {
        read_changed += !same;
      }
    }
  }
  EXPECT_GT(read_changed, 0) << Sys::kType;
}

TEST(UnreadStates, MpcCostReadsNoIgnoredComponent) {
  check_cost_claim(model::Unicycle{}, 10.0);
  check_cost_claim(model::DoubleIntegrator{}, 10.0);
  check_cost_claim(model::DubinsCar(std::vector<double>{1.2}), 10.0);
  check_cost_claim(model::AdaptiveCruise{}, 40.0);
  // A read component is not claimed: the unicycle's speed and position.
  EXPECT_FALSE(mpc_cost_ignore_state<model::Unicycle>(2));
  EXPECT_FALSE(mpc_cost_ignore_state<model::Unicycle>(0));
}

}  // namespace
}  // namespace hocbf::control
