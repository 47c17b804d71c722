#pragma once
// The box-constrained QP of one stage of box DDP:
//   min_d 1/2 d'H d + g'd   s.t. lower <= d <= upper   (lower <= 0 <= upper),
// H symmetric positive definite, d of the system's input dimension (1 to kMaxInputDim = 4).
// Solved exactly by enumerating the 3^m faces of the box: the minimiser of a
// strictly convex QP over a box lies in the relative interior of one face,
// where it is the unconstrained minimiser on that face's free coordinates; so
// the best feasible face minimiser is the global one. No iteration, no
// tolerance, no allocation (fixed maximum sizes).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

namespace hocbf::control {

template <int M>
struct BoxQpSolution {
  /// The minimiser (NaN when no face gave a finite value: a non-finite g).
  Eigen::Matrix<double, M, 1> d =
      Eigen::Matrix<double, M, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
  std::array<bool, M> free{};  ///< coordinate strictly inside its bounds' face
  bool ok = false;             ///< H was positive definite
};

/// Solves the stage QP by enumerating the faces. `free` marks the coordinates
/// of the chosen face that are not held at a bound (box DDP's feedback acts on
/// those only).
template <int M>
BoxQpSolution<M> solve_box_qp_by_faces(const Eigen::Matrix<double, M, M>& h,
                                       const Eigen::Matrix<double, M, 1>& g,
                                       const Eigen::Matrix<double, M, 1>& lower,
                                       const Eigen::Matrix<double, M, 1>& upper) {
  static_assert(M >= 1 && M <= 4, "box QP by face enumeration: 1 to 4 inputs (3^4 faces)");
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, M, M>;
  using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, M, 1>;
  BoxQpSolution<M> best;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> full(h);
  if (full.info() != Eigen::Success) return best;
  best.ok = true;
  // The unconstrained minimiser first: the common case, and exact when feasible.
  const Eigen::Matrix<double, M, 1> unconstrained = -full.solve(g);
  if ((unconstrained.array() >= lower.array()).all() &&
      (unconstrained.array() <= upper.array()).all()) {
    best.d = unconstrained;
    best.free.fill(true);
    return best;
  }
  double best_value = std::numeric_limits<double>::infinity();
  int faces = 1;
  for (int i = 0; i < M; ++i) faces *= 3;
  for (int face = 1; face < faces; ++face) {  // face 0 (all free) was tried above
    // Coordinate i: 0 free, 1 at lower, 2 at upper.
    std::array<int, M> role{};
    int code = face, n_free = 0;
    for (int i = 0; i < M; ++i) {
      role[i] = code % 3;
      code /= 3;
      n_free += role[i] == 0;
    }
    Eigen::Matrix<double, M, 1> d = Eigen::Matrix<double, M, 1>::Zero();
    for (int i = 0; i < M; ++i) {
      if (role[i] == 1) d(i) = lower(i);
      if (role[i] == 2) d(i) = upper(i);
    }
    if (n_free > 0) {
      Small hf(n_free, n_free);
      SmallVec rhs(n_free);
      std::array<int, M> index{};
      for (int i = 0, f = 0; i < M; ++i) {
        if (role[i] == 0) index[f++] = i;
      }
      for (int a = 0; a < n_free; ++a) {
        double r = -g(index[a]);
        for (int j = 0; j < M; ++j) {
          if (role[j] != 0) r -= h(index[a], j) * d(j);
        }
        rhs(a) = r;
        for (int b = 0; b < n_free; ++b) hf(a, b) = h(index[a], index[b]);
      }
      const SmallVec df = Eigen::LLT<Small>(hf).solve(rhs);
      bool feasible = true;
      for (int a = 0; a < n_free; ++a) {
        const int i = index[a];
        feasible = feasible && df(a) >= lower(i) && df(a) <= upper(i);
        d(i) = df(a);
      }
      if (!feasible) continue;
    }
    const double value = 0.5 * d.dot(h * d) + g.dot(d);
    if (value < best_value) {
      best_value = value;
      best.d = d;
      for (int i = 0; i < M; ++i) best.free[i] = role[i] == 0;
    }
  }
  return best;
}

/// The one-input QP min 1/2 h d^2 + g d on [lower, upper] in closed form,
/// with the arithmetic of solve_box_qp_by_faces<1> (so the same bits, which
/// BoxQp.OneInputClosedFormIsTheFaceEnumerationBitForBit checks): Eigen's
/// 1 x 1 LLT fails for h <= 0 (a NaN pivot passes), its solve divides by
/// l = sqrt(h) twice; then the lower face, then the upper one, the first of
/// equal values kept.
inline BoxQpSolution<1> solve_box_qp_one_input(double h, double g, double lower, double upper) {
  BoxQpSolution<1> best;
  if (h <= 0.0) return best;
  best.ok = true;
  const double l = std::sqrt(h);
  const double unconstrained = -((g / l) / l);
  if (unconstrained >= lower && unconstrained <= upper) {
    best.d(0) = unconstrained;
    best.free[0] = true;
    return best;
  }
  double best_value = std::numeric_limits<double>::infinity();
  for (const double d : {lower, upper}) {
    const double value = 0.5 * (d * (h * d)) + g * d;
    if (value < best_value) {
      best_value = value;
      best.d(0) = d;
    }
  }
  return best;
}

/// Solves the stage QP (the closed form for one input, else the faces).
template <int M>
BoxQpSolution<M> solve_box_qp(const Eigen::Matrix<double, M, M>& h,
                              const Eigen::Matrix<double, M, 1>& g,
                              const Eigen::Matrix<double, M, 1>& lower,
                              const Eigen::Matrix<double, M, 1>& upper) {
  if constexpr (M == 1) {
    return solve_box_qp_one_input(h(0, 0), g(0), lower(0), upper(0));
  } else {
    return solve_box_qp_by_faces<M>(h, g, lower, upper);
  }
}

}  // namespace hocbf::control
