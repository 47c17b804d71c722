// The estimators at the edges of double precision (issue 22): measurements
// far more precise than the prior (A10), a measurement that overflows the
// update (A11), and a range-bearing landmark at the estimate (A9).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hocbf/errors.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sensing/estimator.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sim/closed_loop.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::sensing {
namespace {

std::string example(const std::string& name) {
  return std::string(HOCBF_SOURCE_DIR) + "/configs/examples/" + name;
}

const model::System& point_mass() {
  static const model::SystemModel<model::DoubleIntegrator> system(std::vector<double>{});
  return system;
}

MeasurementSpec position_spec(double noise) {
  MeasurementSpec position;
  position.kind = MeasurementKind::kPosition;
  position.states = {0, 1};
  position.noise_std = {noise, noise};
  return position;
}

// A10. With a diagonal prior and the position measured, the Kalman update
// decouples: the posterior variance of x is P R / (P + R) exactly, the mean
// moves by P / (P + R) of the residual, v and its variance do not change.
// With R = 1e-18 against P = 0.01 (the standard form subtracts two numbers
// equal to 1e-16 of each other) the standard form lost positive definiteness
// (the UKF failed at noise_std 1e-9; the EKF's Joseph form at 1e-20).
TEST(EstimatorNumerics, PreciseMeasurementsKeepAPositiveDefiniteCovariance) {
  for (EstimatorType type : {EstimatorType::kEkf, EstimatorType::kUkf}) {
    for (double noise : {1e-9, 1e-7, 1e-6}) {
      SCOPED_TRACE(std::string(type == EstimatorType::kEkf ? "ekf" : "ukf") + ", noise_std " +
                   std::to_string(noise));
      const MeasurementModel measurements({position_spec(noise)}, 4);
      EstimatorSettings settings;
      settings.type = type;
      const auto estimator = make_estimator(point_mass(), measurements, settings);
      const double p0 = 0.01, r = noise * noise;
      const StateVector mean = (StateVector(4) << 10.0, -3.0, 1.0, 0.5).finished();
      estimator->reset(mean, StateMatrix::Identity(4, 4) * p0);
      estimator->predict_measurement(0, 0.0);
      MeasurementVector residual(2);
      residual << 0.05, -0.02;
      ASSERT_NO_THROW(estimator->update(residual, 0.0));
      const StateMatrix& p = estimator->covariance();
      const double expected_variance = p0 * r / (p0 + r);
      // The standard form (kept where it stays positive definite) is
      // accurate to the rounding of p0; at 1e-9 only the fallback stands,
      // and it is accurate relative to the posterior variance itself.
      const double tolerance = 1e-6 * expected_variance + (noise > 1e-9 ? 1e-14 * p0 : 0.0);
      EXPECT_GT(p(0, 0), 0.0);
      EXPECT_NEAR(p(0, 0), expected_variance, tolerance);
      EXPECT_NEAR(p(1, 1), expected_variance, tolerance);
      EXPECT_NEAR(p(2, 2), p0, 1e-12);
      EXPECT_NEAR(p(0, 1), 0.0, tolerance);
      EXPECT_EQ(Eigen::LLT<StateMatrix>(p).info(), Eigen::Success);
      const double gain = p0 / (p0 + r);
      EXPECT_NEAR(estimator->mean()(0), 10.0 + gain * 0.05, 1e-12);
      EXPECT_NEAR(estimator->mean()(1), -3.0 - gain * 0.02, 1e-12);
      // The belief goes on: predictions and updates for a second.
      for (int k = 1; k <= 20; ++k) {
        ASSERT_NO_THROW(estimator->predict(InputVector::Zero(2), 0.05, 0.05 * k)) << k;
        estimator->predict_measurement(k, 0.05 * k);
        MeasurementVector zero = MeasurementVector::Zero(2);
        ASSERT_NO_THROW(estimator->update(zero, 0.05 * k)) << k;
        EXPECT_EQ(Eigen::LLT<StateMatrix>(estimator->covariance()).info(), Eigen::Success);
      }
    }
  }
}

// The runs: the EKF and UKF of configs/examples/estimation_ekf.yaml
// (the unicycle, its position measured) with noise_std 1e-9 finish, and the
// landmarks' example too.
TEST(EstimatorNumerics, PreciseSensorRunsFinish) {
  for (const char* file : {"estimation_ekf.yaml", "estimation_landmarks.yaml"}) {
    for (const char* type : {"ekf", "ukf"}) {
      for (const char* noise : {"1e-9", "1e-8"}) {
        SCOPED_TRACE(std::string(file) + " " + type + " " + noise);
        const sim::LoadedScenario loaded = sim::load_scenario(
            example(file),
            {std::string("estimator.type=") + type,
             std::string("sensing.measurements.0.noise_std=") + noise, "simulation.duration=3"});
        sim::ClosedLoop loop(loaded.scenario);
        sim::RunSummary s;
        ASSERT_NO_THROW(s = loop.run().summary);
        EXPECT_EQ(s.steps, 60);
        EXPECT_TRUE(std::isfinite(s.estimation.mean_nees));
      }
    }
  }
}

// What no update in double precision represents is refused by the reader at
// its key (exit 2): the noise_std 1e-160 and 1e200, initial_std
// 1e-300, ukf.beta 1e300, process noise beyond 1e6.
TEST(EstimatorNumerics, TheReaderBoundsWhatTheCovarianceCannotHold) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sensing.measurements.0.noise_std=1e-160", "sensing.measurements.0.noise_std"},
      {"sensing.measurements.0.noise_std=1e-10", "sensing.measurements.0.noise_std"},
      {"sensing.measurements.0.noise_std=1e200", "sensing.measurements.0.noise_std"},
      {"sensing.measurements.0.noise_std=[0.1, 1e-12]", "sensing.measurements.0.noise_std.1"},
      {"estimator.initial_std.x=1e-300", "estimator.initial_std.x"},
      {"estimator.initial_std.v=1e7", "estimator.initial_std.v"},
      {"estimator.ukf.beta=1e300", "estimator.ukf.beta"},
      {"estimator.process_noise_std.y=2e6", "estimator.process_noise_std.y"},
  };
  for (const auto& [set, key] : cases) {
    SCOPED_TRACE(set);
    try {
      sim::load_scenario(example("estimation_ekf.yaml"), {set});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(key + ": out of range"), std::string::npos) << what;
    }
  }
  // The bounds themselves are accepted.
  for (const char* set :
       {"sensing.measurements.0.noise_std=1e-9", "sensing.measurements.0.noise_std=1e6",
        "estimator.initial_std.x=1e-9", "estimator.ukf.beta=1e6",
        "estimator.process_noise_std.x=1e6", "estimator.process_noise_std.x=0"}) {
    SCOPED_TRACE(set);
    EXPECT_NO_THROW(sim::load_scenario(example("estimation_ekf.yaml"), {set}));
  }
}

// A11. A measurement of 1e308 gave a finite residual whose normalised
// innovation squared overflowed (NaN: no alarm) and a mean of 1e306,
// accepted. Now the update is refused with a RuntimeFailure and the belief
// is kept bit for bit; so is a non-finite residual.
TEST(EstimatorNumerics, AnOverflowingMeasurementIsRefusedAndTheBeliefKept) {
  for (EstimatorType type : {EstimatorType::kEkf, EstimatorType::kUkf}) {
    SCOPED_TRACE(type == EstimatorType::kEkf ? "ekf" : "ukf");
    const MeasurementModel measurements({position_spec(0.1)}, 4);
    EstimatorSettings settings;
    settings.type = type;
    const auto estimator = make_estimator(point_mass(), measurements, settings);
    StateMatrix p0 = StateMatrix::Identity(4, 4) * 0.01;
    p0(0, 2) = p0(2, 0) = 0.002;
    const StateVector mean = (StateVector(4) << 0.0, 10.0, 1.0, 0.5).finished();
    estimator->reset(mean, p0);
    for (const auto& z : {std::vector<double>{1e308, 10.0}, std::vector<double>{-1e300, 1e300},
                          std::vector<double>{NAN, 10.0}, std::vector<double>{0.0, INFINITY}}) {
      SCOPED_TRACE(std::to_string(z[0]) + ", " + std::to_string(z[1]));
      estimator->predict_measurement(0, 0.0);
      MeasurementVector zv(2);
      zv << z[0], z[1];
      MeasurementVector residual;
      estimator->residual(zv, residual);
      try {
        estimator->update(residual, 0.0);
        ADD_FAILURE() << "accepted: mean " << estimator->mean().transpose();
      } catch (const RuntimeFailure& e) {
        EXPECT_NE(std::string(e.what()).find("estimator "), std::string::npos) << e.what();
      }
      EXPECT_EQ(estimator->mean(), mean);
      EXPECT_EQ(estimator->covariance(), p0);
    }
    // And an ordinary measurement after them is taken as usual.
    estimator->predict_measurement(0, 0.0);
    MeasurementVector residual(2);
    residual << 0.1, -0.1;
    ASSERT_NO_THROW(estimator->update(residual, 0.0));
    EXPECT_NE(estimator->mean(), mean);
    EXPECT_TRUE(estimator->mean().allFinite());
  }
}

// The same through a run (the command line's exit 1): a position bias of
// 1e308 makes the first reading overflow the detector's statistic.
TEST(EstimatorNumerics, AnOverflowingReadingStopsTheRunWithAMessage) {
  const sim::LoadedScenario loaded =
      sim::load_scenario(example("estimation_ekf.yaml"),
                         {"sensing.error={type: constant_bias, bias: {x: 1e308, y: 0}}"});
  sim::ClosedLoop loop(loaded.scenario);
  try {
    loop.run();
    ADD_FAILURE() << "the run finished";
  } catch (const RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              "estimator ekf: the normalised innovation squared overflows (a measurement far "
              "outside its prediction) at t = 0 s");
  }
}

// A9. A range-bearing landmark at the estimate: atan2 has no derivative
// there (the EKF stopped with "non-finite measurement Jacobian"). Its
// bearing is skipped at that step: no row of H, no effect on the belief, not
// counted by the detector; the range stays.
MeasurementSpec landmarks_spec(std::vector<Vec2> landmarks) {
  MeasurementSpec m;
  m.kind = MeasurementKind::kRangeBearing;
  m.states = {0, 1, 3};
  m.landmarks = std::move(landmarks);
  for (std::size_t l = 0; l < m.landmarks.size(); ++l) {
    m.noise_std.push_back(0.1);
    m.noise_std.push_back(0.01);
  }
  return m;
}

TEST(EstimatorNumerics, TheBearingOfALandmarkAtTheEstimateIsSkipped) {
  const MeasurementModel measurements({landmarks_spec({{0.0, 10.0}, {20.0, 20.0}})}, 4);
  MeasurementVector mask;
  const StateVector at = (StateVector(4) << 0.0, 10.0, 2.5, 0.0).finished();
  EXPECT_EQ(measurements.skip_mask(0, at, mask), 1);
  EXPECT_EQ(mask, (MeasurementVector(4) << 0.0, 1.0, 0.0, 0.0).finished());
  StateVector near = at;
  near(0) = 5e-10;  // within kBearingMinRange = 1e-9 m
  EXPECT_EQ(measurements.skip_mask(0, near, mask), 1);
  near(0) = 2e-9;
  EXPECT_EQ(measurements.skip_mask(0, near, mask), 0);
  // The Jacobian at the landmark is finite (the range's row 0 there).
  MeasurementVector z;
  MeasurementJacobian h;
  measurements.evaluate(0, at, z, h);
  EXPECT_TRUE(h.allFinite());
  EXPECT_TRUE(h.row(0).isZero());

  const model::SystemModel<model::Unicycle> unicycle(std::vector<double>{});
  for (EstimatorType type : {EstimatorType::kEkf, EstimatorType::kUkf}) {
    SCOPED_TRACE(type == EstimatorType::kEkf ? "ekf" : "ukf");
    EstimatorSettings settings;
    settings.type = type;
    const auto estimator = make_estimator(unicycle, measurements, settings);
    const StateMatrix p0 = StateMatrix::Identity(4, 4) * 0.01;
    // Two readings that differ only in the skipped bearing give the same belief.
    StateVector means[2];
    double nis[2];
    for (int i = 0; i < 2; ++i) {
      estimator->reset(at, p0);
      ASSERT_NO_THROW(estimator->predict_measurement(0, 0.0));
      EXPECT_EQ(estimator->skipped_count(), 1);
      EXPECT_EQ(estimator->degrees_of_freedom(), 3);
      MeasurementVector reading = estimator->predicted_measurement();
      reading(0) += 0.05;                 // the range
      reading(1) += i == 0 ? 0.5 : -2.0;  // the skipped bearing
      reading(2) -= 0.1;
      reading(3) += 0.01;
      MeasurementVector residual;
      estimator->residual(reading, residual);
      EXPECT_EQ(residual(1), 0.0);
      nis[i] = estimator->normalised_innovation_squared(residual);
      ASSERT_NO_THROW(estimator->update(residual, 0.0));
      means[i] = estimator->mean();
      EXPECT_TRUE(means[i].allFinite());
      EXPECT_EQ(Eigen::LLT<StateMatrix>(estimator->covariance()).info(), Eigen::Success);
    }
    EXPECT_EQ(means[0], means[1]);
    EXPECT_EQ(nis[0], nis[1]);
    EXPECT_NE(means[0], at);  // the range and the other landmark were used
  }
}

// The run: estimation_landmarks.yaml with its one landmark at the
// start (the estimate starts there: no initial error drawn).
TEST(EstimatorNumerics, ALandmarkAtTheStartRunFinishes) {
  for (const char* type : {"ekf", "ukf"}) {
    SCOPED_TRACE(type);
    const sim::LoadedScenario loaded = sim::load_scenario(
        example("estimation_landmarks.yaml"),
        {std::string("estimator.type=") + type, "estimator.draw_initial_error=false",
         "sensing.measurements.0.landmarks=[[0, 10]]"});
    sim::ClosedLoop loop(loaded.scenario);
    sim::RunResult r;
    ASSERT_NO_THROW(r = loop.run());
    EXPECT_EQ(r.summary.steps, 240);
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_TRUE(r.trajectory.back().x_hat.allFinite());
  }
}

}  // namespace
}  // namespace hocbf::sensing
