#pragma once
// The input box lo <= u <= hi, one pair per input (input_bounds.<input>).
#include "hocbf/types.hpp"

namespace hocbf::model {

struct InputBounds {
  /// The unicycle's box of the paper: |a| <= 5 m/s^2, |omega| <= 1 rad/s.
  InputVector lo = (InputVector(2) << -5.0, -1.0).finished();
  InputVector hi = (InputVector(2) << 5.0, 1.0).finished();

  InputVector clip(const InputVector& u) const { return u.cwiseMax(lo).cwiseMin(hi); }
  bool contains(const InputVector& u) const {
    return u.size() == lo.size() && (u.array() >= lo.array()).all() &&
           (u.array() <= hi.array()).all();
  }
};

}  // namespace hocbf::model
