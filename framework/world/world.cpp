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

}  // namespace

World::World(std::vector<Obstacle> obstacles) : obstacles_(std::move(obstacles)) {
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

ObstacleTruth World::obstacle(std::size_t index, double t) const {
  if (index >= obstacles_.size()) {
    throw std::out_of_range("World::obstacle: index " + std::to_string(index) + " is not below " +
                            std::to_string(obstacles_.size()));
  }
  const Obstacle& obstacle = obstacles_[index];
  ObstacleTruth truth{obstacle.id, Vec3::Zero(), Vec3::Zero(), obstacle.half_extent};
  try {
    truth.position = obstacle.motion->position(t);
    truth.velocity = obstacle.motion->velocity(t);
  } catch (const MotionUndefinedError& error) {
    fail(index, t, error.axis(), error.what());
  }
  if (!truth.position.allFinite() || !truth.velocity.allFinite())
    fail(index, t, -1,
         "position " + detail::number_text(truth.position) + ", velocity " +
             detail::number_text(truth.velocity) + " at t = " + detail::number_text(t) +
             " are not finite (the motion's numbers overflow)");
  return truth;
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
      ObstacleTruth truth;
      try {
        truth = world.obstacle(index, t);
      } catch (const WorldEvaluationError& error) {
        return error.failure();
      }
      for (int axis = 0; axis < 3; ++axis) {
        const double coordinate = truth.position[axis];
        if (std::abs(coordinate) <= max_coordinate) continue;
        return WorldFailure{
            index, truth.id, t, axis,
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
