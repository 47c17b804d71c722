// Paths that touch an obstacle's boundary without crossing it (issue 9,
// finding 3). A touch is a result: the segment finishes, min_distance is 0
// to round-off (never negative unless the computed path really dips inside),
// and it is not an entry (the obstacle is the open set h < 0). Before the fix,
// h = dx^2 + dy^2 - D^2 cancelled to exactly 0 around the touch point and
// CVODE stopped with "CV_ILL_INPUT ... Root found at and very near t".
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

using config::Obstacle;

constexpr double kPiGrazing = 3.14159265358979323846;

struct Tangent {
  double cx, cy, radius;
};

std::string describe(const Tangent& c) {
  return "centre (" + std::to_string(c.cx) + ", " + std::to_string(c.cy) + "), radius " +
         std::to_string(c.radius);
}

// min_h and min_distance have the same sign; being inside (< 0) is an entry,
// and an entry is inside or on the boundary moving in (<= 0).
void expect_consistent(const SegmentResult& r) {
  EXPECT_EQ(r.min_h < 0.0, r.min_distance < 0.0) << r.min_h << " " << r.min_distance;
  EXPECT_EQ(r.min_h == 0.0, r.min_distance == 0.0) << r.min_h << " " << r.min_distance;
  if (r.min_distance < 0.0) {
    EXPECT_TRUE(r.entered) << "min_distance " << r.min_distance;
  }
  if (r.entered) {
    EXPECT_LE(r.min_distance, 0.0);
  }
}

// Horizontal lines y = cy - D tangent to the circle from below, driven along
// +x through the touch point in one long segment. The numbers are chosen so
// that cy - D is exact: the computed path (y stays exactly cy - D, since
// v sin(0) = 0) touches the boundary exactly, and h = dx^2 >= 0 along it.
TEST(CvodeGrazing, ExactTangentLinesAreTouchesNotFailures) {
  const std::vector<Tangent> cases = {
      {10.0, 12.0, 2.0},  // the paper's Fig. 2 geometry (start y = 10)
      {0.0, 0.5, 0.5},       {-3.75, 5.25, 0.75},  {7.0, -1.0, 3.0},
      {100.0, 1003.5, 1000}, {2.5, 0.125, 0.0625}, {-40.0, 60.0, 17.0},
  };
  for (const Tangent& c : cases) {
    SCOPED_TRACE(describe(c));
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({Obstacle{{c.cx, c.cy}, c.radius}}));
    const double v = 2.0;
    const State x0(c.cx - 8.0, c.cy - c.radius, v, 0.0);
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(0.0, 8.0, x0, Input::Zero()));
    EXPECT_FALSE(r.entered);
    EXPECT_GE(r.min_distance, 0.0);
    EXPECT_LT(r.min_distance, 1e-20);  // the touch was found, not only the ends
    EXPECT_GE(r.min_h, 0.0);
    EXPECT_NEAR(r.x_end(0), c.cx + 8.0, 1e-9);
  }
}

// The same touches crossed as a closed loop does: many control periods.
TEST(CvodeGrazing, ExactTangentOverManyControlPeriods) {
  for (double period : {0.05, 0.0437, 0.1}) {
    SCOPED_TRACE("period " + std::to_string(period));
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({Obstacle{{10.0, 12.0}, 2.0}}));
    State x(0.0, 10.0, 2.5, 0.0);
    double min_distance = INFINITY;
    for (int k = 0; k < 160; ++k) {
      SegmentResult r;
      ASSERT_NO_THROW(r = integ.advance(k * period, (k + 1) * period, x, Input::Zero()))
          << "step " << k;
      EXPECT_FALSE(r.entered) << "step " << k;
      min_distance = std::min(min_distance, r.min_distance);
      x = r.x_end;
    }
    EXPECT_GE(min_distance, 0.0);
    EXPECT_LT(min_distance, 1e-20);
  }
}

// The touch falls exactly on a period boundary: at 2 m/s from x = 0 the
// tangent point x = 10 is reached at t = 5 = 100 periods of 0.05 s, so one
// segment ends on the boundary and the next starts there.
TEST(CvodeGrazing, TouchAtAPeriodBoundary) {
  CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                        hocbf::testing::circles({Obstacle{{10.0, 12.0}, 2.0}}));
  State x(0.0, 10.0, 2.0, 0.0);
  double min_distance = INFINITY;
  for (int k = 0; k < 200; ++k) {
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(k * 0.05, (k + 1) * 0.05, x, Input::Zero())) << k;
    EXPECT_FALSE(r.entered) << "step " << k;
    min_distance = std::min(min_distance, r.min_distance);
    x = r.x_end;
    if (k == 99) {
      EXPECT_NEAR(x(0), 10.0, 1e-12);
    }
  }
  EXPECT_GE(min_distance, 0.0);
  EXPECT_LT(min_distance, 1e-20);
}

// A segment that starts exactly at the touch point (h = 0, dh/dt = 0): moving
// straight on, or turning away, is not an entry and the distance is 0; turning
// towards the centre (d2h/dt2 < 0) goes inside at once: an entry at t0.
TEST(CvodeGrazing, StartingAtTheTouchPoint) {
  const Obstacle o{{10.0, 12.0}, 2.0};
  const State at_touch(10.0, 10.0, 2.0, 0.0);  // heading +x, the centre is 2 m to its left
  {
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({o}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(1.0, 2.0, at_touch, Input::Zero()));
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_distance, 0.0);
    EXPECT_EQ(r.min_h, 0.0);
  }
  {
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({o}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(1.0, 2.0, at_touch, Input(0.0, -0.5)));  // right: away
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_distance, 0.0);
  }
  {
    // Left at 0.5 rad/s, 2 m/s: a turning circle of radius 4 about (10, 14),
    // which holds the obstacle and touches it here: still a touch.
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({o}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(1.0, 2.0, at_touch, Input(0.0, 0.5)));
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_distance, 0.0);
  }
  {
    // Left at 2 rad/s: a turning circle of radius 1, tighter than the
    // obstacle's (d2h/dt2 < 0): inside at once, an entry at t0.
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({o}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(1.0, 2.0, at_touch, Input(0.0, 2.0)));
    ASSERT_TRUE(r.entered);
    EXPECT_EQ(r.entry_time, 1.0);
    EXPECT_LT(r.min_distance, -0.1);
    expect_consistent(r);
  }
  {
    // Left at 1 rad/s: the turning circle is the obstacle's boundary (h = 0
    // all along in exact arithmetic). The run finishes within round-off.
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({o}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(1.0, 8.0, at_touch, Input(0.0, 1.0)));
    EXPECT_LT(std::abs(r.min_distance), 1e-8);
    expect_consistent(r);
  }
}

// A robot that stops exactly on the tangent point and stays there.
TEST(CvodeGrazing, ComingToRestAtTheTouchPoint) {
  // From x = 6 at 2 m/s braking at 0.5 m/s^2: stops after 4 s at x = 10.
  CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                        hocbf::testing::circles({Obstacle{{10.0, 12.0}, 2.0}}));
  SegmentResult r;
  ASSERT_NO_THROW(r = integ.advance(0.0, 4.0, State(6.0, 10.0, 2.0, 0.0), Input(-0.5, 0.0)));
  EXPECT_FALSE(r.entered);
  EXPECT_GE(r.min_distance, 0.0);
  EXPECT_LT(r.min_distance, 1e-12);
  ASSERT_NO_THROW(r = integ.advance(4.0, 5.0, r.x_end, Input::Zero()));
  EXPECT_FALSE(r.entered);
  EXPECT_GE(r.min_distance, 0.0);
}

// Far from the origin a step of 1e-13 s does not change the position's
// doubles, so just after the touch every root function is still exactly what
// it was: CVODE refuses to go on ("root found at and very near t") even with
// an exact h. The integrator restarts there instead of failing.
TEST(CvodeGrazing, TangentFarFromTheOrigin) {
  for (double cx : {1.0e4, 1.0e6, -3.0e5}) {
    SCOPED_TRACE("cx " + std::to_string(cx));
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          hocbf::testing::circles({Obstacle{{cx, 12.0}, 2.0}}));
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(0.0, 10.0, State(cx - 10.0, 10.0, 2.0, 0.0), Input::Zero()));
    EXPECT_FALSE(r.entered);
    EXPECT_GE(r.min_distance, 0.0);
    EXPECT_LT(r.min_distance, 1e-9);
    EXPECT_NEAR(r.x_end(0), cx + 10.0, 1e-6 * std::abs(cx));
  }
}

// Oblique tangent lines: the computed path is tangent only to round-off, so it
// may miss by 1e-15 m or dip in by as much. Whatever it does, the segment
// finishes, the closest approach is 0 to round-off, and collided, min_h and
// min_distance agree.
TEST(CvodeGrazing, ObliqueTangentsFinishAndAgreeWithThemselves) {
  int cases = 0;
  for (double heading : {0.3, 1.0, kPiGrazing / 4, kPiGrazing / 2, 2.5, -0.7, kPiGrazing}) {
    for (double radius : {0.5, 2.0, 9.0}) {
      for (int side : {-1, 1}) {
        SCOPED_TRACE("heading " + std::to_string(heading) + ", radius " + std::to_string(radius) +
                     ", side " + std::to_string(side));
        const Vec2 n(std::cos(heading), std::sin(heading));
        const Vec2 normal(-n.y(), n.x());
        const Vec2 start(1.5, -2.0);
        const Vec2 touch = start + 7.0 * n;  // reached at t = 3.5 at 2 m/s
        const Vec2 centre = touch + side * radius * normal;
        CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                              hocbf::testing::circles({Obstacle{centre, radius}}));
        SegmentResult r;
        ASSERT_NO_THROW(
            r = integ.advance(0.0, 7.0, State(start.x(), start.y(), 2.0, heading), Input::Zero()));
        EXPECT_LT(std::abs(r.min_distance), 1e-9);
        expect_consistent(r);
        if (r.entered) {
          EXPECT_NEAR(r.entry_time, 3.5, 1e-3);
        }
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 42);
}

// A circular path tangent to the obstacle from inside its turning circle: the
// unicycle at v = 1, omega = 0.5 drives a circle of radius 2 about (0, 2),
// which touches a circle of radius 1 about (0, 5) at (0, 4) from outside.
TEST(CvodeGrazing, CurvedPathTouchingACircle) {
  CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                        hocbf::testing::circles({Obstacle{{0.0, 5.0}, 1.0}}));
  SegmentResult r;
  ASSERT_NO_THROW(r = integ.advance(0.0, 9.0, State(0.0, 0.0, 1.0, 0.0), Input(0.0, 0.5)));
  EXPECT_LT(std::abs(r.min_distance), 1e-8);
  expect_consistent(r);
}

// A start on the boundary with a heading tangent to it to round-off (issue
// 22, A8): theta = pi/2 rounded has cos(theta) = 6e-17, so dh/dt is -5e-16 at
// the start and changes sign 6e-17 s later, a time the state's doubles do
// not resolve. CVODE stopped at that root with the state unchanged, then
// refused to go on ("root found at and very near t"), and every restart
// found the same root 6e-17 s further on, until the restarts ran out. The
// segment now finishes; whether it is an entry follows the sign of cos.
TEST(CvodeGrazing, StartOnTheBoundaryWithATangentHeading) {
  const double up = kPiGrazing / 2;  // the double below pi/2: cos(up) > 0
  const double up_next = std::nextafter(up, 4.0);
  ASSERT_GT(std::cos(up), 0.0);
  ASSERT_LT(std::cos(up_next), 0.0);
  struct Case {
    double x, y, theta;
    bool enters;  // the computed field points inside at the start
  };
  // (8, 12) and (12, 12): the circle's leftmost and rightmost points;
  // (10, 14): the top, heading -x (sin(pi) = 1.2e-16 > 0: outwards).
  const std::vector<Case> cases = {
      {8.0, 12.0, up, true},    {8.0, 12.0, up_next, false}, {12.0, 12.0, up, false},
      {12.0, 12.0, -up, false}, {8.0, 12.0, -up, true},      {10.0, 14.0, kPiGrazing, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("start (" + std::to_string(c.x) + ", " + std::to_string(c.y) + "), theta " +
                 std::to_string(c.theta));
    for (double omega : {0.0, 0.3, -0.3}) {
      SCOPED_TRACE("omega " + std::to_string(omega));
      CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                            hocbf::testing::circles({Obstacle{{10.0, 12.0}, 2.0}}));
      SegmentResult r;
      ASSERT_NO_THROW(
          r = integ.advance(0.0, 0.05, State(c.x, c.y, 2.0, c.theta), Input(0.0, omega)));
      EXPECT_EQ(r.min_distance, 0.0);
      if (c.enters) {
        EXPECT_TRUE(r.entered);
        EXPECT_EQ(r.entry_time, 0.0);
      } else if (omega == 0.0) {
        EXPECT_FALSE(r.entered);
      }
      expect_consistent(r);
      // Then on, period after period.
      State x = r.x_end;
      for (int k = 1; k < 40; ++k) {
        ASSERT_NO_THROW(r = integ.advance(k * 0.05, (k + 1) * 0.05, x, Input(0.0, omega))) << k;
        x = r.x_end;
      }
    }
  }
}

// The issue's run: Fig. 2's obstacle, the start (8, 12) heading pi/2,
// go_to_goal to (8, 30), no filter (the start is outside S_1 by 5e-16, which
// the HOCBF filters refuse without filter.allow_unsafe_start).
TEST(CvodeGrazing, TheIssueRunFromATangentStartFinishes) {
  for (const char* filter : {"filter.type=none", "filter.allow_unsafe_start=true"}) {
    SCOPED_TRACE(filter);
    const LoadedScenario loaded = load_scenario(
        std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml",
        {"initial_state={x: 8, y: 12, v: 2, theta: 1.5707963267948966}",
         "controller={type: go_to_goal, goal: [8, 30]}", "sensing.error={type: none}", filter});
    ClosedLoop loop(loaded.scenario);
    RunSummary s;
    ASSERT_NO_THROW(s = loop.run().summary);
    EXPECT_EQ(s.steps, 240);
    EXPECT_EQ(s.min_distance, 0.0);
    EXPECT_TRUE(s.collided);  // cos of the rounded pi/2 > 0: in by 1e-32 m at the start
    EXPECT_EQ(s.collision_time, 0.0);
  }
}

// The metric functions themselves: exact where the naive formula cancels.
TEST(ObstacleMetrics, BarrierHasNoCancellationNearTheBoundary) {
  // dx = 1e-9, dy = -2, D = 2: h = 1e-18 exactly in real numbers; the naive
  // dx^2 + dy^2 - D^2 gives 0.
  const double dx = 1e-9;
  EXPECT_EQ(dx * dx + 4.0 - 4.0, 0.0);  // what the old formula computed
  EXPECT_NEAR(hocbf::barrier::circle_barrier_value(dx, -2.0, 2.0), 1e-18, 1e-33);
  EXPECT_GT(hocbf::barrier::circle_boundary_distance(dx, -2.0, 2.0), 0.0);
  EXPECT_EQ(hocbf::barrier::circle_barrier_value(0.0, -2.0, 2.0), 0.0);
  EXPECT_EQ(hocbf::barrier::circle_boundary_distance(0.0, -2.0, 2.0), 0.0);
  // Away from the boundary they agree with the textbook formulas.
  EXPECT_DOUBLE_EQ(hocbf::barrier::circle_barrier_value(3.0, 4.0, 2.0), 21.0);
  EXPECT_DOUBLE_EQ(hocbf::barrier::circle_boundary_distance(3.0, 4.0, 2.0), 3.0);
  EXPECT_DOUBLE_EQ(hocbf::barrier::circle_boundary_distance(0.3, 0.4, 2.0), -1.5);
  // A point inside by 1e-12 m is inside (negative), not rounded onto the boundary.
  const double inside = 2.0 - 1e-12;  // |d| - D = inside - 2 exactly (Sterbenz)
  EXPECT_LT(hocbf::barrier::circle_barrier_value(0.0, inside, 2.0), 0.0);
  EXPECT_NEAR(hocbf::barrier::circle_boundary_distance(0.0, inside, 2.0), inside - 2.0, 1e-27);
}

}  // namespace
}  // namespace hocbf::sim
