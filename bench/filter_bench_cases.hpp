#pragma once
// The estimates of bench_filter, shared with the tests that certify the exact
// solver on them (tests/filter/test_exact_projection.cpp): outside the
// paper's obstacle (centre (10, 12), D = 2) within 8 m of its centre,
// 0.5..10 m/s, heading roughly at it, with u_perf in a(-2..4), omega(-0.5..0.5).
#include <cmath>
#include <random>
#include <vector>

#include "hocbf/types.hpp"

namespace hocbf::bench {

struct FilterCase {
  State x;
  Input u_perf;
};

inline std::vector<FilterCase> filter_bench_cases(int n) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> r(2.3, 8.0), ang(-M_PI, M_PI), v(0.5, 10.0),
      off(-1.0, 1.0), a(-2.0, 4.0), w(-0.5, 0.5);
  std::vector<FilterCase> cases;
  const Vec2 c(10.0, 12.0);
  while (static_cast<int>(cases.size()) < n) {
    const double phi = ang(rng), rho = r(rng);
    const Vec2 p = c + rho * Vec2(std::cos(phi), std::sin(phi));
    const double heading = phi + M_PI + off(rng);  // towards the centre, +-57 degrees
    cases.push_back({State(p.x(), p.y(), v(rng), heading), Input(a(rng), w(rng))});
  }
  return cases;
}

}  // namespace hocbf::bench
