// TimingHistogram against the exact nearest-rank percentile of the sorted
// samples (what summary.yaml's timing block reported before it was streamed):
// the rank is exact, the value within half a bin, 0.5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hocbf/sim/timing_histogram.hpp"

namespace hocbf::sim {
namespace {

double exact_percentile(std::vector<double> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::min(samples.size() - 1, k == 0 ? 0 : k - 1)];
}

TEST(TimingHistogram, PercentilesAreWithinHalfAPercentOfTheExactOnes) {
  std::mt19937_64 engine(7);
  // Log-uniform over 0.05 us .. 5 s: every decade the solvers can take.
  std::uniform_real_distribution<double> exponent(std::log(0.05), std::log(5e6));
  for (int n : {1, 2, 3, 10, 99, 100, 101, 1000, 40000}) {
    TimingHistogram h;
    std::vector<double> samples;
    for (int i = 0; i < n; ++i) {
      const double v = std::exp(exponent(engine));
      samples.push_back(v);
      h.add(v);
    }
    EXPECT_EQ(h.count(), static_cast<std::uint64_t>(n));
    for (double q : {0.01, 0.5, 0.9, 0.99, 1.0}) {
      const double exact = exact_percentile(samples, q);
      EXPECT_NEAR(h.percentile(q), exact, 0.005 * exact) << "n " << n << " q " << q;
    }
  }
}

TEST(TimingHistogram, RanksAreExactWithTiesAndBinsAreOnePercentWide) {
  TimingHistogram h;
  // 98 samples at 10 us, 2 at 1000 us: the median is 10 us, p99 1000 us.
  for (int i = 0; i < 98; ++i) h.add(10.0);
  h.add(1000.0);
  h.add(1000.0);
  EXPECT_NEAR(h.percentile(0.5), 10.0, 0.05);
  EXPECT_NEAR(h.percentile(0.98), 10.0, 0.05);
  EXPECT_NEAR(h.percentile(0.99), 1000.0, 5.0);
  const std::size_t i = TimingHistogram::bin_of(123.0);
  EXPECT_NEAR(TimingHistogram::middle_of(i + 1) / TimingHistogram::middle_of(i), 1.01, 1e-12);
}

TEST(TimingHistogram, EmptyIsZeroAndOutOfRangeIsClamped) {
  TimingHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0.0);
  h.add(0.0);
  h.add(-1.0);
  EXPECT_NEAR(h.percentile(0.5), TimingHistogram::kLowest, 0.01 * TimingHistogram::kLowest);
  h.clear();
  h.add(1e12);  // beyond 10^8 us: the last bin
  EXPECT_NEAR(h.percentile(1.0), 1e8, 0.01e8);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
}

}  // namespace
}  // namespace hocbf::sim
