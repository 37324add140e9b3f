// World: the simulated world's obstacles and their true motion; the GroundTruth that sim_mocap
// measures and the oracle forecasts with, and that the metrics check collisions against.
//
// A motion may have no finite position or velocity at some time (an expression such as
// sqrt(10 - t) after t = 10, a sampled spline whose numbers overflow). obstacle() then throws
// WorldEvaluationError, which says which obstacle, at what time and, for an expression, which
// axis, and the world keeps the first such failure: a plugin that asked (sim_mocap measuring it)
// reports its own failure, and the host then learns from first_failure() that the world was the
// cause, to name the key of the obstacle in the pipeline file instead of the plugin.
#pragma once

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
  std::optional<std::size_t> index_of(ObstacleId id) const override;

  /// The first evaluation that failed, if any did.
  const std::optional<WorldFailure>& first_failure() const { return first_failure_; }

 private:
  [[noreturn]] void fail(std::size_t index, double t, int axis, const std::string& what) const;

  std::vector<Obstacle> obstacles_;
  std::unordered_map<ObstacleId, std::size_t> index_by_id_;
  mutable std::optional<WorldFailure> first_failure_;  // calls come from one thread
};

/// Evaluates obstacles `indices` at each of `times` and returns the first failure (the earliest
/// time, then the lowest index): a value that is not finite, or a coordinate of the position
/// beyond +-max_coordinate (its axis is the failure's), or nothing when there is none.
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
