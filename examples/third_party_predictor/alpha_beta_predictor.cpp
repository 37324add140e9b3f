// alpha_beta: a third-party predictor written against the Foresight SDK alone.
//
// An alpha-beta tracker per axis: after predicting x and v to the measurement's time, the
// residual r corrects them by x += alpha r and v += (beta / dt) r. It has no covariance of its
// own, so its forecasts inflate obstacles by a fixed `margin` that grows at `margin_growth` m/s
// of look-ahead: the uncertainty a user accepts for a filter this simple. The SDK's measurement
// screen refuses what every predictor refuses (unusable, another obstacle's, older than the state);
// a second fix of the same instant corrects the position only.
#include <foresight/forecast_grid.hpp>
#include <foresight/manifest.hpp>
#include <foresight/measurement_screen.hpp>
#include <foresight/param_binding.hpp>

namespace example {

using foresight::Forecast;
using foresight::Measurement;
using foresight::UpdateOutcome;
using foresight::UpdateResult;
using foresight::Vec3;

struct AlphaBetaSettings {
  double alpha = 0.5;
  double beta = 0.1;
  double horizon = 2.0;
  double step = 0.1;
  double margin = 0.1;
  double margin_growth = 0.2;
};

/// Each parameter once: key, member (its initialiser is the default), doc, range and unit.
foresight::ParamBinding<AlphaBetaSettings> declared() {
  foresight::ParamBinding<AlphaBetaSettings> p;
  using S = AlphaBetaSettings;
  p.add("alpha", &S::alpha, "position correction gain").greater_than(0.0).at_most(1.0);
  p.add("beta", &S::beta, "velocity correction gain").greater_than(0.0).at_most(2.0);
  p.add("horizon", &S::horizon, "forecast horizon").greater_than(0.0).at_most(60.0).in("s");
  p.add("step", &S::step, "forecast grid step").at_least(0.01).at_most(1.0).in("s");
  p.add("margin", &S::margin, "inflation at the start").at_least(0.0).at_most(10.0).in("m");
  p.add("margin_growth", &S::margin_growth, "standard deviation added per second of look-ahead")
      .at_least(0.0)
      .at_most(10.0)
      .in("m/s");
  return p;
}

class AlphaBetaFilter final : public foresight::TrackFilter {
 public:
  AlphaBetaFilter(const AlphaBetaSettings& settings, const Measurement& first)
      : settings_(settings),
        time_(first.time),
        position_(first.position),
        half_extent_(first.half_extent),
        obstacle_(first.obstacle) {}

  UpdateOutcome update(const Measurement& m) override {
    if (const auto rejection = foresight::screen_measurement(m, obstacle_, time_))
      return {*rejection};
    const double dt = m.time - time_;
    const Vec3 predicted = position_ + velocity_ * dt;
    const Vec3 residual = m.position - predicted;
    position_ = predicted + settings_.alpha * residual;
    if (dt > 0.0) velocity_ += (settings_.beta / dt) * residual;
    time_ = m.time;
    half_extent_ = m.half_extent;
    return {UpdateResult::accepted};
  }

  void forecast(double now, Forecast& out) const override {
    const std::size_t points = foresight::points_covering(settings_.horizon, settings_.step);
    foresight::prepare_forecast(out, obstacle_, now, settings_.step, points, half_extent_,
                                settings_.margin);
    for (std::size_t k = 0; k < points; ++k) {
      const double ahead = now - time_ + static_cast<double>(k) * settings_.step;
      out.means[k] = position_ + velocity_ * ahead;
      const double spread = settings_.margin_growth * static_cast<double>(k) * settings_.step;
      out.covariances[k] = foresight::Mat3::Identity() * spread * spread;
    }
  }

  foresight::TrackEstimate estimate() const override {
    foresight::TrackEstimate estimate;
    estimate.time = time_;
    estimate.state << position_, velocity_;
    return estimate;
  }

 private:
  AlphaBetaSettings settings_;
  double time_;
  Vec3 position_;
  Vec3 velocity_ = Vec3::Zero();
  Vec3 half_extent_;
  foresight::ObstacleId obstacle_;
};

class AlphaBetaPredictor final : public foresight::Predictor {
 public:
  foresight::ParamSchema parameters() const override { return declared().schema(); }

  void configure(const foresight::Params& params, const foresight::PluginContext&) override {
    settings_ = declared().read(params);
    // Kalata's stability region of the alpha-beta tracker: 0 < alpha, 0 < beta < 4 - 2 alpha.
    if (settings_.beta >= 4.0 - 2.0 * settings_.alpha)
      throw foresight::ConfigurationError("beta must be below 4 - 2 alpha for a stable tracker");
  }

  std::unique_ptr<foresight::TrackFilter> create_filter(const Measurement& first) override {
    return std::make_unique<AlphaBetaFilter>(settings_, first);
  }

 private:
  AlphaBetaSettings settings_;
};

}  // namespace example

FORESIGHT_PLUGIN_LIBRARY(
    FORESIGHT_PLUGIN(example::AlphaBetaPredictor, "alpha_beta", "1.0.0",
                     "Alpha-beta tracker with constant-velocity forecasts (example plugin)"))
