// The derivative chain against closed forms (unicycle and circle, docs/math.md
// section 1; single and triple integrators) and against nested central
// finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/unicycle.hpp"
#include "test_models.hpp"

namespace hb = hocbf::barrier;
using hocbf::model::Unicycle;
using UnicycleChain = hb::DerivativeChain<Unicycle, hb::CircleBarrier>;

namespace {

hb::ClassK linear(double p1, double p2, double p3 = 1.0, double p4 = 1.0) {
  return hb::ClassK::linear({p1, p2, p3, p4});
}

Eigen::Vector4d random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 25.0), v(-3.0, 12.0), th(-3.5, 3.5);
  return {pos(rng), pos(rng), v(rng), th(rng)};
}

}  // namespace

TEST(DerivativeChain, FindsRelativeDegreeTwoForUnicycleCircle) {
  const hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  const auto probes = UnicycleChain::default_probes(Eigen::Vector4d(0, 0, 2, 0.7));
  EXPECT_EQ(UnicycleChain::find_relative_degree(circle, linear(1.5, 1.5), probes), 2);
}

TEST(DerivativeChain, FindsRelativeDegreeOneAndThreeOnTestModels) {
  using hocbf::testing::DiscBarrier;
  using hocbf::testing::SingleIntegrator;
  using hocbf::testing::TripleIntegrator;
  using hocbf::testing::WallBarrier;
  using C1 = hb::DerivativeChain<SingleIntegrator, DiscBarrier>;
  using C3 = hb::DerivativeChain<TripleIntegrator, WallBarrier>;
  EXPECT_EQ(C1::find_relative_degree(DiscBarrier{}, linear(1, 1),
                                     C1::default_probes(Eigen::Vector2d(0.5, 0.2))),
            1);
  EXPECT_EQ(C3::find_relative_degree(WallBarrier{}, linear(1, 1),
                                     C3::default_probes(Eigen::Vector3d(0, 0, 0))),
            3);
}

TEST(DerivativeChain, UnicycleCircleMatchesClosedForms) {
  std::mt19937 rng(7);
  const Eigen::Vector2d c(10.0, 12.0);
  const double D = 2.0, p1 = 1.5, p2 = 0.7;
  const UnicycleChain chain(hb::CircleBarrier(c, D), linear(p1, p2), 2);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector4d x = random_state(rng);
    const Eigen::Vector2d d = x.head<2>() - c;
    const Eigen::Vector2d n(std::cos(x(3)), std::sin(x(3)));
    const double v = x(2);
    const double h = d.squaredNorm() - D * D;
    const double lfh = 2 * v * d.dot(n);
    const double lf2h = 2 * v * v;
    const Eigen::Vector2d lglfh(2 * d.dot(n), 2 * v * (-d.x() * n.y() + d.y() * n.x()));
    const double psi1 = lfh + p1 * h;
    const double o = p1 * lfh;  // Lf(alpha_1 o h)
    const double F = lf2h + o + p2 * psi1;
    const double c_expected = lf2h + (p1 + p2) * lfh + p1 * p2 * h;  // docs/math.md, u = 0

    const auto t = chain.terms(x);
    const double tol = 1e-9 * (1 + std::abs(F));
    EXPECT_NEAR(t.psi[0], h, 1e-9 * (1 + std::abs(h)));
    EXPECT_NEAR(t.psi[1], psi1, 1e-9 * (1 + std::abs(psi1)));
    EXPECT_NEAR(t.lf_m_h, lf2h, tol);
    EXPECT_NEAR(t.o_h, o, tol);
    EXPECT_NEAR(t.alpha_m_psi, p2 * psi1, tol);
    EXPECT_NEAR(t.F, F, tol);
    EXPECT_NEAR(t.F, c_expected, tol);
    EXPECT_NEAR(t.lg_lf_m1_h(0), lglfh(0), tol);
    EXPECT_NEAR(t.lg_lf_m1_h(1), lglfh(1), tol);
    // the L_sum terms add up to F
    EXPECT_NEAR(t.sum_terms[0] + t.sum_terms[1] + t.sum_terms[2], F, tol);
    const auto cond = chain.condition(x);
    EXPECT_NEAR(cond.F, F, tol);
    EXPECT_NEAR((cond.G - lglfh).norm(), 0.0, tol);
  }
}

TEST(DerivativeChain, MatchesNestedFiniteDifferences) {
  // Power class-K (k = 2), so the chain is not linear in h: FD of FD of h.
  std::mt19937 rng(11);
  const hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  const hb::ClassK k = hb::ClassK::power({0.8, 1.3, 1.0, 1.0}, 2.0);
  const UnicycleChain chain(circle, k, 2);
  const double step = 1e-4;
  auto h = [&](const Eigen::Vector4d& x) { return circle.value<double>(x); };
  auto lf_fd = [&](auto fn, const Eigen::Vector4d& x) {
    const Eigen::Vector4d f = Unicycle::drift<double>(x);
    return (fn(Eigen::Vector4d(x + step * f)) - fn(Eigen::Vector4d(x - step * f))) / (2 * step);
  };
  auto psi1 = [&](const Eigen::Vector4d& x) { return lf_fd(h, x) + k.apply(1, h(x)); };
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector4d x = random_state(rng);
    const double F_fd = lf_fd(psi1, x) + k.apply(2, psi1(x));
    Eigen::Vector2d G_fd;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector4d gj = Unicycle::input_matrix<double>(x).col(j);
      G_fd(j) = (psi1(Eigen::Vector4d(x + step * gj)) - psi1(Eigen::Vector4d(x - step * gj))) /
                (2 * step);
    }
    const auto c = chain.condition(x);
    const double scale = 1 + std::abs(F_fd) + std::abs(h(x));
    EXPECT_NEAR(c.F, F_fd, 2e-4 * scale);
    EXPECT_NEAR(c.G(0), G_fd(0), 1e-5 * scale);
    EXPECT_NEAR(c.G(1), G_fd(1), 1e-5 * scale);
    EXPECT_NEAR(chain.psi(1, x), psi1(x), 1e-6 * scale);
  }
}

TEST(DerivativeChain, SingleIntegratorIsRelativeDegreeOne) {
  using hocbf::testing::DiscBarrier;
  using hocbf::testing::SingleIntegrator;
  const hb::DerivativeChain<SingleIntegrator, DiscBarrier> chain(DiscBarrier{3.0}, linear(2.0, 1),
                                                                 1);
  const Eigen::Vector2d x(1.0, -0.5);
  const auto t = chain.terms(x);
  const double h = 9.0 - x.squaredNorm();
  EXPECT_DOUBLE_EQ(t.psi[0], h);
  EXPECT_DOUBLE_EQ(t.lf_m_h, 0.0);
  EXPECT_DOUBLE_EQ(t.o_h, 0.0);
  EXPECT_DOUBLE_EQ(t.F, 2.0 * h);
  EXPECT_DOUBLE_EQ(t.lg_lf_m1_h(0), -2.0 * x(0));
  EXPECT_DOUBLE_EQ(t.lg_lf_m1_h(1), -2.0 * x(1));
}

TEST(DerivativeChain, TripleIntegratorIsRelativeDegreeThree) {
  using hocbf::testing::TripleIntegrator;
  using hocbf::testing::WallBarrier;
  const double p1 = 1.1, p2 = 0.9, p3 = 2.3;
  const hb::DerivativeChain<TripleIntegrator, WallBarrier> chain(WallBarrier{-1.0},
                                                                 linear(p1, p2, p3), 3);
  const Eigen::Vector3d x(0.4, -0.7, 0.3);
  const double h = x(0) + 1.0, v = x(1), a = x(2);
  const double psi1 = v + p1 * h;
  const double psi2 = a + p1 * v + p2 * psi1;
  // Lf psi2 = Lf a + p1 a + p2 (a + p1 v) with Lf a = 0 (jerk is the input)
  const double lf_psi2 = p1 * a + p2 * (a + p1 * v);
  const auto t = chain.terms(x);
  EXPECT_NEAR(t.psi[0], h, 1e-14);
  EXPECT_NEAR(t.psi[1], psi1, 1e-14);
  EXPECT_NEAR(t.psi[2], psi2, 1e-14);
  EXPECT_NEAR(t.lf_m_h, 0.0, 1e-14);
  EXPECT_NEAR(t.o_h, lf_psi2, 1e-13);
  EXPECT_NEAR(t.F, lf_psi2 + p3 * psi2, 1e-13);
  EXPECT_NEAR(t.lg_lf_m1_h(0), 1.0, 1e-14);
  // O(h) = Lf(alpha_2 o psi_1) + Lf^2(alpha_1 o psi_0) = p2 (a + p1 v) + p1 a
  EXPECT_NEAR(t.sum_terms[1], p2 * (a + p1 * v), 1e-13);
  EXPECT_NEAR(t.sum_terms[2], p1 * a, 1e-13);
  EXPECT_NEAR(t.sum_terms[1] + t.sum_terms[2], t.o_h, 1e-13);
}
