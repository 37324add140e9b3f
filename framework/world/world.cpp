#include "world/world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "world/number_text.hpp"
#include "world/seeded_stream.hpp"

namespace foresight {
namespace {

void check_obstacle(const World::Obstacle& obstacle) {
  const std::string name = "obstacle " + std::to_string(obstacle.id);
  if (!obstacle.motion) throw std::invalid_argument(name + " has no motion");
  if (!obstacle.half_extent.allFinite() || (obstacle.half_extent.array() < 0.0).any()) {
    throw std::invalid_argument(name + ": size must be finite and >= 0 on every axis (got " +
                                detail::number_text(2.0 * obstacle.half_extent) + ")");
  }
}

/// The same instant, bit for bit: -0 is not 0 to a motion that divides by t.
bool same_instant(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

}  // namespace

World::World(std::vector<Obstacle> obstacles)
    : obstacles_(std::move(obstacles)), recent_(obstacles_.size()) {
  for (std::size_t index = 0; index < obstacles_.size(); ++index) {
    check_obstacle(obstacles_[index]);
    const auto [existing, inserted] = index_by_id_.emplace(obstacles_[index].id, index);
    if (!inserted) {
      throw std::invalid_argument("duplicate obstacle id " + std::to_string(obstacles_[index].id) +
                                  " (obstacles #" + std::to_string(existing->second + 1) +
                                  " and #" + std::to_string(index + 1) + ")");
    }
  }
}

std::size_t World::obstacle_count() const { return obstacles_.size(); }

const World::Obstacle& World::checked(std::size_t index) const {
  if (index >= obstacles_.size()) {
    throw std::out_of_range("World::obstacle: index " + std::to_string(index) + " is not below " +
                            std::to_string(obstacles_.size()));
  }
  return obstacles_[index];
}

ObstacleTruth World::obstacle(std::size_t index, double t) const {
  checked(index);
  RecentAnswers& recent = recent_[index];
  for (const int k : {recent.newer, 1 - recent.newer})
    if (recent.truth[k] && same_instant(recent.time[k], t)) return *recent.truth[k];
  ObstacleTruth truth = evaluate(index, t);
  recent.newer = 1 - recent.newer;
  recent.truth[recent.newer] = truth;
  recent.time[recent.newer] = t;
  return truth;
}

ObstacleTruth World::evaluate(std::size_t index, double t) const {
  const Obstacle& obstacle = obstacles_[index];
  return {obstacle.id, position(index, t),
          motion_value(index, t, "velocity", [&] { return obstacle.motion->velocity(t); }),
          obstacle.half_extent};
}

Vec3 World::position(std::size_t index, double t) const {
  const Obstacle& obstacle = checked(index);
  return motion_value(index, t, "position", [&] { return obstacle.motion->position(t); });
}

template <typename Evaluate>
Vec3 World::motion_value(std::size_t index, double t, const char* what,
                         const Evaluate& evaluate) const {
  Vec3 value = Vec3::Zero();
  try {
    value = evaluate();
  } catch (const MotionUndefinedError& error) {
    fail(index, t, error.axis(), error.what());
  }
  if (!value.allFinite())
    fail(index, t, -1,
         std::string(what) + " " + detail::number_text(value) + " at t = " +
             detail::number_text(t) + " is not finite (the motion's numbers overflow)");
  return value;
}

void World::fail(std::size_t index, double t, int axis, const std::string& what) const {
  WorldFailure failure{index, obstacles_[index].id, t, axis, what};
  if (!first_failure_) first_failure_ = failure;
  throw WorldEvaluationError(std::move(failure));
}

std::optional<std::size_t> World::index_of(ObstacleId id) const {
  const auto found = index_by_id_.find(id);
  if (found == index_by_id_.end()) return std::nullopt;
  return found->second;
}

std::optional<WorldFailure> first_failure_at(const World& world,
                                             const std::vector<std::size_t>& indices,
                                             const std::vector<double>& times,
                                             double max_coordinate) {
  for (const double t : times) {
    for (const std::size_t index : indices) {
      Vec3 position;
      try {
        position = world.position(index, t);
      } catch (const WorldEvaluationError& error) {
        return error.failure();
      }
      for (int axis = 0; axis < 3; ++axis) {
        const double coordinate = position[axis];
        if (std::abs(coordinate) <= max_coordinate) continue;
        return WorldFailure{
            index, world.id_of(index), t, axis,
            std::string("the position's ") + "xyz"[axis] + " = " + detail::number_text(coordinate) +
                " m at t = " + detail::number_text(t) + " is outside the world (each coordinate " +
                "within +-" + detail::number_text(max_coordinate) + " m)"};
      }
    }
  }
  return std::nullopt;
}

void draw_parameters(ObstacleSpec& spec, std::uint64_t seed) {
  SeededStream stream(seed);
  for (ExpressionParameter& parameter : spec.parameters)
    parameter.value = Draw::fixed(parameter.value.sample(stream));
}

World build_world(const std::vector<ObstacleSpec>& specs, const std::string& base_directory) {
  std::vector<World::Obstacle> obstacles;
  obstacles.reserve(specs.size());
  for (const ObstacleSpec& spec : specs) {
    try {
      obstacles.push_back({spec.id, spec.half_extent, make_motion(spec, base_directory)});
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("obstacle " + std::to_string(spec.id) + ": " + error.what());
    }
  }
  return World(std::move(obstacles));
}

}  // namespace foresight
