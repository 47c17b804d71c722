// The estimation keys (sensing.measurements, sensing.attack, estimator.*,
// filter.epsilon: {from: covariance}) through the strict reader: every key
// read, the defaults, and each bad value refused at its FILE:LINE:COL
// (docs/estimation.md, README "Scenario keys").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hocbf/config/scenario_reader.hpp"
#include "hocbf/config/yaml_document.hpp"

namespace hocbf::config {
namespace {

struct EstimationReadOutcome {
  Scenario scenario;
  std::string errors;
  bool ok = false;
};

EstimationReadOutcome read_estimation(const std::string& text) {
  YamlDocument doc = YamlDocument::from_string(text, "test.yaml");
  Diagnostics diagnostics;
  EstimationReadOutcome out;
  out.scenario = read_scenario(doc, diagnostics);
  out.errors = format_errors(doc, diagnostics);
  out.ok = diagnostics.ok();
  return out;
}

TEST(EstimationKeys, ReadsEveryKey) {
  const EstimationReadOutcome r = read_estimation(R"(
initial_state: {x: 0, y: 10, v: 2.5, theta: 0}
sensing:
  seed: 4
  measurements:
    - {type: position, noise_std: [0.1, 0.2]}
    - {type: range_bearing, landmarks: [[0, 0], [5, 5]], noise_std: [0.3, 0.01], every: 2}
    - {type: heading, noise_std: 0.02, every: 3}
    - {type: speed, noise_std: 0.05}
  attack: {measurement: 0, direction: [0, -2], magnitude: 1.5, false_alarm_rate: 0.05, start: 2}
estimator:
  type: ukf
  initial_mean: {x: 0.5}
  initial_std: {x: 0.2, theta: 0.05}
  draw_initial_error: true
  process_noise_std: {v: 0.01}
  false_alarm_rate: 0.02
  ukf: {alpha: 0.5, beta: 2, kappa: 1}
filter: {type: ho-mr-cbf, epsilon: {from: covariance, sigma: 2}}
)");
  ASSERT_TRUE(r.ok) << r.errors;
  const Scenario& s = r.scenario;
  ASSERT_EQ(s.sensing.measurements.size(), 4u);
  const auto& rb = s.sensing.measurements[1];
  EXPECT_EQ(rb.kind, sensing::MeasurementKind::kRangeBearing);
  EXPECT_EQ(rb.states, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(rb.noise_std, (std::vector<double>{0.3, 0.01, 0.3, 0.01}));
  EXPECT_EQ(rb.every, 2);
  EXPECT_EQ(s.sensing.measurements[2].states, std::vector<int>{3});
  EXPECT_EQ(s.sensing.measurements[3].states, std::vector<int>{2});
  EXPECT_TRUE(s.sensing.attack.enabled);
  EXPECT_EQ(s.sensing.attack.direction, (std::vector<double>{0, -2}));
  EXPECT_EQ(s.sensing.attack.start, 2.0);
  EXPECT_EQ(s.estimator.type, sensing::EstimatorType::kUkf);
  EXPECT_EQ(s.estimator.initial_mean, (std::vector<double>{0.5, 10, 2.5, 0}));
  EXPECT_EQ(s.estimator.initial_std, (std::vector<double>{0.2, 0.1, 0.1, 0.05}));
  EXPECT_EQ(s.estimator.process_noise_std, (std::vector<double>{0, 0, 0.01, 0}));
  EXPECT_TRUE(s.estimator.draw_initial_error);
  EXPECT_EQ(s.estimator.false_alarm_rate, 0.02);
  EXPECT_EQ(s.estimator.ukf_kappa, 1.0);
  EXPECT_TRUE(s.filter.epsilon_from_covariance);
  EXPECT_EQ(s.filter.epsilon_sigma, 2.0);
  EXPECT_NEAR(s.filter.epsilon, 2 * 0.2, 1e-15);  // the prior's: sigma * max std of [x, y]
}

TEST(EstimationKeys, DefaultIsNoEstimator) {
  const EstimationReadOutcome r = read_estimation("");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.scenario.estimator.type, sensing::EstimatorType::kNone);
  EXPECT_TRUE(r.scenario.sensing.measurements.empty());
  EXPECT_FALSE(r.scenario.sensing.attack.enabled);
  EXPECT_FALSE(r.scenario.filter.epsilon_from_covariance);
}

TEST(EstimationKeys, AccGapAndSpeed) {
  const EstimationReadOutcome r = read_estimation(R"(
model: {type: acc}
barriers: [{type: acc_headway}]
sensing: {measurements: [{type: gap, noise_std: 0.5}, {type: speed, noise_std: 0.1}]}
estimator: {type: ekf}
)");
  ASSERT_TRUE(r.ok) << r.errors;
  EXPECT_EQ(r.scenario.sensing.measurements[0].states, std::vector<int>{2});
  EXPECT_EQ(r.scenario.sensing.measurements[1].states, std::vector<int>{1});
}

struct BadEstimationCase {
  const char* name;
  const char* yaml;
  const char* expected_fragment;
};

class BadEstimationInput : public ::testing::TestWithParam<BadEstimationCase> {};

TEST_P(BadEstimationInput, IsRejectedWithKeyAndLocation) {
  const BadEstimationCase& c = GetParam();
  const EstimationReadOutcome r = read_estimation(c.yaml);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.errors.find(c.expected_fragment), std::string::npos)
      << "expected '" << c.expected_fragment << "' in:\n"
      << r.errors;
  EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 0) << r.errors;  // one line
}

INSTANTIATE_TEST_SUITE_P(
    Classes, BadEstimationInput,
    ::testing::Values(
        BadEstimationCase{
            "unknown_estimator", "estimator: {type: kalman}\n",
            "test.yaml:1:19: estimator.type: unknown value 'kalman' (one of none, ekf, ukf)"},
        BadEstimationCase{
            "estimator_without_measurements", "estimator: {type: ekf}\n",
            "test.yaml:1:19: estimator.type: an estimator needs sensing.measurements"},
        BadEstimationCase{"measurements_without_estimator",
                          "sensing: {measurements: [{type: position, noise_std: 0.1}]}\n",
                          "test.yaml:1:25: sensing.measurements: needs an estimator"},
        BadEstimationCase{
            "unknown_kind",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: gps, noise_std: 1}]}\n",
            "test.yaml:2:33: sensing.measurements.0.type: unknown value 'gps'"},
        BadEstimationCase{"noise_missing",
                          "estimator: {type: ekf}\nsensing: {measurements: [{type: position}]}\n",
                          "test.yaml:2:26: sensing.measurements.0.noise_std: missing"},
        BadEstimationCase{
            "noise_zero",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: 0}]}\n",
            "test.yaml:2:54: sensing.measurements.0.noise_std: out of range"},
        BadEstimationCase{
            "noise_length",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: [1, "
            "2, 3]}]}\n",
            "sensing.measurements.0.noise_std: expected a list of 2 numbers"},
        BadEstimationCase{
            "every_zero",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: 1, "
            "every: 0}]}\n",
            "test.yaml:2:64: sensing.measurements.0.every: out of range"},
        BadEstimationCase{
            "heading_on_double_integrator",
            "model: {type: double_integrator}\nestimator: {type: ekf}\n"
            "sensing: {measurements: [{type: heading, noise_std: 1}]}\n",
            "test.yaml:3:33: sensing.measurements.0.type: heading needs a heading state theta"},
        BadEstimationCase{
            "gap_on_unicycle",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: gap, noise_std: 1}]}\n",
            "sensing.measurements.0.type: gap needs a gap state z"},
        BadEstimationCase{
            "position_on_acc",
            "model: {type: acc}\nbarriers: [{type: acc_headway}]\nestimator: {type: ekf}\n"
            "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
            "sensing.measurements.0.type: position needs a planar position"},
        BadEstimationCase{
            "landmarks_missing",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: range_bearing, noise_std: "
            "1}]}\n",
            "sensing.measurements.0.landmarks: missing for range_bearing"},
        BadEstimationCase{
            "landmarks_elsewhere",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: 1, "
            "landmarks: [[0, 0]]}]}\n",
            "sensing.measurements.0.landmarks: does not apply to type position"},
        BadEstimationCase{
            "too_many_components",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: full_state, noise_std: 1}, "
            "{type: full_state, noise_std: 1}, {type: full_state, noise_std: 1}, "
            "{type: full_state, noise_std: 1}, {type: full_state, noise_std: 1}]}\n",
            "sensing.measurements: the measurements stack to 20 components"},
        BadEstimationCase{
            "attack_direction_zero",
            "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 1}]\n"
            "  attack: {direction: [0, 0], magnitude: 1}\n",
            "test.yaml:4:23: sensing.attack.direction: zero (or overflowing) direction"},
        BadEstimationCase{
            "attack_direction_length",
            "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 1}]\n"
            "  attack: {direction: [1], magnitude: 1}\n",
            "sensing.attack.direction: expected a list of 2 numbers"},
        BadEstimationCase{
            "attack_magnitude_missing",
            "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 1}]\n"
            "  attack: {direction: [1, 0]}\n",
            "sensing.attack.magnitude: missing"},
        BadEstimationCase{
            "attack_unknown_measurement",
            "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 1}]\n"
            "  attack: {measurement: 3, direction: [1, 0], magnitude: 1}\n",
            "test.yaml:4:25: sensing.attack.measurement: no measurement 3"},
        BadEstimationCase{
            "attack_rate_one",
            "estimator: {type: ekf}\nsensing:\n  measurements: [{type: position, noise_std: 1}]\n"
            "  attack: {direction: [1, 0], magnitude: 1, false_alarm_rate: 1}\n",
            "sensing.attack.false_alarm_rate: out of range, found '1' (a number in (0, 1) above "
            "2^-54 = 5.55e-17, so that 1 - rate < 1 "
            "in doubles)"},
        BadEstimationCase{"attack_without_estimator",
                          "sensing: {attack: {direction: [1, 0], magnitude: 1}}\n",
                          "test.yaml:1:19: sensing.attack: needs an estimator"},
        BadEstimationCase{"false_alarm_zero",
                          "estimator: {type: ekf, false_alarm_rate: 0}\n"
                          "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
                          "test.yaml:1:42: estimator.false_alarm_rate: out of range"},
        BadEstimationCase{"initial_std_zero",
                          "estimator: {type: ekf, initial_std: {v: 0}}\n"
                          "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
                          "test.yaml:1:41: estimator.initial_std.v: out of range"},
        BadEstimationCase{"initial_mean_unknown_state",
                          "estimator: {type: ekf, initial_mean: {q: 0}}\n"
                          "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
                          "estimator.initial_mean.q: unknown key"},
        BadEstimationCase{"process_noise_negative",
                          "estimator: {type: ekf, process_noise_std: {x: -1}}\n"
                          "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
                          "estimator.process_noise_std.x: out of range"},
        BadEstimationCase{"ukf_kappa",
                          "estimator: {type: ukf, ukf: {kappa: -4}}\n"
                          "sensing: {measurements: [{type: position, noise_std: 1}]}\n",
                          "estimator.ukf.kappa: alpha^2 (n + kappa) is not > 0"},
        BadEstimationCase{"eps_from_unknown", "filter: {type: ho-mr-cbf, epsilon: {from: truth}}\n",
                          "test.yaml:1:43: filter.epsilon.from: unknown value 'truth'"},
        BadEstimationCase{
            "eps_sigma_zero",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: 1}]}\n"
            "filter: {type: ho-mr-cbf, epsilon: {from: covariance, sigma: 0}}\n",
            "test.yaml:3:62: filter.epsilon.sigma: out of range"},
        BadEstimationCase{"eps_from_without_estimator",
                          "filter: {type: ho-mr-cbf, epsilon: {from: covariance}}\n",
                          "test.yaml:1:36: filter.epsilon: from: covariance needs an estimator"},
        BadEstimationCase{
            "eps_from_on_hocbf",
            "estimator: {type: ekf}\nsensing: {measurements: [{type: position, noise_std: 1}]}\n"
            "filter: {type: hocbf, epsilon: {from: covariance}}\n",
            "filter.epsilon: from: covariance applies to the robust filters"},
        BadEstimationCase{
            "eps_string", "filter: {epsilon: wide}\n",
            "test.yaml:1:19: filter.epsilon: expected a number, found 'wide' (a finite number "
            ">= 0, or {from: covariance, sigma: S})"}),
    [](const ::testing::TestParamInfo<BadEstimationCase>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace hocbf::config
