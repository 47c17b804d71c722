// Issue 22 (A6, A14, A18): the reader's rules and limits checked against what
// they protect, independently of the messages: the false-alarm rule is the
// chi-squared quantile's domain, the problem cap and the echo length hold for
// any count and any text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/diagnostics.hpp"
#include "hocbf/printable_text.hpp"
#include "hocbf/sensing/chi_squared.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/value_rules.hpp"

namespace hocbf::config {
namespace {

// A6: the rule accepted rates (1e-17, 5e-324) for which the threshold
// chi_squared_quantile(1 - rate) throws. The rule must accept a rate exactly
// when every threshold the detector and the attacker compute exists.
TEST(ReaderLimits, FalseAlarmRateRuleIsTheQuantileDomain) {
  const double two_54 = std::ldexp(1.0, -54);
  const std::vector<double> rates = {0.0,
                                     std::numeric_limits<double>::denorm_min(),
                                     1e-300,
                                     1e-17,
                                     std::nextafter(two_54, 0.0),
                                     two_54,
                                     std::nextafter(two_54, 1.0),
                                     1e-16,
                                     1e-6,
                                     0.01,
                                     0.5,
                                     std::nextafter(1.0, 0.0),
                                     1.0,
                                     -1e-17};
  for (const double rate : rates) {
    bool quantile_exists = true;
    for (int dof = 1; dof <= sensing::kMaxMeasurementDim; ++dof) {
      try {
        const double q = sensing::chi_squared_quantile(1.0 - rate, dof);
        quantile_exists = quantile_exists && std::isfinite(q) && q > 0.0;
      } catch (const std::invalid_argument&) {
        quantile_exists = false;
      }
    }
    EXPECT_EQ(rules::kProbability.accepts(rate), quantile_exists) << "rate " << rate;
  }
  // The documented boundary: the smallest rate accepted is the double above 2^-54.
  EXPECT_FALSE(rules::kProbability.accepts(two_54));
  EXPECT_TRUE(rules::kProbability.accepts(std::nextafter(two_54, 1.0)));
}

TEST(ReaderLimits, FalseAlarmRateOfTheReaderIsTheRule) {
  for (const char* key : {"estimator.false_alarm_rate=1e-17", "estimator.false_alarm_rate=5e-324",
                          "sensing.attack.false_alarm_rate=1e-17"}) {
    YamlDocument doc = YamlDocument::from_string(
        "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 0.1}]\n"
        "  attack: {measurement: 0, direction: [1, 0], magnitude: 1}\n",
        "test.yaml");
    Diagnostics d;
    doc.apply_override(key, d);
    read_scenario(doc, d);
    ASSERT_EQ(d.errors().size(), 1u) << key << "\n" << format_errors(doc, d);
    EXPECT_NE(format_errors(doc, d).find("false_alarm_rate: out of range"), std::string::npos)
        << format_errors(doc, d);
  }
}

// A14: past kMaxReportedProblems, errors are counted in one last entry.
TEST(ReaderLimits, DiagnosticsKeepTwentyProblemsAndCountTheRest) {
  Diagnostics d;
  for (int i = 0; i < 100000; ++i) d.error("k" + std::to_string(i), "bad", "good");
  ASSERT_EQ(d.errors().size(), kMaxReportedProblems + 1);
  EXPECT_EQ(d.errors()[19].path, "k19");
  EXPECT_EQ(d.errors().back().path, "(document)");
  EXPECT_EQ(d.errors().back().what, "... 99980 more problems not shown");
  Diagnostics one;
  for (std::size_t i = 0; i <= kMaxReportedProblems; ++i) one.error("k", "bad");
  EXPECT_EQ(one.errors().back().what, "... 1 more problem not shown");
  Diagnostics exactly;
  for (std::size_t i = 0; i < kMaxReportedProblems; ++i) exactly.error("k", "bad");
  EXPECT_EQ(exactly.errors().size(), kMaxReportedProblems);
  EXPECT_EQ(exactly.errors().back().path, "k");
}

TEST(ReaderLimits, UnknownKeysOfAHugeMapGiveTwentyOneLines) {
  std::string text = "controller:\n";
  for (int i = 0; i < 20000; ++i) text += "  u" + std::to_string(i) + ": 1\n";
  YamlDocument doc = YamlDocument::from_string(text, "test.yaml");
  Diagnostics d;
  read_scenario(doc, d);
  const std::string errors = format_errors(doc, d);
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 20) << errors.substr(0, 1000);
  EXPECT_NE(errors.find("test.yaml:1:1: (document): ... 19980 more problems not shown (at most 20 "
                        "are reported)"),
            std::string::npos)
      << errors.substr(errors.size() > 300 ? errors.size() - 300 : 0);
}

TEST(ReaderLimits, ShortenedKeepsAtMostTheDocumentedCharacters) {
  EXPECT_EQ(shortened(std::string(100, 'a')), std::string(100, 'a'));
  EXPECT_EQ(shortened(std::string(101, 'a')), std::string(100, 'a') + "...");
  std::string two_byte;
  for (int i = 0; i < 101; ++i) two_byte += "\xC3\xA9";
  EXPECT_EQ(shortened(two_byte), two_byte.substr(0, 200) + "...");
  EXPECT_EQ(shortened(""), "");
}

// A18: the separators U+2028 and U+2029 end a line in many terminals,
// editors and JSON readers, like U+0085, which was already escaped.
TEST(ReaderLimits, PrintableEscapesTheLineAndParagraphSeparators) {
  EXPECT_EQ(printable("a\xE2\x80\xA8"
                      "b\xE2\x80\xA9"
                      "c"),
            "a\\u2028b\\u2029c");
  EXPECT_EQ(printable(printable("a\xE2\x80\xA8")), "a\\u2028");
  // Their neighbours are ordinary characters (U+2027, U+202A, U+20AC).
  EXPECT_EQ(printable("\xE2\x80\xA7\xE2\x80\xAA\xE2\x82\xAC"),
            "\xE2\x80\xA7\xE2\x80\xAA\xE2\x82\xAC");
  // A truncated sequence at the end is kept as it is.
  EXPECT_EQ(printable("x\xE2\x80"), "x\xE2\x80");
}

}  // namespace
}  // namespace hocbf::config
