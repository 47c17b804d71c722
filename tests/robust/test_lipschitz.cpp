// Lipschitz constants: the analytic local bounds hold (pairs of states in the
// eps-ball never change a term by more), are never below the sampled
// estimate, and the sampled estimate comes close to them (so both are tight).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/unicycle.hpp"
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
