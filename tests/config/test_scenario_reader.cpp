// The strict reader: defaults, every key read, and one test per bad-input
// class, each checking that the message names the key and its line.
#include <gtest/gtest.h>

#include <string>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"
#include "hocbf/errors.hpp"

namespace hocbf::config {
namespace {

struct ReadOutcome {
  Scenario scenario;
  std::string errors;  // formatted, one a line
  bool ok = false;
};

ReadOutcome read(const std::string& text, const std::vector<std::string>& overrides = {}) {
  YamlDocument doc = YamlDocument::from_string(text, "test.yaml");
  Diagnostics diagnostics;
  for (const auto& o : overrides) doc.apply_override(o, diagnostics);
  ReadOutcome out;
  out.scenario = read_scenario(doc, diagnostics);
  out.errors = format_errors(doc, diagnostics);
  out.ok = diagnostics.ok();
  return out;
}

TEST(ScenarioReader, EmptyDocumentGivesDefaults) {
  const ReadOutcome r = read("");
  ASSERT_TRUE(r.ok) << r.errors;
  const Scenario defaults;
  EXPECT_EQ(r.scenario.simulation.control_period, defaults.simulation.control_period);
  EXPECT_EQ(r.scenario.obstacles.size(), 1u);
  EXPECT_EQ(r.scenario.filter.type, FilterType::kNone);
}

TEST(ScenarioReader, ReadsEveryKeyGroup) {
  const ReadOutcome r = read(R"(
model: {type: unicycle}
initial_state: {x: 1, y: 2, v: 3, theta: 0.5}
input_bounds: {a: [-4, 3], omega: [-0.5, 0.75]}
simulation: {duration: 12, control_period: 0.1, rel_tol: 1e-7, abs_tol: 1e-9, max_internal_steps: 500}
obstacles:
  - {center: [10, 12], radius: 2.5}
  - {center: [-3, 4], radius: 1}
sensing: {seed: 42, error: {type: constant_bias, bias: {x: 1, y: -0.5}}}
controller:
  type: mpc
  goal: [20, 25]
  horizon: 15
  step: 0.2
  weights: {goal: 2, terminal: 5}
  algorithm: LD_MMA
filter:
  type: ho-mr-cbf
  epsilon: 1
  class_k: {type: linear, penalty: [1.5, 2]}
  lipschitz: {mode: manual, l_sum: 3, l_g: 4}
  on_infeasible: brake
bound_map: {x: [0, 20, 50], y: [2, 22, 40], v: 10, theta: 3.14}
)");
  ASSERT_TRUE(r.ok) << r.errors;
  const Scenario& s = r.scenario;
  EXPECT_EQ(s.initial_state, State(1, 2, 3, 0.5));
  EXPECT_EQ(s.input_bounds.lo, Input(-4, -0.5));
  EXPECT_EQ(s.input_bounds.hi, Input(3, 0.75));
  EXPECT_EQ(s.simulation.duration, 12);
  EXPECT_EQ(s.simulation.max_internal_steps, 500);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].center, Vec2(-3, 4));
  EXPECT_EQ(s.sensing.seed, 42u);
  EXPECT_EQ(s.sensing.type, SensingErrorType::kConstantBias);
  EXPECT_EQ(s.sensing.bias, (std::vector<std::pair<int, double>>{{0, 1.0}, {1, -0.5}}));
  EXPECT_EQ(s.controller.goal, Vec2(20, 25));
  EXPECT_EQ(s.controller.horizon, 15);
  EXPECT_EQ(s.controller.weights.goal, 2);
  EXPECT_EQ(s.controller.algorithm, "LD_MMA");
  EXPECT_EQ(s.filter.type, FilterType::kHoMrCbf);
  EXPECT_EQ(s.filter.class_k.penalty, (std::vector<double>{1.5, 2}));
  EXPECT_EQ(s.filter.lipschitz.mode, LipschitzMode::kManual);
  EXPECT_EQ(s.filter.on_infeasible, OnInfeasible::kBrake);
  EXPECT_EQ(s.bound_map.axes[1].count, 40);
}

// Each bad-input class: the message must carry the key path and a location.
struct BadCase {
  const char* name;
  const char* yaml;
  const char* expected_fragment;  // "LINE:COL: key.path"
};

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, IsRejectedWithKeyAndLocation) {
  const BadCase& c = GetParam();
  const ReadOutcome r = read(c.yaml);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find(c.expected_fragment), std::string::npos)
      << "expected '" << c.expected_fragment << "' in:\n"
      << r.errors;
}

INSTANTIATE_TEST_SUITE_P(
    Classes, BadInput,
    ::testing::Values(
        BadCase{"unknown_top_key", "simulaton: {duration: 1}\n",
                "test.yaml:1:1: simulaton: unknown key"},
        BadCase{"unknown_nested_key", "filter:\n  epsilom: 1\n",
                "test.yaml:2:3: filter.epsilom: unknown key"},
        BadCase{"wrong_type_number", "filter: {epsilon: big}\n",
                "test.yaml:1:19: filter.epsilon: expected a number"},
        BadCase{"wrong_type_map", "simulation: 3\n", "test.yaml:1:13: simulation: expected a map"},
        BadCase{"wrong_type_bool", "filter: {allow_unsafe_start: 3}\n",
                "filter.allow_unsafe_start: expected true or false"},
        BadCase{"nan", "filter: {epsilon: .nan}\n",
                "test.yaml:1:19: filter.epsilon: NaN and infinity"},
        BadCase{"inf", "initial_state: {x: .inf}\n",
                "test.yaml:1:20: initial_state.x: NaN and infinity"},
        BadCase{"radius_zero", "obstacles:\n  - {center: [1, 1], radius: 0}\n",
                "test.yaml:2:30: obstacles.0.radius: out of range"},
        BadCase{"radius_negative", "obstacles:\n  - {center: [1, 1], radius: -2}\n",
                "obstacles.0.radius: out of range"},
        BadCase{"period_zero", "simulation: {control_period: 0}\n",
                "test.yaml:1:30: simulation.control_period: out of range"},
        BadCase{"duration_short", "simulation: {duration: 0.01, control_period: 0.05}\n",
                "simulation.duration: shorter than control_period"},
        BadCase{"bounds_lo_gt_hi", "input_bounds: {omega: [1, -1]}\n",
                "test.yaml:1:23: input_bounds.omega: lo > hi"},
        BadCase{"rel_tol_zero", "simulation: {rel_tol: 0}\n", "simulation.rel_tol: out of range"},
        BadCase{"abs_tol_negative", "simulation: {abs_tol: -1e-9}\n",
                "simulation.abs_tol: out of range"},
        BadCase{"filter_tol_zero", "filter: {tolerance: 0}\n", "filter.tolerance: out of range"},
        BadCase{"start_inside",
                "initial_state: {x: 10, y: 11}\nobstacles:\n  - {center: [10, 12], radius: 2}\n",
                "test.yaml:1:16: initial_state: the start lies inside obstacle 0"},
        BadCase{"unknown_enum", "filter: {type: qp}\n", "filter.type: unknown value 'qp'"},
        BadCase{"bias_on_ball",
                "sensing: {error: {type: uniform_ball, magnitude: 1, bias: {x: 1}}}\n",
                "sensing.error.bias: does not apply"},
        BadCase{"bias_missing", "sensing: {error: {type: constant_bias}}\n",
                "sensing.error.bias: missing"},
        BadCase{"list_length", "controller: {goal: [1, 2, 3]}\n",
                "controller.goal: expected a list of 2 numbers"},
        BadCase{"integer_fraction", "controller: {horizon: 2.5}\n",
                "controller.horizon: expected an integer"},
        BadCase{"negative_seed", "sensing: {seed: -1}\n", "sensing.seed: expected an integer"},
        BadCase{"obstacle_missing_radius", "obstacles:\n  - {center: [1, 1]}\n",
                "obstacles.0.radius: missing"},
        BadCase{"top_level_not_map", "- 1\n- 2\n", "(document): expected a map"},
        BadCase{"grid_min_ge_max", "bound_map: {x: [3, 1, 10]}\n", "bound_map.x: min >= max"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(ScenarioReader, ReportsEveryProblemOneLineEach) {
  const ReadOutcome r = read("filter: {epsilon: -1, tolerance: 0}\nsimulation: {rel_tol: 0}\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 2) << r.errors;
}

TEST(Overrides, SetAnyKeyWithTheSameValidation) {
  const std::string base = "obstacles:\n  - {center: [10, 12], radius: 2}\n";
  ReadOutcome r = read(base, {"filter.class_k.penalty=2", "obstacles.0.center=[5,6]",
                              "sensing.error.type=constant_bias", "sensing.error.bias.y=-1"});
  ASSERT_TRUE(r.ok) << r.errors;
  EXPECT_EQ(r.scenario.filter.class_k.penalty, std::vector<double>{2.0});
  EXPECT_EQ(r.scenario.obstacles[0].center, Vec2(5, 6));
  EXPECT_EQ(r.scenario.sensing.bias[1], (std::pair<int, double>{1, -1.0}));

  r = read(base, {"obstacles.0.radius=-3"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("--set:1:20: obstacles.0.radius: out of range"), std::string::npos)
      << r.errors;
}

TEST(Overrides, BadPathIsAnErrorThatNamesIt) {
  const std::string base = "obstacles:\n  - {center: [10, 12], radius: 2}\n";
  ReadOutcome r = read(base, {"filter.epsilno=1"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("filter.epsilno: unknown key"), std::string::npos) << r.errors;
  r = read(base, {"obstacles.4.radius=1"});
  EXPECT_FALSE(r.ok);
  // Reported at the override, not in the file.
  EXPECT_NE(r.errors.find("--set:1:20: obstacles.4.radius: obstacles has no element '4'"),
            std::string::npos)
      << r.errors;
  r = read(base, {"obstacles.0.radius.x=1"});
  EXPECT_NE(r.errors.find("--set:1:22: obstacles.0.radius.x: obstacles.0.radius is a scalar"),
            std::string::npos)
      << r.errors;
  // A list that is not in the file (the default is used) has no index to set.
  r = read("", {"obstacles.0.center=[5,6]"});
  EXPECT_NE(
      r.errors.find("obstacles.0.center: obstacles is not in the file, so it has no element 0"),
      std::string::npos)
      << r.errors;
  r = read(base, {"=1"});
  EXPECT_NE(r.errors.find("--set:1:1: --set: '=1' is not an override"), std::string::npos)
      << r.errors;
  r = read(base, {"filter.epsilon"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("KEY.PATH=VALUE"), std::string::npos) << r.errors;
  r = read(base, {"filter.epsilon=[1,"});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("filter.epsilon: the value '[1,' is not valid YAML"), std::string::npos)
      << r.errors;
}

TEST(ScenarioReader, DuplicateKeysAreErrors) {
  ReadOutcome r = read("filter: {type: hocbf}\nfilter: {type: bogus}\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find("filter: duplicate key at test.yaml:2:1"), std::string::npos) << r.errors;
  r = read("obstacles:\n  - {center: [5, 5], radius: 1, radius: 7}\n");
  EXPECT_NE(r.errors.find("obstacles.0.radius: duplicate key"), std::string::npos) << r.errors;
}

TEST(ScenarioReader, BadErrorComponentIsNotAlsoARepeat) {
  const ReadOutcome r = read("filter: {error_components: [0, 7]}\n");
  EXPECT_NE(r.errors.find("filter.error_components.1: out of range"), std::string::npos)
      << r.errors;
  EXPECT_EQ(r.errors.find("repeated"), std::string::npos) << r.errors;
}

TEST(ScenarioReader, SizesThatCannotBeHeldAreRefusedAtValidation) {
  ReadOutcome r = read("simulation: {duration: 1.0e7, control_period: 1.0e-3}\n");
  EXPECT_NE(r.errors.find("simulation.duration: more than 10^7 control steps"), std::string::npos)
      << r.errors;
  r = read("bound_map: {x: [0, 20, 100000], y: [0, 20, 100000]}\n");
  EXPECT_NE(r.errors.find("bound_map.x: more than 10^7 cells"), std::string::npos) << r.errors;
}

TEST(ScenarioReader, AFilterNeedsAnObstacle) {
  ReadOutcome r = read("obstacles: []\nfilter: {type: hocbf}\n");
  EXPECT_NE(r.errors.find("obstacles: empty, so the safety filter has no barrier"),
            std::string::npos)
      << r.errors;
  EXPECT_TRUE(read("obstacles: []\nfilter: {type: none}\n").ok);
}

TEST(Document, OneDocumentWithoutAliases) {
  try {
    YamlDocument::from_string("filter: {type: hocbf}\n---\nfilter: {type: bogus}\n", "two.yaml");
    FAIL() << "a second document was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two.yaml:2:1: (document): a second YAML document"),
              std::string::npos)
        << e.what();
  }
  try {
    YamlDocument::from_string("obstacles:\n  - &o {center: [5, 5], radius: 1}\n  - *o\n",
                              "alias.yaml");
    FAIL() << "an alias was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("alias.yaml:3:5: (document): YAML aliases are not supported"),
        std::string::npos)
        << e.what();
  }
}

TEST(Document, ADirectoryIsNotAScenario) {
  EXPECT_THROW(YamlDocument::from_file(HOCBF_SOURCE_DIR), InputError);
}

TEST(Document, MissingAndMalformedFilesAreInputErrors) {
  EXPECT_THROW(YamlDocument::from_file("/nonexistent/scenario.yaml"), InputError);
  try {
    YamlDocument::from_string("a: [1,\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:1:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hocbf::config
