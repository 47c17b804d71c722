// Touches and crossings for every barrier kind (issue 22, A22). A touch (the
// path reaches the boundary and leaves it, or runs along it) is not an
// entry, and min_h is 0 to round-off; a real crossing is an entry at its
// root-found time. Before the fix only the circle had an accurate h: an
// ellipse's q1^2 + q2^2 - 1 rounded to exactly 0 over a stretch of a tangent
// path before the touch point, where dh/dt < 0, and the stretch counted as
// "on the boundary moving in" (collided: true for min_h 0).
// The paths are chosen so that the computed path touches exactly: a
// straight line at theta = 0 keeps y exact, and the numbers make the
// tangent line exact, so the exact h along the computed path is >= 0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/barrier/barrier_kinds.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/cvode_integrator.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sim {
namespace {

using barrier::AnyBarrier;

constexpr double kPiKinds = 3.14159265358979323846;

const model::System& double_integrator() {
  static const model::SystemModel<model::DoubleIntegrator> system(std::vector<double>{});
  return system;
}

// The adaptive cruise control without drag (f0 = f1 = f2 = 0), so that a
// held force F gives the exact constant acceleration F / m.
const model::System& acc_without_drag() {
  static const model::SystemModel<model::AdaptiveCruise> system(
      std::vector<double>{1000.0, 10.0, 0.0, 0.0, 0.0, 14.0});
  return system;
}

barrier::EllipseBarrier ellipse(Vec2 c, Vec2 axes, double angle) {
  barrier::EllipseBarrier e;
  e.center = c;
  e.semi_axes = axes;
  e.angle = angle;
  return e;
}

barrier::HalfPlaneBarrier half_plane(Vec2 unit_normal, double offset, int ix = 0, int iy = 1) {
  barrier::HalfPlaneBarrier b;
  b.normal = unit_normal;
  b.offset = offset;
  b.ix = ix;
  b.iy = iy;
  return b;
}

barrier::StateBoundBarrier state_bound(int component, double bound, bool upper) {
  barrier::StateBoundBarrier b;
  b.component = component;
  b.bound = bound;
  b.upper = upper;
  return b;
}

barrier::AccHeadwayBarrier headway(double time_headway) {
  barrier::AccHeadwayBarrier b;
  b.time_headway = time_headway;
  b.cd = 0.3;
  b.lead_speed = 14.0;
  b.gravity = 10.0;
  b.iv = 1;
  b.iz = 2;
  return b;
}

SegmentResult advance(const model::System& system, AnyBarrier b, double t1, const StateVector& x0,
                      const InputVector& u) {
  CvodeIntegrator integ(config::SimulationConfig{}, system, {std::move(b)});
  return integ.advance(0.0, t1, x0, u);
}

StateVector vec(std::initializer_list<double> v) {
  StateVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) x(i++) = d;
  return x;
}
InputVector input(std::initializer_list<double> v) {
  InputVector u(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double d : v) u(i++) = d;
  return u;
}

// A touch: finished, no entry, the closest approach found (not only the ends)
// and 0 to round-off, never negative (the computed path does not dip in).
void expect_touch(const SegmentResult& r, double h_scale) {
  EXPECT_FALSE(r.entered) << "entry at " << r.entry_time;
  EXPECT_GE(r.min_h, 0.0);
  EXPECT_LE(r.min_h, 1e-20 * h_scale);
  EXPECT_GE(r.min_distance, 0.0);
  EXPECT_LE(r.min_distance, 1e-12);
  EXPECT_EQ(r.min_h == 0.0, r.min_distance == 0.0) << r.min_h << " " << r.min_distance;
}

// Ellipses touched by the line y = 10 at x = 10, driven through the touch
// point at 2 m/s (the touch at t = 4): round, non-round, and rotated so that
// the axis of length 2 points along y (angles pi/2, pi, -pi/2: cos and sin
// are then 0 or +-1 to 1e-16, and the computed h at the representable
// positions around the touch point is >= 0).
TEST(CvodeBarrierKinds, EllipseTouchesAreNotEntries) {
  struct Case {
    Vec2 axes;
    double angle;
  };
  const std::vector<Case> cases = {
      {{2.0, 2.0}, 0.0},          {{3.0, 2.0}, 0.0},      {{0.5, 2.0}, 0.0},
      {{2.0, 3.0}, kPiKinds / 2}, {{3.0, 2.0}, kPiKinds}, {{2.0, 7.0}, -kPiKinds / 2},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("semi_axes " + std::to_string(c.axes.x()) + ", " + std::to_string(c.axes.y()) +
                 ", angle " + std::to_string(c.angle));
    SegmentResult r;
    ASSERT_NO_THROW(r = advance(hocbf::testing::unicycle(), ellipse({10.0, 12.0}, c.axes, c.angle),
                                8.0, vec({2.0, 10.0, 2.0, 0.0}), input({0.0, 0.0})));
    expect_touch(r, 1.0);
    EXPECT_NEAR(r.x_end(0), 18.0, 1e-9);
  }
}

// Rotated by other angles, the line is tangent only to round-off (cos^2 +
// sin^2 of the rounded angle is not 1, the half-width not a double): the
// computed path may miss by 1e-16 or dip in by as much. Whatever it does,
// the segment finishes, the closest approach is 0 to round-off, and an entry
// happens exactly when h went below 0.
TEST(CvodeBarrierKinds, ObliqueEllipseTouchesAgreeWithThemselves) {
  int entries = 0, cases = 0;
  for (double angle : {0.3, kPiKinds / 4, 1.0, 2.0, -0.7}) {
    for (const Vec2& axes : {Vec2(2.0, 2.0), Vec2(3.0, 1.5), Vec2(0.7, 4.0)}) {
      SCOPED_TRACE("angle " + std::to_string(angle) + ", semi_axes " + std::to_string(axes.x()) +
                   ", " + std::to_string(axes.y()));
      const double c = std::cos(angle), s = std::sin(angle);
      // The support of the ellipse in the direction -y: the tangent line below it.
      const double half_width = std::hypot(axes.x() * s, axes.y() * c);
      SegmentResult r;
      ASSERT_NO_THROW(r = advance(hocbf::testing::unicycle(), ellipse({10.0, 12.0}, axes, angle),
                                  20.0, vec({-10.0, 12.0 - half_width, 2.0, 0.0}),
                                  input({0.0, 0.0})));
      EXPECT_LT(std::abs(r.min_h), 1e-14);
      EXPECT_LT(std::abs(r.min_distance), 1e-14);
      EXPECT_EQ(r.entered, r.min_h < 0.0) << r.min_h;
      EXPECT_EQ(r.min_h < 0.0, r.min_distance < 0.0) << r.min_h << " " << r.min_distance;
      entries += r.entered ? 1 : 0;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 15);
  EXPECT_LT(entries, cases);  // the rounding goes both ways
}

// The same touch over many control periods, as a run integrates it.
TEST(CvodeBarrierKinds, EllipseTouchOverManyControlPeriods) {
  CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                        {AnyBarrier(ellipse({10.0, 12.0}, {3.0, 2.0}, 0.0))});
  StateVector x = vec({0.0, 10.0, 2.5, 0.0});
  double min_h = INFINITY;
  for (int k = 0; k < 160; ++k) {
    SegmentResult r;
    ASSERT_NO_THROW(r = integ.advance(k * 0.05, (k + 1) * 0.05, x, input({0.0, 0.0}))) << k;
    EXPECT_FALSE(r.entered) << "step " << k;
    min_h = std::min(min_h, r.min_h);
    x = r.x_end;
  }
  EXPECT_GE(min_h, 0.0);
  EXPECT_LT(min_h, 1e-20);
}

// The issue's command: Fig. 2 without a filter or an input, the obstacle an
// ellipse of semi-axes [2, 2] (the circle of radius 2, which was already not
// a collision), the path y = 10 touching it at (10, 10).
TEST(CvodeBarrierKinds, TheIssueCommandTouchesWithoutACollision) {
  for (const std::string axes : {"[2, 2]", "[3, 2]", "[2.5, 2]"}) {
    SCOPED_TRACE(axes);
    const LoadedScenario loaded = load_scenario(
        std::string(HOCBF_SOURCE_DIR) + "/configs/paper/fig2_homrcbf.yaml",
        {"obstacles=[]", "barriers=[{type: ellipse, center: [10, 12], semi_axes: " + axes + "}]",
         "input_bounds.a=[0,0]", "input_bounds.omega=[0,0]", "filter.type=none",
         "simulation.duration=8", "initial_state.theta=0"});
    ClosedLoop loop(loaded.scenario);
    const RunSummary s = loop.run().summary;
    EXPECT_FALSE(s.collided) << "collision_time " << s.collision_time;
    EXPECT_GE(s.min_h, 0.0);
    EXPECT_LT(s.min_h, 1e-20);
  }
}

// A circle, for the record of every kind (test_cvode_grazing.cpp has more).
TEST(CvodeBarrierKinds, CircleTouch) {
  const SegmentResult r =
      advance(hocbf::testing::unicycle(), barrier::CircleBarrier({10.0, 12.0}, 2.0), 8.0,
              vec({2.0, 10.0, 2.0, 0.0}), input({0.0, 0.0}));
  expect_touch(r, 4.0);
}

// A wall y <= 0.5 (normal (0, -1)) and the parabola of a point mass thrown at
// (1, 1) m/s under ay = -1 m/s^2: y = t - t^2 / 2 touches 0.5 at t = 1 (the
// computed path is the parabola to round-off: Adams is exact on it). And a
// path along the wall y = 10 (h = 0 all along).
TEST(CvodeBarrierKinds, HalfPlaneTouches) {
  {
    SCOPED_TRACE("parabola touching the wall");
    const SegmentResult r = advance(double_integrator(), half_plane({0.0, -1.0}, -0.5), 2.0,
                                    vec({0.0, 0.0, 1.0, 1.0}), input({0.0, -1.0}));
    EXPECT_FALSE(r.entered) << r.entry_time;
    EXPECT_GE(r.min_h, 0.0);
    EXPECT_LT(r.min_h, 1e-12);  // the closest approach's time, to CVODE's root tolerance
    EXPECT_EQ(r.min_h, r.min_distance);
  }
  {
    SCOPED_TRACE("along the wall");
    const SegmentResult r = advance(hocbf::testing::unicycle(), half_plane({0.0, -1.0}, -10.0), 8.0,
                                    vec({2.0, 10.0, 2.0, 0.0}), input({0.0, 0.0}));
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_h, 0.0);
    EXPECT_EQ(r.min_distance, 0.0);
  }
  {
    SCOPED_TRACE("starting on the wall, tangent, turning away");
    // h = 10 - y = 0, dh/dt = -v sin(theta) = 0, d2h/dt2 = -v^2 cos(theta) omega > 0.
    const SegmentResult r = advance(hocbf::testing::unicycle(), half_plane({0.0, -1.0}, -10.0), 2.0,
                                    vec({2.0, 10.0, 2.0, 0.0}), input({0.0, -0.5}));
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_h, 0.0);
  }
}

// A bound y <= 0.5 on the same parabola; a speed limit v <= 2 the unicycle
// holds exactly (h = 0 all along), and one it reaches at the end of a period
// and leaves in the next.
TEST(CvodeBarrierKinds, StateBoundTouches) {
  {
    SCOPED_TRACE("parabola touching y <= 0.5");
    const SegmentResult r = advance(double_integrator(), state_bound(1, 0.5, true), 2.0,
                                    vec({0.0, 0.0, 1.0, 1.0}), input({0.0, -1.0}));
    EXPECT_FALSE(r.entered) << r.entry_time;
    EXPECT_GE(r.min_h, 0.0);
    EXPECT_LT(r.min_h, 1e-12);
  }
  {
    SCOPED_TRACE("at the speed limit");
    const SegmentResult r = advance(hocbf::testing::unicycle(), state_bound(2, 2.0, true), 8.0,
                                    vec({0.0, 0.0, 2.0, 0.3}), input({0.0, 0.2}));
    EXPECT_FALSE(r.entered);
    EXPECT_EQ(r.min_h, 0.0);
  }
  {
    SCOPED_TRACE("reaching the speed limit and braking");
    CvodeIntegrator integ(config::SimulationConfig{}, hocbf::testing::unicycle(),
                          {AnyBarrier(state_bound(2, 2.0, true))});
    const SegmentResult a = integ.advance(0.0, 1.0, vec({0.0, 0.0, 1.0, 0.0}), input({1.0, 0.0}));
    EXPECT_FALSE(a.entered);
    EXPECT_EQ(a.min_h, 2.0 - a.x_end(2));
    EXPECT_LT(std::abs(a.x_end(2) - 2.0), 1e-14);
    const SegmentResult b = integ.advance(1.0, 2.0, a.x_end, input({-1.0, 0.0}));
    EXPECT_FALSE(b.entered);
    EXPECT_EQ(b.min_h, a.min_h);
  }
}

// The headway barrier with T = 1.5 s: following the lead car at its speed
// (14 m/s) at the gap T v0 = 21 m, the headway is exactly used up all along.
TEST(CvodeBarrierKinds, AccHeadwayTouch) {
  const SegmentResult r =
      advance(acc_without_drag(), headway(1.5), 10.0, vec({0.0, 14.0, 21.0}), input({0.0}));
  EXPECT_FALSE(r.entered);
  EXPECT_EQ(r.min_h, 0.0);
  EXPECT_EQ(r.min_distance, 0.0);
}

// Real crossings: an entry for each kind, at the crossing time found by root
// finding (within CVODE's tolerance of the analytic time), not at a sample.
TEST(CvodeBarrierKinds, CrossingsAreEntriesAtTheirTime) {
  struct Case {
    const char* what;
    const model::System* system;
    AnyBarrier barrier;
    StateVector x0;
    InputVector u;
    double t1;
    double expected_entry;
  };
  const double g = 10.0, cd = 0.3;
  // ACC: v = 14 + t, z = 30 - t^2 / 2, h = 30 - t^2/2 - 1.5 (14 + t) - t^2 / (2 cd g).
  const double qa = 0.5 + 1.0 / (2.0 * cd * g), qb = 1.5, qc = 30.0 - 21.0;
  const double acc_entry = (-qb + std::sqrt(qb * qb + 4.0 * qa * qc)) / (2.0 * qa);
  const std::vector<Case> cases = {
      {"circle", &hocbf::testing::unicycle(), barrier::CircleBarrier({10.0, 12.0}, 2.0),
       vec({2.0, 11.0, 2.0, 0.0}), input({0.0, 0.0}), 8.0, (10.0 - std::sqrt(3.0) - 2.0) / 2.0},
      {"ellipse", &hocbf::testing::unicycle(), ellipse({10.0, 12.0}, {3.0, 2.0}, 0.0),
       vec({2.0, 11.0, 2.0, 0.0}), input({0.0, 0.0}), 8.0,
       (10.0 - 3.0 * std::sqrt(0.75) - 2.0) / 2.0},
      {"rotated ellipse", &hocbf::testing::unicycle(),
       ellipse({10.0, 12.0}, {2.0, 3.0}, kPiKinds / 2), vec({2.0, 11.0, 2.0, 0.0}),
       input({0.0, 0.0}), 8.0, (10.0 - 3.0 * std::sqrt(0.75) - 2.0) / 2.0},
      {"half_plane", &hocbf::testing::unicycle(), half_plane({0.0, -1.0}, -10.0),
       vec({0.0, 9.0, 2.0, 0.5}), input({0.0, 0.0}), 2.0, 1.0 / (2.0 * std::sin(0.5))},
      {"state_bound", &hocbf::testing::unicycle(), state_bound(2, 3.0, true),
       vec({0.0, 0.0, 2.0, 0.0}), input({0.5, 0.0}), 4.0, 2.0},
      {"acc_headway", &acc_without_drag(), headway(1.5), vec({0.0, 14.0, 30.0}), input({1000.0}),
       5.0, acc_entry},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    SegmentResult r;
    ASSERT_NO_THROW(r = advance(*c.system, c.barrier, c.t1, c.x0, c.u));
    ASSERT_TRUE(r.entered);
    EXPECT_NEAR(r.entry_time, c.expected_entry, 1e-7);
    EXPECT_LT(r.min_h, 0.0);
    EXPECT_LT(r.min_distance, 0.0);
  }
}

// The accurate value itself: exact where the double formula cancels.
TEST(CvodeBarrierKinds, AccurateValueHasNoCancellation) {
  const AnyBarrier e(ellipse({10.0, 12.0}, {2.0, 2.0}, 0.0));
  const double x[4] = {10.0 + 1e-9, 10.0, 0.0, 0.0};
  const double dx = x[0] - 10.0;  // exact (Sterbenz), about 1e-9
  // h = (dx / 2)^2 in real numbers; in double q1^2 + 1 - 1 = 0.
  EXPECT_EQ(e.value<double>(barrier::RawState{x}), 0.0);
  EXPECT_NEAR(e.value_at(x, 0.0), dx * dx / 4.0, 1e-33);
  EXPECT_GT(e.distance(x, 0.0), 0.0);
  const double at[4] = {10.0, 10.0, 0.0, 0.0};
  EXPECT_EQ(e.value_at(at, 0.0), 0.0);
  EXPECT_EQ(e.distance(at, 0.0), 0.0);
  // Away from the boundary the two agree.
  const double far[4] = {13.0, 16.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(e.value_at(far, 0.0), e.value<double>(barrier::RawState{far}));
  EXPECT_DOUBLE_EQ(e.distance(far, 0.0), 5.0 - 2.0);
}

}  // namespace
}  // namespace hocbf::sim
