// CvodeIntegrator against the closed-form unicycle solution for a held input,
// re-initialisation over many periods, and the failure paths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/unicycle_fixtures.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/sim/cvode_integrator.hpp"

namespace hocbf::sim {
namespace {

// Exact state after time t under constant a and omega. Position by parts:
//   int (v0 + a s) cos(th0 + w s) ds = [(v0 + a s) sin th(s)] / w + a [cos th(s)] / w^2,
//   int (v0 + a s) sin(th0 + w s) ds = -[(v0 + a s) cos th(s)] / w + a [sin th(s)] / w^2.
State closed_form(const State& x0, const Input& u, double t) {
  const double v0 = x0(2), th0 = x0(3), a = u(0), w = u(1);
  const double v = v0 + a * t, th = th0 + w * t;
  State x;
  if (w == 0.0) {
    const double s = v0 * t + 0.5 * a * t * t;
    x << x0(0) + s * std::cos(th0), x0(1) + s * std::sin(th0), v, th;
  } else {
    x << x0(0) + (v * std::sin(th) - v0 * std::sin(th0)) / w +
             a * (std::cos(th) - std::cos(th0)) / (w * w),
        x0(1) - (v * std::cos(th) - v0 * std::cos(th0)) / w +
            a * (std::sin(th) - std::sin(th0)) / (w * w),
        v, th;
  }
  return x;
}

config::SimulationConfig default_sim() { return config::SimulationConfig{}; }

TEST(CvodeIntegrator, MatchesClosedFormOverOneLongSegment) {
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(), hocbf::testing::circles({}));
  const State x0(1.0, -2.0, 3.0, 0.3);
  const Input u(0.7, -0.4);
  const auto& r = integ.advance(0.0, 5.0, x0, u);
  const State exact = closed_form(x0, u, 5.0);
  for (int i = 0; i < kStateDim; ++i) EXPECT_NEAR(r.x_end(i), exact(i), 1e-7) << "component " << i;
  EXPECT_GT(r.internal_steps, 0);
}

TEST(CvodeIntegrator, MatchesClosedFormWithZeroTurnRate) {
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(), hocbf::testing::circles({}));
  const State x0(0.0, 0.0, 2.0, 0.785398);
  const Input u(-0.3, 0.0);
  const auto& r = integ.advance(2.0, 6.0, x0, u);
  const State exact = closed_form(x0, u, 4.0);
  for (int i = 0; i < kStateDim; ++i) EXPECT_NEAR(r.x_end(i), exact(i), 1e-7) << "component " << i;
}

TEST(CvodeIntegrator, ManyReInitialisedPeriodsStayAccurate) {
  // 20000 periods of 0.05 s: the solver is created once and re-initialised each
  // time; the chained result must still follow the closed form.
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(),
                        hocbf::testing::circles({config::Obstacle{{100.0, 100.0}, 1.0}}));
  const Input u(0.001, 0.2);
  const State x_start(0.0, 0.0, 1.0, 0.0);
  State x = x_start;
  const double dt = 0.05;
  const int n = 20000;
  long max_steps = 0;
  for (int k = 0; k < n; ++k) {
    const auto& r = integ.advance(k * dt, (k + 1) * dt, x, u);
    x = r.x_end;
    max_steps = std::max(max_steps, r.internal_steps);
  }
  const State exact = closed_form(x_start, u, n * dt);
  // CVODE keeps each period's local error near rel_tol * |y|; |p| stays below
  // 2 v/omega = 10 m on this circle, and the errors add up over n periods.
  const double per_period = config::SimulationConfig{}.rel_tol * 10.0;
  EXPECT_NEAR(x(2), exact(2), 1e-9);
  EXPECT_NEAR(x(3), exact(3), 1e-9);
  EXPECT_NEAR(x(0), exact(0), n * per_period);
  EXPECT_NEAR(x(1), exact(1), n * per_period);
  // Counters are reset by CVodeReInit: a 0.05 s period needs only a few steps.
  EXPECT_LT(max_steps, 200);
}

TEST(CvodeIntegrator, ZeroLengthSegmentReturnsTheInitialState) {
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(),
                        hocbf::testing::circles({config::Obstacle{{5.0, 0.0}, 1.0}}));
  const State x0(0.0, 0.0, 1.0, 0.0);
  const auto& r = integ.advance(1.0, 1.0, x0, Input(1.0, 1.0));
  EXPECT_EQ(r.x_end, x0);
  EXPECT_DOUBLE_EQ(r.min_distance, 4.0);
  EXPECT_FALSE(r.entered);
}

TEST(CvodeIntegrator, TooFewInternalStepsIsARuntimeFailure) {
  config::SimulationConfig sim;
  sim.max_internal_steps = 1;
  CvodeIntegrator integ(sim, hocbf::testing::unicycle(), hocbf::testing::circles({}));
  const State x0(0.0, 0.0, 1.0, 0.0);
  try {
    integ.advance(0.0, 10.0, x0, Input(1.0, 1.0));
    FAIL() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CVode"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
    EXPECT_NE(what.find("simulation.max_internal_steps"), std::string::npos) << what;
  }
}

TEST(CvodeIntegrator, NonPositiveStepBudgetIsRejected) {
  // CVODE itself would quietly use 500 steps instead.
  config::SimulationConfig sim;
  sim.max_internal_steps = 0;
  EXPECT_THROW(CvodeIntegrator(sim, hocbf::testing::unicycle(), hocbf::testing::circles({})),
               RuntimeFailure);
}

TEST(CvodeIntegrator, StepBudgetCountsTheWholePeriodAcrossRootReturns) {
  // Every root return starts a new CVode call; the budget must still be per period.
  config::SimulationConfig sim;
  CvodeIntegrator unlimited(sim, hocbf::testing::unicycle(),
                            hocbf::testing::circles({config::Obstacle{{5.0, 1.0}, 2.0}}));
  const State x0(0.0, 0.0, 2.0, 0.0);
  const long needed = unlimited.advance(0.0, 5.0, x0, Input::Zero()).internal_steps;
  ASSERT_GT(needed, 2);
  sim.max_internal_steps = static_cast<int>(needed - 1);
  CvodeIntegrator limited(sim, hocbf::testing::unicycle(),
                          hocbf::testing::circles({config::Obstacle{{5.0, 1.0}, 2.0}}));
  EXPECT_THROW(limited.advance(0.0, 5.0, x0, Input::Zero()), RuntimeFailure);
}

TEST(CvodeIntegrator, UsableAgainAfterAFailure) {
  config::SimulationConfig sim;
  sim.max_internal_steps = 50;
  CvodeIntegrator integ(sim, hocbf::testing::unicycle(), hocbf::testing::circles({}));
  const State x0(0.0, 0.0, 1.0, 0.0);
  EXPECT_THROW(integ.advance(0.0, 1e4, x0, Input(1.0, 1.0)), RuntimeFailure);
  // A control period right after succeeds (about a dozen steps).
  const auto& r = integ.advance(0.0, 0.05, x0, Input::Zero());
  EXPECT_NEAR(r.x_end(0), 0.05, 1e-12);
}

TEST(CvodeIntegrator, NonPositiveToleranceIsRejectedWithTheFlagName) {
  config::SimulationConfig sim;
  sim.rel_tol = -1.0;
  try {
    CvodeIntegrator integ(sim, hocbf::testing::unicycle(), hocbf::testing::circles({}));
    FAIL() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CVodeSStolerances"), std::string::npos) << what;
    EXPECT_NE(what.find("CV_ILL_INPUT"), std::string::npos) << what;
  }
}

TEST(CvodeIntegrator, HugeStatesFailInsteadOfReturningTheInitialState) {
  // CVODE 6.4 returns CV_SUCCESS here without stepping (its step size
  // underflows); the error it reports through the handler must surface.
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(), hocbf::testing::circles({}));
  EXPECT_THROW(integ.advance(0.0, 10.0, State(0.0, 0.0, 0.0, 0.0), Input(1e308, 0.0)),
               RuntimeFailure);
}

TEST(CvodeIntegrator, ExceptionInACallbackIsRethrownNotLeaked) {
  // |p - c|^2 overflows: the root function throws, its wrapper catches and
  // returns -1 (CV_RTFUNC_FAIL), and advance() rethrows the original exception.
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(),
                        hocbf::testing::circles({config::Obstacle{{1e300, 0.0}, 1.0}}));
  try {
    integ.advance(0.0, 1.0, State(0.0, 0.0, 1.0, 0.0), Input::Zero());
    FAIL() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite barrier value"), std::string::npos)
        << e.what();
  }
}

TEST(CvodeIntegrator, RejectsBackwardsOrNonFiniteArguments) {
  CvodeIntegrator integ(default_sim(), hocbf::testing::unicycle(), hocbf::testing::circles({}));
  const State x0(0.0, 0.0, 1.0, 0.0);
  EXPECT_THROW(integ.advance(1.0, 0.5, x0, Input::Zero()), RuntimeFailure);
  EXPECT_THROW(integ.advance(0.0, 1.0, State(NAN, 0.0, 1.0, 0.0), Input::Zero()), RuntimeFailure);
  EXPECT_THROW(integ.advance(0.0, 1.0, x0, Input(INFINITY, 0.0)), RuntimeFailure);
}

}  // namespace
}  // namespace hocbf::sim
