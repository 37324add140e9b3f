#include "seeded_random.hpp"

#include <cmath>

namespace foresight::detail {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

}  // namespace

double SeededRandom::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 1 - u is in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double angle = kTwoPi * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace foresight::detail
