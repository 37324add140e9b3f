// oracle: the true future of each obstacle, read from the simulated world (the benchmark's
// `ORACLE+MADER`, the ceiling any predictor can reach).
//
// It needs PluginContext::world, so it exists only in simulation: configure() refuses a pipeline
// without one. Measurements only pace the filter (unusable and out-of-order ones are rejected like
// everywhere else, see measurement_screen.hpp); the forecast is the world's truth at
// now + k step over a fixed horizon, with zero covariance and the world's box half-extent. The
// world must outlive every filter (the host owns both and drops filters first).
#pragma once

#include <cstddef>
#include <memory>

#include "foresight/configured.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/predictor.hpp"
#include "foresight/update_counts.hpp"

namespace foresight::oracle {

/// The parameters, as oracle_parameters() declares them; the initialisers are their defaults.
struct OracleOptions {
  double horizon = 10.0;       ///< s
  double forecast_step = 0.1;  ///< s
  double margin = 0.0;         ///< m
};

ParamBinding<OracleOptions> oracle_parameters();

class OracleFilter final : public TrackFilter {
 public:
  OracleFilter(const OracleOptions& options, const GroundTruth& world, std::size_t index,
               const Measurement& first);

  UpdateOutcome update(const Measurement& measurement) override;
  void forecast(double now, Forecast& out) const override;
  /// The world's true [q; q_dot] at the last measurement's time, with zero covariance.
  TrackEstimate estimate() const override;

  const UpdateCounts& counts() const { return counts_; }

 private:
  OracleOptions options_;
  const GroundTruth* world_;
  std::size_t index_;
  ObstacleId obstacle_;
  double time_;
  UpdateCounts counts_;
};

class OraclePredictor final : public Predictor {
 public:
  ParamSchema parameters() const override;
  /// Throws ConfigurationError when context.world is nullptr.
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override;
  /// Throws std::logic_error before configure(), and std::runtime_error naming the obstacle when
  /// the world has no obstacle with first.obstacle's id (the sensing source and the world
  /// disagree, which no forecast can paper over).
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override;

 private:
  Configured<OracleOptions> options_{"oracle"};
  const GroundTruth* world_ = nullptr;
};

}  // namespace foresight::oracle
