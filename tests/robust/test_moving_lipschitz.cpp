// Analytic Lipschitz constants for a moving circle (docs/math.md,
// "Time-varying barriers"): the error is in the position only and t is exact,
// so the constants are the static ones at the centre of the moment with the
// velocity relative to the obstacle. Checked against the sampled estimate of
// the time-varying chain (AD gradients over the eps-ball at time t), which
// they must never be below and which must come close to them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/robust/analytic_lipschitz.hpp"
#include "hocbf/robust/ball_samples.hpp"
#include "hocbf/robust/lipschitz.hpp"

namespace hb = hocbf::barrier;
namespace hr = hocbf::robust;

namespace {

hb::AnyBarrier moving(const Eigen::Vector2d& velocity) {
  hb::CircleBarrier c({10.0, 12.0}, 2.0);
  c.velocity = velocity;
  return hb::AnyBarrier(c);
}

template <class Sys>
void expect_analytic_covers_sampled(const Eigen::Vector4d& lo, const Eigen::Vector4d& hi,
                                    unsigned seed, double min_ratio) {
  using Chain = hb::DerivativeChain<Sys, hb::AnyBarrier>;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), pen(0.2, 3.0), vel(-3.0, 3.0);
  const hr::BallSamples samples(2, 64);
  const std::vector<int> position{0, 1};
  double worst_ratio = 1.0;
  int below_static = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const double p1 = pen(rng), p2 = pen(rng), eps = 2.0 * unit(rng), t = 10.0 * unit(rng);
    const hb::ClassK k = hb::ClassK::linear({p1, p2, 1, 1});
    const hb::AnyBarrier b = moving(Eigen::Vector2d(vel(rng), vel(rng)));
    Eigen::Vector4d x;
    for (int j = 0; j < 4; ++j) x(j) = lo(j) + (hi(j) - lo(j)) * unit(rng);
    const Chain chain(b, k, 2);
    const auto a = hr::analytic_bounds<Sys>(b, k, x, eps, t);
    const auto s = hr::sampled_lipschitz(chain, x, eps, position, samples, 1.0, t);
    EXPECT_GE(a.l_sum, s.l_sum - 1e-9 * (1 + a.l_sum)) << "trial " << trial;
    EXPECT_GE(a.l_g, s.l_g - 1e-9 * (1 + a.l_g)) << "trial " << trial;
    if (a.l_sum > 0) worst_ratio = std::min(worst_ratio, s.l_sum / a.l_sum);
    EXPECT_DOUBLE_EQ(hr::analytic_bounds_in_eps<Sys>(b, k, x, t).at(eps).l_sum, a.l_sum);
    const auto ap = hr::analytic_psi_bounds<Sys>(b, k, x, eps, t);
    const auto sp = hr::sampled_psi_lipschitz(chain, x, eps, position, samples, 1.0, t);
    EXPECT_GE(ap[0], sp[0] - 1e-9 * (1 + ap[0]));
    EXPECT_GE(ap[1], sp[1] - 1e-9 * (1 + ap[1]));
    // The static formulas at the centre of the moment (the robot's own
    // velocity, not the relative one) would be too small here.
    hb::CircleBarrier at_t({10.0, 12.0}, 2.0);
    at_t.center = b.get_if<hb::CircleBarrier>()->center_at(t);
    const auto st = hr::analytic_bounds<Sys>(hb::AnyBarrier(at_t), k, x, eps);
    if (st.l_sum < s.l_sum * (1 - 1e-6)) ++below_static;
  }
  EXPECT_GT(worst_ratio, min_ratio);
  EXPECT_GT(below_static, 100);  // the relative velocity matters
}

}  // namespace

TEST(MovingLipschitz, UnicycleAnalyticIsNeverBelowSampledAndClose) {
  expect_analytic_covers_sampled<hocbf::model::Unicycle>(
      Eigen::Vector4d(-5, -5, -3, -3.5), Eigen::Vector4d(25, 25, 12, 3.5), 43, 0.95);
}

TEST(MovingLipschitz, DoubleIntegratorAnalyticIsNeverBelowSampledAndClose) {
  expect_analytic_covers_sampled<hocbf::model::DoubleIntegrator>(
      Eigen::Vector4d(-5, -5, -4, -4), Eigen::Vector4d(25, 25, 4, 4), 47, 0.95);
}

TEST(MovingLipschitz, ZeroVelocityGivesTheStaticConstantsBitForBit) {
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> pos(-5, 25), v(-3, 12), th(-3.5, 3.5);
  const hb::ClassK k = hb::ClassK::linear({1.5, 0.7, 1, 1});
  const hb::AnyBarrier b = moving(Eigen::Vector2d(0.0, 0.0));
  for (int trial = 0; trial < 100; ++trial) {
    const hocbf::State x(pos(rng), pos(rng), v(rng), th(rng));
    const auto a = hr::analytic_bounds<hocbf::model::Unicycle>(b, k, x, 0.5, 3.0 * trial);
    const auto s = hr::analytic_unicycle_circle(x, {10.0, 12.0}, 1.5, 0.7, 0.5);
    EXPECT_EQ(a.l_sum, s.l_sum);
    EXPECT_EQ(a.l_g, s.l_g);
  }
}
