// TrackManager: one agent's obstacle tracks, with the lifecycle of the paper's Algorithm 1.
//
// The per-agent perception gate admits a measurement when its position lies within the agent's
// perception range r_p (eq. 20; we gate on the measured position because the true one is unknown
// outside simulation). A filter is created, from the predictor, when an admitted measurement of an
// untracked obstacle arrives; it is updated with every admitted measurement of that obstacle; it is
// dropped when a measurement places the obstacle outside r_p (the obstacle left D_i(t)), or when
// the obstacle has not been measured for longer than the grace period (missed measurements).
//
// Filters are created by a plugin, so the manager keeps the predictor (and through it the plugin
// library) alive for as long as any filter exists.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "foresight/predictor.hpp"
#include "foresight/run_metrics.hpp"

namespace foresight {

struct TrackManagerOptions {
  double perception_range = 10.0;  ///< r_p (m)
  double grace_period = 1.0;       ///< s without a measurement before a track is dropped
};

class TrackManager {
 public:
  TrackManager(std::shared_ptr<Predictor> predictor, TrackManagerOptions options);

  /// Feeds one batch of measurements (in time order) as seen by an agent at `agent_position`,
  /// then drops tracks not measured since now - grace_period.
  void process(const std::vector<Measurement>& batch, const Vec3& agent_position, double now);

  /// The forecast of every live track from `now` on, ordered by obstacle id; `out` is reused.
  void forecasts(double now, std::vector<Forecast>& out) const;

  std::vector<ObstacleId> tracked() const;
  const TrackingCounts& counts() const { return counts_; }

 private:
  struct Track {
    std::unique_ptr<TrackFilter> filter;
    double last_measured = 0.0;
  };

  std::shared_ptr<Predictor> predictor_;  // declared first: outlives every filter in tracks_
  TrackManagerOptions options_;
  std::map<ObstacleId, Track> tracks_;
  TrackingCounts counts_;
};

}  // namespace foresight
