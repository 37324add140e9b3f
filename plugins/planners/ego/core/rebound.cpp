#include "rebound.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace foresight::ego {
namespace {

constexpr double kParallel = 1e-9;  // below this a vector has no direction

Vec3 position_at(const ControlPoints& q, const ClearanceSample& sample) {
  return q.middleCols<4>(sample.segment) * sample.weights;
}

}  // namespace

Vec3 sideways(const Vec3& offset, const Vec3& relative_motion) {
  const double speed = relative_motion.norm();
  const Vec3 along = speed > kParallel ? (relative_motion / speed).eval() : Vec3::UnitX();
  const Vec3 across = offset - offset.dot(along) * along;
  if (across.norm() > kParallel) return across.normalized();
  const Vec3 horizontal = Vec3::UnitZ().cross(along);
  if (horizontal.norm() > kParallel) return horizontal.normalized();
  return Vec3::UnitX().cross(along).normalized();
}

Vec3 with_room(const Vec3& direction, const Vec3& point, double reach,
               const Eigen::AlignedBox3d& room, const Vec3& fallback) {
  Vec3 kept = direction;
  for (int axis = 0; axis < 3; ++axis) {
    const double to = point[axis] + reach * direction[axis];
    if (to < room.min()[axis] || to > room.max()[axis]) kept[axis] = 0.0;
  }
  if (kept == direction) return direction;
  return kept.norm() > kParallel ? kept.normalized().eval() : fallback;
}

Rebound::Rebound(std::size_t body_count, AstarRebound astar,
                 std::optional<Eigen::AlignedBox3d> room)
    : directions_(body_count, Vec3::Zero()),
      by_astar_(body_count, false),
      astar_(std::move(astar)),
      room_(std::move(room)) {
  for (const std::size_t body : astar_.bodies) by_astar_[body] = true;
}

std::optional<Vec3> plane_crossing(const std::vector<Vec3>& polyline, const Vec3& point,
                                   const Vec3& normal) {
  std::optional<Vec3> nearest;
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    const double before = (polyline[k - 1] - point).dot(normal);
    const double after = (polyline[k] - point).dot(normal);
    if ((before > 0.0) == (after > 0.0) || before == after) continue;
    const Vec3 crossing =
        polyline[k - 1] + (polyline[k] - polyline[k - 1]) * (before / (before - after));
    if (!nearest || (crossing - point).norm() < (*nearest - point).norm()) nearest = crossing;
  }
  return nearest;
}

Vec3 ray_exit(const AxisAlignedBox& box, const Vec3& inside, const Vec3& direction) {
  double exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(direction(a)) <= kParallel) continue;
    const double face =
        box.center(a) + (direction(a) > 0.0 ? box.half_extent(a) : -box.half_extent(a));
    exit = std::min(exit, (face - inside(a)) / direction(a));
  }
  return inside + std::max(exit, 0.0) * direction;
}

int Rebound::update(const ControlPoints& q, SplineCost& cost) {
  return add_sideways_directions(q, cost) + add_astar_pairs(q, cost);
}

int Rebound::add_sideways_directions(const ControlPoints& q, SplineCost& cost) {
  const std::size_t bodies = directions_.size();
  int new_directions = 0;
  for (std::size_t body = 0; body < bodies; ++body) {
    if (by_astar_[body] || !directions_[body].isZero()) continue;
    double closest = std::numeric_limits<double>::infinity();
    std::size_t closest_sample = 0;
    for (std::size_t s = 0; s < cost.samples.size(); ++s) {
      const ClearanceTarget& target = cost.targets[cost.samples[s].first_target + body];
      const double clearance =
          euclidean_clearance(position_at(q, cost.samples[s]), target, nullptr);
      if (clearance < closest) {
        closest = clearance;
        closest_sample = s;
      }
    }
    const ClearanceTarget& at_closest =
        cost.targets[cost.samples[closest_sample].first_target + body];
    if (closest >= at_closest.clearance) continue;
    // The relative motion across the closest sample, from its neighbours.
    const std::size_t before = closest_sample == 0 ? 0 : closest_sample - 1;
    const std::size_t after = std::min(closest_sample + 1, cost.samples.size() - 1);
    const auto offset = [&](std::size_t s) {
      return (position_at(q, cost.samples[s]) -
              cost.targets[cost.samples[s].first_target + body].center)
          .eval();
    };
    const Vec3 motion = offset(after) - offset(before);
    directions_[body] = sideways(offset(closest_sample), motion);
    if (room_) {
      // Far enough along the direction to clear the body: past its centre, its half-width that
      // way, both radii and the wanted clearance.
      const Vec3& v = directions_[body];
      const double reach = -offset(closest_sample).dot(v) +
                           at_closest.half_widths.dot(v.cwiseAbs()) + at_closest.radius +
                           at_closest.clearance;
      const Vec3 horizontal = sideways(Vec3::Zero(), motion);
      directions_[body] = with_room(v, position_at(q, cost.samples[closest_sample]),
                                    std::max(reach, 0.0), *room_, horizontal);
    }
    ++new_directions;
  }
  for (const ClearanceSample& sample : cost.samples) {
    const Vec3 position = position_at(q, sample);
    for (std::size_t body = 0; body < bodies; ++body) {
      ClearanceTarget& target = cost.targets[sample.first_target + body];
      if (directions_[body].isZero() || !target.push.isZero()) continue;
      if (euclidean_clearance(position, target, nullptr) < target.clearance)
        target.push = directions_[body];
    }
  }
  return new_directions;
}

int Rebound::add_astar_pairs(const ControlPoints& q, SplineCost& cost) const {
  if (astar_.bodies.empty()) return 0;
  const std::size_t count = cost.samples.size();
  std::vector<Vec3> positions(count);
  // inside[s]: the static box (index into astar_) sample s is deepest in, among those it has no
  // pair for yet; -1 when none.
  std::vector<int> inside(count, -1);
  for (std::size_t s = 0; s < count; ++s) {
    positions[s] = position_at(q, cost.samples[s]);
    double deepest = 0.0;
    for (std::size_t k = 0; k < astar_.bodies.size(); ++k) {
      const ClearanceTarget& target = cost.targets[cost.samples[s].first_target + astar_.bodies[k]];
      if (!target.push.isZero()) continue;
      const double clearance = euclidean_clearance(positions[s], target, nullptr);
      if (clearance < deepest) {
        deepest = clearance;
        inside[s] = static_cast<int>(k);
      }
    }
  }
  // The A* ends must be free cells: samples farther than the search's inflation from every box.
  const auto searchable = [&](const Vec3& p) {
    return std::all_of(astar_.boxes.begin(), astar_.boxes.end(), [&](const AxisAlignedBox& box) {
      return box.distance_to(p) > astar_.search.inflation;
    });
  };
  int pairs = 0;
  for (std::size_t first = 0; first < count;) {
    if (inside[first] < 0) {
      ++first;
      continue;
    }
    std::size_t last = first;
    while (last + 1 < count && inside[last + 1] >= 0) ++last;
    std::size_t before = first;  // one past the sample the detour starts from (0: the start)
    while (before > 0 && !searchable(positions[before - 1])) --before;
    std::size_t after = last + 1;
    while (after < count && !searchable(positions[after])) ++after;
    // A run that reaches the end has no free sample after it to aim the detour at.
    if (after < count)
      pairs += pair_run(positions, before == 0 ? q.col(0).eval() : positions[before - 1],
                        positions[after], first, last, inside, cost);
    first = last + 1;
  }
  return pairs;
}

int Rebound::pair_run(const std::vector<Vec3>& positions, const Vec3& from, const Vec3& to,
                      std::size_t first, std::size_t last, const std::vector<int>& inside,
                      SplineCost& cost) const {
  const GridPath detour = grid_astar(from, to, astar_.boxes, astar_.search);
  if (detour.status != GridPathStatus::found) return 0;
  int pairs = 0;
  for (std::size_t s = first; s <= last; ++s) {
    const Vec3& point = positions[s];
    const Vec3 along = positions[s + 1] - (s == 0 ? from : positions[s - 1]);
    const std::optional<Vec3> crossing = plane_crossing(detour.points, point, along);
    if (!crossing || (*crossing - point).norm() <= kParallel) continue;
    const Vec3 direction = (*crossing - point).normalized();
    const auto box_index = static_cast<std::size_t>(inside[s]);
    ClearanceTarget& target = cost.targets[cost.samples[s].first_target + astar_.bodies[box_index]];
    const AxisAlignedBox& box = astar_.boxes[box_index];
    // The agent is a point against the box grown by its radius: p is on that grown surface.
    const AxisAlignedBox grown{box.center, box.half_extent + Vec3::Constant(target.radius)};
    target.center = ray_exit(grown, point, direction);
    target.half_widths = Vec3::Zero();
    target.radius = 0.0;
    target.push = direction;
    ++pairs;
  }
  return pairs;
}

}  // namespace foresight::ego
