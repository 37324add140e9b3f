// World: the simulated world's obstacles and their true motion; the GroundTruth that sim_mocap
// measures and the oracle forecasts with, and that the metrics check collisions against.
//
// A motion may have no finite position or velocity at some time (an expression such as
// sqrt(10 - t) after t = 10, a sampled spline whose numbers overflow). obstacle() then throws
// WorldEvaluationError, which says which obstacle, at what time and, for an expression, which
// axis, and the world keeps the first such failure: a plugin that asked (sim_mocap measuring it)
// reports its own failure, and the host then learns from first_failure() that the world was the
// cause, to name the key of the obstacle in the pipeline file instead of the plugin.
//
// A run asks for each obstacle at the same instant several times in a step (sim_mocap measures
// it, the referee reads it at both ends of the step, the run log records it), and an expression's
// velocity costs four evaluations of its formulas. The world keeps each obstacle's last two
// answers and gives them again for the same instant (bit for bit the same t): a motion is a pure
// function of t, so the answer is the one evaluating again would give.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "foresight/ground_truth.hpp"
#include "world/motion.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight {

/// Where and when the world could not be evaluated.
struct WorldFailure {
  std::size_t index = 0;  ///< the obstacle's index in the world
  ObstacleId id = 0;
  double time = 0.0;
  int axis = -1;  ///< 0, 1, 2: the expression of that axis failed; -1: not one axis'
  std::string message;
};

class WorldEvaluationError : public std::domain_error {
 public:
  explicit WorldEvaluationError(WorldFailure failure)
      : std::domain_error(failure.message), failure_(std::move(failure)) {}
  const WorldFailure& failure() const { return failure_; }

 private:
  WorldFailure failure_;
};

class World final : public GroundTruth {
 public:
  struct Obstacle {
    ObstacleId id = 0;
    Vec3 half_extent = Vec3::Zero();
    std::unique_ptr<Motion> motion;
  };

  /// Throws std::invalid_argument on duplicate ids, a missing motion or a negative or non-finite
  /// half_extent.
  explicit World(std::vector<Obstacle> obstacles);

  std::size_t obstacle_count() const override;
  /// Throws std::out_of_range for an index >= obstacle_count(), and WorldEvaluationError when the
  /// position or velocity is not finite (recorded as first_failure() if it is the first).
  ObstacleTruth obstacle(std::size_t index, double t) const override;
  /// The position alone (a fifth of an expression's cost); throws as obstacle() does.
  Vec3 position(std::size_t index, double t) const;
  std::optional<std::size_t> index_of(ObstacleId id) const override;
  /// Throws std::out_of_range for an index >= obstacle_count().
  ObstacleId id_of(std::size_t index) const { return checked(index).id; }

  /// The first evaluation that failed, if any did.
  const std::optional<WorldFailure>& first_failure() const { return first_failure_; }

 private:
  /// An obstacle's last two answers; `newer` is the index of the later one.
  struct RecentAnswers {
    std::array<std::optional<ObstacleTruth>, 2> truth;
    std::array<double, 2> time{};
    int newer = 0;
  };

  const Obstacle& checked(std::size_t index) const;
  ObstacleTruth evaluate(std::size_t index, double t) const;
  /// evaluate() of the motion's `what` ("position", "velocity") at t, its failures as fail()'s.
  template <typename Evaluate>
  Vec3 motion_value(std::size_t index, double t, const char* what, const Evaluate& evaluate) const;
  [[noreturn]] void fail(std::size_t index, double t, int axis, const std::string& what) const;

  std::vector<Obstacle> obstacles_;
  std::unordered_map<ObstacleId, std::size_t> index_by_id_;
  // Calls come from one thread (the run loop's).
  mutable std::optional<WorldFailure> first_failure_;
  mutable std::vector<RecentAnswers> recent_;
};

/// Evaluates the positions of obstacles `indices` at each of `times` and returns the first failure
/// (the earliest time, then the lowest index): a position that is not finite, or a coordinate
/// beyond +-max_coordinate (its axis is the failure's), or nothing when there is none. Velocities
/// are not evaluated: at five times the cost, they would make this check most of a short run's
/// work; a velocity undefined where the positions around it are not is met by the run.
std::optional<WorldFailure> first_failure_at(
    const World& world, const std::vector<std::size_t>& indices, const std::vector<double>& times,
    double max_coordinate = std::numeric_limits<double>::infinity());

/// Builds every spec's motion; errors name the obstacle id and the problem.
World build_world(const std::vector<ObstacleSpec>& specs, const std::string& base_directory);

/// Draws every drawn parameter of `spec` (in order) from a stream seeded with `seed`, and fixes it
/// at the value drawn, so that make_motion() can build it. The runtime seeds it from the run seed
/// and the obstacle's id, so each obstacle of each seed flies its own sample.
void draw_parameters(ObstacleSpec& spec, std::uint64_t seed);

}  // namespace foresight
