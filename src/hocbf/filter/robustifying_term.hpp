#pragma once
// The robustifying terms of the baseline filters issf, tissf, rcbf and trcbf
// (docs/baselines.md). Each is a number that depends on the estimate only
// (through G = Lg Lf^{m-1} h and psi_{m-1}), subtracted from the last HOCBF
// condition F + G u: the condition stays affine in u, so the filter's
// margin is F' + G u with F' = F - term, and every solver path (SLSQP, the
// exact projection, the KKT check, the fallbacks) applies unchanged.
//   issf:  ||G||^2 / eps_issf                      (Kolathaya and Ames, LCSS 2019)
//   tissf: ||G||^2 / eps(psi)                      (Alan et al., LCSS 2022)
//   rcbf:  k1 ||G|| + k2 ||G||^2
//   trcbf: (k1 ||G|| + k2 ||G||^2) / eps(psi)
// with eps(psi) = eps0 exp(beta psi), psi = psi_{m-1}(x_hat) (h itself for
// relative degree 1).
#include <algorithm>
#include <cmath>

#include "hocbf/filter/filter_settings.hpp"
#include "hocbf/filter/filter_types.hpp"

namespace hocbf::filter {

class RobustifyingTerm {
 public:
  /// 1 / eps(psi) = exp(-beta psi) / eps0 with the exponent capped here, so
  /// that an estimate far inside the unsafe set (psi << 0) gives a large
  /// finite term (an infeasible condition) rather than an overflow.
  static constexpr double kMaxExponent = 300.0;

  RobustifyingTerm() = default;
  explicit RobustifyingTerm(const FilterSettings& s) : term_(filter_type_info(s.type).term) {
    switch (term_) {
      case RobustTerm::kIssf:
        k2_ = 1.0 / s.issf.epsilon;
        break;
      case RobustTerm::kTissf:
        k2_ = 1.0;
        eps0_ = s.tissf.eps0;
        beta_ = s.tissf.beta;
        break;
      case RobustTerm::kRcbf:
        k1_ = s.rcbf.k1;
        k2_ = s.rcbf.k2;
        break;
      case RobustTerm::kTrcbf:
        k1_ = s.trcbf.k1;
        k2_ = s.trcbf.k2;
        eps0_ = s.trcbf.eps0;
        beta_ = s.trcbf.beta;
        break;
      case RobustTerm::kNone:
      case RobustTerm::kLipschitz:
        break;
    }
  }

  /// Whether the type subtracts anything from F.
  bool active() const { return term_ != RobustTerm::kNone && term_ != RobustTerm::kLipschitz; }

  /// The term at an estimate with ||G||^2 = g_norm2 and psi_{m-1} = psi.
  double operator()(double g_norm2, double psi) const {
    if (!active()) return 0.0;
    const double base = k1_ * std::sqrt(g_norm2) + k2_ * g_norm2;
    if (term_ == RobustTerm::kTissf || term_ == RobustTerm::kTrcbf) {
      const double exponent = std::min(-beta_ * psi, kMaxExponent);
      return base * std::exp(exponent) / eps0_;
    }
    return base;
  }

 private:
  RobustTerm term_ = RobustTerm::kNone;
  double k1_ = 0.0;    ///< multiplies ||G||
  double k2_ = 0.0;    ///< multiplies ||G||^2
  double eps0_ = 1.0;  ///< tunable types
  double beta_ = 0.0;
};

}  // namespace hocbf::filter
