#include "world/layout.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "world/analytic_motions.hpp"
#include "world/number_text.hpp"
#include "world/seeded_stream.hpp"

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
  if (const std::string problem = layout.lateral_offset.problem(); !problem.empty())
    reject("lateral_offset", "a valid draw", problem);
  if (layout.motion == MotionKind::samples || layout.motion == MotionKind::expression)
    require_positive("speed", layout.speed);
  if (!start.allFinite()) reject("the agent's start", "finite", detail::number_text(start));
  if (!goal.allFinite()) reject("the agent's goal", "finite", detail::number_text(goal));
  if (start == goal)
    reject("the agent's goal", "different from its start", detail::number_text(goal));
  if (!std::isfinite(start_time)) reject("start_time", "finite", detail::number_text(start_time));
}

Vec3 rotated_about_z(const Vec3& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

bool is_path(MotionKind kind) {
  return kind == MotionKind::samples || kind == MotionKind::expression;
}

/// The horizontal part of `v`, normalised; zero when `v` is vertical.
Vec3 horizontal_direction(const Vec3& v) {
  const Vec3 horizontal(v.x(), v.y(), 0.0);
  return horizontal.norm() <= 1e-9 ? Vec3::Zero() : horizontal.normalized();
}

/// A path's copy: the layout's path, retimed to the layout's speed and turned so that its x axis
/// points back along the route (world x for a vertical route).
ObstacleSpec path_prototype(const CrossingLayoutSpec& layout, const Vec3& route_direction) {
  ObstacleSpec spec = layout.path;
  spec.kind = layout.motion;
  spec.path.speed = layout.speed;
  spec.path.anchored = true;
  const Vec3 back = horizontal_direction(-route_direction);
  spec.path.yaw = back.isZero() ? 0.0 : std::atan2(back.y(), back.x());
  return spec;
}

/// The obstacle every placement starts from: everything but where and when it meets the agent.
ObstacleSpec prototype(const CrossingLayoutSpec& layout, const Vec3& route_direction) {
  if (is_path(layout.motion)) {
    ObstacleSpec spec = path_prototype(layout, route_direction);
    spec.half_extent = layout.half_extent;
    return spec;
  }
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

/// Phases `spec` so that its motion is at `point` at `spec.anchor_time` (a path draws nothing).
void place(ObstacleSpec& spec, const Vec3& point, double max_heading_deviation,
           SeededStream& draws) {
  spec.anchor = point;
  switch (spec.kind) {
    case MotionKind::samples:
    case MotionKind::expression:
      break;
    case MotionKind::straight:
      spec.heading = rotated_about_z(spec.heading, max_heading_deviation * draws.symmetric());
      break;
    case MotionKind::sinusoid:
    case MotionKind::vertical_wave:
      // sin(0) = sin(pi) = 0: on the centre line at anchor_time, going up (0) or down (pi).
      spec.phase = draws.uniform() < 0.5 ? 0.0 : kPi;
      break;
    default:
      spec.phase = 2.0 * kPi * draws.uniform();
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
                                          const Vec3& goal, double start_time, std::uint64_t seed,
                                          std::uint64_t offset_seed) {
  check_layout(layout, start, goal, start_time);
  const Vec3 route = goal - start;
  const ObstacleSpec base = prototype(layout, route.normalized());
  if (!is_path(base.kind)) {
    try {
      detail::check_analytic_spec(base);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(kWhere + std::string(error.what()));
    }
  }
  const Vec3 ahead = horizontal_direction(route);
  const Vec3 left(-ahead.y(), ahead.x(), 0.0);  // z cross ahead
  if (left.isZero() && !(layout.lateral_offset.is_fixed() && layout.lateral_offset.value() == 0.0))
    throw std::invalid_argument(std::string(kWhere) +
                                "a lateral offset is horizontal and square to the route, so a "
                                "vertical route (start and goal differ only in z) cannot have one");

  SeededStream draws(seed);
  SeededStream offsets(offset_seed);
  std::vector<ObstacleSpec> specs;
  specs.reserve(static_cast<std::size_t>(layout.count));
  const double span = layout.last_fraction - layout.first_fraction;
  for (int k = 0; k < layout.count; ++k) {
    const double fraction = layout.first_fraction + span * (k + draws.uniform()) / layout.count;
    const Vec3 encounter = start + fraction * route;
    ObstacleSpec spec = base;
    spec.id = layout.first_id + k;
    spec.anchor_time =
        start_time + nominal_arrival_time((encounter - start).norm(), layout.nominal_speed,
                                          layout.nominal_acceleration);
    const Vec3 offset = layout.jitter * draws.in_unit_ball();
    const Vec3 lateral = layout.lateral_offset.sample(offsets) * left;
    place(spec, encounter + offset + lateral, layout.max_heading_deviation, draws);
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace foresight
