#include "hold_last.hpp"

#include <algorithm>

#include "forecast_grid.hpp"
#include "foresight/forecast_grid.hpp"
#include "foresight/measurement_screen.hpp"

namespace foresight::hold_last {

HoldLastFilter::HoldLastFilter(const HoldLastOptions& options, const Measurement& first)
    : options_(options), last_(first) {}

UpdateOutcome HoldLastFilter::update(const Measurement& measurement) {
  if (const auto rejection = screen_measurement(measurement, last_.obstacle, last_.time))
    return counts_.record({*rejection});
  last_ = measurement;
  return counts_.record({UpdateResult::accepted});
}

void HoldLastFilter::forecast(double now, Forecast& out) const {
  const std::size_t points = points_covering(options_.horizon, options_.forecast_step);
  prepare_forecast(out, last_.obstacle, std::max(now, last_.time), options_.forecast_step, points,
                   last_.half_extent, options_.margin);
  const Mat3 covariance = options_.measurement_covariance
                              ? (0.5 * (last_.covariance + last_.covariance.transpose())).eval()
                              : Mat3::Zero();
  std::fill(out.means.begin(), out.means.end(), last_.position);
  std::fill(out.covariances.begin(), out.covariances.end(), covariance);
}

TrackEstimate HoldLastFilter::estimate() const {
  TrackEstimate estimate;
  estimate.time = last_.time;
  estimate.state.head<3>() = last_.position;
  estimate.covariance.topLeftCorner<3, 3>() = last_.covariance;
  return estimate;
}

ParamSchema HoldLastPredictor::parameters() const {
  ParamSchema schema;
  schema.add(
      ParamSpec::text("covariance", "zero",
                      "forecast covariance: zero (what MADER sees) or the last measurement's R")
          .one_of({"zero", "measurement"}));
  schema.add(predictors::horizon_param(10.0));
  schema.add(predictors::forecast_step_param());
  schema.add(predictors::margin_param());
  return schema;
}

void HoldLastPredictor::configure(const Params& params, const PluginContext& /*context*/) {
  HoldLastOptions options;
  options.measurement_covariance = params.text("covariance") == "measurement";
  options.horizon = params.real("horizon");
  options.forecast_step = params.real("forecast_step");
  options.margin = params.real("margin");
  options_ = options;
}

std::unique_ptr<TrackFilter> HoldLastPredictor::create_filter(const Measurement& first) {
  return std::make_unique<HoldLastFilter>(options_.in("create_filter()"), first);
}

}  // namespace foresight::hold_last
