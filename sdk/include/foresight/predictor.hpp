// Predictor: a factory of per-obstacle filters that forecast where an obstacle is going.
//
// The host's track manager owns the lifecycle of the paper's Algorithm 1: when an obstacle's
// measurement falls inside an agent's perception range it calls create_filter() with that first
// measurement; afterwards every measurement of that obstacle goes to the filter's update(); when
// the obstacle leaves the range (or is not seen for the grace period) the filter is destroyed.
// Before each replan the host asks every live filter for a forecast from the planning time on.
//
// update() is gated: a measurement that cannot be used (non-finite, implausible, of another
// obstacle, older than the filter's state) or that is a statistical outlier is rejected and
// reported in the outcome, never absorbed into the state; a measurement at the time of the last
// one is usable. measurement_screen.hpp makes the first checks, nis_gate.hpp the statistical one.
// The host counts the outcomes, and after every update hands outputs the filter's estimate()
// (StepRecord::updates; the run log writes them as `estimate` rows).
#pragma once

#include <limits>
#include <memory>

#include "foresight/forecast.hpp"
#include "foresight/measurement.hpp"
#include "foresight/plugin.hpp"

namespace foresight {

enum class UpdateResult {
  accepted,          ///< the measurement entered the state
  reinitialised,     ///< the filter restarted from this measurement (e.g. after repeated outliers)
  rejected_invalid,  ///< unusable: non-finite or implausible values (see measurement_defect)
  rejected_outlier,  ///< failed the statistical gate (NIS above the threshold)
  rejected_out_of_order,  ///< older than the filter's current state
};

inline const char* to_string(UpdateResult result) {
  switch (result) {
    case UpdateResult::accepted:
      return "accepted";
    case UpdateResult::reinitialised:
      return "reinitialised";
    case UpdateResult::rejected_invalid:
      return "rejected_invalid";
    case UpdateResult::rejected_outlier:
      return "rejected_outlier";
    case UpdateResult::rejected_out_of_order:
      return "rejected_out_of_order";
  }
  return "?";
}

struct UpdateOutcome {
  UpdateResult result = UpdateResult::accepted;
  /// Normalised innovation squared y' S^-1 y when the filter computed one, else NaN.
  double nis = std::numeric_limits<double>::quiet_NaN();
};

/// A filter's posterior at its last update, in the paper's state layout [q; q_dot].
struct TrackEstimate {
  double time = 0.0;
  Vec6 state = Vec6::Zero();
  Mat6 covariance = Mat6::Zero();
};

class TrackFilter {
 public:
  virtual ~TrackFilter() = default;
  virtual UpdateOutcome update(const Measurement& measurement) = 0;
  /// Writes the forecast from `now` (>= the last update time) into `out`, reusing its storage.
  /// The filter chooses the horizon (for kf_cv, the adaptive horizon of eq. 19).
  virtual void forecast(double now, Forecast& out) const = 0;
  /// The posterior at the last update (a filter without a velocity or a covariance reports zeros
  /// there); the host records it after every update.
  virtual TrackEstimate estimate() const = 0;
};

class Predictor : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::predictor;
  PluginKind kind() const final { return kKind; }
  /// A filter initialised from `first`, which has passed measurement_defect() == nullptr, or
  /// nullptr when this predictor cannot start from it (e.g. it carries no noise covariance and
  /// none is configured): the host then counts it as rejected_invalid and creates no track.
  virtual std::unique_ptr<TrackFilter> create_filter(const Measurement& first) = 0;
};

}  // namespace foresight
