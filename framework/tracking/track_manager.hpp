// TrackManager: one agent's obstacle tracks, with the lifecycle of the paper's Algorithm 1.
//
// The per-agent perception gate admits a measurement when its position lies within the agent's
// perception range r_p (eq. 20; we gate on the measured position because the true one is unknown
// outside simulation). A filter is created, from the predictor, when an admitted measurement of an
// untracked obstacle arrives; it is updated with every admitted measurement of that obstacle; it is
// dropped when a measurement places the obstacle outside r_p (the obstacle left D_i(t)), or when
// the obstacle has not been measured for longer than the grace period (missed measurements).
//
// Only a measurement the filter used (accepted or reinitialised) renews a track's grace period: a
// filter that rejects everything it is given has lost its obstacle, so it is dropped after the
// grace period and the next admitted measurement starts a fresh one.
//
// Filters are created by a plugin, so the manager keeps the predictor (and through it the plugin
// library) alive for as long as any filter exists. Exceptions thrown by the predictor or its
// filters propagate unchanged: the runtime translates them at its plugin boundary.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "foresight/output.hpp"
#include "foresight/predictor.hpp"
#include "foresight/run_metrics.hpp"

namespace foresight {

struct TrackManagerOptions {
  double perception_range = 10.0;  ///< r_p (m), > 0
  double grace_period = 1.0;       ///< s without a used measurement before a track is dropped, >= 0
};

class TrackManager {
 public:
  /// Throws std::invalid_argument for a null predictor or options out of range.
  TrackManager(std::shared_ptr<Predictor> predictor, TrackManagerOptions options);

  /// Feeds one batch of measurements (in time order) as seen by an agent at `agent_position`,
  /// then drops tracks not measured since now - grace_period.
  ///
  /// Counting: a measurement with a defect (measurement_defect) counts as rejected_invalid and is
  /// otherwise ignored; it is never gated, so it is not in `measurements`. A valid one outside r_p
  /// is not counted (it only ends its obstacle's track, if any). A valid one inside r_p counts in
  /// `measurements` and in exactly one outcome: the first of a track counts as accepted (it
  /// initialised the filter), the others by their UpdateResult.
  ///
  /// With `updates`, every measurement given to a track (the first of a track included) is
  /// appended to it with its outcome and the filter's estimate() after it; `agent` is left 0 for
  /// the caller, which knows whose tracks these are.
  void process(const std::vector<Measurement>& batch, const Vec3& agent_position, double now,
               std::vector<TrackUpdate>* updates = nullptr);

  /// The forecast of every live track from `now` on, ordered by obstacle id; `out` is reused.
  void forecasts(double now, std::vector<Forecast>& out) const;

  std::vector<ObstacleId> tracked() const;
  const TrackingCounts& counts() const { return counts_; }

 private:
  struct Track {
    std::unique_ptr<TrackFilter> filter;
    double last_measured = 0.0;  ///< time of the last measurement the filter used
  };

  void admit(const Measurement& measurement, std::vector<TrackUpdate>* updates);
  std::size_t& counter(UpdateResult result);
  void drop_unmeasured_since(double time);

  std::shared_ptr<Predictor> predictor_;  // declared first: outlives every filter in tracks_
  TrackManagerOptions options_;
  std::map<ObstacleId, Track> tracks_;
  TrackingCounts counts_;
};

}  // namespace foresight
