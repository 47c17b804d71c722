#pragma once
// Central differences on the unicycle for the tests of a time-varying chain:
// along the drift with time advancing with it, (f, 1), and along the columns
// of g with time held. They are the independent references the chain's
// psi_1, Lf^2 h and Lg Lf h are compared with.
#include <Eigen/Core>

#include "hocbf/model/unicycle.hpp"

namespace hocbf::testing {

/// d/ds fn(x + s f(x), t + s) at s = 0, by a central difference of step S.
template <class Fn>
double along_unicycle_drift(const Fn& fn, const Eigen::Vector4d& x, double t, double s) {
  const Eigen::Vector4d f = model::Unicycle::drift<double>(x);
  return (fn(Eigen::Vector4d(x + s * f), t + s) - fn(Eigen::Vector4d(x - s * f), t - s)) / (2 * s);
}

/// d/ds fn(x + s g_j(x), t) at s = 0 for each input j, by central differences of step S.
template <class Fn>
Eigen::Vector2d along_unicycle_inputs(const Fn& fn, const Eigen::Vector4d& x, double t, double s) {
  Eigen::Vector2d d;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector4d gj = model::Unicycle::input_matrix<double>(x).col(j);
    d(j) = (fn(Eigen::Vector4d(x + s * gj), t) - fn(Eigen::Vector4d(x - s * gj), t)) / (2 * s);
  }
  return d;
}

}  // namespace hocbf::testing
