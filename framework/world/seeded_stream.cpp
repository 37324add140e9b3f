#include "world/seeded_stream.hpp"

#include <algorithm>
#include <cmath>

namespace foresight {

double SeededStream::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  // 1 - u is in (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  const double angle = 2.0 * kPi * uniform();
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return radius * std::cos(angle);
}

std::size_t SeededStream::index(std::size_t count) {
  // u * count < count for u < 1; the min guards against rounding up at the top.
  const auto drawn = static_cast<std::size_t>(uniform() * static_cast<double>(count));
  return std::min(drawn, count - 1);
}

Vec3 SeededStream::in_unit_ball() {
  while (true) {
    const double x = symmetric();
    const double y = symmetric();
    const double z = symmetric();
    if (x * x + y * y + z * z <= 1.0) return Vec3(x, y, z);
  }
}

}  // namespace foresight
