// GroundTruth: the simulated world's true obstacle motion, offered to plugins that legitimately
// need it in simulation (sim_mocap measures it; the oracle predictor forecasts with it).
//
// It exists only in simulation: PluginContext::world is nullptr when the pipeline runs on replayed
// or live data, and a plugin that needs it must refuse to configure with a ConfigurationError.
// Calls come from the runtime thread only.
#pragma once

#include <cstddef>
#include <optional>

#include "foresight/types.hpp"

namespace foresight {

struct ObstacleTruth {
  ObstacleId id = 0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 half_extent = Vec3::Zero();
};

class GroundTruth {
 public:
  virtual ~GroundTruth() = default;
  virtual std::size_t obstacle_count() const = 0;
  /// The obstacle with index `index` (0 <= index < obstacle_count()) at time t.
  virtual ObstacleTruth obstacle(std::size_t index, double t) const = 0;
  virtual std::optional<std::size_t> index_of(ObstacleId id) const = 0;
};

}  // namespace foresight
