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

struct FilterSettings {
  FilterType type = FilterType::kNone;
  barrier::ClassKSettings class_k;
  double epsilon = 0.0;  ///< the error bound the filter assumes (units of the error components)
  /// State components the measurement error touches (indices into the state).
  std::vector<int> error_components{0, 1};
  bool allow_unsafe_start = false;
  robust::LipschitzSettings lipschitz;
  OnInfeasible on_infeasible = OnInfeasible::kLeastViolation;
  FilterSolver solver = FilterSolver::kSlsqp;
  double tolerance = 1e-10;  ///< SLSQP tolerance on u
  int max_iterations = 200;
};

}  // namespace hocbf::filter
