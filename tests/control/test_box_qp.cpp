// The stage QP of box DDP (box_qp.hpp) against its optimality conditions:
// for a strictly convex QP over a box, d is the minimiser exactly when it is
// feasible and the gradient r = H d + g vanishes on the free coordinates,
// is >= 0 where d sits at its lower bound and <= 0 at its upper bound.
#include <gtest/gtest.h>

#include <random>

#include "hocbf/control/box_qp.hpp"

namespace hocbf::control {
namespace {

template <int M>
void check_random_problems(unsigned seed) {
  using Mat = Eigen::Matrix<double, M, M>;
  using Vec = Eigen::Matrix<double, M, 1>;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> width(0.0, 2.0);
  int clamped = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Mat a;
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j < M; ++j) a(i, j) = n(rng);
    }
    const Mat h = a * a.transpose() + 0.05 * Mat::Identity();
    Vec g, lower, upper;
    for (int i = 0; i < M; ++i) {
      g(i) = 3.0 * n(rng);
      lower(i) = -width(rng);
      upper(i) = width(rng);
    }
    const BoxQpSolution<M> s = solve_box_qp<M>(h, g, lower, upper);
    ASSERT_TRUE(s.ok);
    const Vec r = h * s.d + g;
    const double scale = 1e-10 * (1.0 + g.cwiseAbs().maxCoeff());
    for (int i = 0; i < M; ++i) {
      ASSERT_GE(s.d(i), lower(i));
      ASSERT_LE(s.d(i), upper(i));
      if (s.free[i]) {
        EXPECT_NEAR(r(i), 0.0, scale) << "trial " << trial;
      } else if (s.d(i) == lower(i)) {
        EXPECT_GE(r(i), -scale) << "trial " << trial;
        ++clamped;
      } else {
        EXPECT_EQ(s.d(i), upper(i));
        EXPECT_LE(r(i), scale) << "trial " << trial;
        ++clamped;
      }
    }
  }
  EXPECT_GT(clamped, 500) << "the test should clamp often";
}

TEST(BoxQp, OneInputMeetsTheKktConditions) { check_random_problems<1>(1); }
TEST(BoxQp, TwoInputsMeetTheKktConditions) { check_random_problems<2>(2); }
TEST(BoxQp, ThreeInputsMeetTheKktConditions) { check_random_problems<3>(3); }

TEST(BoxQp, ReportsAnIndefiniteHessian) {
  Eigen::Matrix2d h;
  h << 1.0, 0.0, 0.0, -1.0;
  const BoxQpSolution<2> s =
      solve_box_qp<2>(h, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  EXPECT_FALSE(s.ok);
}

}  // namespace
}  // namespace hocbf::control
