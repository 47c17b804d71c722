#pragma once
// The extended class-K functions alpha_1..alpha_m of the HOCBF chain (eq. 9).
//   linear: alpha_i(s) = p_i s              (the paper's penalty method)
//   power:  alpha_i(s) = p_i sign(s)|s|^k   (k >= 1, one exponent for every order)
// Written on the scalar type so the chain can differentiate through it.
#include <array>
#include <cstddef>
#include <vector>

#include "hocbf/math/dual.hpp"

namespace hocbf::barrier {

enum class ClassKType { kLinear, kPower };

/// filter.class_k.*
struct ClassKSettings {
  ClassKType type = ClassKType::kLinear;
  /// One penalty for every order (size 1) or one per order (size = relative degree).
  std::vector<double> penalty{1.5};
  double exponent = 1.0;  ///< power type only: alpha(s) = p s |s|^(exponent-1)
};

/// The deepest relative degree the chain is instantiated for.
inline constexpr int kMaxRelativeDegree = 4;

class ClassK {
 public:
  ClassK() { penalty_.fill(1.0); }
  /// From the scenario's filter.class_k. A single penalty applies to every
  /// order; a list gives one per order (extra orders repeat the last entry, but
  /// validate_filter requires the length to be 1 or m).
  explicit ClassK(const ClassKSettings& cfg) : type_(cfg.type), exponent_(cfg.exponent) {
    penalty_.fill(cfg.penalty.empty() ? 1.0 : cfg.penalty.back());
    for (std::size_t i = 0; i < cfg.penalty.size() && i < penalty_.size(); ++i) {
      penalty_[i] = cfg.penalty[i];
    }
  }
  static ClassK linear(std::array<double, kMaxRelativeDegree> penalty) {
    ClassK k;
    k.penalty_ = penalty;
    return k;
  }
  static ClassK power(std::array<double, kMaxRelativeDegree> penalty, double exponent) {
    ClassK k;
    k.type_ = ClassKType::kPower;
    k.penalty_ = penalty;
    k.exponent_ = exponent;
    return k;
  }

  /// alpha_order(s), order in 1..kMaxRelativeDegree.
  template <class S>
  S apply(int order, const S& s) const {
    const double p = penalty_[static_cast<std::size_t>(order - 1)];
    if (type_ == ClassKType::kLinear) return S(p) * s;
    return S(p) * signed_power(s, exponent_);
  }

  double penalty(int order) const { return penalty_[static_cast<std::size_t>(order - 1)]; }
  ClassKType type() const { return type_; }
  double exponent() const { return exponent_; }

 private:
  ClassKType type_ = ClassKType::kLinear;
  std::array<double, kMaxRelativeDegree> penalty_{};
  double exponent_ = 1.0;
};

}  // namespace hocbf::barrier
