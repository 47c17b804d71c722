#include "hocbf/sensing/estimator.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "hocbf/errors.hpp"
#include "hocbf/sensing/extended_kalman_filter.hpp"
#include "hocbf/sensing/random.hpp"
#include "hocbf/sensing/unscented_kalman_filter.hpp"

namespace hocbf::sensing {
namespace {

// The prior's error draws from a stream of its own (the seed xor a
// constant), so that the error model's sequence, seeded with sensing.seed
// itself, is the same with or without it.
constexpr std::uint64_t kPriorStream = 0x7072696f72000002ULL;

}  // namespace

Estimator::Estimator(const model::System& system, const MeasurementModel& measurements,
                     const EstimatorSettings& settings, const char* name)
    : system_(system),
      measurements_(measurements),
      name_(name),
      n_(system.state_dim()),
      q_diag_(StateVector::Zero(system.state_dim())),
      x_(StateVector::Zero(system.state_dim())),
      p_(StateMatrix::Identity(system.state_dim(), system.state_dim())) {
  for (std::size_t i = 0; i < settings.process_noise_std.size() && static_cast<int>(i) < n_; ++i) {
    const double q = settings.process_noise_std[i];
    q_diag_(static_cast<Eigen::Index>(i)) = q * q;
  }
}

void Estimator::reset(const StateVector& mean, const StateMatrix& covariance) {
  x_ = mean;
  p_ = covariance;
  step_ = -1;
}

void Estimator::residual(const MeasurementVector& z, MeasurementVector& residual) const {
  const Eigen::Index m = z.size();
  residual.resize(m);
  for (Eigen::Index r = 0; r < m; ++r) {
    const double d = z(r) - z_pred_(r);
    residual(r) = angles_(r) != 0.0 ? wrap_angle(d) : d;
    if (skipped_ > 0 && skip_(r) != 0.0) residual(r) = 0.0;
  }
}

MeasurementVector Estimator::without_skipped(const MeasurementVector& residual) const {
  MeasurementVector kept = residual;
  for (Eigen::Index r = 0; r < kept.size(); ++r)
    if (skip_(r) != 0.0) kept(r) = 0.0;
  return kept;
}

double Estimator::normalised_innovation_squared(const MeasurementVector& residual) const {
  if (skipped_ > 0) return s_factor_.matrixL().solve(without_skipped(residual)).squaredNorm();
  return s_factor_.matrixL().solve(residual).squaredNorm();
}

void Estimator::update(const MeasurementVector& residual, double t) {
  if (!residual.allFinite())
    fail("non-finite innovation (the measurement minus its prediction)", t);
  if (!std::isfinite(normalised_innovation_squared(residual))) {
    fail("the normalised innovation squared overflows (a measurement far outside its prediction)",
         t);
  }
  const StateVector mean = x_;
  const StateMatrix covariance = p_;
  try {
    // A skipped component's residual (e.g. an attack's bias added to it)
    // is not used: its column of K is 0 only in exact arithmetic.
    if (skipped_ > 0) {
      correct(without_skipped(residual), t);
    } else {
      correct(residual, t);
    }
  } catch (...) {
    x_ = mean;
    p_ = covariance;
    throw;
  }
}

void Estimator::fail(const std::string& what, double t) const {
  char when[64];
  std::snprintf(when, sizeof when, " at t = %.6g s", t);
  throw RuntimeFailure(std::string("estimator ") + name_ + ": " + what + when);
}

void Estimator::factor_innovation(double t) {
  if (!s_.allFinite()) fail("non-finite innovation covariance", t);
  s_factor_.compute(s_);
  if (s_factor_.info() != Eigen::Success) {
    fail("the innovation covariance is not positive definite (Cholesky failed)", t);
  }
}

void Estimator::settle(const char* stage, double t) {
  if (!x_.allFinite()) fail(std::string("non-finite state estimate after the ") + stage, t);
  if (!p_.allFinite()) fail(std::string("non-finite covariance after the ") + stage, t);
  for (int i = 0; i < n_; ++i) {
    if (!(p_(i, i) > 0.0)) {
      fail(
          std::string("covariance not positive definite after the ") + stage + " (a variance <= 0)",
          t);
    }
    for (int j = 0; j < i; ++j) {
      const double m = 0.5 * (p_(i, j) + p_(j, i));
      p_(i, j) = m;
      p_(j, i) = m;
    }
  }
}

bool Estimator::covariance_usable() {
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < i; ++j) {
      const double m = 0.5 * (p_(i, j) + p_(j, i));
      p_(i, j) = m;
      p_(j, i) = m;
    }
  }
  if (!p_.allFinite()) return false;
  for (int i = 0; i < n_; ++i)
    if (!(p_(i, i) > 0.0)) return false;
  return Eigen::LLT<StateMatrix>(p_).info() == Eigen::Success;
}

void Estimator::information_update(const StateMatrix& prior, const MeasurementJacobian& h,
                                   const MeasurementMatrix& r, double t) {
  const Eigen::LLT<StateMatrix> prior_factor(prior);
  const Eigen::LLT<MeasurementMatrix> r_factor(r);
  if (prior_factor.info() != Eigen::Success || r_factor.info() != Eigen::Success) {
    fail("covariance not positive definite after the update (and no information form)", t);
  }
  const StateMatrix identity = StateMatrix::Identity(n_, n_);
  StateMatrix information = prior_factor.solve(identity);
  const MeasurementJacobian r_inv_h = r_factor.solve(h);
  information += h.transpose() * r_inv_h;
  information = (0.5 * (information + information.transpose())).eval();
  const Eigen::LLT<StateMatrix> information_factor(information);
  if (!information.allFinite() || information_factor.info() != Eigen::Success) {
    fail("covariance not positive definite after the update, in information form too", t);
  }
  p_ = information_factor.solve(identity);
}

void Estimator::keep_positive_definite(const char* stage, double t) {
  if (Eigen::LLT<StateMatrix>(p_).info() == Eigen::Success) return;
  const StateVector variances = p_.diagonal();
  for (double fraction = 1e-15; fraction <= 1.5e-10; fraction *= 10.0) {
    StateMatrix inflated = p_;
    inflated.diagonal() += fraction * variances;
    if (Eigen::LLT<StateMatrix>(inflated).info() == Eigen::Success) {
      p_ = inflated;
      return;
    }
  }
  fail(std::string("covariance not positive definite after the ") + stage + " (Cholesky failed)",
       t);
}

std::unique_ptr<Estimator> make_estimator(const model::System& system,
                                          const MeasurementModel& measurements,
                                          const EstimatorSettings& settings) {
  switch (settings.type) {
    case EstimatorType::kEkf:
      return std::make_unique<ExtendedKalmanFilter>(system, measurements, settings);
    case EstimatorType::kUkf:
      return std::make_unique<UnscentedKalmanFilter>(system, measurements, settings);
    case EstimatorType::kNone:
      break;
  }
  throw std::invalid_argument("make_estimator: estimator.type none has no estimator");
}

Prior run_prior(const EstimatorSettings& settings, const StateVector& initial_state,
                std::uint64_t seed) {
  const int n = static_cast<int>(initial_state.size());
  Prior prior{initial_state, StateMatrix::Zero(n, n)};
  const auto& mean = settings.initial_mean;
  for (int i = 0; i < n && i < static_cast<int>(mean.size()); ++i) {
    prior.mean(i) = mean[static_cast<std::size_t>(i)];
  }
  const auto& sd = settings.initial_std;
  for (int i = 0; i < n; ++i) {
    const double s = i < static_cast<int>(sd.size()) ? sd[static_cast<std::size_t>(i)] : 0.1;
    prior.covariance(i, i) = s * s;
  }
  if (settings.draw_initial_error) {
    std::mt19937_64 prior_engine(seed ^ kPriorStream);
    for (int i = 0; i < n; ++i) {
      prior.mean(i) += std::sqrt(prior.covariance(i, i)) * standard_normal(prior_engine);
    }
  }
  return prior;
}

}  // namespace hocbf::sensing
