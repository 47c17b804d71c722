// validate_filter: refusals name the key path and say why; the start check.
#include <gtest/gtest.h>

#include <string>

#include "hocbf/filter/filter_settings_check.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hf = hocbf::filter;
namespace cfg = hocbf::config;

namespace {

cfg::Scenario paper_scenario(cfg::FilterType type) {
  cfg::Scenario s;  // defaults: unicycle from (0, 0) at 45 degrees, obstacle at (10, 12) r = 2
  s.filter.type = type;
  s.filter.epsilon = 1.0;
  return s;
}

const cfg::Diagnostic* find(const std::vector<cfg::Diagnostic>& list, const std::string& path) {
  for (const auto& d : list)
    if (d.path == path) return &d;
  return nullptr;
}

}  // namespace

TEST(ValidateFilter, PaperSetupIsValid) {
  for (auto type : {cfg::FilterType::kNone, cfg::FilterType::kHocbf, cfg::FilterType::kHoMrCbf}) {
    cfg::Diagnostics d;
    hocbf::systems::validate_filter(paper_scenario(type), d);
    EXPECT_TRUE(d.ok()) << (d.errors().empty() ? ""
                                               : d.errors()[0].path + ": " + d.errors()[0].what);
  }
}

TEST(ValidateFilter, FirstOrderFiltersAreRefusedForRelativeDegreeTwo) {
  for (auto type : {cfg::FilterType::kCbf, cfg::FilterType::kMrCbf}) {
    cfg::Diagnostics d;
    hocbf::systems::validate_filter(paper_scenario(type), d);
    const cfg::Diagnostic* e = find(d.errors(), "filter.type");
    ASSERT_NE(e, nullptr);
    EXPECT_NE(e->what.find("relative degree 2"), std::string::npos) << e->what;
    EXPECT_NE(e->what.find("Lg h is identically 0"), std::string::npos) << e->what;
  }
}

TEST(ValidateFilter, PenaltyListLengthMustBeOneOrM) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.filter.class_k.penalty = {1.0, 2.0};
  cfg::Diagnostics ok;
  hocbf::systems::validate_filter(s, ok);
  EXPECT_TRUE(ok.ok());
  s.filter.class_k.penalty = {1.0, 2.0, 3.0};
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  const cfg::Diagnostic* e = find(d.errors(), "filter.class_k.penalty");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->what.find("3 penalties for relative degree 2"), std::string::npos) << e->what;
}

TEST(ValidateFilter, NonPositivePenaltyIsRefusedWithItsIndex) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.filter.class_k.penalty = {1.0, -2.0};
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  EXPECT_NE(find(d.errors(), "filter.class_k.penalty.1"), nullptr);
}

TEST(ValidateFilter, AnalyticLipschitzNeedsLinearClassK) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHoMrCbf);
  s.filter.class_k.type = cfg::ClassKType::kPower;
  s.filter.class_k.exponent = 2.0;
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  EXPECT_NE(find(d.errors(), "filter.lipschitz.mode"), nullptr);
  s.filter.lipschitz.mode = cfg::LipschitzMode::kSampled;
  cfg::Diagnostics d2;
  hocbf::systems::validate_filter(s, d2);
  EXPECT_TRUE(d2.ok());
}

TEST(ValidateFilter, PowerExponentBelowOneIsRefused) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.filter.class_k.type = cfg::ClassKType::kPower;
  s.filter.class_k.exponent = 0.5;
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  EXPECT_NE(find(d.errors(), "filter.class_k.exponent"), nullptr);
}

TEST(ValidateFilter, StartInsideObstacleNamesPsi0AndItsValue) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.initial_state << 10.0, 11.0, 2.0, 0.0;  // h = 1 - 4 = -3
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  const cfg::Diagnostic* e = find(d.errors(), "initial_state");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->what.find("psi_0(x0) = -3"), std::string::npos) << e->what;
  s.filter.allow_unsafe_start = true;
  cfg::Diagnostics w;
  hocbf::systems::validate_filter(s, w);
  EXPECT_TRUE(w.ok());
  EXPECT_NE(find(w.warnings(), "initial_state"), nullptr);
}

TEST(ValidateFilter, RobustStartCheckCoversTheEpsBall) {
  // h(x0) = 0.5 > 0 but a state 1 m closer is inside: only ho-mr-cbf refuses.
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.initial_state << 10.0 - std::sqrt(4.5), 12.0, 0.0, 0.0;  // h = 4.5 - 4 = 0.5, v = 0
  cfg::Diagnostics plain;
  hocbf::systems::validate_filter(s, plain);
  EXPECT_TRUE(plain.ok()) << (plain.errors().empty() ? "" : plain.errors()[0].what);
  s.filter.type = cfg::FilterType::kHoMrCbf;
  cfg::Diagnostics robust;
  hocbf::systems::validate_filter(s, robust);
  const cfg::Diagnostic* e = find(robust.errors(), "initial_state");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->what.find("psi_0"), std::string::npos) << e->what;
}

TEST(ValidateFilter, MovingTowardsObstacleFailsPsi1) {
  // h > 0 but psi_1 = Lf h + p h < 0: heading fast straight at the obstacle.
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHocbf);
  s.initial_state << 10.0, 9.0, 10.0, M_PI / 2;  // d = (0, -3): h = 5, Lf h = -60
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  const cfg::Diagnostic* e = find(d.errors(), "initial_state");
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->what.find("psi_1(x0) = -52.5"), std::string::npos) << e->what;
}

TEST(ValidateFilter, NegativeEpsilonIsRefused) {
  cfg::Scenario s = paper_scenario(cfg::FilterType::kHoMrCbf);
  s.filter.epsilon = -0.1;
  cfg::Diagnostics d;
  hocbf::systems::validate_filter(s, d);
  EXPECT_NE(find(d.errors(), "filter.epsilon"), nullptr);
}

// filter.epsilon is warned about exactly for the registered types that do
// not use it (FilterTypeInfo::uses_epsilon), with the list of those that do
// derived from the registry.
TEST(ValidateFilter, EpsilonIsIgnoredExactlyByTheTypesThatDoNotUseIt) {
  EXPECT_EQ(hf::filter_types_using_epsilon(), "mr-cbf, ho-mr-cbf and inflated");
  for (const auto& t : hf::filter_types()) {
    cfg::Diagnostics d;
    hf::check_filter_settings(paper_scenario(t.type).filter, 4, 2, d);
    const cfg::Diagnostic* w = find(d.warnings(), "filter.epsilon");
    EXPECT_EQ(w != nullptr, !t.uses_epsilon()) << t.name;
    if (w != nullptr) {
      EXPECT_EQ(w->what, std::string("ignored by `") + t.name +
                             "`: only mr-cbf, ho-mr-cbf and inflated use it");
    }
  }
}
