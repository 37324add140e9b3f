#include "world/layout.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "world/analytic_motions.hpp"
#include "world/number_text.hpp"

namespace foresight {
namespace {

constexpr const char* kWhere = "crossing layout: ";

[[noreturn]] void reject(const std::string& field, const std::string& allowed,
                         const std::string& got) {
  throw std::invalid_argument(kWhere + field + " must be " + allowed + " (got " + got + ")");
}

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    reject(field, "finite and > 0", detail::number_text(value));
  }
}

void require_fraction(const char* field, double value) {
  if (!(value >= 0.0 && value <= 1.0)) reject(field, "in [0, 1]", detail::number_text(value));
}

void check_layout(const CrossingLayoutSpec& layout, const Vec3& start, const Vec3& goal,
                  double start_time) {
  if (layout.count < 0) reject("count", ">= 0", std::to_string(layout.count));
  require_fraction("first_fraction", layout.first_fraction);
  require_fraction("last_fraction", layout.last_fraction);
  if (layout.first_fraction > layout.last_fraction) {
    reject("first_fraction", "<= last_fraction (" + detail::number_text(layout.last_fraction) + ")",
           detail::number_text(layout.first_fraction));
  }
  if (!std::isfinite(layout.jitter) || layout.jitter < 0.0) {
    reject("jitter", "finite and >= 0 m", detail::number_text(layout.jitter));
  }
  require_positive("nominal_speed", layout.nominal_speed);
  require_positive("nominal_acceleration", layout.nominal_acceleration);
  if (!(layout.max_heading_deviation >= 0.0 && layout.max_heading_deviation <= kPi)) {
    reject("max_heading_deviation", "in [0, pi] rad",
           detail::number_text(layout.max_heading_deviation));
  }
  if (!layout.half_extent.allFinite() || (layout.half_extent.array() < 0.0).any()) {
    reject("size", "finite and >= 0 on every axis", detail::number_text(2.0 * layout.half_extent));
  }
  const MotionKind kind = layout.motion;
  if (kind != MotionKind::straight && kind != MotionKind::sinusoid &&
      kind != MotionKind::vertical_wave && kind != MotionKind::trefoil) {
    reject("motion", "one of straight, sinusoid, vertical_wave, trefoil", motion_kind_name(kind));
  }
  if (!start.allFinite()) reject("the agent's start", "finite", detail::number_text(start));
  if (!goal.allFinite()) reject("the agent's goal", "finite", detail::number_text(goal));
  if (start == goal)
    reject("the agent's goal", "different from its start", detail::number_text(goal));
  if (!std::isfinite(start_time)) reject("start_time", "finite", detail::number_text(start_time));
}

/// Uniform doubles in [0, 1) from the 53 high bits of mt19937_64, whose output sequence the
/// standard fixes (std::uniform_real_distribution's is implementation-defined).
class UnitDraws {
 public:
  explicit UnitDraws(std::uint64_t seed) : engine_(seed) {}
  double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double symmetric() { return 2.0 * next() - 1.0; }

  /// Uniform in the unit ball, by rejection from the cube (arithmetic only, so exact everywhere).
  Vec3 in_unit_ball() {
    while (true) {
      const double x = symmetric();
      const double y = symmetric();
      const double z = symmetric();
      if (x * x + y * y + z * z <= 1.0) return Vec3(x, y, z);
    }
  }

 private:
  std::mt19937_64 engine_;
};

Vec3 rotated_about_z(const Vec3& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

/// The obstacle every placement starts from: everything but where and when it meets the agent.
ObstacleSpec prototype(const CrossingLayoutSpec& layout, const Vec3& route_direction) {
  ObstacleSpec spec;
  spec.kind = layout.motion;
  spec.speed = layout.speed;
  spec.shape = layout.shape;
  spec.half_extent = layout.half_extent;
  spec.heading = -route_direction;
  if (spec.kind == MotionKind::sinusoid) {
    const Vec3 horizontal(spec.heading.x(), spec.heading.y(), 0.0);
    if (horizontal.norm() <= 1e-9) {
      throw std::invalid_argument(std::string(kWhere) +
                                  "a sinusoid travels horizontally, so it cannot cross a vertical "
                                  "route (start and goal differ only in z)");
    }
    spec.heading = horizontal.normalized();
  }
  return spec;
}

/// Phases `spec` so that its motion is at `point` at `spec.anchor_time`.
void place(ObstacleSpec& spec, const Vec3& point, double max_heading_deviation, UnitDraws& draws) {
  spec.anchor = point;
  switch (spec.kind) {
    case MotionKind::straight:
      spec.heading = rotated_about_z(spec.heading, max_heading_deviation * draws.symmetric());
      break;
    case MotionKind::sinusoid:
    case MotionKind::vertical_wave:
      // sin(0) = sin(pi) = 0: on the centre line at anchor_time, going up (0) or down (pi).
      spec.phase = draws.next() < 0.5 ? 0.0 : kPi;
      break;
    default:
      spec.phase = 2.0 * kPi * draws.next();
      spec.anchor = point - spec.shape.trefoil_scale * detail::trefoil_curve(spec.phase);
      break;
  }
}

}  // namespace

double nominal_arrival_time(double distance, double speed, double acceleration) {
  if (!std::isfinite(distance) || distance < 0.0) {
    throw std::invalid_argument("nominal_arrival_time: distance must be finite and >= 0 (got " +
                                detail::number_text(distance) + ")");
  }
  require_positive("nominal_speed", speed);
  require_positive("nominal_acceleration", acceleration);
  const double cruise_distance = speed * speed / (2.0 * acceleration);
  if (distance <= cruise_distance) return std::sqrt(2.0 * distance / acceleration);
  return speed / acceleration + (distance - cruise_distance) / speed;
}

std::vector<ObstacleSpec> crossing_layout(const CrossingLayoutSpec& layout, const Vec3& start,
                                          const Vec3& goal, double start_time, std::uint64_t seed) {
  check_layout(layout, start, goal, start_time);
  const Vec3 route = goal - start;
  const ObstacleSpec base = prototype(layout, route.normalized());
  try {
    detail::check_analytic_spec(base);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(kWhere + std::string(error.what()));
  }

  UnitDraws draws(seed);
  std::vector<ObstacleSpec> specs;
  specs.reserve(static_cast<std::size_t>(layout.count));
  const double span = layout.last_fraction - layout.first_fraction;
  for (int k = 0; k < layout.count; ++k) {
    const double fraction = layout.first_fraction + span * (k + draws.next()) / layout.count;
    const Vec3 encounter = start + fraction * route;
    ObstacleSpec spec = base;
    spec.id = layout.first_id + k;
    spec.anchor_time =
        start_time + nominal_arrival_time((encounter - start).norm(), layout.nominal_speed,
                                          layout.nominal_acceleration);
    const Vec3 offset = layout.jitter * draws.in_unit_ball();
    place(spec, encounter + offset, layout.max_heading_deviation, draws);
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace foresight
