#pragma once
// An independent solver of the filter problem for tests, sharing nothing with
// the SLSQP path but the margin formula: feasibility from a fine grid over the
// box, the minimiser from a primal log-barrier method with Newton steps (the
// problem is convex: a strictly convex objective and concave margins).
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "hocbf/filter/barrier_condition.hpp"

namespace hocbf::testing {

struct ReferenceResult {
  enum class Verdict { kFeasible, kInfeasible, kAmbiguous } verdict = Verdict::kAmbiguous;
  Input u = Input::Zero();
  double grid_max_min_margin = 0.0;
};

class ReferenceProjection {
 public:
  ReferenceProjection(std::vector<filter::BarrierCondition> c, double eps, Input lo, Input hi)
      : c_(std::move(c)), eps_(eps), lo_(lo), hi_(hi) {}

  double min_margin(const Input& u) const {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& c : c_) m = std::min(m, filter::condition_margin(c, eps_, u));
    return m;
  }

  ReferenceResult solve(const Input& u_perf, int grid = 301) const {
    ReferenceResult out;
    // 1. grid: the largest smallest margin, and a strictly interior start
    double best = -std::numeric_limits<double>::infinity(), best_interior = best;
    Input start = Input::Zero();
    // cell centres: strictly inside the box, so a log-barrier start exists
    const Input step = (hi_ - lo_) / grid;
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) {
        const Input u(lo_(0) + (i + 0.5) * step(0), lo_(1) + (j + 0.5) * step(1));
        const double mm = min_margin(u);
        best = std::max(best, mm);
        const double slack =
            std::min({mm, u(0) - lo_(0), hi_(0) - u(0), u(1) - lo_(1), hi_(1) - u(1)});
        if (slack > best_interior) {
          best_interior = slack;
          start = u;
        }
      }
    }
    out.grid_max_min_margin = best;
    double lip = 0.0;  // Lipschitz constant of the smallest margin in u
    for (const auto& c : c_) lip = std::max(lip, c.G.norm() + eps_ * c.l_g);
    if (best > 1e-6 && best_interior > 0.0) {
      out.verdict = ReferenceResult::Verdict::kFeasible;
    } else if (best + lip * step.norm() < -1e-9 && !corner_feasible()) {
      out.verdict = ReferenceResult::Verdict::kInfeasible;
      return out;
    } else {
      return out;
    }
    // 2. log-barrier path following from the strictly feasible start
    Input u = start;
    for (double mu = 1.0; mu >= 1e-13; mu *= 0.1) {
      for (int it = 0; it < 100; ++it) {
        Eigen::Vector2d g = u - u_perf;
        Eigen::Matrix2d H = Eigen::Matrix2d::Identity();
        for (const auto& c : c_) {
          const double m = filter::condition_margin(c, eps_, u);
          const double r = u.norm();
          const double k = eps_ * c.l_g;
          Eigen::Vector2d dm = c.G;
          Eigen::Matrix2d d2m = Eigen::Matrix2d::Zero();
          if (k > 0 && r > 1e-300) {
            const Eigen::Vector2d uh = u / r;
            dm -= k * uh;
            d2m = -k / r * (Eigen::Matrix2d::Identity() - uh * uh.transpose());
          }
          g -= mu * dm / m;
          H += mu * (dm * dm.transpose() / (m * m) - d2m / m);
        }
        for (int a = 0; a < 2; ++a) {
          const double sl = u(a) - lo_(a), su = hi_(a) - u(a);
          g(a) += mu * (-1.0 / sl + 1.0 / su);
          H(a, a) += mu * (1.0 / (sl * sl) + 1.0 / (su * su));
        }
        const Eigen::Vector2d dir = -H.ldlt().solve(g);
        if (dir.norm() < 1e-15) break;
        double t = 1.0;
        const double phi0 = phi(u, u_perf, mu);
        for (int ls = 0; ls < 60; ++ls, t *= 0.5) {
          const Input cand = u + t * dir;
          if (!strictly_inside(cand)) continue;
          if (phi(cand, u_perf, mu) <= phi0 + 1e-4 * t * g.dot(dir)) break;
        }
        const Input next = u + t * dir;
        if (!strictly_inside(next)) break;
        u = next;
      }
    }
    out.u = u;
    return out;
  }

 private:
  bool corner_feasible() const {
    for (int k = 0; k < 4; ++k) {
      if (min_margin(Input(k & 1 ? hi_(0) : lo_(0), k & 2 ? hi_(1) : lo_(1))) >= 0) return true;
    }
    return false;
  }
  bool strictly_inside(const Input& u) const {
    return (u.array() > lo_.array()).all() && (u.array() < hi_.array()).all() && min_margin(u) > 0;
  }
  double phi(const Input& u, const Input& u_perf, double mu) const {
    double v = 0.5 * (u - u_perf).squaredNorm();
    for (const auto& c : c_) v -= mu * std::log(filter::condition_margin(c, eps_, u));
    for (int a = 0; a < 2; ++a) v -= mu * (std::log(u(a) - lo_(a)) + std::log(hi_(a) - u(a)));
    return v;
  }

  std::vector<filter::BarrierCondition> c_;
  double eps_;
  Input lo_, hi_;
};

}  // namespace hocbf::testing
