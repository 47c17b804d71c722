// The estimators' pieces against independent references: the portable
// logarithm and normal draws, the chi-squared quantiles against closed forms
// and tables, the RK4 Jacobian and the measurement Jacobian against finite
// differences, and the EKF and the UKF on a linear system against the
// Kalman filter's closed form written out here (docs/estimation.md).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/unicycle.hpp"
#include "hocbf/sensing/chi_squared.hpp"
#include "hocbf/sensing/discrete_prediction.hpp"
#include "hocbf/sensing/estimator.hpp"
#include "hocbf/sensing/measurement_model.hpp"
#include "hocbf/sensing/random.hpp"

namespace hocbf::sensing {
namespace {

TEST(PortableLog, MatchesStdLogToTwoUlp) {
  std::mt19937_64 engine(5);
  for (int i = 0; i < 100000; ++i) {
    // values over many binades, and the unit interval the polar method uses
    const double x = i % 2 == 0
                         ? uniform01(engine) + 1e-300
                         : std::ldexp(1.0 + uniform01(engine), static_cast<int>(i % 600) - 300);
    const double ref = std::log(x);
    EXPECT_NEAR(portable_log(x), ref,
                2.0 * std::abs(ref) * std::numeric_limits<double>::epsilon() + 1e-300)
        << x;
  }
  EXPECT_EQ(portable_log(1.0), 0.0);
}

TEST(StandardNormal, MomentsAndTailsOfTheStandardNormal) {
  std::mt19937_64 engine(11);
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0, sum_4 = 0.0;
  int within_1 = 0, beyond_2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(engine);
    sum += z;
    sum_sq += z * z;
    sum_4 += z * z * z * z;
    within_1 += std::abs(z) <= 1.0;
    beyond_2 += std::abs(z) > 2.0;
  }
  // standard errors: mean 1/sqrt(n) = 0.0022, variance sqrt(2/n) = 0.0032
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.015);
  EXPECT_NEAR(sum_4 / n, 3.0, 0.08);
  EXPECT_NEAR(static_cast<double>(within_1) / n, 0.682689492, 0.005);
  EXPECT_NEAR(static_cast<double>(beyond_2) / n, 0.045500264, 0.0025);
}

TEST(StandardNormal, SameSeedSameDraws) {
  std::mt19937_64 a(3), b(3);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
}

TEST(ChiSquared, QuantilesMatchClosedFormsAndTables) {
  // dof 2: the exponential with mean 2, quantile -2 ln(1 - p)
  for (double p : {0.5, 0.9, 0.95, 0.99, 0.999}) {
    EXPECT_NEAR(chi_squared_quantile(p, 2), -2.0 * std::log(1.0 - p), 1e-12);
  }
  // dof 1: the square of a standard normal, CDF erf(sqrt(x / 2))
  for (double x : {0.1, 1.0, 3.841458820694124, 10.0}) {
    EXPECT_NEAR(chi_squared_cdf(x, 1), std::erf(std::sqrt(0.5 * x)), 1e-13);
  }
  // tables (SciPy 1.10's scipy.stats.chi2.ppf)
  EXPECT_NEAR(chi_squared_quantile(0.95, 1), 3.841458820694124, 1e-11);
  EXPECT_NEAR(chi_squared_quantile(0.99, 4), 13.276704135987622, 1e-10);
  EXPECT_NEAR(chi_squared_quantile(0.975, 80), 106.62856773166568, 1e-8);
  EXPECT_NEAR(chi_squared_quantile(0.025, 800), 723.5125932622869, 1e-7);
  EXPECT_NEAR(chi_squared_quantile(0.975, 800), 880.2753368931507, 1e-7);
  for (int dof = 1; dof <= 16; ++dof) {
    for (double p : {0.01, 0.5, 0.95, 0.99}) {
      EXPECT_NEAR(chi_squared_cdf(chi_squared_quantile(p, dof), dof), p, 1e-13) << dof;
    }
  }
}

template <class Sys>
void expect_jacobian_matches_finite_differences(const std::vector<double>& parameters,
                                                const StateVector& x, const InputVector& u) {
  const model::SystemModel<Sys> sys(parameters);
  const double dt = 0.05;
  StateMatrix f;
  const StateVector next = rk4_predict(sys, x, u, dt, f);
  EXPECT_EQ(next, rk4_predict(sys, x, u, dt));
  const int n = sys.state_dim();
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(x(c)));
    StateVector xp = x, xm = x;
    xp(c) += h;
    xm(c) -= h;
    const StateVector fd = (rk4_predict(sys, xp, u, dt) - rk4_predict(sys, xm, u, dt)) / (2.0 * h);
    for (int r = 0; r < n; ++r) EXPECT_NEAR(f(r, c), fd(r), 1e-8) << Sys::kType << " " << r << c;
  }
}

TEST(Rk4Prediction, JacobianMatchesFiniteDifferences) {
  StateVector x(4), xu(4);
  x << 1.0, -2.0, 0.7, 0.3;
  InputVector u(2);
  u << 0.4, -0.2;
  expect_jacobian_matches_finite_differences<model::Unicycle>({}, x, u);
  expect_jacobian_matches_finite_differences<model::DoubleIntegrator>({}, x, u);
}

TEST(Rk4Prediction, ExactForTheDoubleIntegrator) {
  // RK4 integrates a polynomial of degree <= 4 in t exactly: x+ = x + v dt + a dt^2 / 2.
  const model::SystemModel<model::DoubleIntegrator> sys(std::vector<double>{});
  StateVector x(4);
  x << 1.0, 2.0, -0.5, 0.25;
  InputVector u(2);
  u << 0.3, -0.7;
  const double dt = 0.1;
  const StateVector next = rk4_predict(sys, x, u, dt);
  EXPECT_NEAR(next(0), 1.0 - 0.5 * dt + 0.15 * dt * dt, 1e-15);
  EXPECT_NEAR(next(1), 2.0 + 0.25 * dt - 0.35 * dt * dt, 1e-15);
  EXPECT_NEAR(next(2), -0.5 + 0.3 * dt, 1e-15);
  EXPECT_NEAR(next(3), 0.25 - 0.7 * dt, 1e-15);
}

MeasurementSpec range_bearing(std::vector<Vec2> landmarks, int theta) {
  MeasurementSpec m;
  m.kind = MeasurementKind::kRangeBearing;
  m.states = {0, 1, theta};
  m.landmarks = std::move(landmarks);
  m.noise_std = std::vector<double>(2 * m.landmarks.size(), 0.1);
  return m;
}

TEST(MeasurementModel, JacobianMatchesFiniteDifferencesAndDueSteps) {
  MeasurementSpec position;
  position.states = {0, 1};
  position.noise_std = {0.1, 0.2};
  MeasurementSpec heading;
  heading.kind = MeasurementKind::kHeading;
  heading.states = {3};
  heading.every = 3;
  heading.noise_std = {0.01};
  const MeasurementModel model({position, range_bearing({{5.0, 1.0}, {-2.0, 7.0}}, 3), heading}, 4);
  EXPECT_EQ(model.due_dim(0), 7);
  EXPECT_EQ(model.due_dim(1), 6);
  EXPECT_EQ(model.offset(2, 3), 6);
  EXPECT_EQ(model.offset(2, 4), -1);
  StateVector x(4);
  x << 1.0, 2.0, 1.5, 0.4;
  MeasurementVector z;
  MeasurementJacobian h;
  model.evaluate(0, x, z, h);
  ASSERT_EQ(z.size(), 7);
  EXPECT_NEAR(z(2), std::hypot(4.0, -1.0), 1e-15);
  EXPECT_NEAR(z(3), std::atan2(-1.0, 4.0) - 0.4, 1e-15);
  EXPECT_EQ(z(6), 0.4);
  for (int c = 0; c < 4; ++c) {
    StateVector xp = x, xm = x;
    xp(c) += 1e-6;
    xm(c) -= 1e-6;
    MeasurementVector zp, zm;
    model.evaluate(0, xp, zp);
    model.evaluate(0, xm, zm);
    for (int r = 0; r < 7; ++r) EXPECT_NEAR(h(r, c), (zp(r) - zm(r)) / 2e-6, 1e-8) << r << c;
  }
  MeasurementVector sd, mask;
  model.noise_std(0, sd);
  model.angle_mask(0, mask);
  EXPECT_EQ(sd(1), 0.2);
  EXPECT_EQ(mask(3), 1.0);
  EXPECT_EQ(mask(2), 0.0);
  EXPECT_EQ(mask(6), 1.0);
  EXPECT_NEAR(wrap_angle(3.5), 3.5 - 2 * M_PI, 1e-15);
  EXPECT_EQ(wrap_angle(-M_PI), M_PI);
}

// The linear Kalman filter, written out for the double integrator with the
// position measured: F = [I dt I; 0 I], G = [dt^2/2 I; dt I], H = [I 0].
struct ClosedFormKalman {
  Eigen::Matrix4d p;
  Eigen::Vector4d x;
  double dt;
  Eigen::Vector4d q;
  Eigen::Vector2d r;
  void predict(const Eigen::Vector2d& u) {
    Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
    f(0, 2) = f(1, 3) = dt;
    Eigen::Matrix<double, 4, 2> g = Eigen::Matrix<double, 4, 2>::Zero();
    g(0, 0) = g(1, 1) = 0.5 * dt * dt;
    g(2, 0) = g(3, 1) = dt;
    x = f * x + g * u;
    p = f * p * f.transpose();
    p.diagonal() += q;
  }
  double update(const Eigen::Vector2d& z) {
    Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
    h(0, 0) = h(1, 1) = 1.0;
    const Eigen::Vector2d innovation = z - h * x;
    Eigen::Matrix2d s = h * p * h.transpose();
    s.diagonal() += r;
    const Eigen::Matrix<double, 4, 2> k = p * h.transpose() * s.inverse();
    x += k * innovation;
    p = (Eigen::Matrix4d::Identity() - k * h) * p;
    return innovation.dot(s.inverse() * innovation);
  }
};

void expect_matches_closed_form(EstimatorType type) {
  const model::SystemModel<model::DoubleIntegrator> sys(std::vector<double>{});
  MeasurementSpec position;
  position.states = {0, 1};
  position.every = 2;  // prediction-only steps in between
  position.noise_std = {0.1, 0.3};
  const MeasurementModel measurements({position}, 4);
  EstimatorSettings settings;
  settings.type = type;
  settings.process_noise_std = {0.01, 0.02, 0.05, 0.04};
  const auto estimator = make_estimator(sys, measurements, settings);
  ClosedFormKalman reference;
  reference.dt = 0.05;
  reference.x << 1.0, -1.0, 0.5, 2.0;
  reference.p << 0.3, 0.05, 0.01, 0.0, 0.05, 0.2, 0.0, 0.02, 0.01, 0.0, 0.4, 0.1, 0.0, 0.02, 0.1,
      0.5;
  reference.q << 1e-4, 4e-4, 25e-4, 16e-4;
  reference.r << 0.01, 0.09;
  estimator->reset(StateVector(reference.x), StateMatrix(reference.p));
  std::mt19937_64 engine(9);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d u(std::sin(0.1 * k), std::cos(0.07 * k));
    if (k > 0) {
      estimator->predict(InputVector(u), reference.dt, k * reference.dt);
      reference.predict(u);
    }
    if (measurements.due_dim(k) > 0) {
      const Eigen::Vector2d z(reference.x(0) + 0.1 * standard_normal(engine),
                              reference.x(1) + 0.3 * standard_normal(engine));
      estimator->predict_measurement(k, k * reference.dt);
      const MeasurementVector residual = MeasurementVector(z) - estimator->predicted_measurement();
      const double nis = estimator->innovation_factor().matrixL().solve(residual).squaredNorm();
      estimator->update(residual, k * reference.dt);
      EXPECT_NEAR(nis, reference.update(z), 1e-10);
    }
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(estimator->mean()(i), reference.x(i), 1e-10) << k;
      for (int j = 0; j < 4; ++j) {
        EXPECT_NEAR(estimator->covariance()(i, j), reference.p(i, j), 1e-10) << k << i << j;
      }
    }
  }
}

TEST(Estimators, EkfEqualsTheLinearKalmanFilter) {
  expect_matches_closed_form(EstimatorType::kEkf);
}
TEST(Estimators, UkfEqualsTheLinearKalmanFilter) {
  expect_matches_closed_form(EstimatorType::kUkf);
}

TEST(Estimators, CovarianceNotPositiveDefiniteIsARuntimeFailure) {
  const model::SystemModel<model::Unicycle> sys(std::vector<double>{});
  MeasurementSpec position;
  position.states = {0, 1};
  position.noise_std = {0.1, 0.1};
  const MeasurementModel measurements({position}, 4);
  EstimatorSettings settings;
  settings.type = EstimatorType::kUkf;
  const auto ukf = make_estimator(sys, measurements, settings);
  StateMatrix bad = StateMatrix::Identity(4, 4);
  bad(0, 1) = bad(1, 0) = 2.0;  // indefinite
  ukf->reset(StateVector::Zero(4), bad);
  try {
    ukf->predict(InputVector::Zero(2), 0.05, 0.05);
    FAIL() << "no failure";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("ukf: the covariance is not positive definite"),
              std::string::npos)
        << e.what();
  }
  settings.type = EstimatorType::kEkf;
  const auto ekf = make_estimator(sys, measurements, settings);
  StateVector nan_state = StateVector::Zero(4);
  nan_state(2) = std::numeric_limits<double>::quiet_NaN();
  ekf->reset(nan_state, StateMatrix::Identity(4, 4));
  EXPECT_THROW(ekf->predict(InputVector::Zero(2), 0.05, 0.05), RuntimeFailure);
}

}  // namespace
}  // namespace hocbf::sensing
