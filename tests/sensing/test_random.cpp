// The platform-independent random draws behind the sensing models.
#include <gtest/gtest.h>

#include <cmath>

#include "hocbf/sensing/random.hpp"

namespace hocbf::sensing {
namespace {

TEST(Random, EngineIsTheStandardMt19937_64) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(Random, DrawsArePinnedBitForBit) {
  // Golden values: a machine that produces other bytes breaks reproducibility.
  std::mt19937_64 a(42);
  EXPECT_EQ(uniform01(a), 0x1.82a3befaddcbcp-1);
  EXPECT_EQ(uniform01(a), 0x1.472f1f73724ap-1);
  std::mt19937_64 b(7);
  const Vec2 p = uniform_in_unit_disk(b);
  EXPECT_EQ(p.x(), -0x1.f1571c460c858p-2);
  EXPECT_EQ(p.y(), 0x1.be4555e9708e4p-2);
  std::mt19937_64 c(7);
  const Vec2 d = uniform_unit_direction(c);
  EXPECT_EQ(d.x(), -0x1.7d13311231538p-1);
  EXPECT_EQ(d.y(), 0x1.55f1ba464c43bp-1);
}

TEST(Random, Uniform01IsInTheHalfOpenUnitInterval) {
  std::mt19937_64 engine(3);
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(engine);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 5e-3);  // standard error 9e-4
}

TEST(Random, DiskSamplesAreUniformByArea) {
  std::mt19937_64 engine(11);
  const int n = 200000;
  double sum_r = 0.0;
  int inner = 0;
  int quadrant[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Vec2 p = uniform_in_unit_disk(engine);
    const double r = p.norm();
    ASSERT_LE(r, 1.0);
    sum_r += r;
    if (r < 0.5) ++inner;
    ++quadrant[(p.x() < 0.0 ? 1 : 0) + (p.y() < 0.0 ? 2 : 0)];
  }
  // Uniform by area: E[r] = 2/3 (sd 0.236), P(r < 1/2) = 1/4. Uniform in
  // radius would give 1/2 for both.
  EXPECT_NEAR(sum_r / n, 2.0 / 3.0, 3e-3);
  EXPECT_NEAR(static_cast<double>(inner) / n, 0.25, 5e-3);
  for (int q : quadrant) EXPECT_NEAR(static_cast<double>(q) / n, 0.25, 5e-3);
}

TEST(Random, DirectionsAreUnitAndUnbiased) {
  std::mt19937_64 engine(5);
  const int n = 100000;
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec2 d = uniform_unit_direction(engine);
    ASSERT_NEAR(d.norm(), 1.0, 1e-15);
    sum += d;
  }
  // Each component has variance 1/2: standard error of the mean 2.2e-3.
  EXPECT_NEAR(sum.x() / n, 0.0, 1e-2);
  EXPECT_NEAR(sum.y() / n, 0.0, 1e-2);
}

}  // namespace
}  // namespace hocbf::sensing
