// The derivative chain of a barrier that depends on time (a moving circle,
// c(t) = c0 + w t): t is a state with t' = 1, so every "Lf" of the chain is
// the derivative along (f, 1). Checked against closed forms and against
// nested central finite differences in t and x, at random states and times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "unicycle_differences.hpp"

namespace hb = hocbf::barrier;
using hocbf::model::Unicycle;
using MovingChain = hb::DerivativeChain<Unicycle, hb::CircleBarrier>;
using AnyChain = hb::DerivativeChain<Unicycle, hb::AnyBarrier>;

namespace {

hb::CircleBarrier moving_circle() {
  hb::CircleBarrier c({10.0, 12.0}, 2.0);
  c.velocity = Eigen::Vector2d(-0.8, 1.3);
  return c;
}

Eigen::Vector4d random_unicycle_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 25.0), v(-3.0, 12.0), th(-3.5, 3.5);
  return {pos(rng), pos(rng), v(rng), th(rng)};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(TimeVaryingChain, MovingCircleMatchesClosedForms) {
  // d = p - c(t), q = v n - w (the velocity relative to the obstacle):
  // h = |d|^2 - D^2, dh/dt = 2 d.q, Lf^2 h (along (f, 1)) = 2 |q|^2 (the
  // unicycle's drift leaves v and theta alone), Lg Lf h = (2 d.n, 2 v d x n).
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> time(-4.0, 9.0);
  const hb::CircleBarrier circle = moving_circle();
  const double D = 2.0, p1 = 1.5, p2 = 0.7;
  const MovingChain chain(circle, hb::ClassK::linear({p1, p2, 1.0, 1.0}), 2);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector4d x = random_unicycle_state(rng);
    const double t = time(rng);
    const Eigen::Vector2d c = circle.center + circle.velocity * t;
    const Eigen::Vector2d d = x.head<2>() - c;
    const Eigen::Vector2d n(std::cos(x(3)), std::sin(x(3)));
    const Eigen::Vector2d q = x(2) * n - circle.velocity;
    const double h = d.squaredNorm() - D * D;
    const double lfh = 2 * d.dot(q);
    const double lf2h = 2 * q.squaredNorm();
    const double psi1 = lfh + p1 * h;
    const double F = lf2h + p1 * lfh + p2 * psi1;
    const Eigen::Vector2d G(2 * d.dot(n), 2 * x(2) * (-d.x() * n.y() + d.y() * n.x()));

    const auto terms = chain.terms(x, t);
    const double tol = 1e-9 * (1 + std::abs(F) + std::abs(h));
    EXPECT_NEAR(terms.psi[0], h, tol);
    EXPECT_NEAR(terms.psi[1], psi1, tol);
    EXPECT_NEAR(terms.lf_m_h, lf2h, tol);
    EXPECT_NEAR(terms.o_h, p1 * lfh, tol);
    EXPECT_NEAR(terms.F, F, tol);
    EXPECT_NEAR((terms.lg_lf_m1_h - G).norm(), 0.0, tol);
    const auto cond = chain.condition(x, t);
    EXPECT_NEAR(cond.F, F, tol);
    EXPECT_NEAR((cond.G - G).norm(), 0.0, tol);
    // The time terms matter: at t = 0 the same state gives other numbers.
    if (std::abs(t) > 0.5) {
      EXPECT_GT(std::abs(chain.terms(x, 0.0).psi[1] - psi1), 1e-6);
    }
  }
}

TEST(TimeVaryingChain, MatchesNestedFiniteDifferencesInTimeAndState) {
  // Power class-K (k = 2): the chain is not linear in h. psi_1 = dh/dt +
  // alpha_1(h) with dh/dt = h_t + Lf h by a central difference along (f, 1);
  // F = d psi_1/dt (along (f, 1)) + alpha_2(psi_1) by a difference of those
  // differences; G by differences along the columns of g (t held).
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> time(-4.0, 9.0);
  const hb::CircleBarrier circle = moving_circle();
  const hb::ClassK k = hb::ClassK::power({0.8, 1.3, 1.0, 1.0}, 2.0);
  const MovingChain chain(circle, k, 2);
  const double s = 1e-4;
  auto h = [&](const Eigen::Vector4d& x, double t) { return circle.value<double>(x, t); };
  auto along_f = [&](auto fn, const Eigen::Vector4d& x, double t) {
    return hocbf::testing::along_unicycle_drift(fn, x, t, s);
  };
  auto psi1 = [&](const Eigen::Vector4d& x, double t) {
    return along_f(h, x, t) + k.apply(1, h(x, t));
  };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector4d x = random_unicycle_state(rng);
    const double t = time(rng);
    const double F_fd = along_f(psi1, x, t) + k.apply(2, psi1(x, t));
    const double lf2h_fd =
        along_f([&](const Eigen::Vector4d& y, double ty) { return along_f(h, y, ty); }, x, t);
    const Eigen::Vector2d G_fd = hocbf::testing::along_unicycle_inputs(psi1, x, t, s);
    const auto c = chain.condition(x, t);
    const auto terms = chain.terms(x, t);
    const double scale = 1 + std::abs(F_fd) + std::abs(h(x, t));
    EXPECT_NEAR(c.F, F_fd, 2e-4 * scale);
    EXPECT_NEAR(terms.F, c.F, 1e-9 * scale);
    EXPECT_NEAR(terms.lf_m_h, lf2h_fd, 2e-4 * scale);
    EXPECT_NEAR(c.G(0), G_fd(0), 1e-5 * scale);
    EXPECT_NEAR(c.G(1), G_fd(1), 1e-5 * scale);
    EXPECT_NEAR(chain.psi(1, x, t), psi1(x, t), 1e-6 * scale);
    EXPECT_NEAR(terms.psi[0], h(x, t), 1e-9 * scale);
  }
}

TEST(TimeVaryingChain, DoubleIntegratorThroughAnyBarrierMatchesTheRelativeFrame) {
  // The double integrator is Galilean: a circle moving at w seen from a robot
  // with velocity u is a static circle seen from a robot with velocity u - w.
  // So the moving chain at (x, t) equals the static chain at the relative
  // state, an independent check of every term through AnyBarrier.
  using hocbf::model::DoubleIntegrator;
  using DiChain = hb::DerivativeChain<DoubleIntegrator, hb::AnyBarrier>;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> pos(-5.0, 25.0), vel(-4.0, 4.0), time(-3.0, 8.0);
  const hb::CircleBarrier moving = moving_circle();
  const hb::ClassK k = hb::ClassK::linear({1.2, 0.9, 1.0, 1.0});
  const DiChain moving_chain(hb::AnyBarrier(moving), k, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector4d x(pos(rng), pos(rng), vel(rng), vel(rng));
    const double t = time(rng);
    const hb::CircleBarrier at_t(moving.center + moving.velocity * t, 2.0);
    const DiChain static_chain(hb::AnyBarrier(at_t), k, 2);
    Eigen::Vector4d relative = x;
    relative.tail<2>() -= moving.velocity;
    const auto a = moving_chain.terms(x, t);
    const auto b = static_chain.terms(relative);
    const double tol = 1e-9 * (1 + std::abs(b.F) + std::abs(b.psi[0]));
    EXPECT_NEAR(a.psi[0], b.psi[0], tol);
    EXPECT_NEAR(a.psi[1], b.psi[1], tol);
    EXPECT_NEAR(a.F, b.F, tol);
    EXPECT_NEAR(a.lf_m_h, b.lf_m_h, tol);
    EXPECT_NEAR((a.lg_lf_m1_h - b.lg_lf_m1_h).norm(), 0.0, tol);
  }
}

TEST(TimeVaryingChain, StaticCircleIgnoresTimeBitForBit) {
  // velocity [0, 0]: h(x, t) is the same doubles as h(x) at every t, and so
  // is every term of the chain (the static results do not move).
  std::mt19937 rng(37);
  const hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  ASSERT_FALSE(circle.time_varying());
  ASSERT_FALSE(hb::AnyBarrier(circle).time_varying());
  ASSERT_TRUE(hb::AnyBarrier(moving_circle()).time_varying());
  const AnyChain chain(hb::AnyBarrier(circle), hb::ClassK::power({0.8, 1.3, 1.0, 1.0}, 2.0), 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector4d x = random_unicycle_state(rng);
    const double t = 17.0 * trial - 300.0;
    const auto a = chain.terms(x);
    const auto b = chain.terms(x, t);
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(same_bits(a.psi[i], b.psi[i]));
    EXPECT_TRUE(same_bits(a.F, b.F));
    EXPECT_TRUE(same_bits(a.lf_m_h, b.lf_m_h));
    const auto ca = chain.condition(x);
    const auto cb = chain.condition(x, t);
    EXPECT_TRUE(same_bits(ca.F, cb.F));
    EXPECT_TRUE(same_bits(ca.G(0), cb.G(0)) && same_bits(ca.G(1), cb.G(1)));
    const hb::AnyBarrier any(circle);
    EXPECT_TRUE(same_bits(any.value_at(x.data(), 0.0), any.value_at(x.data(), t)));
    EXPECT_TRUE(same_bits(any.distance(x.data(), 0.0), any.distance(x.data(), t)));
  }
}

TEST(TimeVaryingChain, TheErrorIsInStateOnlySoHsGradientKeepsItsShape) {
  // MR-CBF's constants bound gradients in x (t has no error): for a moving
  // circle the gradient of h in the position is 2 (p - c(t)), the static
  // circle's formula at the centre of the moment; the relative degree is 2.
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> time(-4.0, 9.0);
  const hb::CircleBarrier circle = moving_circle();
  const MovingChain chain(circle, hb::ClassK::linear({1.5, 1.5, 1.0, 1.0}), 2);
  const auto probes = MovingChain::default_probes(Eigen::Vector4d(0, 0, 2, 0.3));
  EXPECT_EQ(MovingChain::find_relative_degree(circle, chain.class_k(), probes), 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector4d x = random_unicycle_state(rng);
    const double t = time(rng);
    const Eigen::Vector2d d = x.head<2>() - (circle.center + circle.velocity * t);
    const auto sens = chain.sensitivity(x, {0, 1}, t);
    EXPECT_NEAR(sens.psi_gradient[0], 2 * d.norm(), 1e-9 * (1 + d.norm()));
  }
}

TEST(TimeVaryingChain, AccurateValueAndDistanceFollowTheCentre) {
  hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  circle.velocity = Eigen::Vector2d(-0.75, 1.25);  // exact in binary, so is c(2.5)
  const hb::AnyBarrier any(circle);
  const double t = 2.5;
  const Eigen::Vector2d c = circle.center + circle.velocity * t;  // (8.125, 15.125)
  // On the boundary at time t: exactly 0 (no cancellation), and outside at t = 0.
  const Eigen::Vector4d on(c.x() + 2.0, c.y(), 1.0, 0.0);
  EXPECT_EQ(any.value_at(on.data(), t), 0.0);
  EXPECT_EQ(any.distance(on.data(), t), 0.0);
  EXPECT_GT(any.value_at(on.data(), 0.0), 0.0);
  const Eigen::Vector4d inside(c.x() + 1.0, c.y(), 1.0, 0.0);
  EXPECT_DOUBLE_EQ(any.value_at(inside.data(), t), 1.0 - 4.0);
  EXPECT_DOUBLE_EQ(any.distance(inside.data(), t), -1.0);
}
