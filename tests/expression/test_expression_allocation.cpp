// An evaluation allocates nothing (evaluator.hpp: the values live in a fixed
// array on the stack), for every scalar. This file replaces the global
// operator new (support/counting_new.hpp); it is the only one of its
// program that includes it.
#include <gtest/gtest.h>

#include <vector>

#include "../support/counting_new.hpp"
#include "hocbf/expression/evaluator.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/math/multi_dual.hpp"

namespace hocbf::expression {
namespace {

template <class S>
long allocations_of_evaluations(const Program& p, const S* state) {
  const double parameters[] = {0.5};
  const Variables<S> at{state, nullptr, parameters, S(1.0)};
  S sum(0.0);
  const long before = hocbf::testing::g_allocations.load();
  for (int k = 0; k < 1000; ++k) sum = sum + evaluate(p, at);
  const long after = hocbf::testing::g_allocations.load();
  EXPECT_TRUE(math::value_of(sum) == math::value_of(sum));  // used, so not optimized away
  return after - before;
}

TEST(ExpressionAllocation, AnEvaluationAllocatesNothing) {
  HOCBF_SKIP_IF_SANITIZED();
  const SymbolTable symbols(Declarations{{"x", "y", "v", "theta"}, {}, {"L"}, "t"});
  const Program p = parse(
      "v*cos(theta) - L*sin(theta)^2 + atan2(y, x) + hypot(x, y) + min(x, t) + exp(-t)*sqrt(v)",
      symbols);
  // The counter counts: parsing allocates.
  const long before = hocbf::testing::g_allocations.load();
  const Program copy = parse("x + y", symbols);
  EXPECT_GT(hocbf::testing::g_allocations.load(), before);

  const double x[] = {1.0, 2.0, 1.5, 0.3};
  EXPECT_EQ(allocations_of_evaluations(p, x), 0);
  using NestedDual = math::Dual<math::Dual<double>>;
  const NestedDual xd[] = {NestedDual(1.0), NestedDual(2.0),
                           NestedDual(math::Dual<double>(1.5, 1.0), 1.0), NestedDual(0.3)};
  EXPECT_EQ(allocations_of_evaluations(p, xd), 0);
  math::MultiDual<3> xm[] = {1.0, 2.0, 1.5, 0.3};
  xm[3].d = {1.0, 0.0, 0.5};
  EXPECT_EQ(allocations_of_evaluations(p, xm), 0);
  EXPECT_EQ(copy.code.size(), 3u);
}

}  // namespace
}  // namespace hocbf::expression
