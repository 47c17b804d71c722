// Lipschitz constants: the analytic local bounds hold (pairs of states in the
// eps-ball never change a term by more), are never below the sampled
// estimate, and the sampled estimate comes close to them (so both are tight).
// For every pair with analytic constants (docs/math.md): the unicycle and the
// double integrator with a circle (position error), the adaptive cruise
// control with its headway barrier (error on the gap z).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "hocbf/barrier/acc_headway_barrier.hpp"
#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/robust/analytic_lipschitz.hpp"
#include "hocbf/robust/ball_samples.hpp"
#include "hocbf/robust/lipschitz.hpp"

namespace hb = hocbf::barrier;
namespace hr = hocbf::robust;
using Chain = hb::DerivativeChain<hocbf::model::Unicycle, hb::CircleBarrier>;

namespace {

hocbf::State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 25.0), v(-3.0, 12.0), th(-3.5, 3.5);
  return {pos(rng), pos(rng), v(rng), th(rng)};
}

}  // namespace

TEST(BallSamples, AreInsideTheUnitBallAndDeterministic) {
  const hr::BallSamples a(2, 64), b(2, 64);
  ASSERT_EQ(a.points().size(), 64u);
  for (std::size_t i = 0; i < a.points().size(); ++i) {
    EXPECT_LE(a.points()[i].norm(), 1.0 + 1e-12);
    EXPECT_EQ(a.points()[i], b.points()[i]);
    EXPECT_EQ(a.points()[i](2), 0.0);
  }
  EXPECT_EQ(a.points()[0].norm(), 0.0);
  EXPECT_NEAR(a.points()[1].norm(), 1.0, 1e-12);  // a sphere point
}

TEST(Lipschitz, AnalyticIsNeverBelowSampled) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pen(0.2, 3.0), eps_d(0.0, 2.0);
  const hr::BallSamples samples(2, 64);
  const std::vector<int> position{0, 1};
  const hocbf::Vec2 c(10.0, 12.0);
  double worst_ratio_sum = 1.0, worst_ratio_g = 1.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double p1 = pen(rng), p2 = pen(rng), eps = eps_d(rng);
    const Chain chain(hb::CircleBarrier(c, 2.0), hb::ClassK::linear({p1, p2, 1, 1}), 2);
    const hocbf::State x = random_state(rng);
    const auto a = hr::analytic_unicycle_circle(x, c, p1, p2, eps);
    const auto s = hr::sampled_lipschitz(chain, x, eps, position, samples, 1.0);
    EXPECT_GE(a.l_sum, s.l_sum - 1e-9 * (1 + a.l_sum)) << "trial " << trial;
    EXPECT_GE(a.l_g, s.l_g - 1e-9 * (1 + a.l_g)) << "trial " << trial;
    if (a.l_sum > 0) worst_ratio_sum = std::min(worst_ratio_sum, s.l_sum / a.l_sum);
    worst_ratio_g = std::min(worst_ratio_g, s.l_g / a.l_g);
    const auto ap = hr::analytic_unicycle_circle_psi(x, c, p1, eps);
    const auto sp = hr::sampled_psi_lipschitz(chain, x, eps, position, samples, 1.0);
    EXPECT_GE(ap[0], sp[0] - 1e-9 * (1 + ap[0]));
    EXPECT_GE(ap[1], sp[1] - 1e-9 * (1 + ap[1]));
  }
  // The analytic bounds are local and exact, so the samples get close to them.
  EXPECT_GT(worst_ratio_sum, 0.95);
  EXPECT_GT(worst_ratio_g, 0.999);
}

TEST(Lipschitz, AnalyticBoundsHoldForPairsInTheBall) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const hocbf::Vec2 c(10.0, 12.0);
  const double p1 = 1.5, p2 = 0.8, eps = 1.0;
  const Chain chain(hb::CircleBarrier(c, 2.0), hb::ClassK::linear({p1, p2, 1, 1}), 2);
  auto in_ball = [&](const hocbf::State& x) {
    hocbf::Vec2 e;
    do e = hocbf::Vec2(unit(rng), unit(rng));
    while (e.norm() > 1.0);
    hocbf::State y = x;
    y.head<2>() += eps * e;
    return y;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const hocbf::State x = random_state(rng);
    const auto L = hr::analytic_unicycle_circle(x, c, p1, p2, eps);
    const hocbf::State a = in_ball(x), b = in_ball(x);
    const double dist = (a - b).norm();
    const auto ta = chain.terms(a), tb = chain.terms(b);
    const double d_sum = std::abs(ta.F - tb.F);
    const double d_g = (ta.lg_lf_m1_h - tb.lg_lf_m1_h).norm();
    EXPECT_LE(d_sum, L.l_sum * dist + 1e-9);
    EXPECT_LE(d_g, L.l_g * dist + 1e-9);
  }
}

// ---- The double integrator [x, y, vx, vy] and a circle, position error ----

namespace {

using DiChain = hb::DerivativeChain<hocbf::model::DoubleIntegrator, hb::CircleBarrier>;

Eigen::Vector4d random_di_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 25.0), vel(-6.0, 6.0);
  return {pos(rng), pos(rng), vel(rng), vel(rng)};
}

}  // namespace

TEST(LipschitzDoubleIntegrator, AnalyticIsNeverBelowSampled) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pen(0.2, 3.0), eps_d(0.0, 2.0);
  const hr::BallSamples samples(2, 64);
  const std::vector<int> position{0, 1};
  const hocbf::Vec2 c(10.0, 12.0);
  double worst_ratio_sum = 1.0, worst_ratio_g = 1.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double p1 = pen(rng), p2 = pen(rng), eps = eps_d(rng);
    const DiChain chain(hb::CircleBarrier(c, 2.0), hb::ClassK::linear({p1, p2, 1, 1}), 2);
    const Eigen::Vector4d x = random_di_state(rng);
    const auto a = hr::analytic_double_integrator_circle(x, c, p1, p2, eps);
    const auto s = hr::sampled_lipschitz(chain, x, eps, position, samples, 1.0);
    EXPECT_GE(a.l_sum, s.l_sum - 1e-9 * (1 + a.l_sum)) << "trial " << trial;
    EXPECT_GE(a.l_g, s.l_g - 1e-9 * (1 + a.l_g)) << "trial " << trial;
    if (a.l_sum > 0) worst_ratio_sum = std::min(worst_ratio_sum, s.l_sum / a.l_sum);
    worst_ratio_g = std::min(worst_ratio_g, s.l_g / a.l_g);
    const auto ap = hr::analytic_double_integrator_circle_psi(x, c, p1, eps);
    const auto sp = hr::sampled_psi_lipschitz(chain, x, eps, position, samples, 1.0);
    EXPECT_GE(ap[0], sp[0] - 1e-9 * (1 + ap[0])) << "trial " << trial;
    EXPECT_GE(ap[1], sp[1] - 1e-9 * (1 + ap[1])) << "trial " << trial;
  }
  // Exact local bounds: the samples of the ball reach them.
  EXPECT_GT(worst_ratio_sum, 0.95);
  EXPECT_GT(worst_ratio_g, 0.999);  // L[Lg Lf h] = L[2 d] = 2 everywhere
}

TEST(LipschitzDoubleIntegrator, AnalyticBoundsHoldForPairsInTheBall) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const hocbf::Vec2 c(10.0, 12.0);
  const double p1 = 1.5, p2 = 0.8, eps = 1.0;
  const DiChain chain(hb::CircleBarrier(c, 2.0), hb::ClassK::linear({p1, p2, 1, 1}), 2);
  auto in_ball = [&](const Eigen::Vector4d& x) {
    hocbf::Vec2 e;
    do e = hocbf::Vec2(unit(rng), unit(rng));
    while (e.norm() > 1.0);
    Eigen::Vector4d y = x;
    y.head<2>() += eps * e;
    return y;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector4d x = random_di_state(rng);
    const auto L = hr::analytic_double_integrator_circle(x, c, p1, p2, eps);
    const auto Lpsi = hr::analytic_double_integrator_circle_psi(x, c, p1, eps);
    const Eigen::Vector4d a = in_ball(x), b = in_ball(x);
    const double dist = (a - b).norm();
    const auto ta = chain.terms(a), tb = chain.terms(b);
    EXPECT_LE(std::abs(ta.F - tb.F), L.l_sum * dist + 1e-9) << "trial " << trial;
    EXPECT_LE((ta.lg_lf_m1_h - tb.lg_lf_m1_h).norm(), L.l_g * dist + 1e-9) << "trial " << trial;
    EXPECT_LE(std::abs(ta.psi[0] - tb.psi[0]), Lpsi[0] * dist + 1e-9) << "trial " << trial;
    EXPECT_LE(std::abs(ta.psi[1] - tb.psi[1]), Lpsi[1] * dist + 1e-9) << "trial " << trial;
  }
}

// ---- The adaptive cruise control's headway barrier, error on the gap z ----

namespace {

using AccChain = hb::DerivativeChain<hocbf::model::AdaptiveCruise, hb::AccHeadwayBarrier>;

Eigen::Vector3d random_acc_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> p(-100.0, 500.0), v(0.0, 40.0), z(-20.0, 150.0);
  return {p(rng), v(rng), z(rng)};
}

}  // namespace

TEST(LipschitzAcc, AnalyticEqualsSampledGradientsOverTheGapBall) {
  // h = z - T v - (v0 - v)^2 / (2 cd g): Lf h and Lg h are functions of v
  // alone, alpha(h) = p h has dh/dz = 1. So the sampled gradient norms over
  // the eps-ball in z are exactly p and 0, which the analytic constants are.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> pen(0.2, 10.0), eps_d(0.0, 20.0);
  const hr::BallSamples samples(1, 64);
  const std::vector<int> gap{2};
  const hocbf::model::AdaptiveCruise acc;
  const hb::AccHeadwayBarrier headway;  // T = 1.8 s, cd = 0.3, v0 = 14 m/s, g = 9.81
  for (int trial = 0; trial < 2000; ++trial) {
    const double p = pen(rng), eps = eps_d(rng);
    const hb::ClassK k = hb::ClassK::linear({p, 1, 1, 1});
    const AccChain chain(acc, headway, k, 1);
    const Eigen::Vector3d x = random_acc_state(rng);
    const auto a = hr::analytic_acc_headway_gap(p);
    const auto s = hr::sampled_lipschitz(chain, x, eps, gap, samples, 1.0);
    EXPECT_GE(a.l_sum, s.l_sum - 1e-12 * (1 + a.l_sum)) << "trial " << trial;
    EXPECT_GE(a.l_g, s.l_g) << "trial " << trial;
    EXPECT_NEAR(s.l_sum, p, 1e-12 * p) << "trial " << trial;  // tight
    EXPECT_EQ(s.l_g, 0.0) << "trial " << trial;
    // The dispatch the filter uses gives the same constants and L[h] = 1.
    const hb::AnyBarrier any(headway);
    const auto d = hr::analytic_bounds<hocbf::model::AdaptiveCruise>(any, k, x, eps);
    EXPECT_EQ(d.l_sum, a.l_sum);
    EXPECT_EQ(d.l_g, a.l_g);
    const auto ap = hr::analytic_psi_bounds<hocbf::model::AdaptiveCruise>(any, k, x, eps);
    const auto sp = hr::sampled_psi_lipschitz(chain, x, eps, gap, samples, 1.0);
    EXPECT_GE(ap[0], sp[0] - 1e-12);
    EXPECT_NEAR(sp[0], 1.0, 1e-12);
  }
}

TEST(LipschitzAcc, TheConditionMovesWithTheGapExactlyAsTheConstantsSay) {
  // Shifting z by delta changes F = Lf h + p h by exactly p delta and G not
  // at all, at any state and any shift: the constants are global and exact.
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> shift(-10.0, 10.0);
  const double p = 5.0;
  const AccChain chain(hocbf::model::AdaptiveCruise{}, hb::AccHeadwayBarrier{},
                       hb::ClassK::linear({p, 1, 1, 1}), 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d x = random_acc_state(rng);
    Eigen::Vector3d y = x;
    const double delta = shift(rng);
    y(2) += delta;
    const auto cx = chain.condition(x), cy = chain.condition(y);
    EXPECT_NEAR(cy.F - cx.F, p * delta, 1e-9 * (1 + std::abs(cx.F))) << "trial " << trial;
    EXPECT_EQ(cy.G(0), cx.G(0)) << "trial " << trial;
  }
}

// Issue 11: the constants as functions of eps (LipschitzInEps, kept across the
// probes of the error-bound searches) are, at every eps, the doubles of the
// formulas as they were written out before (here term for term).
TEST(LipschitzInEps, AtEpsIsBitForBitTheFormulaWrittenOut) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> pen(0.2, 3.0), eps_d(0.0, 5.0);
  const hocbf::Vec2 c(10.0, 12.0);
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; };
  for (int trial = 0; trial < 2000; ++trial) {
    const double p1 = pen(rng), p2 = pen(rng);
    const hocbf::State x = random_state(rng);
    const Eigen::Vector4d xd = random_di_state(rng);
    const hr::LipschitzInEps u = hr::analytic_unicycle_circle_in_eps(x, c, p1, p2);
    const hr::LipschitzInEps d = hr::analytic_double_integrator_circle_in_eps(xd, c, p1, p2);
    for (const double eps : {0.0, 1e-9, 0.5, 1.0, eps_d(rng)}) {
      // unicycle, as lipschitz.cpp had it
      const double v = x(2);
      const hocbf::Vec2 n(std::cos(x(3)), std::sin(x(3)));
      const hocbf::Vec2 dh = x.head<2>() - c;
      const double u_sum = 0.0 + 2.0 * p1 * std::abs(v) +
                           (p2 * (2.0 * v * n + 2.0 * p1 * dh).norm() + 2.0 * p1 * p2 * eps);
      EXPECT_TRUE(same(u.at(eps).l_sum, u_sum)) << trial << " eps " << eps;
      EXPECT_TRUE(same(u.at(eps).l_g, 2.0 * std::max(1.0, std::abs(v))));
      EXPECT_TRUE(same(hr::analytic_unicycle_circle(x, c, p1, p2, eps).l_sum, u_sum));
      // double integrator
      const hocbf::Vec2 w = xd.tail<2>(), dd = xd.head<2>() - c;
      const double d_sum =
          2.0 * p1 * w.norm() + p2 * (2.0 * w + 2.0 * p1 * dd).norm() + 2.0 * p1 * p2 * eps;
      EXPECT_TRUE(same(d.at(eps).l_sum, d_sum)) << trial << " eps " << eps;
      EXPECT_TRUE(same(d.at(eps).l_g, 2.0));
      // acc
      EXPECT_TRUE(same(hr::analytic_acc_headway_gap_in_eps(p1).at(eps).l_sum, p1));
      EXPECT_TRUE(same(hr::analytic_acc_headway_gap_in_eps(p1).at(eps).l_g, 0.0));
    }
  }
}
