#pragma once
// The geometry of the filter's conditions over the input box lo <= u <= hi,
// without any optimiser: the smallest margin, the exact maximum of one margin,
// the KKT certificate of the projection, the Newton polish of an end on its
// active set, the proof of infeasibility, the repair of a nearly feasible
// point. Instantiated for NU = 1..kMaxInputDim (margin_geometry.cpp); every
// function is deterministic and allocates nothing.
#include <Eigen/Core>

#include "hocbf/filter/barrier_condition.hpp"

namespace hocbf::filter {

/// Margins at or above -kFeasibilityTolerance count as satisfied.
inline constexpr double kFeasibilityTolerance = 1e-8;

/// d^2 margin / du^2: -(k / r) (I - u u^T / r^2), k = eps l_g, r = ||u||
/// (0 where the norm has its kink, u = 0, or k = 0).
template <int NU>
Eigen::Matrix<double, NU, NU> margin_hessian(const BarrierConditionT<NU>& c, double eps,
                                             const InputT<NU>& u);

/// argmax over the box of one margin, exact up to rounding for every NU.
/// G u - k ||u|| is concave and positively homogeneous. k = 0: the corner
/// given by the signs of G. k > 0: the maximum is at clip(0) or at the
/// stationary point inside some face of the box (coordinates at lo, at hi or
/// free): on a face with fixed part f, the free part is w = s G_F / |G_F| with
/// s / sqrt(s^2 + |f|^2) = |G_F| / k, if that ratio is < 1. NU = 1 checks lo,
/// hi, 0; NU = 2 the corners, clip(0) and one point an edge (the historic
/// closed form); NU >= 3 enumerates the 3^NU faces (81 for NU = 4).
template <int NU>
InputT<NU> maximize_single_margin(const BarrierConditionT<NU>& c, double eps, const InputT<NU>& lo,
                                  const InputT<NU>& hi);

template <int NU>
class MarginGeometry {
 public:
  using Vec = InputT<NU>;
  using Condition = BarrierConditionT<NU>;

  /// barrier_count >= 0 conditions (every call reads that many), lo <= hi.
  MarginGeometry(int barrier_count, const Vec& lo, const Vec& hi);

  int barrier_count() const { return n_; }
  const Vec& lo() const { return lo_; }
  const Vec& hi() const { return hi_; }
  Vec clip(const Vec& u) const { return u.cwiseMax(lo_).cwiseMin(hi_); }
  /// The smallest margin at u (+inf with no barriers).
  double min_margin(const Condition* conditions, double eps, const Vec& u) const;

  /// First-order optimality of u for the projection problem: u - u_perf is a
  /// nonnegative combination of the active constraints' normals (margins
  /// within 1e-7 of 0 or below, bounds within 1e-12) up to
  /// 1e-8 (1 + ||u - u_perf||). The problem is convex, so this certifies the
  /// minimiser. NU = 1: exact (a normal of the right sign; at the kink u = 0
  /// both one-sided slopes count). NU = 2: singletons and pairs of normals
  /// (Caratheodory in the plane). NU >= 3: the nonnegative least-squares
  /// residual over every active normal (Lawson-Hanson). At u = 0 (NU >= 2)
  /// a margin's normal is its gradient G, not its whole superdifferential.
  bool satisfies_kkt(const Condition* conditions, double eps, const Vec& u_perf,
                     const Vec& u) const;

  /// Newton refinement of a solver end on the active set it suggests
  /// (margins within 1e-6 of 0, bounds within 1e-9). Returns the first
  /// refinement that is in the box, has every margin >= -1e-12 and satisfies
  /// the KKT conditions, else u itself. NU = 1: the suggested margins' exact
  /// roots and the bounds. NU = 2: one margin's Lagrangian stationary point,
  /// one margin with a bound, or two margins' intersection. NU >= 3: one
  /// margin alone, one margin with every suggested bound, then the whole
  /// suggested active set (KKT-Newton on the free coordinates).
  Vec polish(const Condition* conditions, double eps, const Vec& u_perf, const Vec& u) const;

  /// True only when no input in the box satisfies every condition (within
  /// kFeasibilityTolerance), proven. NU = 1: exact (the least-violation
  /// maximum, by enumeration, is below -tolerance): false means feasible.
  /// NU >= 2: some barrier's exact single maximum (maximize_single_margin) is
  /// below -tolerance; with several barriers false does not mean feasible
  /// (jointly infeasible conditions are left to the least-violation search).
  bool certainly_infeasible(const Condition* conditions, double eps) const;

  /// Moves a nearly feasible u (smallest margin slightly below 0) towards a
  /// strictly feasible `inside` just far enough that every margin is >= 0:
  /// the margins are concave, so along the segment they lie above the chord.
  /// Returns u unchanged unless min margin(u) < 0 < min margin(inside).
  Vec repair(const Condition* conditions, double eps, const Vec& u, const Vec& inside) const;

 private:
  bool accept(const Condition* conditions, double eps, const Vec& u_perf, const Vec& v) const;

  int n_;
  Vec lo_, hi_;
};

}  // namespace hocbf::filter
