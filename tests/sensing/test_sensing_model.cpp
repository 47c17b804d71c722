// The sensing error models (README, sensing.error.*): bounds, reproducibility,
// reset, and the worst-case direction.
#include <gtest/gtest.h>

#include <vector>

#include "hocbf/errors.hpp"
#include "hocbf/sensing/sensing_model.hpp"
#include "hocbf/sensing/worst_case.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::sensing {
namespace {

using config::SensingErrorType;

config::Scenario scenario(SensingErrorType type, double magnitude, std::uint64_t seed = 1) {
  config::Scenario s;
  s.sensing.type = type;
  s.sensing.magnitude = magnitude;
  s.sensing.seed = seed;
  return s;
}

// A short walk of true states, so that models see a moving robot.
std::vector<State> walk(int n) {
  std::vector<State> xs;
  for (int k = 0; k < n; ++k) xs.emplace_back(0.1 * k, 0.05 * k, 2.0, 0.7);
  return xs;
}

std::vector<State> measure_all(SensingModel& m, const std::vector<State>& xs) {
  std::vector<State> zs;
  for (const State& x : xs) zs.push_back(m.measure(x));
  return zs;
}

// The error on the position; asserts that v and theta are untouched.
Vec2 position_error(const State& z, const State& x) {
  EXPECT_EQ(z(2), x(2));
  EXPECT_EQ(z(3), x(3));
  return (z - x).head<2>();
}

TEST(SensingModel, NoneIsTheTrueState) {
  auto m = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kNone, 0.0));
  for (const State& x : walk(10)) EXPECT_EQ(m->measure(x), x);
}

TEST(SensingModel, ConstantBiasAddsTheBiasToThePosition) {
  auto s = scenario(SensingErrorType::kConstantBias, 0.0);
  s.sensing.bias = {{0, 0.3}, {1, -1.0}};
  auto m = hocbf::systems::make_sensing_model(s);
  for (const State& x : walk(10)) {
    const State z = m->measure(x);
    EXPECT_EQ(z, (State() << x(0) + 0.3, x(1) - 1.0, x(2), x(3)).finished());
  }
}

TEST(SensingModel, RandomBiasIsConstantWithTheGivenNorm) {
  auto m = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kRandomBias, 0.7, 9));
  const auto xs = walk(50);
  const Vec2 first = position_error(m->measure(xs[0]), xs[0]);
  EXPECT_NEAR(first.norm(), 0.7, 1e-14);
  for (const State& x : xs) {
    const Vec2 e = position_error(m->measure(x), x);
    EXPECT_NEAR((e - first).norm(), 0.0, 1e-14);
  }
}

TEST(SensingModel, RandomBiasDirectionDependsOnTheSeed) {
  const State x(1.0, 2.0, 0.0, 0.0);
  auto a = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kRandomBias, 1.0, 1));
  auto a2 = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kRandomBias, 1.0, 1));
  auto b = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kRandomBias, 1.0, 2));
  EXPECT_EQ(a->measure(x), a2->measure(x));
  EXPECT_GT((a->measure(x) - b->measure(x)).norm(), 1e-6);
  const State before = a->measure(x);
  a->reset();
  EXPECT_EQ(a->measure(x), before);
}

TEST(SensingModel, RandomBiasDirectionsCoverTheCircle) {
  // Over many seeds the bias direction is unbiased (mean near zero).
  const State x = State::Zero();
  Vec2 sum = Vec2::Zero();
  const int n = 4000;
  for (int seed = 0; seed < n; ++seed) {
    auto m = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kRandomBias, 1.0, seed));
    sum += m->measure(x).head<2>();
  }
  EXPECT_LT((sum / n).norm(), 0.05);  // standard error per component 0.011
}

TEST(SensingModel, UniformBallStaysInsideTheBall) {
  const double magnitude = 0.4;
  auto m =
      hocbf::systems::make_sensing_model(scenario(SensingErrorType::kUniformBall, magnitude, 3));
  const auto xs = walk(2000);
  Vec2 previous = Vec2::Constant(1e9);
  int repeats = 0;
  for (const State& x : xs) {
    const Vec2 e = position_error(m->measure(x), x);
    // Within the radius up to the rounding of magnitude * (unit-disk sample).
    EXPECT_LE(e.norm(), magnitude * (1.0 + 1e-15));
    if (e == previous) ++repeats;
    previous = e;
  }
  EXPECT_EQ(repeats, 0) << "a fresh error every step";
}

TEST(SensingModel, UniformBallMeanRadiusIsTwoThirds) {
  const double magnitude = 2.5;
  auto m =
      hocbf::systems::make_sensing_model(scenario(SensingErrorType::kUniformBall, magnitude, 17));
  const State x(3.0, -4.0, 1.0, 0.2);
  const int n = 100000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (m->measure(x) - x).head<2>().norm();
  // Standard error of the mean radius: 0.236 * magnitude / sqrt(n) = 1.9e-3.
  EXPECT_NEAR(sum / n, 2.0 / 3.0 * magnitude, 1e-2);
}

TEST(SensingModel, UniformBallSequenceIsReproducibleAndResettable) {
  const auto xs = walk(100);
  auto a = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kUniformBall, 1.0, 5));
  auto a2 = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kUniformBall, 1.0, 5));
  auto b = hocbf::systems::make_sensing_model(scenario(SensingErrorType::kUniformBall, 1.0, 6));
  const auto za = measure_all(*a, xs);
  EXPECT_EQ(za, measure_all(*a2, xs));
  const auto zb = measure_all(*b, xs);
  int same = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) same += za[i] == zb[i];
  EXPECT_EQ(same, 0);
  // Without a reset the sequence continues; after it, it starts over.
  EXPECT_NE(measure_all(*a, xs), za);
  a->reset();
  EXPECT_EQ(measure_all(*a, xs), za);
}

TEST(SensingModel, WorstCasePointsAwayFromTheNearestObstacle) {
  auto s = scenario(SensingErrorType::kWorstCase, 0.5);
  // The big obstacle's centre is farther, but its boundary is nearer.
  s.obstacles = {config::Obstacle{{4.0, 0.0}, 1.0}, config::Obstacle{{-10.0, 0.0}, 9.5}};
  auto m = hocbf::systems::make_sensing_model(s);
  const State x(0.0, 1.0, 2.0, 0.3);
  const Vec2 e = position_error(m->measure(x), x);
  EXPECT_NEAR(e.norm(), 0.5, 1e-15);
  const Vec2 away = (x.head<2>() - Vec2(-10.0, 0.0)).normalized();
  EXPECT_NEAR((e.normalized() - away).norm(), 0.0, 1e-15);
  // The estimate looks exactly magnitude farther from that boundary.
  const double true_distance = (x.head<2>() - Vec2(-10.0, 0.0)).norm() - 9.5;
  const double seen_distance = (x.head<2>() + e - Vec2(-10.0, 0.0)).norm() - 9.5;
  EXPECT_NEAR(seen_distance - true_distance, 0.5, 1e-12);
}

TEST(SensingModel, WorstCaseFollowsTheRobot) {
  auto s = scenario(SensingErrorType::kWorstCase, 0.2);
  s.obstacles = {config::Obstacle{{10.0, 12.0}, 2.0}};
  auto m = hocbf::systems::make_sensing_model(s);
  for (const State& x : walk(100)) {
    const Vec2 e = position_error(m->measure(x), x);
    EXPECT_NEAR(e.norm(), 0.2, 1e-15);
    // Away from the centre: the error has a positive component along p - c.
    EXPECT_NEAR(e.dot((x.head<2>() - Vec2(10.0, 12.0)).normalized()), 0.2, 1e-14);
  }
}

TEST(SensingModel, WorstCaseAtTheCentreIsDefined) {
  const std::vector<hocbf::barrier::CircleBarrier> obstacles{
      hocbf::barrier::CircleBarrier({1.0, 2.0}, 1.0)};
  EXPECT_EQ(worst_case_error(Vec2(1.0, 2.0), obstacles, 0.3), Vec2(0.3, 0.0));
}

TEST(SensingModel, WorstCaseWithoutObstaclesIsAnInputError) {
  auto s = scenario(SensingErrorType::kWorstCase, 0.3);
  s.obstacles.clear();
  EXPECT_THROW(hocbf::systems::make_sensing_model(s), InputError);
}

TEST(SensingModel, ZeroMagnitudeGivesTheTrueState) {
  for (auto type : {SensingErrorType::kRandomBias, SensingErrorType::kUniformBall,
                    SensingErrorType::kWorstCase}) {
    auto m = hocbf::systems::make_sensing_model(scenario(type, 0.0));
    for (const State& x : walk(5)) EXPECT_EQ(m->measure(x), x);
  }
}

}  // namespace
}  // namespace hocbf::sensing
