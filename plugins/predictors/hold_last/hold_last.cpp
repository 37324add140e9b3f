#include "hold_last.hpp"

#include <algorithm>
#include <string>

#include "forecast_grid.hpp"
#include "forecast_limit.hpp"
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

ParamBinding<HoldLastOptions> hold_last_parameters() {
  ParamBinding<HoldLastOptions> p;
  p.add("covariance", &HoldLastOptions::measurement_covariance,
        {{"zero", false}, {"measurement", true}},
        "forecast covariance: zero (what MADER sees) or the last measurement's R");
  predictors::add_horizon(p, &HoldLastOptions::horizon);
  predictors::add_forecast_step(p, &HoldLastOptions::forecast_step);
  predictors::add_margin(p, &HoldLastOptions::margin);
  return p;
}

ParamSchema HoldLastPredictor::parameters() const { return hold_last_parameters().schema(); }

void HoldLastPredictor::configure(const Params& params, const PluginContext& context) {
  const HoldLastOptions options = hold_last_parameters().read(params);
  predictors::check_forecast_horizon("hold_last", options.horizon, options.forecast_step,
                                     context.run);
  options_ = options;
}

std::unique_ptr<TrackFilter> HoldLastPredictor::create_filter(const Measurement& first) {
  return std::make_unique<HoldLastFilter>(options_.in("create_filter()"), first);
}

}  // namespace foresight::hold_last
