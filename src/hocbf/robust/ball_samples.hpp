#pragma once
// A fixed, deterministic set of points of the closed unit ball in 1..4
// dimensions (the error components): the centre, then alternately a Halton
// point inside the ball and a Halton direction on the sphere, where the
// gradient norms of the barrier terms usually peak. Being fixed, two runs (and
// two machines) sample the same errors.
#include <Eigen/Core>
#include <vector>

namespace hocbf::robust {

class BallSamples {
 public:
  /// dim in 1..4, count >= 1.
  BallSamples(int dim, int count);
  int dim() const { return dim_; }
  /// Unit-ball points; entries beyond dim are 0.
  const std::vector<Eigen::Vector4d>& points() const { return points_; }

 private:
  int dim_;
  std::vector<Eigen::Vector4d> points_;
};

}  // namespace hocbf::robust
