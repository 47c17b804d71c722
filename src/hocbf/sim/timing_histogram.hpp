#pragma once
// Percentiles of per-step solve times in memory that does not grow with the
// run: a histogram with log-spaced bins 1 % wide from 0.01 us to 10^8 us
// (100 s). The rank is exact (nearest rank over the counts); the value
// reported is the geometric middle of the bin holding that rank, so it is
// within 0.5 % of the exact sample (times outside the range are clamped to
// its ends). Timing is measured, not reproducible, so this resolution is
// what summary.yaml's timing.* promise (README "Outputs").
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hocbf::sim {

class TimingHistogram {
 public:
  static constexpr double kLowest = 0.01;  ///< us, lower end of the first bin
  static constexpr double kRatio = 1.01;   ///< upper / lower end of every bin

  /// Allocates the bins once; add() and percentile() never allocate.
  TimingHistogram() : counts_(bin_count(), 0) {}

  void clear() {
    std::fill(counts_.begin(), counts_.end(), 0u);
    total_ = 0;
  }

  void add(double microseconds) {
    ++counts_[bin_of(microseconds)];
    ++total_;
  }

  std::uint64_t count() const { return total_; }

  /// Nearest-rank percentile Q in (0, 1]: the value of the ceil(Q n)-th
  /// smallest sample, to the bin's resolution; 0 without samples.
  double percentile(double q) const {
    if (total_ == 0) return 0.0;
    auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(total_)));
    rank = std::clamp<std::uint64_t>(rank, 1, total_);
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < counts_.size(); ++i) {
      seen += counts_[i];
      if (seen >= rank) return middle_of(i);
    }
    return middle_of(counts_.size() - 1);
  }

  /// Geometric middle of bin I: kLowest * kRatio^(I + 1/2).
  static double middle_of(std::size_t i) {
    return kLowest * std::pow(kRatio, static_cast<double>(i) + 0.5);
  }
  /// The bin of a time in us (clamped to the first and last bin).
  static std::size_t bin_of(double microseconds) {
    if (!(microseconds > kLowest)) return 0;  // also NaN
    const double i = std::floor(std::log(microseconds / kLowest) / std::log(kRatio));
    return static_cast<std::size_t>(std::min(i, static_cast<double>(bin_count() - 1)));
  }
  /// Bins up to 10^8 us: ceil(ln(10^10) / ln(1.01)).
  static std::size_t bin_count() {
    return static_cast<std::size_t>(std::ceil(std::log(1e8 / kLowest) / std::log(kRatio)));
  }

 private:
  std::vector<std::uint32_t> counts_;
  std::uint64_t total_ = 0;
};

}  // namespace hocbf::sim
