#pragma once
// filter.*: the safety filter's type and settings (docs/filters.md).
#include <vector>

#include "hocbf/barrier/class_k.hpp"
#include "hocbf/filter/filter_types.hpp"
#include "hocbf/robust/lipschitz_settings.hpp"

namespace hocbf::filter {

enum class OnInfeasible { kLeastViolation, kPerformance, kBrake };

/// filter.solver: how the projection with an active condition is solved.
/// kSlsqp: NLopt SLSQP with the norm constraint, the design's default;
/// kExact: the exact active-set solve (exact_projection.hpp), for systems of
/// at most kExactMaxInputDim inputs. One input is exact either way.
enum class FilterSolver { kSlsqp, kExact };

/// The baselines' own parameters (docs/baselines.md). eps(psi) = eps0
/// exp(beta psi) for the tunable types.
struct IssfSettings {
  double epsilon = 1.0;  ///< eps_issf > 0
};
struct TunableIssfSettings {
  double eps0 = 1.0;  ///< > 0
  double beta = 1.0;  ///< >= 0
};
struct RcbfSettings {
  double k1 = 1.0;  ///< >= 0, multiplies ||G||
  double k2 = 0.0;  ///< >= 0, multiplies ||G||^2
};
struct TunableRcbfSettings {
  double k1 = 1.0;
  double k2 = 0.0;
  double eps0 = 1.0;
  double beta = 1.0;
};

struct FilterSettings {
  FilterType type = FilterType::kNone;
  barrier::ClassKSettings class_k;
  double epsilon = 0.0;  ///< the error bound the filter assumes (units of the error components)
  /// filter.epsilon: {from: covariance, sigma: S}: eps at each step is S times
  /// the square root of the largest eigenvalue of the estimator's covariance
  /// over error_components (set_epsilon each step; epsilon above is then the
  /// eps of the prior's covariance, used by the start checks).
  bool epsilon_from_covariance = false;
  double epsilon_sigma = 3.0;
  /// State components the measurement error touches (indices into the state).
  std::vector<int> error_components{0, 1};
  bool allow_unsafe_start = false;
  robust::LipschitzSettings lipschitz;
  OnInfeasible on_infeasible = OnInfeasible::kLeastViolation;
  FilterSolver solver = FilterSolver::kSlsqp;
  double tolerance = 1e-10;  ///< SLSQP tolerance on u
  int max_iterations = 200;
  IssfSettings issf;          ///< filter.issf.*
  TunableIssfSettings tissf;  ///< filter.tissf.*
  RcbfSettings rcbf;          ///< filter.rcbf.*
  TunableRcbfSettings trcbf;  ///< filter.trcbf.*
};

}  // namespace hocbf::filter
