#include "hocbf/sensing/estimation_pipeline.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "hocbf/errors.hpp"
#include "hocbf/sensing/chi_squared.hpp"

namespace hocbf::sensing {

EstimationPipeline::EstimationPipeline(const model::System& system, EstimationSetup setup)
    : system_(system), setup_(std::move(setup)) {
  error_ = make_sensing_model(setup_.sensing, setup_.barriers);
  if (setup_.estimator.type == EstimatorType::kNone) return;
  const int n = system_.state_dim();
  measurements_ = std::make_unique<MeasurementModel>(setup_.sensing.measurements, n);
  estimator_ = make_estimator(system_, *measurements_, setup_.estimator);
  for (int m = 1; m <= kMaxMeasurementDim; ++m) {
    thresholds_[static_cast<std::size_t>(m)] =
        chi_squared_quantile(1.0 - setup_.estimator.false_alarm_rate, m);
  }
  if (setup_.sensing.attack.enabled) {
    attack_ = std::make_unique<StealthyAttack>(setup_.sensing.attack, *measurements_,
                                               setup_.estimator.false_alarm_rate);
  }
  readings_ = std::make_unique<SensorReadings>(*error_, *measurements_, setup_.sensing.seed);
}

EstimationPipeline::~EstimationPipeline() = default;

void EstimationPipeline::reset() {
  error_->reset();
  if (!active()) return;
  readings_->reset();
  const Prior prior = run_prior(setup_.estimator, setup_.initial_state, setup_.sensing.seed);
  estimator_->reset(prior.mean, prior.covariance);
}

const EstimationStep& EstimationPipeline::step(int k, double t, const StateVector& x,
                                               const InputVector& u_prev, double dt) {
  if (!active()) {
    out_.x_hat = error_->measure(x);
    return out_;
  }
  if (k > 0) estimator_->predict(u_prev, dt, t);
  out_.measured = false;
  out_.nis = std::numeric_limits<double>::quiet_NaN();
  out_.dof = 0;
  out_.alarm = false;
  out_.attack_bias = 0.0;
  const int m = measurements_->due_dim(k);
  if (m > 0) {
    readings_->read(k, x, z_);
    estimator_->predict_measurement(k, t);
    estimator_->residual(z_, r_);
    const auto& factor = estimator_->innovation_factor();
    if (attack_) {
      out_.attack_bias = attack_->bias(k, t, r_, factor, bias_);
      r_ += bias_;
    }
    out_.nis = estimator_->normalised_innovation_squared(r_);
    out_.dof = estimator_->degrees_of_freedom();
    out_.alarm = out_.dof > 0 && out_.nis > threshold(out_.dof);
    out_.measured = true;
    estimator_->update(r_, t);
  }
  finish_step(x, t);
  return out_;
}

void EstimationPipeline::finish_step(const StateVector& x, double t) {
  const StateVector& mean = estimator_->mean();
  const StateMatrix& p = estimator_->covariance();
  out_.x_hat = mean;
  const Eigen::LLT<StateMatrix> factor(p);
  if (factor.info() != Eigen::Success) {
    throw RuntimeFailure(std::string("estimator ") + estimator_->name() +
                         ": the covariance is not positive definite at t = " + std::to_string(t) +
                         " s");
  }
  out_.nees = factor.matrixL().solve(StateVector(x - mean)).squaredNorm();
  const auto& c = setup_.error_components;
  const int dim = static_cast<int>(c.size());
  StateMatrix block(dim, dim);
  double trace = 0.0;
  for (int i = 0; i < dim; ++i) {
    for (int j = 0; j < dim; ++j) {
      block(i, j) = p(c[static_cast<std::size_t>(i)], c[static_cast<std::size_t>(j)]);
    }
    trace += block(i, i);
  }
  out_.cov_trace = trace;
  out_.eps = 0.0;
  if (setup_.eps_sigma > 0.0 && dim > 0) {
    double largest = block(0, 0);
    if (dim > 1) {
      const Eigen::SelfAdjointEigenSolver<StateMatrix> eig(block, Eigen::EigenvaluesOnly);
      largest = eig.eigenvalues().maxCoeff();
    }
    out_.eps = setup_.eps_sigma * std::sqrt(std::max(largest, 0.0));
  }
}

}  // namespace hocbf::sensing
