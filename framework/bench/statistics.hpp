// The statistics of the bench's tables: the mean of a column, and two on success rates.
//
// Mean: sum / count, NaN for no sample (a table cell with nothing to average).
//
// Wilson score interval: for s successes in n runs, the 95% interval of the success probability
// that stays inside [0, 1] and keeps close to its nominal coverage for small n and rates near 0
// or 1 (where the normal-approximation interval collapses to a point). With p = s/n and z the
// normal quantile (1.959964 for 95%):
//   centre = (p + z^2 / 2n) / (1 + z^2 / n),  half = z / (1 + z^2 / n) sqrt(p (1 - p) / n + z^2 /
//   4n^2).
//
// McNemar's exact test: two algorithms on the same seeds; b seeds where only A succeeded, c where
// only B did. Under "no difference" each discordant seed goes either way with probability 1/2,
// so the two-sided p-value is min(1, 2 P[X <= min(b, c)]) for X ~ Binomial(b + c, 1/2).
#pragma once

#include <cstdint>
#include <limits>

namespace foresight {

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

inline constexpr double kZ95 = 1.959963984540054;

/// sum / count; NaN when count is 0.
inline double mean_or_nan(double sum, int count) {
  return count == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / count;
}

/// NaN bounds for n = 0. Requires successes <= runs.
Interval wilson_interval(std::uint64_t successes, std::uint64_t runs, double z = kZ95);

/// 1 when there is no discordant seed (b = c = 0).
double mcnemar_exact_p(std::uint64_t only_a, std::uint64_t only_b);

}  // namespace foresight
