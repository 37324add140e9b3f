#include "oracle.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "forecast_grid.hpp"
#include "forecast_limit.hpp"
#include "foresight/errors.hpp"
#include "foresight/forecast_grid.hpp"
#include "foresight/measurement_screen.hpp"

namespace foresight::oracle {

OracleFilter::OracleFilter(const OracleOptions& options, const GroundTruth& world,
                           std::size_t index, const Measurement& first)
    : options_(options),
      world_(&world),
      index_(index),
      obstacle_(first.obstacle),
      time_(first.time) {}

UpdateOutcome OracleFilter::update(const Measurement& measurement) {
  if (const auto rejection = screen_measurement(measurement, obstacle_, time_))
    return counts_.record({*rejection});
  time_ = measurement.time;
  return counts_.record({UpdateResult::accepted});
}

void OracleFilter::forecast(double now, Forecast& out) const {
  const double start = std::max(now, time_);
  const std::size_t points = points_covering(options_.horizon, options_.forecast_step);
  const Vec3 half_extent = world_->obstacle(index_, start).half_extent;
  prepare_forecast(out, obstacle_, start, options_.forecast_step, points, half_extent,
                   options_.margin);
  for (std::size_t k = 0; k < points; ++k)
    out.means[k] = world_->obstacle(index_, out.time_at(k)).position;
  std::fill(out.covariances.begin(), out.covariances.end(), Mat3::Zero());
}

TrackEstimate OracleFilter::estimate() const {
  const ObstacleTruth truth = world_->obstacle(index_, time_);
  TrackEstimate estimate;
  estimate.time = time_;
  estimate.state << truth.position, truth.velocity;
  return estimate;
}

ParamBinding<OracleOptions> oracle_parameters() {
  ParamBinding<OracleOptions> p;
  predictors::add_horizon(p, &OracleOptions::horizon);
  predictors::add_forecast_step(p, &OracleOptions::forecast_step);
  predictors::add_margin(p, &OracleOptions::margin);
  return p;
}

ParamSchema OraclePredictor::parameters() const { return oracle_parameters().schema(); }

void OraclePredictor::configure(const Params& params, const PluginContext& context) {
  if (context.world == nullptr)
    throw ConfigurationError(
        "oracle needs a simulated world (PluginContext::world is null): it cannot run on replayed "
        "or live data; use kf_cv or hold_last");
  const OracleOptions options = oracle_parameters().read(params);
  predictors::check_forecast_horizon("oracle", options.horizon, options.forecast_step, context.run);
  world_ = context.world;
  options_ = options;
}

void OraclePredictor::cleanup() {
  options_.reset();
  world_ = nullptr;
}

std::unique_ptr<TrackFilter> OraclePredictor::create_filter(const Measurement& first) {
  const OracleOptions& options = options_.in("create_filter()");
  const std::optional<std::size_t> index = world_->index_of(first.obstacle);
  if (!index)
    throw std::runtime_error(
        "oracle: the simulated world has no obstacle with id " + std::to_string(first.obstacle) +
        ", but the sensing source measured one; their obstacle lists disagree");
  return std::make_unique<OracleFilter>(options, *world_, *index, first);
}

}  // namespace foresight::oracle
