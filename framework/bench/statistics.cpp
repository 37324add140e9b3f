#include "bench/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foresight {

Interval wilson_interval(std::uint64_t successes, std::uint64_t runs, double z) {
  if (successes > runs) throw std::invalid_argument("wilson_interval: more successes than runs");
  if (runs == 0)
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double n = static_cast<double>(runs);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double scale = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / scale;
  const double half = z / scale * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At p = 0 or 1 one bound is exactly 0 or 1 in exact arithmetic; clamp the rounding.
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemar_exact_p(std::uint64_t only_a, std::uint64_t only_b) {
  const std::uint64_t n = only_a + only_b;
  if (n == 0) return 1.0;
  const std::uint64_t k = std::min(only_a, only_b);
  // Binomial terms in logs: 2^-n underflows for n > 1074.
  const double log_n_factorial = std::lgamma(static_cast<double>(n) + 1.0);
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  double tail = 0.0;
  for (std::uint64_t i = 0; i <= k; ++i)
    tail += std::exp(log_n_factorial - std::lgamma(static_cast<double>(i) + 1.0) -
                     std::lgamma(static_cast<double>(n - i) + 1.0) + log_half_n);
  return std::min(1.0, 2.0 * tail);
}

}  // namespace foresight
