#include "tracking/track_manager.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace foresight {

namespace {

void check_options(const TrackManagerOptions& options) {
  if (!(std::isfinite(options.perception_range) && options.perception_range > 0.0))
    throw std::invalid_argument(
        "TrackManager: perception_range must be a finite value > 0 m, got " +
        std::to_string(options.perception_range));
  if (!(std::isfinite(options.grace_period) && options.grace_period >= 0.0))
    throw std::invalid_argument("TrackManager: grace_period must be a finite value >= 0 s, got " +
                                std::to_string(options.grace_period));
}

bool is_used(UpdateResult result) {
  return result == UpdateResult::accepted || result == UpdateResult::reinitialised;
}

}  // namespace

TrackManager::TrackManager(std::shared_ptr<Predictor> predictor, TrackManagerOptions options)
    : predictor_(std::move(predictor)), options_(options) {
  if (predictor_ == nullptr) throw std::invalid_argument("TrackManager: no predictor");
  check_options(options_);
}

void TrackManager::process(const std::vector<Measurement>& batch, const Vec3& agent_position,
                           double now, std::vector<TrackUpdate>* updates) {
  // A non-finite agent position would make every distance NaN and so pass no gate silently.
  if (!agent_position.allFinite())
    throw std::invalid_argument("TrackManager::process: the agent position is not finite");
  if (!std::isfinite(now)) throw std::invalid_argument("TrackManager::process: now is not finite");

  for (const Measurement& measurement : batch) {
    if (measurement_defect(measurement) != nullptr) {
      ++counts_.rejected_invalid;
      continue;
    }
    if ((measurement.position - agent_position).norm() > options_.perception_range) {
      // Algorithm 1's exit: the obstacle left D_i(t), its filter is terminated.
      if (tracks_.erase(measurement.obstacle) > 0) ++counts_.tracks_dropped;
      continue;
    }
    admit(measurement, updates);
  }
  drop_unmeasured_since(now - options_.grace_period);
}

void TrackManager::admit(const Measurement& measurement, std::vector<TrackUpdate>* updates) {
  const auto record = [&](const UpdateOutcome& outcome, const TrackFilter& filter) {
    if (updates != nullptr)
      updates->push_back({0, measurement.obstacle, measurement.time, outcome, filter.estimate()});
  };
  ++counts_.measurements;
  const auto found = tracks_.find(measurement.obstacle);
  if (found == tracks_.end()) {
    std::unique_ptr<TrackFilter> filter = predictor_->create_filter(measurement);
    if (filter == nullptr) {
      ++counts_.rejected_invalid;
      return;
    }
    record(UpdateOutcome{}, *filter);
    tracks_.emplace(measurement.obstacle, Track{std::move(filter), measurement.time});
    ++counts_.tracks_created;
    ++counts_.accepted;
    return;
  }
  Track& track = found->second;
  const UpdateOutcome outcome = track.filter->update(measurement);
  ++counter(outcome.result);
  if (is_used(outcome.result))
    track.last_measured = std::max(track.last_measured, measurement.time);
  record(outcome, *track.filter);
}

std::size_t& TrackManager::counter(UpdateResult result) {
  switch (result) {
    case UpdateResult::accepted:
      return counts_.accepted;
    case UpdateResult::reinitialised:
      return counts_.reinitialised;
    case UpdateResult::rejected_invalid:
      return counts_.rejected_invalid;
    case UpdateResult::rejected_outlier:
      return counts_.rejected_outlier;
    case UpdateResult::rejected_out_of_order:
      return counts_.rejected_out_of_order;
  }
  throw std::runtime_error("TrackManager: a filter returned an unknown UpdateResult " +
                           std::to_string(static_cast<int>(result)));
}

void TrackManager::drop_unmeasured_since(double time) {
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (it->second.last_measured < time) {
      it = tracks_.erase(it);
      ++counts_.tracks_dropped;
    } else {
      ++it;
    }
  }
}

void TrackManager::forecasts(double now, std::vector<Forecast>& out) const {
  out.resize(tracks_.size());
  std::size_t i = 0;
  for (const auto& [id, track] : tracks_) {
    track.filter->forecast(now, out[i]);
    out[i].obstacle = id;  // the manager, not the plugin, knows which track this is
    ++i;
  }
}

std::vector<ObstacleId> TrackManager::tracked() const {
  std::vector<ObstacleId> ids;
  ids.reserve(tracks_.size());
  for (const auto& entry : tracks_) ids.push_back(entry.first);
  return ids;
}

}  // namespace foresight
