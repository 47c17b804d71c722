#pragma once
// The stacked measurement function s(x) of the measurements due at a control
// step (sensing.measurements), its Jacobian ds/dx by dual numbers (the same
// forward-mode differentiation as the barriers'), the noise's standard
// deviations and which components are angles (their residuals are wrapped
// to (-pi, pi]). Built once per run; no allocation per call.
#include <Eigen/Core>
#include <vector>

#include "hocbf/sensing/measurement_settings.hpp"
#include "hocbf/types.hpp"

namespace hocbf::sensing {

using MeasurementVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMeasurementDim, 1>;
using MeasurementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                        kMaxMeasurementDim, kMaxMeasurementDim>;
using MeasurementJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                          kMaxMeasurementDim, kMaxStateDim>;

/// A range_bearing landmark closer than this (m) to the state's position has
/// no bearing the estimators can use: atan2 is undefined at the landmark and
/// its derivative grows as 1 / distance. Its bearing is skipped at that step
/// (docs/estimation.md); the range stays (its derivative is the unit vector,
/// 0 at the landmark itself).
inline constexpr double kBearingMinRange = 1e-9;

/// The number of components of one measurement block.
int measurement_dim(const MeasurementSpec& spec);

/// a - b for an angle, wrapped to (-pi, pi].
double wrap_angle(double a);

class MeasurementModel {
 public:
  /// SPECS must be valid for a system of STATE_DIM states (the reader checks).
  MeasurementModel(std::vector<MeasurementSpec> specs, int state_dim);

  int state_dim() const { return state_dim_; }
  int block_count() const { return static_cast<int>(specs_.size()); }
  const MeasurementSpec& block(int i) const { return specs_[static_cast<std::size_t>(i)]; }
  /// Whether block I is due at STEP.
  bool due(int i, int step) const;
  /// The stacked dimension of the blocks due at STEP (0: nothing measured).
  int due_dim(int step) const;
  /// Where block I starts in the stack of STEP (-1 when it is not due).
  int offset(int i, int step) const;

  /// s(x) of the blocks due at STEP, stacked in block order.
  void evaluate(int step, const StateVector& x, MeasurementVector& z) const;
  /// s(x) and its Jacobian H = ds/dx (due_dim x state_dim).
  void evaluate(int step, const StateVector& x, MeasurementVector& z, MeasurementJacobian& h) const;
  /// The noise's standard deviation of each component due at STEP.
  void noise_std(int step, MeasurementVector& sd) const;
  /// 1 for the components due at STEP that are angles, else 0.
  void angle_mask(int step, MeasurementVector& mask) const;
  /// 1 for the components due at STEP that an estimator at X skips (the
  /// bearings of landmarks within kBearingMinRange of X's position), else 0;
  /// returns how many.
  int skip_mask(int step, const StateVector& x, MeasurementVector& mask) const;

 private:
  std::vector<MeasurementSpec> specs_;
  int state_dim_;
};

}  // namespace hocbf::sensing
