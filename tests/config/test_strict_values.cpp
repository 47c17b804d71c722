// Issue 9, findings 9, 13 and 2 (reader side): what the reader accepts as a
// value. Key paths have no empty parts; null never stands for "the defaults";
// anchors are refused like aliases; a quoted scalar is a string, never a
// number or boolean; each key has one domain, checked the same way by the
// reader and by the math-side validations (value_rules.hpp).
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/value_rules.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/control/performance_controller.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/filter/safety_filter.hpp"
#include "hocbf/systems/system_registry.hpp"

namespace hocbf::config {
namespace {

struct StrictReadOutcome {
  Scenario scenario;
  std::string errors;  // formatted, one a line
  bool ok = false;
};

StrictReadOutcome read_strict(const std::string& text,
                              const std::vector<std::string>& overrides = {}) {
  YamlDocument doc = YamlDocument::from_string(text, "test.yaml");
  Diagnostics diagnostics;
  for (const auto& o : overrides) doc.apply_override(o, diagnostics);
  StrictReadOutcome out;
  out.scenario = read_scenario(doc, diagnostics);
  out.errors = format_errors(doc, diagnostics);
  out.ok = diagnostics.ok();
  return out;
}

std::string io_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The message of the InputError that parsing TEXT throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    YamlDocument::from_string(text, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// --- key paths ---------------------------------------------------------------

TEST(OverridePath, EmptyComponentsAreRefusedWherever) {
  for (const std::string path :
       {"filter.epsilon.", "controller.", "filter..epsilon", ".filter", "obstacles.0.", "a.b.c."}) {
    SCOPED_TRACE(path);
    const StrictReadOutcome r = read_strict("", {path + "=1"});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.errors, "--set:1:" + std::to_string(path.size() + 2) + ": " + path +
                                       ": empty component in the key path"))
        << r.errors;
    // One problem, reported at the override (not at line 1 of the file).
    EXPECT_EQ(r.errors.find('\n'), std::string::npos) << r.errors;
  }
  // The same keys without the stray dot are fine.
  EXPECT_TRUE(read_strict("", {"filter.epsilon=0"}).ok);
}

// --- null values ---------------------------------------------------------------

TEST(NullValues, AnOverrideOfNullDoesNotResetABlockToItsDefaults) {
  const std::string file = "simulation: {duration: 3, control_period: 0.1}\n";
  for (const std::string null_text : {"null", "~", "Null", "NULL"}) {
    SCOPED_TRACE(null_text);
    const StrictReadOutcome r = read_strict(file, {"simulation=" + null_text});
    EXPECT_FALSE(r.ok) << "simulation was reset to " << r.scenario.simulation.duration;
    EXPECT_TRUE(contains(r.errors, "--set:1:12: simulation: expected a map, found nothing (null)"))
        << r.errors;
  }
  // A scalar key given null is not a number either.
  const StrictReadOutcome r = read_strict(file, {"filter.epsilon=~"});
  EXPECT_TRUE(contains(r.errors, "filter.epsilon: expected a number, found nothing (null)"))
      << r.errors;
  // An empty map is the explicit way to ask for the defaults.
  const StrictReadOutcome reset = read_strict(file, {"simulation={}"});
  ASSERT_TRUE(reset.ok) << reset.errors;
  EXPECT_EQ(reset.scenario.simulation.duration, SimulationConfig{}.duration);
}

TEST(NullValues, AKeyWithoutAValueInTheFileIsAnError) {
  for (const std::string text : {"simulation:\n", "simulation: ~\n", "simulation: null\n"}) {
    SCOPED_TRACE(text);
    const StrictReadOutcome r = read_strict(text);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.errors, "simulation: expected a map, found nothing (null)")) << r.errors;
  }
  EXPECT_TRUE(contains(read_strict("filter: {epsilon: }\n").errors,
                       "test.yaml:1:19: filter.epsilon: expected a number, found nothing"));
}

TEST(NullValues, OnlyAFileWithoutContentIsTheEmptyScenario) {
  for (const std::string text : {"", "\n\n", "# only a comment\n", "   \n# two\n"}) {
    SCOPED_TRACE(text);
    EXPECT_TRUE(read_strict(text).ok) << read_strict(text).errors;
  }
  for (const std::string text : {"~\n", "null\n"}) {
    SCOPED_TRACE(text);
    const StrictReadOutcome r = read_strict(text);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.errors, "test.yaml:1:1: (document): expected a map")) << r.errors;
  }
}

// --- anchors -----------------------------------------------------------------

TEST(Anchors, AreRefusedEvenWithoutAnAlias) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"filter: &f {epsilon: 1}\n", "test.yaml:1:9:"},
      {"filter: {epsilon: &e 1}\n", "test.yaml:1:19:"},
      {"obstacles:\n  - &o {center: [5, 5], radius: 1}\n", "test.yaml:2:5:"},
      {"input_bounds: {a: &a [-1, 1]}\n", "test.yaml:1:19:"},
      {"&root\nfilter: {epsilon: 1}\n", "test.yaml:1:1:"},
  };
  for (const auto& [text, where] : cases) {
    SCOPED_TRACE(text);
    const std::string e = parse_error(text);
    EXPECT_TRUE(contains(e, where + std::string(" (document): YAML anchors are not supported")))
        << e;
  }
  // In an override's value too.
  const StrictReadOutcome r = read_strict("", {"filter.epsilon=&a 1"});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.errors, "YAML anchors are not supported")) << r.errors;
  // A '&' inside a quoted string is just a character.
  EXPECT_TRUE(read_strict("controller: {algorithm: \"LD_SLSQP\"}\nfilter: {type: 'none'}\n").ok);
}

// --- quoted scalars ----------------------------------------------------------

TEST(QuotedScalars, AreStringsNotNumbers) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"filter: {epsilon: '1'}\n",
       "test.yaml:1:19: filter.epsilon: expected a number, found the "
       "quoted string '1'"},
      {"filter: {epsilon: \"1\"}\n", "filter.epsilon: expected a number, found the quoted string"},
      {"filter:\n  epsilon: |\n    1\n", "filter.epsilon: expected a number, found the quoted"},
      {"filter: {epsilon: !!str 1}\n", "filter.epsilon: expected a number, found '1' tagged"},
      {"controller: {horizon: '5'}\n", "controller.horizon: expected an integer, found the quoted"},
      {"sensing: {seed: '3'}\n", "sensing.seed: expected an integer, found the quoted"},
      {"filter: {allow_unsafe_start: 'true'}\n",
       "filter.allow_unsafe_start: expected true or false, found the quoted"},
      {"obstacles:\n  - {center: ['5', 6], radius: 1}\n",
       "obstacles.0.center.0: expected a number, found the quoted"},
      {"filter: {class_k: {penalty: ['1.5', 2]}}\n",
       "filter.class_k.penalty.0: expected a number, found the quoted"},
      {"filter: {error_components: [0, '1']}\n",
       "filter.error_components.1: expected an integer, found the quoted"},
      {"bound_map: {x: [0, 20, '11']}\n", "bound_map.x.2: expected an integer, found the quoted"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    const StrictReadOutcome r = read_strict(text);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.errors, message)) << r.errors;
  }
  // Through --set: the shell passes the quotes to YAML.
  const StrictReadOutcome r = read_strict("", {"filter.epsilon='1'"});
  EXPECT_TRUE(contains(r.errors,
                       "--set:1:16: filter.epsilon: expected a number, found the quoted "
                       "string '1'"))
      << r.errors;
  // Strings may be quoted where a string is expected.
  const StrictReadOutcome s =
      read_strict("filter: {type: \"hocbf\"}\ncontroller: {algorithm: 'LD_MMA'}\n");
  ASSERT_TRUE(s.ok) << s.errors;
  EXPECT_EQ(s.scenario.filter.type, FilterType::kHocbf);
  EXPECT_EQ(s.scenario.controller.algorithm, "LD_MMA");
  // And plain numbers are still numbers.
  EXPECT_EQ(read_strict("filter: {epsilon: 1.5}\n").scenario.filter.epsilon, 1.5);
}

// --- one domain a key ----------------------------------------------------------

TEST(OneRule, ClassKExponentIsAtLeastOneInTheReaderToo) {
  for (const std::string type : {"linear", "power"}) {
    SCOPED_TRACE(type);
    const StrictReadOutcome r =
        read_strict("filter: {class_k: {type: " + type + ", exponent: 0.5}}\n");
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(contains(r.errors,
                         "filter.class_k.exponent: out of range, found '0.5' (a finite number >= "
                         "1: below 1 the chain's derivatives of alpha are unbounded at psi = 0)"))
        << r.errors;
  }
  EXPECT_TRUE(read_strict("filter: {class_k: {type: power, exponent: 1}}\n").ok);
  EXPECT_TRUE(read_strict("filter: {class_k: {type: power, exponent: 2.5}}\n").ok);
}

// Every key whose domain both the reader and a math-side validation check:
// each value is accepted by both or refused by both.
TEST(OneRule, ReaderAndValidationsAgreeOnEveryValue) {
  struct Case {
    std::string key;                     // dotted path
    std::string yaml;                    // the scenario with the value
    std::function<void(Scenario&)> set;  // the same value in a struct
  };
  const std::string f = "filter: {type: ho-mr-cbf, epsilon: 0.1, ";
  const auto with_filter = [](Scenario& s) {
    s.filter.type = FilterType::kHoMrCbf;
    s.filter.epsilon = 0.1;
  };
  std::vector<Case> cases;
  for (double v : {-1.0, 0.0, 0.5, 1.0, 2.0}) {
    const std::string t = io_text(v);
    cases.push_back({"controller.k_speed", "controller: {k_speed: " + t + "}\n",
                     [v](Scenario& s) { s.controller.k_speed = v; }});
    cases.push_back({"controller.k_heading", "controller: {k_heading: " + t + "}\n",
                     [v](Scenario& s) { s.controller.k_heading = v; }});
    cases.push_back({"controller.tolerance", "controller: {tolerance: " + t + "}\n",
                     [v](Scenario& s) { s.controller.tolerance = v; }});
    cases.push_back({"controller.speed_ref", "controller: {speed_ref: " + t + "}\n",
                     [v](Scenario& s) { s.controller.speed_ref = v; }});
    cases.push_back({"controller.step", "controller: {step: " + t + "}\n",
                     [v](Scenario& s) { s.controller.step = v; }});
    cases.push_back({"controller.max_time", "controller: {max_time: " + t + "}\n",
                     [v](Scenario& s) { s.controller.max_time = v; }});
    cases.push_back({"controller.weights.goal", "controller: {weights: {goal: " + t + "}}\n",
                     [v](Scenario& s) { s.controller.weights.goal = v; }});
    cases.push_back(
        {"filter.epsilon", "filter: {type: ho-mr-cbf, epsilon: " + t + "}\n", [v](Scenario& s) {
           s.filter.type = FilterType::kHoMrCbf;
           s.filter.epsilon = v;
         }});
    cases.push_back(
        {"filter.tolerance", f + "tolerance: " + t + "}\n", [v, with_filter](Scenario& s) {
           with_filter(s);
           s.filter.tolerance = v;
         }});
    cases.push_back({"filter.class_k.penalty", f + "class_k: {penalty: " + t + "}}\n",
                     [v, with_filter](Scenario& s) {
                       with_filter(s);
                       s.filter.class_k.penalty = {v};
                     }});
    cases.push_back(
        {"filter.class_k.exponent",
         f + "class_k: {type: power, exponent: " + t + "}, lipschitz: {mode: sampled}}\n",
         [v, with_filter](Scenario& s) {
           with_filter(s);
           s.filter.class_k.type = ClassKType::kPower;
           s.filter.class_k.exponent = v;
           s.filter.lipschitz.mode = LipschitzMode::kSampled;
         }});
    cases.push_back({"filter.lipschitz.safety_factor",
                     f + "lipschitz: {mode: sampled, safety_factor: " + t + "}}\n",
                     [v, with_filter](Scenario& s) {
                       with_filter(s);
                       s.filter.lipschitz.mode = LipschitzMode::kSampled;
                       s.filter.lipschitz.safety_factor = v;
                     }});
    cases.push_back({"filter.lipschitz.l_sum",
                     f + "lipschitz: {mode: manual, l_sum: " + t + ", l_g: 1}}\n",
                     [v, with_filter](Scenario& s) {
                       with_filter(s);
                       s.filter.lipschitz.mode = LipschitzMode::kManual;
                       s.filter.lipschitz.l_sum = v;
                       s.filter.lipschitz.l_g = 1.0;
                     }});
  }
  for (long n : {0L, 1L, 1000L, 1001L, 1000000L, 1000001L}) {
    const std::string t = std::to_string(n);
    const int i = static_cast<int>(n);
    cases.push_back({"controller.horizon", "controller: {horizon: " + t + "}\n",
                     [i](Scenario& s) { s.controller.horizon = i; }});
    cases.push_back({"controller.max_iterations", "controller: {max_iterations: " + t + "}\n",
                     [i](Scenario& s) { s.controller.max_iterations = i; }});
    cases.push_back({"filter.max_iterations", f + "max_iterations: " + t + "}\n",
                     [i, with_filter](Scenario& s) {
                       with_filter(s);
                       s.filter.max_iterations = i;
                     }});
    cases.push_back({"filter.lipschitz.samples",
                     f + "lipschitz: {mode: sampled, samples: " + t + "}}\n",
                     [i, with_filter](Scenario& s) {
                       with_filter(s);
                       s.filter.lipschitz.mode = LipschitzMode::kSampled;
                       s.filter.lipschitz.samples = i;
                     }});
  }
  int refused = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const StrictReadOutcome r = read_strict(c.yaml);
    const bool reader_refuses = contains(r.errors, c.key + ": ");
    Scenario s;
    c.set(s);
    Diagnostics d;
    hocbf::systems::validate_controller(s, d);
    hocbf::systems::validate_filter(s, d);
    bool validation_refuses = false;
    for (const auto& e : d.errors()) validation_refuses = validation_refuses || e.path == c.key;
    EXPECT_EQ(reader_refuses, validation_refuses) << "reader: " << r.errors;
    refused += reader_refuses;
  }
  // Both outcomes were exercised.
  EXPECT_GT(refused, 20);
  EXPECT_LT(refused, static_cast<int>(cases.size()) - 20);
}

// --- bound_map.eps_tolerance against eps_max (finding 2) ------------------------

TEST(BoundMapTolerance, BelowTheSpacingOfDoublesNearEpsMaxIsRefused) {
  StrictReadOutcome r =
      read_strict("bound_map: {eps_tolerance: 1.0e-16}\n");  // eps_max 10: spacing 1.8e-15
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.errors,
                       "test.yaml:1:28: bound_map.eps_tolerance: below the spacing of "
                       "doubles near eps_max"))
      << r.errors;
  r = read_strict("bound_map: {eps_max: 1.0e-3, eps_tolerance: 1.0e-18}\n");
  EXPECT_TRUE(r.ok) << r.errors;  // relative to eps_max: 1e-3 * 2^-52 = 2.2e-19
  r = read_strict("bound_map: {eps_max: 1.0e6, eps_tolerance: 1.0e-10}\n");
  EXPECT_TRUE(contains(r.errors, "bound_map.eps_tolerance: below the spacing")) << r.errors;
  EXPECT_TRUE(read_strict("bound_map: {eps_tolerance: 2.3e-15}\n").ok);
}

}  // namespace
}  // namespace hocbf::config
