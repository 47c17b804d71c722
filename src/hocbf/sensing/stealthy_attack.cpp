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
  const int p = static_cast<int>(settings_.direction.size());
  MeasurementVector d(p);
  for (int j = 0; j < p; ++j) d(j) = settings_.direction[static_cast<std::size_t>(j)];
  // NIS(b) = (r0 + E b)^T S^-1 (r0 + E b) = b^T A b + 2 c^T b + k, E the
  // attacked block's columns: A = E^T S^-1 E, c = E^T S^-1 r0, k = r0^T S^-1 r0.
  MeasurementMatrix e = MeasurementMatrix::Zero(m, p);
  for (int j = 0; j < p; ++j) e(at + j, j) = 1.0;
  const MeasurementMatrix s_inv_e = s_factor.solve(e);
  const MeasurementMatrix a = s_inv_e.middleRows(at, p);
  const MeasurementVector s_inv_r0 = s_factor.solve(r0);
  const MeasurementVector c = s_inv_r0.segment(at, p);
  const Eigen::LLT<MeasurementMatrix> a_factor(a);
  // The bias of the smallest statistic, and the room left under the threshold
  // (just under it, so that round-off cannot lift the statistic over it).
  const MeasurementVector centre = -a_factor.solve(c);
  const double tau = threshold(m) * (1.0 - 1e-9);
  const double room = tau - r0.dot(s_inv_r0) - c.dot(centre);
  const double magnitude = settings_.magnitude;
  MeasurementVector chosen = centre;
  if (room > 0.0) {
    // Along the line centre + s w, w = A^-1 d, the progress d . b grows
    // fastest inside the ellipsoid NIS <= tau; its ends are s = +-s_end.
    const MeasurementVector w = a_factor.solve(d);
    const double dw = d.dot(w);
    const double s_end = std::sqrt(room / dw);
    // As far as the magnitude along d, hidden: if even the nearest end is
    // beyond it (the estimate has run past the bias), that end.
    const double s_cap = (magnitude - d.dot(centre)) / dw;
    chosen = centre + std::clamp(s_cap, -s_end, s_end) * w;
  }
  b.segment(at, p) = chosen;
  return d.dot(chosen);
}

}  // namespace hocbf::sensing
