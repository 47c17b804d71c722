// Behaviour of the safety filter: statuses, fallbacks stay in the box and are
// never NaN, the kink of ||u|| at 0, the fast path, every filter variant
// solves, and no heap allocation on our side of a solve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hocbf/filter/barrier_safety_filter.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "switchable_counting_new.hpp"

namespace hf = hocbf::filter;
namespace cfg = hocbf::config;
using hocbf::Input;
using hocbf::State;

namespace {

cfg::Scenario scenario(cfg::FilterType type, double eps = 1.0) {
  cfg::Scenario s;
  s.filter.type = type;
  s.filter.epsilon = eps;
  return s;
}

bool in_box(const cfg::Scenario& s, const Input& u) {
  return u.allFinite() && (u.array() >= s.input_bounds.lo.array()).all() &&
         (u.array() <= s.input_bounds.hi.array()).all();
}

}  // namespace

TEST(SafetyFilter, NonePassesThroughClipped) {
  const cfg::Scenario s = scenario(cfg::FilterType::kNone);
  auto f = hocbf::systems::make_safety_filter(s);
  const auto& r = f->filter(State(10, 8, 2, 1.57), Input(7.0, -0.3));
  EXPECT_EQ(r.status, hf::FilterStatus::kSolved);
  EXPECT_EQ(r.stage, hf::FilterStage::kPassThrough);
  EXPECT_DOUBLE_EQ(r.u(0), 5.0);
  EXPECT_DOUBLE_EQ(r.u(1), -0.3);
}

TEST(SafetyFilter, FarFromObstacleReturnsUperfWithoutIterations) {
  const cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
  auto f = hocbf::systems::make_safety_filter(s);
  const auto& r = f->filter(State(0, 0, 2, 0.785), Input(1.0, 0.2));
  EXPECT_EQ(r.status, hf::FilterStatus::kSolved);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.stage, hf::FilterStage::kFastPath);
  EXPECT_EQ(r.u, Input(1.0, 0.2));
  ASSERT_EQ(r.margins.size(), 1u);
  EXPECT_GT(r.margins[0], 0.0);
}

TEST(SafetyFilter, ActiveConstraintEndsOnTheBoundary) {
  // Heading at the obstacle at 4 m/s, 4.5 m from its centre, MPC accelerating.
  const cfg::Scenario s = scenario(cfg::FilterType::kHocbf);
  auto f = hocbf::systems::make_safety_filter(s);
  const auto& r = f->filter(State(10, 7.5, 4, M_PI / 2 + 0.1), Input(2.0, 0.0));
  EXPECT_EQ(r.status, hf::FilterStatus::kSolved);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.stage,
            hf::FilterStage::kWarmProjection);  // (no previous solution: from clip(u_perf))
  EXPECT_NEAR(r.margins[0], 0.0, 1e-8);
  EXPECT_LT(r.u(0), 2.0);
}

TEST(SafetyFilter, InfeasibleUsesLeastViolationInTheBox) {
  // 5 m/s straight at the obstacle 0.2 m from it: nothing in the box helps.
  cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
  auto f = hocbf::systems::make_safety_filter(s);
  const auto& r = f->filter(State(10, 9.8, 5, M_PI / 2), Input(5.0, 0.0));
  EXPECT_EQ(r.status, hf::FilterStatus::kInfeasible);
  EXPECT_EQ(r.stage, hf::FilterStage::kProvenInfeasible);  // one barrier: decided exactly
  EXPECT_TRUE(in_box(s, r.u));
  EXPECT_LT(r.margins[0], 0.0);
  // no grid point of the box has a larger margin than the fallback
  double best = -1e300;
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const Input u(-5 + 0.05 * i, -1 + 0.01 * j);
      hf::BarrierCondition c;
      static_cast<const hf::BarrierSafetyFilter&>(*f).problem().conditions(
          State(10, 9.8, 5, M_PI / 2), 1.0, &c);
      best = std::max(best, hf::condition_margin(c, 1.0, u));
    }
  }
  EXPECT_GE(r.margins[0], best - 1e-6);
}

TEST(SafetyFilter, OtherFallbacksStayInTheBox) {
  for (auto mode : {cfg::OnInfeasible::kPerformance, cfg::OnInfeasible::kBrake}) {
    cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
    s.filter.on_infeasible = mode;
    auto f = hocbf::systems::make_safety_filter(s);
    const auto& r = f->filter(State(10, 9.8, 5, M_PI / 2), Input(9.0, 3.0));
    EXPECT_EQ(r.status, hf::FilterStatus::kInfeasible);
    EXPECT_TRUE(in_box(s, r.u));
    if (mode == cfg::OnInfeasible::kBrake) {
      EXPECT_DOUBLE_EQ(r.u(0), -5.0);
      EXPECT_DOUBLE_EQ(r.u(1), 0.0);
    } else {
      EXPECT_EQ(r.u, Input(5.0, 1.0));
    }
  }
}

TEST(SafetyFilter, NonFiniteInputsFailInsideTheBox) {
  const cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
  auto f = hocbf::systems::make_safety_filter(s);
  const double nan = std::nan("");
  const auto& r1 = f->filter(State(nan, 1, 1, 1), Input(1, 0));
  EXPECT_EQ(r1.status, hf::FilterStatus::kFailed);
  EXPECT_EQ(r1.stage, hf::FilterStage::kNotFinite);
  EXPECT_TRUE(in_box(s, r1.u));
  const auto& r2 = f->filter(State(1, 1, 1, 1), Input(nan, 0));
  EXPECT_EQ(r2.status, hf::FilterStatus::kFailed);
  EXPECT_EQ(r2.stage, hf::FilterStage::kNotFinite);
  EXPECT_TRUE(in_box(s, r2.u));
}

TEST(SafetyFilter, NormKinkAtZeroGivesNoNaN) {
  // u_perf = 0 with an active robust constraint: SLSQP starts at the kink.
  const cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
  auto f = hocbf::systems::make_safety_filter(s);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> px(6, 14), py(6, 10), v(0, 5), th(0, M_PI);
  int active = 0;
  for (int i = 0; i < 300; ++i) {
    f->reset();
    const auto& r = f->filter(State(px(rng), py(rng), v(rng), th(rng)), Input::Zero());
    EXPECT_TRUE(in_box(s, r.u));
    for (double m : r.margins) EXPECT_FALSE(std::isnan(m));
    if (r.iterations > 0) ++active;
  }
  EXPECT_GT(active, 10);
}

TEST(SafetyFilter, EveryVariantAndLipschitzModeSolves) {
  std::vector<cfg::Scenario> variants;
  variants.push_back(scenario(cfg::FilterType::kHocbf));
  variants.push_back(scenario(cfg::FilterType::kHoMrCbf));
  cfg::Scenario sampled = scenario(cfg::FilterType::kHoMrCbf);
  sampled.filter.lipschitz.mode = cfg::LipschitzMode::kSampled;
  variants.push_back(sampled);
  cfg::Scenario manual = scenario(cfg::FilterType::kHoMrCbf);
  manual.filter.lipschitz.mode = cfg::LipschitzMode::kManual;
  manual.filter.lipschitz.l_sum = 10.0;
  manual.filter.lipschitz.l_g = 4.0;
  variants.push_back(manual);
  cfg::Scenario power = scenario(cfg::FilterType::kHocbf);
  power.filter.class_k.type = cfg::ClassKType::kPower;
  power.filter.class_k.exponent = 1.5;
  variants.push_back(power);
  // A power class-K grows fast far from the obstacle, and so do its Lipschitz
  // constants: with eps = 1 this state is infeasible, with 0.1 it is not.
  power.filter.type = cfg::FilterType::kHoMrCbf;
  power.filter.epsilon = 0.1;
  power.filter.lipschitz.mode = cfg::LipschitzMode::kSampled;
  variants.push_back(power);
  for (size_t k = 0; k < variants.size(); ++k) {
    SCOPED_TRACE("variant " + std::to_string(k));
    const cfg::Scenario& s = variants[k];
    cfg::Diagnostics d;
    hocbf::systems::validate_filter(s, d);
    ASSERT_TRUE(d.ok());
    auto f = hocbf::systems::make_safety_filter(s);
    const auto& r = f->filter(State(10, 6.0, 2, M_PI / 2), Input(2.0, 0.0));
    EXPECT_EQ(r.status, hf::FilterStatus::kSolved);
    EXPECT_GE(r.margins[0], -1e-8);
    EXPECT_TRUE(in_box(s, r.u));
  }
}

TEST(SafetyFilter, RobustFilterIsMoreCautiousThanPlain) {
  auto plain = hocbf::systems::make_safety_filter(scenario(cfg::FilterType::kHocbf));
  auto robust = hocbf::systems::make_safety_filter(scenario(cfg::FilterType::kHoMrCbf, 0.5));
  const State x(10, 6.0, 3, M_PI / 2);
  const Input a_plain = plain->filter(x, Input(3.0, 0.0)).u;
  const Input a_robust = robust->filter(x, Input(3.0, 0.0)).u;
  EXPECT_LT(a_robust(0), a_plain(0));
}

TEST(SafetyFilter, NoHeapAllocationInOurSolvePath) {
#ifdef HOCBF_UNDER_SANITIZER
  GTEST_SKIP() << "counts heap allocations by replacing operator new, which AddressSanitizer "
                  "replaces itself; runs in the normal suite (scripts/test.sh)";
#endif
  // NLopt's SLSQP allocates its work arrays with malloc inside nlopt_optimize
  // (not counted here); the filter itself must not allocate per solve.
  const cfg::Scenario s = scenario(cfg::FilterType::kHoMrCbf);
  auto f = hocbf::systems::make_safety_filter(s);
  std::vector<State> xs;
  std::vector<Input> us;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> px(4, 16), py(4, 16), v(0, 10), th(-3, 3), ua(-6, 6);
  for (int i = 0; i < 500; ++i) {
    xs.emplace_back(px(rng), py(rng), v(rng), th(rng));
    us.emplace_back(ua(rng), ua(rng) / 5);
  }
  hocbf::testing::g_new_calls = 0;
  hocbf::testing::g_counting_new = true;
  int solved = 0;
  for (int i = 0; i < 500; ++i) solved += f->filter(xs[i], us[i]).iterations > 0;
  hocbf::testing::g_counting_new = false;
  EXPECT_EQ(hocbf::testing::g_new_calls.load(), 0);
  EXPECT_GT(solved, 50);
}
