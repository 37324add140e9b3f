#include "kf_cv_filter.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "covariance_guard.hpp"
#include "cv_update.hpp"
#include "filter_settings.hpp"
#include "foresight/forecast_grid.hpp"
#include "foresight/measurement_screen.hpp"

namespace foresight::kf_cv {

KfCvFilter::KfCvFilter(const KfCvOptions& options, const Measurement& first)
    : options_(options),
      obstacle_(first.obstacle),
      process_noise_(options.accel_noise_density, options.adaptation),
      gate_(options.gate_threshold, options.max_consecutive_outliers) {
  const std::optional<Mat3> noise = predictors::measurement_noise(options_, first);
  if (!noise)
    throw std::invalid_argument(
        "kf_cv: the first measurement of obstacle " + std::to_string(first.obstacle) +
        " has no usable noise covariance R (it carries none and measurement_variance is empty, or "
        "it is not positive definite); the filter cannot start from it");
  start_from(first, *noise);
}

void KfCvFilter::start_from(const Measurement& m, const Mat3& noise) {
  belief_ = predictors::CvGaussian();
  belief_.position = m.position;
  belief_.pp = noise;
  belief_.vv.diagonal().setConstant(options_.initial_velocity_sigma *
                                    options_.initial_velocity_sigma);
  time_ = m.time;
  half_extent_ = m.half_extent;
  awaiting_second_fix_ = options_.initialisation == Initialisation::two_point;
  process_noise_.reset();
  gate_.reset();
  history_.clear();
  remember();
}

bool KfCvFilter::windowed() const {
  return options_.adaptation.enabled && options_.adaptation.window > 0.0;
}

const KfCvFilter::Snapshot* KfCvFilter::window_start(double now) {
  if (!windowed()) return nullptr;
  const double start = now - options_.adaptation.window;
  while (history_.size() >= 2 && history_[1].time <= start) history_.pop_front();
  return !history_.empty() && history_.front().time <= start ? &history_.front() : nullptr;
}

void KfCvFilter::remember() {
  if (!windowed()) return;
  if (history_.empty() || time_ - history_.back().time >= options_.adaptation.window / 8.0)
    history_.push_back({time_, belief_});
}

void KfCvFilter::observe_residual(const Measurement& m, const Mat3& noise,
                                  const predictors::CvGaussian& prior, const Innovation& innovation,
                                  double dt) {
  if (const Snapshot* start = window_start(m.time)) {
    // Predicted with today's q: the evidence asks whether the q in use now explains the window's
    // error, so q stops rising as soon as it does (with the q of then, it would keep rising for a
    // whole window after that).
    predictors::CvGaussian past = start->belief;
    predictors::predict(past, m.time - start->time, process_noise_.density());
    process_noise_.observe(m.position - past.position, past.pp.diagonal(), noise.diagonal(), dt);
    return;
  }
  process_noise_.observe(innovation.residual, prior.pp.diagonal(), noise.diagonal(), dt);
}

void KfCvFilter::take_second_fix(const Measurement& m, const Mat3& noise) {
  const double dt = m.time - time_;
  predictors::CvGaussian two_point;
  two_point.position = m.position;
  two_point.velocity = (m.position - belief_.position) / dt;
  two_point.pp = noise;
  two_point.pv = noise / dt;
  two_point.vv = (belief_.pp + noise) / (dt * dt);
  two_point.vv.diagonal() += process_noise_.density() * (dt / 3.0);
  belief_ = two_point;
  awaiting_second_fix_ = false;
  history_.clear();  // the single-point stand-in is no prediction to judge q by
}

UpdateOutcome KfCvFilter::update(const Measurement& measurement) {
  if (const auto rejection = screen_measurement(measurement, obstacle_, time_))
    return counts_.record({*rejection});
  const std::optional<Mat3> noise = predictors::measurement_noise(options_, measurement);
  if (!noise) return counts_.record({UpdateResult::rejected_invalid});

  const double dt = measurement.time - time_;
  predictors::CvGaussian prior = belief_;
  predictors::predict(prior, dt, process_noise_.density());
  const Innovation innovation = compute_innovation(prior, measurement.position, *noise);
  if (!innovation.valid()) return counts_.record({UpdateResult::rejected_invalid});

  const UpdateResult verdict = gate_.judge(innovation.nis);
  if (verdict == UpdateResult::rejected_outlier) return counts_.record({verdict, innovation.nis});
  if (verdict == UpdateResult::reinitialised) {
    start_from(measurement, *noise);
    return counts_.record({verdict, innovation.nis});
  }

  if (awaiting_second_fix_ && dt > 0.0) {
    take_second_fix(measurement, *noise);
  } else {
    observe_residual(measurement, *noise, prior, innovation, dt);
    joseph_update(prior, innovation, *noise);
    belief_ = prior;
  }
  if (predictors::ensure_positive_definite(belief_)) ++covariance_repairs_;
  time_ = measurement.time;
  remember();
  half_extent_ = measurement.half_extent;
  return counts_.record({UpdateResult::accepted, innovation.nis});
}

void KfCvFilter::forecast(double now, Forecast& out) const {
  // The filter does not retrodict: a `now` before the last update forecasts from that update.
  const double start = std::max(now, time_);
  const double lead = start - time_;
  const std::size_t steps = predictors::adaptive_horizon_steps(belief_.velocity.norm(), options_);
  prepare_forecast(out, obstacle_, start, options_.forecast_step, steps + 1, half_extent_,
                   options_.margin);
  const predictors::PositionCovarianceAhead covariance_ahead(belief_, process_noise_.density());
  for (std::size_t k = 0; k <= steps; ++k) {
    const double tau = lead + static_cast<double>(k) * options_.forecast_step;
    const double gain = options_.velocity_reversion.displacement_gain(tau);
    out.means[k] = belief_.position + gain * belief_.velocity;
    out.covariances[k] =
        covariance_ahead.with_gains(gain, options_.velocity_reversion.noise_position_variance(tau));
  }
}

TrackEstimate KfCvFilter::estimate() const {
  return {time_, belief_.state(), belief_.covariance()};
}

}  // namespace foresight::kf_cv
