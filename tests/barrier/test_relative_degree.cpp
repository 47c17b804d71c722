// Issue 9, finding 11: the relative-degree search judges "Lg psi_i is
// identically 0" against the rounding error of the computation (Uncertain),
// not against 1e-10 (1 + |psi_i|), which called large numbers zero.
#include <gtest/gtest.h>

#include <cmath>

#include "hocbf/barrier/circle_barrier.hpp"
#include "hocbf/barrier/derivative_chain.hpp"
#include "hocbf/math/uncertain.hpp"
#include "hocbf/model/unicycle.hpp"
#include "test_models.hpp"

namespace hb = hocbf::barrier;
using hocbf::model::Unicycle;
using UnicycleChain = hb::DerivativeChain<Unicycle, hb::CircleBarrier>;

namespace {

hb::ClassK linear_class_k(double p1, double p2) { return hb::ClassK::linear({p1, p2, p2, p2}); }

const auto kProbes = UnicycleChain::default_probes(Eigen::Vector4d(0.0, 10.0, 2.5, 0.0));

// p' = v, v' = u, w' = u; h = p + (sqrt(w)^2 - w). Mathematically h = p, so
// Lg h = 0 and the degree is 2; computed, dh/dw is a round-off residue
// (2 sqrt(w) / (2 sqrt(w)) - 1) that must not count as a way in for u.
struct CancellingModel {
  static constexpr int kStateDim = 3;
  static constexpr int kInputDim = 1;
  template <class S>
  using StateT = Eigen::Matrix<S, 3, 1>;
  template <class S>
  static StateT<S> drift(const StateT<S>& x) {
    return StateT<S>(x(1), S(0), S(0));
  }
  template <class S>
  static Eigen::Matrix<S, 3, 1> input_matrix(const StateT<S>& /*x*/) {
    return Eigen::Matrix<S, 3, 1>(S(0), S(1), S(1));
  }
};
struct CancellingBarrier {
  template <class S, class X>
  S value(const X& x) const {
    using std::sqrt;
    const S r = sqrt(x(2));
    return x(0) + (r * r - x(2));
  }
};

}  // namespace

TEST(RelativeDegree, TheCircleHasDegreeTwoWhateverThePenalties) {
  const hb::CircleBarrier circle({10.0, 12.0}, 2.0);
  for (double p : {1e-12, 1.5, 1e10, 1e11, 1e12, 1e20, 1e40}) {
    SCOPED_TRACE(p);
    EXPECT_EQ(UnicycleChain::find_relative_degree(circle, linear_class_k(p, p), kProbes), 2);
    EXPECT_EQ(UnicycleChain::find_relative_degree(circle, linear_class_k(p, 1.5), kProbes), 2);
    EXPECT_EQ(UnicycleChain::find_relative_degree(circle, linear_class_k(1.5, p), kProbes), 2);
  }
  for (double k : {1.0, 2.0, 3.5}) {
    const auto power = hb::ClassK::power({1e11, 1.5, 1.5, 1.5}, k);
    EXPECT_EQ(UnicycleChain::find_relative_degree(circle, power, kProbes), 2) << k;
  }
}

TEST(RelativeDegree, TheTestModelsKeepTheirDegrees) {
  using hocbf::testing::TripleIntegrator;
  using hocbf::testing::WallBarrier;
  using C3 = hb::DerivativeChain<TripleIntegrator, WallBarrier>;
  for (double p : {1.0, 1e12, 1e-12}) {
    EXPECT_EQ(C3::find_relative_degree(WallBarrier{}, hb::ClassK::linear({p, p, p, p}),
                                       C3::default_probes(Eigen::Vector3d(0, 0, 0))),
              3)
        << p;
  }
}

TEST(RelativeDegree, ARoundOffResidueIsNotAWayIn) {
  using C = hb::DerivativeChain<CancellingModel, CancellingBarrier>;
  const auto probes = C::default_probes(Eigen::Vector3d(0.0, 1.0, 10.0));
  // The residue is really there at some probe (else the test proves nothing).
  bool residue = false;
  for (const auto& x : probes) {
    using D = hb::Dual<double>;
    Eigen::Matrix<D, 3, 1> xd;
    for (int j = 0; j < 3; ++j) xd(j) = D(x(j), j == 2 ? 1.0 : 0.0);
    residue = residue || CancellingBarrier{}.value<D>(xd).d != 0.0;
  }
  EXPECT_TRUE(residue);
  const auto found = C::relative_degree(CancellingBarrier{}, linear_class_k(1.0, 1.0), probes);
  EXPECT_EQ(found.degree, 2);
  EXPECT_FALSE(found.not_finite);
}

TEST(RelativeDegree, OverflowIsNotFiniteNotADegree) {
  const hb::CircleBarrier far({1e200, 12.0}, 2.0);
  const auto found = UnicycleChain::relative_degree(far, linear_class_k(1.5, 1.5), kProbes);
  EXPECT_TRUE(found.not_finite);
  EXPECT_EQ(found.degree, 0);
}

TEST(Uncertain, BoundsTheRoundingErrorOfTheOperations) {
  using hb::Uncertain;
  // sqrt(2)^2 - 2 is 4.4e-16 in doubles and 0 exactly: within its bound.
  const Uncertain root = sqrt(Uncertain(2.0));
  const Uncertain r = root * root - Uncertain(2.0);
  EXPECT_NE(r.v, 0.0);
  EXPECT_FALSE(r.surely_nonzero());
  EXPECT_LT(r.e, 1e-14);  // and the bound is not uselessly wide
  // Exact zeros stay exact: 0 * x and x - x have bound 0 when x is exact.
  EXPECT_EQ((Uncertain(0.0) * Uncertain(1e300)).e, 0.0);
  EXPECT_EQ((Uncertain(3.0) - Uncertain(3.0)).e, 0.0);
  // A value well above its bound is nonzero, at any scale.
  for (double s : {1e-200, 1.0, 1e200}) {
    const Uncertain x = Uncertain(s) * Uncertain(3.0) + Uncertain(s);
    EXPECT_TRUE(x.surely_nonzero()) << s;
    EXPECT_NEAR(x.v, 4.0 * s, 4.0 * s * 1e-15);
  }
  // The bound covers the error of a known cancellation: 1 + 1e-16 - 1.
  const Uncertain c = (Uncertain(1.0) + Uncertain(1e-16)) - Uncertain(1.0);
  EXPECT_LE(std::abs(c.v - 1e-16), c.e);
  EXPECT_FALSE(Uncertain(std::numeric_limits<double>::infinity()).finite());
}
