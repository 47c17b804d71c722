#pragma once
// An independent solver of the filter problem for tests, sharing nothing with
// the solver layer but the margin formula: feasibility from a grid of cell
// centres over the box, the minimiser from a primal log-barrier method with
// Newton steps (the problem is convex: a strictly convex objective and
// concave margins). For any input dimension NU; ReferenceProjection is NU = 2.
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "hocbf/filter/barrier_condition.hpp"

namespace hocbf::testing {

template <int NU>
struct ReferenceResultT {
  enum class Verdict { kFeasible, kInfeasible, kAmbiguous } verdict = Verdict::kAmbiguous;
  filter::InputT<NU> u = filter::InputT<NU>::Zero();
  double grid_max_min_margin = 0.0;
};

template <int NU>
class ReferenceProjectionT {
 public:
  using Vec = filter::InputT<NU>;
  using Mat = Eigen::Matrix<double, NU, NU>;
  using Result = ReferenceResultT<NU>;

  ReferenceProjectionT(std::vector<filter::BarrierConditionT<NU>> c, double eps, Vec lo, Vec hi)
      : c_(std::move(c)), eps_(eps), lo_(lo), hi_(hi) {}

  double min_margin(const Vec& u) const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& c : c_) m = std::min(m, filter::condition_margin(c, eps_, u));
    return m;
  }

  /// `grid` cells per coordinate (grid^NU evaluations).
  Result solve(const Vec& u_perf, int grid = 301) const {
    Result out;
    // 1. grid: the largest smallest margin, and a strictly interior start
    double best = -std::numeric_limits<double>::infinity(), best_interior = best;
    Vec start = Vec::Zero();
    // cell centres: strictly inside the box, so a log-barrier start exists
    const Vec step = (hi_ - lo_) / grid;
    long cells = 1;
    for (int a = 0; a < NU; ++a) cells *= grid;
    for (long index = 0; index < cells; ++index) {
      Vec u;
      long rest = index;
      for (int a = NU - 1; a >= 0; --a, rest /= grid) {
        u(a) = lo_(a) + (static_cast<double>(rest % grid) + 0.5) * step(a);
      }
      const double mm = min_margin(u);
      best = std::max(best, mm);
      double slack = mm;
      for (int a = 0; a < NU; ++a) slack = std::min({slack, u(a) - lo_(a), hi_(a) - u(a)});
      if (slack > best_interior) {
        best_interior = slack;
        start = u;
      }
    }
    out.grid_max_min_margin = best;
    double lip = 0.0;  // Lipschitz constant of the smallest margin in u
    for (const auto& c : c_) lip = std::max(lip, c.G.norm() + eps_ * c.l_g);
    if (best > 1e-6 && best_interior > 0.0) {
      out.verdict = Result::Verdict::kFeasible;
    } else if (best + lip * step.norm() < -1e-9 && !corner_feasible()) {
      out.verdict = Result::Verdict::kInfeasible;
      return out;
    } else {
      return out;
    }
    // 2. log-barrier path following from the strictly feasible start
    Vec u = start;
    for (double mu = 1.0; mu >= 1e-13; mu *= 0.1) {
      for (int it = 0; it < 100; ++it) {
        Vec g = u - u_perf;
        Mat H = Mat::Identity();
        for (const auto& c : c_) {
          const double m = filter::condition_margin(c, eps_, u);
          const double r = u.norm();
          const double k = eps_ * c.l_g;
          Vec dm = c.G;
          Mat d2m = Mat::Zero();
          if (k > 0 && r > 1e-300) {
            const Vec uh = u / r;
            dm -= k * uh;
            d2m = -k / r * (Mat::Identity() - uh * uh.transpose());
          }
          g -= mu * dm / m;
          H += mu * (dm * dm.transpose() / (m * m) - d2m / m);
        }
        for (int a = 0; a < NU; ++a) {
          const double sl = u(a) - lo_(a), su = hi_(a) - u(a);
          g(a) += mu * (-1.0 / sl + 1.0 / su);
          H(a, a) += mu * (1.0 / (sl * sl) + 1.0 / (su * su));
        }
        const Vec dir = -H.ldlt().solve(g);
        if (dir.norm() < 1e-15) break;
        double t = 1.0;
        const double phi0 = phi(u, u_perf, mu);
        for (int ls = 0; ls < 60; ++ls, t *= 0.5) {
          const Vec cand = u + t * dir;
          if (!strictly_inside(cand)) continue;
          if (phi(cand, u_perf, mu) <= phi0 + 1e-4 * t * g.dot(dir)) break;
        }
        const Vec next = u + t * dir;
        if (!strictly_inside(next)) break;
        u = next;
      }
    }
    out.u = u;
    return out;
  }

 private:
  bool corner_feasible() const {
    for (int k = 0; k < (1 << NU); ++k) {
      Vec u;
      for (int a = 0; a < NU; ++a) u(a) = (k >> a) & 1 ? hi_(a) : lo_(a);
      if (min_margin(u) >= 0) return true;
    }
    return false;
  }
  bool strictly_inside(const Vec& u) const {
    return (u.array() > lo_.array()).all() && (u.array() < hi_.array()).all() && min_margin(u) > 0;
  }
  double phi(const Vec& u, const Vec& u_perf, double mu) const {
    double v = 0.5 * (u - u_perf).squaredNorm();
    for (const auto& c : c_) v -= mu * std::log(filter::condition_margin(c, eps_, u));
    for (int a = 0; a < NU; ++a) v -= mu * (std::log(u(a) - lo_(a)) + std::log(hi_(a) - u(a)));
    return v;
  }

  std::vector<filter::BarrierConditionT<NU>> c_;
  double eps_;
  Vec lo_, hi_;
};

using ReferenceResult = ReferenceResultT<2>;
using ReferenceProjection = ReferenceProjectionT<2>;

}  // namespace hocbf::testing
