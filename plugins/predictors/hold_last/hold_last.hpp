// hold_last: the obstacle stays where it was last measured. This is what MADER assumes without
// future knowledge, the paper's baseline (the `MADER` algorithm of the benchmark).
//
// The forecast holds the last accepted raw measurement over a fixed horizon. Its covariance is
// zero (covariance: zero, what MADER sees) or that measurement's own R (covariance: measurement;
// zero when the measurement carried none). Unusable and out-of-order measurements are rejected
// (measurement_screen.hpp); there is no statistical gate, since the model predicts nothing to
// gate against.
#pragma once

#include <memory>

#include "foresight/configured.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/predictor.hpp"
#include "foresight/update_counts.hpp"

namespace foresight::hold_last {

/// The parameters, as hold_last_parameters() declares them; the initialisers are their defaults.
struct HoldLastOptions {
  bool measurement_covariance = false;  ///< covariance: measurement
  double horizon = 10.0;                ///< s
  double forecast_step = 0.1;           ///< s
  double margin = 0.0;                  ///< m
};

ParamBinding<HoldLastOptions> hold_last_parameters();

class HoldLastFilter final : public TrackFilter {
 public:
  HoldLastFilter(const HoldLastOptions& options, const Measurement& first);

  UpdateOutcome update(const Measurement& measurement) override;
  void forecast(double now, Forecast& out) const override;
  /// [last position; 0] with covariance blkdiag(last R, 0), at the last measurement's time.
  TrackEstimate estimate() const override;

  const UpdateCounts& counts() const { return counts_; }

 private:
  HoldLastOptions options_;
  Measurement last_;
  UpdateCounts counts_;
};

class HoldLastPredictor final : public Predictor {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override { options_.reset(); }
  /// Throws std::logic_error before configure().
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override;

 private:
  Configured<HoldLastOptions> options_{"hold_last"};
};

}  // namespace foresight::hold_last
