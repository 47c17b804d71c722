#pragma once
// The chi-squared distribution's CDF and quantile, for the detector's
// threshold (an alarm when the normalised innovation squared exceeds the
// quantile of 1 - false-alarm rate) and the stealthy attacker's.
namespace hocbf::sensing {

/// P(X <= x) for X chi-squared with DOF >= 1 degrees of freedom: the
/// regularised lower incomplete gamma P(dof / 2, x / 2), by its series below
/// x / 2 < dof / 2 + 1 and its continued fraction above (relative error ~1e-15).
double chi_squared_cdf(double x, int dof);

/// The x with chi_squared_cdf(x, dof) = p, 0 < p < 1, by bisection to the
/// spacing of doubles.
double chi_squared_quantile(double p, int dof);

}  // namespace hocbf::sensing
