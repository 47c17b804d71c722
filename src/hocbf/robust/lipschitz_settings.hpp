#pragma once
// filter.lipschitz.*: where the robust filters' Lipschitz constants come from.
namespace hocbf::robust {

enum class LipschitzMode { kAnalytic, kManual, kSampled };

struct LipschitzSettings {
  LipschitzMode mode = LipschitzMode::kAnalytic;
  double l_sum = 0.0;          ///< manual: L_sum
  double l_g = 0.0;            ///< manual: L[Lg Lf^{m-1} h]
  int samples = 64;            ///< sampled: samples of the eps-ball per evaluation
  double safety_factor = 1.2;  ///< sampled: multiplies the largest sampled gradient norm
};

}  // namespace hocbf::robust
