// World: the simulated world's obstacles and their true motion; the GroundTruth that sim_mocap
// measures and the oracle forecasts with, and that the metrics check collisions against.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "foresight/ground_truth.hpp"
#include "world/motion.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight {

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
  /// Throws std::out_of_range for an index >= obstacle_count().
  ObstacleTruth obstacle(std::size_t index, double t) const override;
  std::optional<std::size_t> index_of(ObstacleId id) const override;

 private:
  std::vector<Obstacle> obstacles_;
  std::unordered_map<ObstacleId, std::size_t> index_by_id_;
};

/// Builds every spec's motion; errors name the obstacle id and the problem.
World build_world(const std::vector<ObstacleSpec>& specs, const std::string& base_directory);

/// Draws every drawn parameter of `spec` (in order) from a stream seeded with `seed`, and fixes it
/// at the value drawn, so that make_motion() can build it. The runtime seeds it from the run seed
/// and the obstacle's id, so each obstacle of each seed flies its own sample.
void draw_parameters(ObstacleSpec& spec, std::uint64_t seed);

}  // namespace foresight
