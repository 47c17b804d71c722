// Issue 9, finding 11: validate_filter judges the relative degree by the
// scale of the numbers that make up Lg psi_i, so large penalties or far-away
// obstacles keep the true degree (2 for the unicycle and a circle), and
// numbers that overflow get that reason, never a message with NaN in it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hocbf/config/scenario.hpp"
#include "hocbf/filter/filter_problem.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hf = hocbf::filter;
namespace cfg = hocbf::config;

namespace {

cfg::Scenario fig2(std::vector<double> penalty) {
  cfg::Scenario s;
  s.initial_state << 0.0, 10.0, 2.5, 0.0;
  s.filter.type = cfg::FilterType::kHoMrCbf;
  s.filter.epsilon = 1.0;
  s.filter.class_k.penalty = std::move(penalty);
  return s;
}

std::string all_errors(const cfg::Diagnostics& d) {
  std::string out;
  for (const auto& e : d.errors()) out += e.path + ": " + e.what + " (" + e.expected + ")\n";
  return out;
}

}  // namespace

TEST(RelativeDegreeScale, LargeAndSmallPenaltiesKeepDegreeTwo) {
  const std::vector<std::vector<double>> penalties = {
      {1e-12}, {1e-3}, {1.5},       {1e3},       {1e8},        {1e11},
      {1e12},  {1e30}, {1e12, 1.5}, {1.5, 1e12}, {1e11, 1e11}, {1e-9, 1e9}};
  for (const auto& p : penalties) {
    SCOPED_TRACE(std::to_string(p.front()) + (p.size() > 1 ? ", " + std::to_string(p[1]) : ""));
    const cfg::Scenario s = fig2(p);
    const auto found = hocbf::systems::barrier_relative_degree(s, 0);
    EXPECT_EQ(found.degree, 2);
    EXPECT_FALSE(found.not_finite);
    // The filter's validation has no relative-degree complaint (what it said
    // before: "the input never reaches this barrier" for 1e11, "2 penalties
    // for relative degree 3" for [1e12, 1.5]).
    cfg::Diagnostics d;
    hocbf::systems::validate_filter(s, d);
    for (const auto& e : d.errors()) {
      EXPECT_NE(e.path, "obstacles.0") << all_errors(d);
      EXPECT_NE(e.path, "filter.class_k.penalty") << all_errors(d);
      EXPECT_EQ(e.what.find("relative degree"), std::string::npos) << all_errors(d);
    }
  }
}

TEST(RelativeDegreeScale, FarObstaclesAndFastStartsKeepDegreeTwo) {
  for (double far : {1e3, 1e8, 1e50, 1e100, 1e150}) {
    SCOPED_TRACE(far);
    cfg::Scenario s = fig2({1.5});
    s.obstacles[0].center << far, 12.0;
    EXPECT_EQ(hocbf::systems::barrier_relative_degree(s, 0).degree, 2);
    s.obstacles[0].center << 10.0, 12.0;
    s.initial_state(2) = far;  // speed
    EXPECT_EQ(hocbf::systems::barrier_relative_degree(s, 0).degree, 2);
  }
}

TEST(RelativeDegreeScale, OverflowIsReportedAsOverflowNeverAsNan) {
  for (double far : {1e160, 1e200, 1e300}) {
    SCOPED_TRACE(far);
    cfg::Scenario s = fig2({1.5});
    s.obstacles[0].center << far, 12.0;
    const auto found = hocbf::systems::barrier_relative_degree(s, 0);
    EXPECT_TRUE(found.not_finite);
    EXPECT_EQ(found.degree, 0);
    cfg::Diagnostics d;
    hocbf::systems::validate_filter(s, d);
    ASSERT_EQ(d.errors().size(), 1u) << all_errors(d);
    const cfg::Diagnostic& e = d.errors()[0];
    EXPECT_EQ(e.path, "obstacles.0");
    EXPECT_NE(e.what.find("overflow"), std::string::npos) << e.what;
    EXPECT_NE(e.what.find("from the centre [" + std::string(far == 1e160 ? "1e+160" : "")),
              std::string::npos)
        << e.what;
    const std::string text = all_errors(d);
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
    EXPECT_EQ(text.find("never reaches"), std::string::npos) << text;
  }
  // A penalty so large that psi_1 = Lf h + p h overflows.
  cfg::Scenario s = fig2({1e300});
  s.obstacles[0].center << 1e10, 12.0;
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  const std::string text = all_errors(d);
  EXPECT_NE(text.find("obstacles.0: the barrier's derivatives overflow"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}
