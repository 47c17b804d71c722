// MultiDual<K> (math/multi_dual.hpp): every operation gives each tangent the
// same double as a Dual<double> seeded with that one direction, alone and
// nested under Dual (as the derivative chain uses it), on a function that
// uses every operation; and the tangents are the derivatives (against
// central differences).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>

#include "hocbf/math/dual.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace hm = hocbf::math;

namespace {

// Every operation of the two types, on three inputs.
template <class S>
S every_operation(const std::array<S, 3>& x) {
  using std::abs;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  S y = x[0] * x[1] - x[2] / (S(2.0) + x[0] * x[0]);
  y += sin(x[1]) * cos(x[2]) + exp(-x[0] * x[0]) + sqrt(S(1.0) + x[1] * x[1]);
  y -= abs(x[2] - S(0.3)) * 0.5;
  y *= S(1.5) + hm::signed_power(x[0], 1.7) + hm::abs_power(x[1], 2.3);
  y /= S(3.0) + x[2] * x[2];
  return -y + (+x[0]);
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

}  // namespace

TEST(MultiDual, EachTangentIsBitForBitTheDualOfItsDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<double, 3> x0;
    std::array<std::array<double, 3>, 3> dirs;
    for (double& v : x0) v = u(rng);
    for (auto& d : dirs) {
      for (double& v : d) v = u(rng);
    }
    if (trial % 7 == 0) x0[2] = 0.3;  // abs at its kink
    std::array<hm::MultiDual<3>, 3> xm;
    for (int i = 0; i < 3; ++i) {
      xm[i] = hm::MultiDual<3>(x0[i]);
      for (int k = 0; k < 3; ++k) xm[i].d[k] = dirs[k][i];
    }
    const hm::MultiDual<3> ym = every_operation(xm);
    for (int k = 0; k < 3; ++k) {
      std::array<hm::Dual<double>, 3> xd;
      for (int i = 0; i < 3; ++i) xd[i] = hm::Dual<double>(x0[i], dirs[k][i]);
      const hm::Dual<double> yd = every_operation(xd);
      ASSERT_TRUE(same(ym.v, yd.v)) << trial;
      ASSERT_TRUE(same(ym.d[k], yd.d)) << trial << " tangent " << k;
      // and it is the derivative
      const double h = 1e-6;
      std::array<double, 3> xp = x0, xn = x0;
      for (int i = 0; i < 3; ++i) {
        xp[i] += h * dirs[k][i];
        xn[i] -= h * dirs[k][i];
      }
      if (trial % 7 != 0) {
        const double fd = (every_operation(xp) - every_operation(xn)) / (2 * h);
        EXPECT_NEAR(ym.d[k], fd, 1e-5 * (1.0 + std::abs(fd))) << trial;
      }
    }
  }
}

TEST(MultiDual, NestedUnderDualIsBitForBitTheNestedDual) {
  // Dual<MultiDual<2>> against Dual<Dual<double>> per direction: the second
  // derivatives the chain's condition takes.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 500; ++trial) {
    std::array<double, 3> x0, inner, d0, d1;
    for (int i = 0; i < 3; ++i) {
      x0[i] = u(rng);
      inner[i] = u(rng);
      d0[i] = u(rng);
      d1[i] = u(rng);
    }
    using J = hm::MultiDual<2>;
    std::array<hm::Dual<J>, 3> xm;
    for (int i = 0; i < 3; ++i) {
      J v(x0[i]);
      v.d = {d0[i], d1[i]};
      xm[i] = hm::Dual<J>(v, J(inner[i]));
    }
    const hm::Dual<J> ym = every_operation(xm);
    for (int k = 0; k < 2; ++k) {
      using D = hm::Dual<double>;
      std::array<hm::Dual<D>, 3> xd;
      for (int i = 0; i < 3; ++i) {
        xd[i] = hm::Dual<D>(D(x0[i], k == 0 ? d0[i] : d1[i]), D(inner[i]));
      }
      const hm::Dual<D> yd = every_operation(xd);
      ASSERT_TRUE(same(ym.v.v, yd.v.v)) << trial;
      ASSERT_TRUE(same(ym.d.v, yd.d.v)) << trial;
      ASSERT_TRUE(same(ym.v.d[k], yd.v.d)) << trial << " tangent " << k;
      ASSERT_TRUE(same(ym.d.d[k], yd.d.d)) << trial << " mixed tangent " << k;
    }
  }
}
