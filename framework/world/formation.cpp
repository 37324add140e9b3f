#include "world/formation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "world/number_text.hpp"

namespace foresight {

std::vector<SwapRoute> swap_formation(FormationKind kind, int count, double radius,
                                      const Vec3& centre) {
  if (count < 1)
    throw std::invalid_argument("formation: count must be >= 1 (got " + std::to_string(count) +
                                ")");
  if (!(std::isfinite(radius) && radius > 0.0))
    throw std::invalid_argument("formation: radius must be finite and > 0 m (got " +
                                detail::number_text(radius) + ")");
  if (!centre.allFinite())
    throw std::invalid_argument("formation: centre must be finite (got " +
                                detail::number_text(centre) + ")");
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  const double n = static_cast<double>(count);
  std::vector<SwapRoute> routes;
  routes.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    Vec3 direction;
    if (kind == FormationKind::circle) {
      const double angle = 2.0 * kPi * i / n;
      direction = Vec3(std::cos(angle), std::sin(angle), 0.0);
    } else {
      const double z = 1.0 - (2.0 * i + 1.0) / n;
      const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double azimuth = golden_angle * i;
      direction = Vec3(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
    }
    routes.push_back({centre + radius * direction, centre - radius * direction});
  }
  return routes;
}

}  // namespace foresight
