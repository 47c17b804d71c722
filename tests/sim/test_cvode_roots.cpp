// CVODE root finding in CvodeIntegrator: obstacle entry with its time, and the
// continuous-time closest approach even when it falls strictly inside a period.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/sim/cvode_integrator.hpp"

namespace hocbf::sim {
namespace {

using config::Obstacle;

constexpr double kPi = 3.14159265358979323846;

CvodeIntegrator make(std::vector<Obstacle> obstacles) {
  return CvodeIntegrator(config::SimulationConfig{}, hocbf::testing::unicycle(),
                         hocbf::testing::circles(std::move(obstacles)));
}

// Straight line along +x from the origin at 2 m/s; circle (5, 1), D = 2.
// Perpendicular distance 1 < D: enters at x = 5 - sqrt(3), deepest at x = 5.
TEST(CvodeRoots, StraightChordThroughACircle) {
  auto integ = make({Obstacle{{5.0, 1.0}, 2.0}});
  const auto& r = integ.advance(0.0, 4.0, State(0.0, 0.0, 2.0, 0.0), Input::Zero());
  ASSERT_TRUE(r.entered);
  EXPECT_NEAR(r.entry_time, (5.0 - std::sqrt(3.0)) / 2.0, 1e-9);
  EXPECT_NEAR(r.min_distance, 1.0 - 2.0, 1e-9);
  EXPECT_NEAR(r.min_h, 1.0 - 4.0, 1e-9);
  EXPECT_NEAR(r.x_end(0), 8.0, 1e-9);
}

// Perpendicular distance 3 > D = 2: a miss by exactly 1 m at t = 2.5, which is
// strictly inside [0, 4]; both endpoints are much farther.
TEST(CvodeRoots, StraightChordThatMissesReportsThePerpendicularDistance) {
  auto integ = make({Obstacle{{5.0, 3.0}, 2.0}});
  const auto& r = integ.advance(0.0, 4.0, State(0.0, 0.0, 2.0, 0.0), Input::Zero());
  EXPECT_FALSE(r.entered);
  EXPECT_TRUE(std::isnan(r.entry_time));
  EXPECT_NEAR(r.min_distance, 1.0, 1e-9);
  EXPECT_NEAR(r.min_h, 9.0 - 4.0, 1e-9);
}

// The closest approach strictly inside one short control period, on an oblique line.
TEST(CvodeRoots, ClosestApproachInsideAShortPeriod) {
  const double th = 0.3, v = 3.0;
  const Vec2 c(6.0, 4.0), n(std::cos(th), std::sin(th));
  const double D = 1.0;
  const double perpendicular = std::abs(c.x() * n.y() - c.y() * n.x());
  const double t_closest = c.dot(n) / v;
  auto integ = make({Obstacle{c, D}});
  const double t0 = t_closest - 0.03, t1 = t_closest + 0.02;
  const State x0(v * t0 * n.x(), v * t0 * n.y(), v, th);
  const auto& r = integ.advance(t0, t1, x0, Input::Zero());
  EXPECT_FALSE(r.entered);
  EXPECT_NEAR(r.min_distance, perpendicular - D, 1e-10);
  // Sampling only the endpoints would overestimate it.
  const double endpoint = (x0.head<2>() - c).norm() - D;
  EXPECT_GT(endpoint - r.min_distance, 1e-3);
}

// Chaining many control periods: the overall minimum is the analytic one.
TEST(CvodeRoots, ClosestApproachOverManyPeriods) {
  auto integ = make({Obstacle{{5.0, 3.0}, 2.0}});
  State x(0.0, 0.0, 2.0, 0.0);
  double min_distance = INFINITY;
  for (int k = 0; k < 80; ++k) {
    // 0.0437 s periods so that no period ends exactly at t = 2.5.
    const auto& r = integ.advance(k * 0.0437, (k + 1) * 0.0437, x, Input::Zero());
    x = r.x_end;
    min_distance = std::min(min_distance, r.min_distance);
    EXPECT_FALSE(r.entered);
  }
  EXPECT_NEAR(min_distance, 1.0, 1e-9);
}

// A grazing chord: 0.1 mm deep and 4 cm long, crossed at 10 m/s inside one
// long segment, so CVODE's steps can step over it. The entry is still found.
TEST(CvodeRoots, GrazingEntryInsideOneStepIsFound) {
  const double D = 2.0, depth = 1e-4;
  const double d = D - depth;
  auto integ = make({Obstacle{{10.0, d}, D}});
  const auto& r = integ.advance(0.0, 2.0, State(0.0, 0.0, 10.0, 0.0), Input::Zero());
  ASSERT_TRUE(r.entered);
  EXPECT_NEAR(r.entry_time, (10.0 - std::sqrt(D * D - d * d)) / 10.0, 1e-7);
  EXPECT_NEAR(r.min_distance, -depth, 1e-9);
  // The chord lasts 4 ms; the average step is at least ten times longer, so
  // the entry was not found by sampling.
  EXPECT_LT(r.internal_steps, 50);
}

// On a circular path (a = 0, omega = 0.5, v = 1: radius 2 about (0, 2)), an
// obstacle at (0, 5) with D = 1.5. The robot at angle phi = omega t is at
// (2 sin phi, 2 - 2 cos phi); squared distance 13 + 12 cos phi.
TEST(CvodeRoots, EntryAndDeepestPointOnACircularPath) {
  auto integ = make({Obstacle{{0.0, 5.0}, 1.5}});
  const double w = 0.5;
  const auto& r = integ.advance(0.0, 8.0, State(0.0, 0.0, 1.0, 0.0), Input(0.0, w));
  ASSERT_TRUE(r.entered);
  EXPECT_NEAR(r.entry_time, std::acos((2.25 - 13.0) / 12.0) / w, 1e-7);
  // Deepest at phi = pi (t = 2 pi, inside [0, 8]): distance 1 - 1.5.
  EXPECT_NEAR(r.min_distance, -0.5, 1e-8);
}

TEST(CvodeRoots, StartingInsideCountsAsEnteredAtT0) {
  auto integ = make({Obstacle{{0.5, 0.0}, 1.0}});
  const auto& r = integ.advance(3.0, 3.5, State(0.0, 0.0, 1.0, kPi), Input::Zero());
  ASSERT_TRUE(r.entered);
  EXPECT_EQ(r.entry_time, 3.0);
  EXPECT_NEAR(r.min_distance, -0.5, 1e-12);
}

TEST(CvodeRoots, StartingOnTheBoundaryMovingOutIsNotAnEntry) {
  auto integ = make({Obstacle{{-1.0, 0.0}, 1.0}});
  const auto& r = integ.advance(0.0, 1.0, State(0.0, 0.0, 1.0, 0.0), Input::Zero());
  EXPECT_FALSE(r.entered);
  EXPECT_EQ(r.min_distance, 0.0);
}

TEST(CvodeRoots, StartingOnTheBoundaryMovingInIsAnEntryAtT0) {
  auto integ = make({Obstacle{{1.0, 0.0}, 1.0}});
  const auto& r = integ.advance(0.0, 1.0, State(0.0, 0.0, 1.0, 0.0), Input::Zero());
  ASSERT_TRUE(r.entered);
  EXPECT_EQ(r.entry_time, 0.0);
}

// Two obstacles on the line: the second in the list is met first. entry_time
// is the first entry over all obstacles; min_distance the minimum over all.
TEST(CvodeRoots, FirstEntryAndMinimumOverSeveralObstacles) {
  auto integ =
      make({Obstacle{{9.0, 0.5}, 1.0}, Obstacle{{4.0, 0.8}, 1.0}, Obstacle{{2.0, -3.0}, 0.5}});
  const auto& r = integ.advance(0.0, 6.0, State(0.0, 0.0, 2.0, 0.0), Input::Zero());
  ASSERT_TRUE(r.entered);
  EXPECT_NEAR(r.entry_time, (4.0 - std::sqrt(1.0 - 0.64)) / 2.0, 1e-9);
  EXPECT_NEAR(r.min_distance, 0.5 - 1.0, 1e-9);  // the deeper chord of the first obstacle
  EXPECT_NEAR(r.min_h, 0.25 - 1.0, 1e-9);
}

TEST(CvodeRoots, ReversingRobotHasItsClosestApproachAtTheTurn) {
  // Heading +x at 2 m/s, braking at 1 m/s^2: stops at x = 2 (t = 2), then backs
  // off. Obstacle boundary at x = 3 on the axis: closest distance 1 at the stop.
  auto integ = make({Obstacle{{4.0, 0.0}, 1.0}});
  const auto& r = integ.advance(0.0, 3.5, State(0.0, 0.0, 2.0, 0.0), Input(-1.0, 0.0));
  EXPECT_FALSE(r.entered);
  EXPECT_NEAR(r.min_distance, 1.0, 1e-9);
}

TEST(CvodeRoots, NoObstaclesMeansInfiniteDistance) {
  auto integ = make({});
  const auto& r = integ.advance(0.0, 1.0, State(0.0, 0.0, 1.0, 0.0), Input::Zero());
  EXPECT_FALSE(r.entered);
  EXPECT_TRUE(std::isinf(r.min_distance));
  EXPECT_TRUE(std::isinf(r.min_h));
}

}  // namespace
}  // namespace hocbf::sim
