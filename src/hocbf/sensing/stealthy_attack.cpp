#include "hocbf/sensing/stealthy_attack.hpp"

#include <algorithm>
#include <cmath>

#include "hocbf/sensing/chi_squared.hpp"

namespace hocbf::sensing {

StealthyAttack::StealthyAttack(const AttackSettings& settings, const MeasurementModel& measurements,
                               double detector_rate)
    : settings_(settings), measurements_(measurements) {
  const double rate = settings.false_alarm_rate > 0.0 ? settings.false_alarm_rate : detector_rate;
  for (int m = 1; m <= kMaxMeasurementDim; ++m) {
    thresholds_[static_cast<std::size_t>(m)] = chi_squared_quantile(1.0 - rate, m);
  }
  double norm_sq = 0.0;
  for (double c : settings_.direction) norm_sq += c * c;
  const double norm = std::sqrt(norm_sq);  // the reader refuses a zero direction
  for (double& c : settings_.direction) c /= norm;
}

double StealthyAttack::bias(int step, double t, const MeasurementVector& r0,
                            const Eigen::LLT<MeasurementMatrix>& s_factor,
                            MeasurementVector& b) const {
  const int m = static_cast<int>(r0.size());
  b.setZero(m);
  const int at = measurements_.offset(settings_.measurement, step);
  // 1e-9: a start written as a multiple of the period is reached at that step.
  if (at < 0 || t + 1e-9 < settings_.start || settings_.magnitude <= 0.0) return 0.0;
  MeasurementVector d = MeasurementVector::Zero(m);
  for (std::size_t j = 0; j < settings_.direction.size(); ++j) {
    d(at + static_cast<int>(j)) = settings_.direction[j];
  }
  // NIS(beta) = qa beta^2 + 2 qb beta + qc with whitened d and r0.
  const MeasurementVector wd = s_factor.matrixL().solve(d);
  const MeasurementVector wr = s_factor.matrixL().solve(r0);
  const double qa = wd.squaredNorm();
  const double qb = wd.dot(wr);
  const double qc = wr.squaredNorm();
  // Just under the threshold, so that round-off cannot lift the statistic over it.
  const double tau = threshold(m) * (1.0 - 1e-9);
  const double magnitude = settings_.magnitude;
  double beta = std::clamp(-qb / qa, 0.0, magnitude);  // the smallest statistic
  const double disc = qb * qb - qa * (qc - tau);
  if (disc >= 0.0) {
    const double root = std::sqrt(disc);
    const double hi = (-qb + root) / qa;  // NIS <= tau on [lo, hi]
    const double lo = (-qb - root) / qa;
    if (hi >= 0.0 && lo <= magnitude) beta = std::min(hi, magnitude);
  }
  b = beta * d;
  return beta;
}

}  // namespace hocbf::sensing
