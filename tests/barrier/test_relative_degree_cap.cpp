// The shipped models declare kMaxRelativeDegree = 2, so their derivative
// chains are compiled for depths 1..2 only and the search stops at 2
// (derivative_chain.hpp: MaxRelativeDegreeOf). Each model's header argues the
// bound from f and g; this checks it against the chain compiled for every
// depth (1..4): for generic barriers on every set of state components, both
// find the same degree, and it is at most 2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/model/adaptive_cruise.hpp"
#include "hocbf/model/double_integrator.hpp"
#include "hocbf/model/dubins_car.hpp"
#include "hocbf/model/unicycle.hpp"
#include "test_models.hpp"

namespace hb = hocbf::barrier;
namespace cap_models = hocbf::model;

namespace {

/// Sys without its bound: the search and the chain go to depth 4.
template <class Sys>
struct Uncapped : Sys {
  static constexpr int kMaxRelativeDegree = hb::kMaxRelativeDegree;
};

/// h(x) = sum_j a_j sin(b_j x_j + c_j) + (sum_j d_j x_j)^2 over the
/// components in `mask` only: a generic smooth function of those components.
struct GenericBarrier {
  std::array<double, 4> a{}, b{}, c{}, d{};
  unsigned mask = 0;
  template <class S, class X>
  S value(const X& x) const {
    using std::sin;
    S waves(0.0), line(0.0);
    for (int j = 0; j < static_cast<int>(x.size()); ++j) {
      if ((mask & (1u << j)) == 0u) continue;
      waves = waves + S(a[j]) * sin(S(b[j]) * x(j) + S(c[j]));
      line = line + S(d[j]) * x(j);
    }
    return waves + line * line;
  }
};

/// (x_0 + x_2)^2: for the acc, p + z grows at the lead's speed whatever the
/// input, so this barrier has no relative degree.
struct GapPlusPositionBarrier {
  template <class S, class X>
  S value(const X& x) const {
    const S s = x(0) + x(2);
    return s * s;
  }
};

template <class Sys>
void expect_cap_holds(unsigned seed) {
  using Capped = hb::DerivativeChain<Sys, GenericBarrier>;
  using Full = hb::DerivativeChain<Uncapped<Sys>, GenericBarrier>;
  static_assert(Capped::kMaxDegree == 2 && Full::kMaxDegree == hb::kMaxRelativeDegree);
  const Sys sys;
  const Uncapped<Sys> full_sys{sys};
  const hb::ClassK k = hb::ClassK::linear({1.5, 1.5, 1.5, 1.5});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coef(0.5, 2.0), phase(-3.0, 3.0), start(-4.0, 4.0);
  constexpr int n = Sys::kStateDim;
  int seen[hb::kMaxRelativeDegree + 1] = {};
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    for (int draw = 0; draw < 3; ++draw) {
      GenericBarrier h;
      h.mask = mask;
      for (int j = 0; j < n; ++j) {
        h.a[j] = coef(rng);
        h.b[j] = coef(rng);
        h.c[j] = phase(rng);
        h.d[j] = coef(rng);
      }
      typename Capped::StateVec x0;
      for (int j = 0; j < n; ++j) x0(j) = start(rng);
      const auto probes = Capped::default_probes(x0);
      const hb::RelativeDegree capped = Capped::relative_degree(sys, h, k, probes);
      const hb::RelativeDegree uncapped = Full::relative_degree(full_sys, h, k, probes);
      SCOPED_TRACE(std::string(Sys::kType) + " mask " + std::to_string(mask));
      EXPECT_FALSE(uncapped.not_finite);
      EXPECT_EQ(capped.degree, uncapped.degree);
      EXPECT_EQ(capped.not_finite, uncapped.not_finite);
      EXPECT_GE(uncapped.degree, 1) << "a generic barrier has a degree along a shipped model";
      EXPECT_LE(uncapped.degree, 2);
      ++seen[uncapped.degree];
    }
  }
  // both degrees occur: components the input drives (1) and the others (2)
  EXPECT_GT(seen[1], 0) << Sys::kType;
  EXPECT_GT(seen[2], 0) << Sys::kType;
}

}  // namespace

TEST(RelativeDegreeCap, UnicycleNeverAboveTwo) { expect_cap_holds<cap_models::Unicycle>(1); }
TEST(RelativeDegreeCap, DoubleIntegratorNeverAboveTwo) {
  expect_cap_holds<cap_models::DoubleIntegrator>(2);
}
TEST(RelativeDegreeCap, DubinsCarNeverAboveTwo) { expect_cap_holds<cap_models::DubinsCar>(3); }
TEST(RelativeDegreeCap, AdaptiveCruiseNeverAboveTwo) {
  expect_cap_holds<cap_models::AdaptiveCruise>(4);
}

TEST(RelativeDegreeCap, AccGapPlusPositionHasNoDegreeCappedOrNot) {
  const cap_models::AdaptiveCruise acc;
  const Uncapped<cap_models::AdaptiveCruise> full{acc};
  const hb::ClassK k = hb::ClassK::linear({1.5, 1.5, 1.5, 1.5});
  using Capped = hb::DerivativeChain<cap_models::AdaptiveCruise, GapPlusPositionBarrier>;
  using Full = hb::DerivativeChain<Uncapped<cap_models::AdaptiveCruise>, GapPlusPositionBarrier>;
  const auto probes = Capped::default_probes(Capped::StateVec(0.0, 20.0, 100.0));
  EXPECT_EQ(Capped::relative_degree(acc, {}, k, probes).degree, 0);
  EXPECT_EQ(Full::relative_degree(full, {}, k, probes).degree, 0);
}

TEST(RelativeDegreeCap, ACappedChainRefusesADegreeAboveItsBound) {
  const hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  const hb::ClassK k = hb::ClassK::linear({1.5, 1.5, 1.5, 1.5});
  EXPECT_NO_THROW((hb::DerivativeChain<cap_models::Unicycle, hb::CircleBarrier>(circle, k, 2)));
  EXPECT_THROW((hb::DerivativeChain<cap_models::Unicycle, hb::CircleBarrier>(circle, k, 3)),
               std::logic_error);
  EXPECT_NO_THROW(
      (hb::DerivativeChain<Uncapped<cap_models::Unicycle>, hb::CircleBarrier>(circle, k, 3)));
}

namespace {
/// p''' = u (test_models.hpp) with a wrong bound of 2: the check above would catch it.
struct WronglyBoundedTripleIntegrator : hocbf::testing::TripleIntegrator {
  static constexpr int kMaxRelativeDegree = 2;
};
}  // namespace

TEST(RelativeDegreeCap, AWrongBoundIsSeenAgainstTheFullChainAndRefusedNotMisread) {
  using Wrong = WronglyBoundedTripleIntegrator;
  GenericBarrier h;  // a generic function of the position p alone: degree 3
  h.mask = 1u;
  h.a[0] = 1.0;
  h.b[0] = 0.7;
  h.c[0] = 0.3;
  h.d[0] = 1.2;
  const hb::ClassK k = hb::ClassK::linear({1.5, 1.5, 1.5, 1.5});
  using Capped = hb::DerivativeChain<Wrong, GenericBarrier>;
  using Full = hb::DerivativeChain<Uncapped<Wrong>, GenericBarrier>;
  const auto probes = Capped::default_probes(Capped::StateVec(0.5, -1.0, 2.0));
  EXPECT_EQ(Full::relative_degree(Uncapped<Wrong>{}, h, k, probes).degree, 3);
  // the bounded search does not find it: no degree, which validation refuses
  EXPECT_EQ(Capped::relative_degree(Wrong{}, h, k, probes).degree, 0);
}
