// The stage QP of box DDP (box_qp.hpp) against its optimality conditions:
// for a strictly convex QP over a box, d is the minimiser exactly when it is
// feasible and the gradient r = H d + g vanishes on the free coordinates,
// is >= 0 where d sits at its lower bound and <= 0 at its upper bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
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

bool same_double_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// The one-input closed form against the face enumeration it replaces for
// box DDP: the same bits of d, the same free flag and status, on random
// problems (interior, clamped at either bound, ties), zero, negative and NaN
// curvature, and non-finite gradients.
TEST(BoxQp, OneInputClosedFormIsTheFaceEnumerationBitForBit) {
  std::mt19937 rng(19);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> width(0.0, 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int interior = 0, clamped = 0, failed = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    double h = std::exp(3.0 * n(rng));
    double g = 3.0 * n(rng);
    double lower = -width(rng), upper = width(rng);
    switch (trial % 50) {
      case 0:
        h = 0.0;
        break;
      case 1:
        h = -h;
        break;
      case 2:
        h = nan;
        break;
      case 3:
        g = nan;
        break;
      case 4:
        g = trial % 100 < 50 ? inf : -inf;
        break;
      case 5:
        lower = upper = 0.0;
        break;  // a pinned input
      case 6:
        g = 0.0;
        lower = -1.0;
        upper = 1.0;
        break;  // d = -0
      case 7:
        lower = -upper;
        g = 1e3;
        break;  // far outside
      default:
        break;
    }
    const BoxQpSolution<1> faces = solve_box_qp_by_faces<1>(
        Eigen::Matrix<double, 1, 1>(h), Eigen::Matrix<double, 1, 1>(g),
        Eigen::Matrix<double, 1, 1>(lower), Eigen::Matrix<double, 1, 1>(upper));
    const BoxQpSolution<1> closed = solve_box_qp_one_input(h, g, lower, upper);
    ASSERT_EQ(faces.ok, closed.ok) << "trial " << trial << " h " << h;
    if (!faces.ok) {
      ++failed;
      continue;
    }
    ASSERT_TRUE(same_double_bits(faces.d(0), closed.d(0)))
        << "trial " << trial << ": " << faces.d(0) << " against " << closed.d(0);
    ASSERT_EQ(faces.free[0], closed.free[0]) << "trial " << trial;
    (closed.free[0] ? interior : clamped) += 1;
  }
  EXPECT_GT(interior, 50000);
  EXPECT_GT(clamped, 50000);
  EXPECT_GT(failed, 4000);
}

}  // namespace
}  // namespace hocbf::control
