// Predictor conformance: the checks every predictor plugin must pass, for plugin authors to run
// from their own GoogleTest suites (like Ceres' manifold test utilities).
//
//   TEST(MyPredictor, Conforms) {
//     my::MyPredictor predictor;
//     foresight::testing::expect_predictor_conforms(predictor);
//   }
//
// It checks that the parameter schema is well formed and resolves with its defaults (plus the
// values in the options); that the lifecycle configure, activate, deactivate, cleanup can be run
// twice; that a filter fed a clean straight-line track accepts every measurement and forecasts a
// grid that starts at `now`, has a positive step, finite means and symmetric positive
// semi-definite covariances, and is the same whatever the reused Forecast held before; that
// unusable (NaN, infinite, implausible, another obstacle's) and out-of-order measurements are
// rejected with the right UpdateResult (measurement_screen.hpp) and change neither the forecast nor
// the estimate; and that a measurement at the time of the last one is not refused as out of order.
// Given `another_instance`, it also checks plugin.hpp's "Threads" contract: instances following
// their tracks at once on their own threads forecast what one instance alone does. Failures are
// reported through GoogleTest (EXPECT/ADD_FAILURE) with the lifecycle cycle and the measurement
// concerned.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "foresight/forecast.hpp"
#include "foresight/measurement.hpp"
#include "foresight/params.hpp"
#include "foresight/plugin.hpp"
#include "foresight/predictor.hpp"
#include "foresight/testing/plugin_checks.hpp"

namespace foresight {

/// Lets GoogleTest print an UpdateResult by name (found by argument-dependent lookup).
inline void PrintTo(UpdateResult result, std::ostream* os) { *os << to_string(result); }

}  // namespace foresight

namespace foresight::testing {

struct PredictorConformanceOptions {
  /// Parameter values given to the plugin; resolve() fills in the defaults of the rest.
  std::map<std::string, ParamValue> params;
  /// Handed to configure(); a logger is supplied when it has none. Set `world` for plugins that
  /// need ground truth (make it agree with track_position()).
  PluginContext context;

  // The clean straight-line track the filter is fed: position start + velocity * t at
  // t = k * period, k = 0 .. measurements - 1, each with covariance `noise` (exact positions).
  ObstacleId obstacle = 7;
  Vec3 start = Vec3(1.0, -2.0, 1.5);
  Vec3 velocity = Vec3(1.5, 0.5, -0.2);
  double period = 0.02;
  int measurements = 50;
  Mat3 noise = 0.01 * Mat3::Identity();
  Vec3 half_extent = Vec3::Constant(0.15);

  /// Makes another unconfigured instance of the predictor under test. Given, the suite also
  /// checks plugin.hpp's "Threads" contract: kInstancesAtOnce instances, configured alike, each on
  /// its own thread and each taking kThreadTracks tracks (the track above, shifted and sped up) in
  /// its own order, follow them at the same time, and each must forecast after every measurement
  /// what one instance alone does. A predictor that keeps state outside its instance and its
  /// filters (a static cache, say) fails it.
  std::function<std::unique_ptr<Predictor>()> another_instance;
};

/// The track's true position at time t.
inline Vec3 track_position(const PredictorConformanceOptions& options, double t) {
  return options.start + t * options.velocity;
}

/// The track's k-th measurement.
inline Measurement track_measurement(const PredictorConformanceOptions& options, int k) {
  Measurement m;
  m.obstacle = options.obstacle;
  m.time = k * options.period;
  m.position = track_position(options, m.time);
  m.covariance = options.noise;
  m.half_extent = options.half_extent;
  return m;
}

namespace detail {

inline bool symmetric(const Mat3& c) {
  return (c - c.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + c.cwiseAbs().maxCoeff());
}

inline bool positive_semidefinite(const Mat3& c) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(c, Eigen::EigenvaluesOnly);
  return solver.eigenvalues()(0) >= -1e-9 * (1.0 + c.cwiseAbs().maxCoeff());
}

inline bool identical(const Forecast& a, const Forecast& b) {
  return a.obstacle == b.obstacle && a.start_time == b.start_time && a.step == b.step &&
         a.means == b.means && a.covariances == b.covariances && a.half_extent == b.half_extent &&
         a.margin == b.margin;
}

inline bool identical(const TrackEstimate& a, const TrackEstimate& b) {
  return a.time == b.time && a.state == b.state && a.covariance == b.covariance;
}

inline void expect_valid_forecast(const Forecast& f, double now,
                                  const PredictorConformanceOptions& o) {
  EXPECT_GE(f.size(), 1u) << "the forecast is empty";
  ASSERT_EQ(f.means.size(), f.covariances.size()) << "means and covariances differ in length";
  EXPECT_EQ(f.obstacle, o.obstacle) << "the forecast names another obstacle";
  EXPECT_DOUBLE_EQ(f.start_time, now) << "the forecast does not start at `now`";
  EXPECT_TRUE(std::isfinite(f.step) && f.step > 0.0) << "forecast step " << f.step << " is not > 0";
  EXPECT_TRUE(f.half_extent.allFinite() && (f.half_extent.array() >= 0.0).all())
      << "half_extent " << f.half_extent.transpose() << " is not a size";
  EXPECT_TRUE(std::isfinite(f.margin) && f.margin >= 0.0)
      << "margin " << f.margin << " is not >= 0";
  for (std::size_t k = 0; k < f.size(); ++k) {
    ASSERT_TRUE(f.means[k].allFinite())
        << "mean " << k << " is not finite: " << f.means[k].transpose();
    ASSERT_TRUE(f.covariances[k].allFinite()) << "covariance " << k << " is not finite";
    ASSERT_TRUE(symmetric(f.covariances[k])) << "covariance " << k << " is not symmetric:\n"
                                             << f.covariances[k];
    ASSERT_TRUE(positive_semidefinite(f.covariances[k]))
        << "covariance " << k << " is not positive semi-definite:\n"
        << f.covariances[k];
  }
}

inline void expect_valid_estimate(const TrackEstimate& e, double now) {
  EXPECT_TRUE(std::isfinite(e.time) && e.time <= now)
      << "estimate time " << e.time << " (now " << now << ")";
  EXPECT_TRUE(e.state.allFinite()) << "estimate state is not finite: " << e.state.transpose();
  EXPECT_TRUE(e.covariance.allFinite() &&
              (e.covariance - e.covariance.transpose()).cwiseAbs().maxCoeff() <=
                  1e-9 * (1.0 + e.covariance.cwiseAbs().maxCoeff()))
      << "estimate covariance is not finite and symmetric:\n"
      << e.covariance;
}

/// A measurement that must be refused, what it must be refused as, and why.
struct BadMeasurement {
  std::string what;
  Measurement measurement;
  UpdateResult expected;
};

inline std::vector<BadMeasurement> bad_measurements(const Measurement& next,
                                                    const Measurement& last, double period) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<BadMeasurement> bad;
  auto with = [&](std::string what, auto edit, UpdateResult expected) {
    Measurement m = next;
    edit(m);
    bad.push_back({std::move(what), m, expected});
  };
  with(
      "a NaN position", [&](Measurement& m) { m.position.x() = nan; },
      UpdateResult::rejected_invalid);
  with(
      "an infinite position", [&](Measurement& m) { m.position.z() = inf; },
      UpdateResult::rejected_invalid);
  with(
      "a NaN time", [&](Measurement& m) { m.time = nan; }, UpdateResult::rejected_invalid);
  with(
      "an implausibly far position",
      [&](Measurement& m) { m.position.y() = 10.0 * kMaxPlausibleCoordinate; },
      UpdateResult::rejected_invalid);
  with(
      "a NaN covariance", [&](Measurement& m) { m.covariance(1, 1) = nan; },
      UpdateResult::rejected_invalid);
  with(
      "a negative variance", [&](Measurement& m) { m.covariance(0, 0) = -1.0; },
      UpdateResult::rejected_invalid);
  with(
      "another obstacle's id", [&](Measurement& m) { m.obstacle = next.obstacle + 1; },
      UpdateResult::rejected_invalid);
  Measurement old = last;
  old.time = last.time - period;
  bad.push_back({"a time before the last update", old, UpdateResult::rejected_out_of_order});
  return bad;
}

/// One filter's life on the straight-line track, from creation to the rejections.
inline void exercise_filter(Predictor& predictor, const PredictorConformanceOptions& o) {
  std::unique_ptr<TrackFilter> filter;
  ASSERT_NO_THROW(filter = predictor.create_filter(track_measurement(o, 0)));
  ASSERT_NE(filter, nullptr) << "create_filter() returned nullptr";
  for (int k = 1; k < o.measurements; ++k) {
    const UpdateOutcome outcome = filter->update(track_measurement(o, k));
    ASSERT_EQ(outcome.result, UpdateResult::accepted)
        << "clean measurement " << k << " of the straight-line track was "
        << to_string(outcome.result) << " (NIS " << outcome.nis << ")";
  }
  const Measurement last = track_measurement(o, o.measurements - 1);
  const double now = last.time + 0.5 * o.period;

  Forecast forecast;
  filter->forecast(now, forecast);
  expect_valid_forecast(forecast, now, o);
  expect_valid_estimate(filter->estimate(), now);

  Forecast reused;
  reused.obstacle = o.obstacle + 1;
  reused.start_time = -1.0;
  reused.means.assign(forecast.size() + 100, Vec3::Constant(-3.0));
  reused.covariances.assign(forecast.size() + 100, Mat3::Identity());
  filter->forecast(now, reused);
  EXPECT_TRUE(identical(forecast, reused))
      << "forecast() into a Forecast that held other data gave a different result";

  const TrackEstimate estimate = filter->estimate();
  for (const BadMeasurement& bad :
       bad_measurements(track_measurement(o, o.measurements), last, o.period)) {
    const UpdateOutcome outcome = filter->update(bad.measurement);
    EXPECT_EQ(outcome.result, bad.expected)
        << "a measurement with " << bad.what << " was " << to_string(outcome.result)
        << ", expected " << to_string(bad.expected);
    Forecast after;
    filter->forecast(now, after);
    EXPECT_TRUE(identical(forecast, after))
        << "a measurement with " << bad.what << " changed the forecast";
    EXPECT_TRUE(identical(estimate, filter->estimate()))
        << "a measurement with " << bad.what << " changed the estimate";
  }
  const Measurement next = track_measurement(o, o.measurements);
  const UpdateOutcome resumed = filter->update(next);
  EXPECT_EQ(resumed.result, UpdateResult::accepted)
      << "after the rejected measurements, the next clean one was " << to_string(resumed.result);
  const UpdateOutcome same_time = filter->update(next);
  EXPECT_NE(same_time.result, UpdateResult::rejected_out_of_order)
      << "a measurement at the time of the last one was refused as out of order; only older "
         "ones are (two sources may report the same instant)";
  EXPECT_NE(same_time.result, UpdateResult::rejected_invalid)
      << "a clean measurement at the time of the last one was refused as invalid";
}

inline constexpr int kThreadTracks = 4;

/// Track `variant` of the threads check: the options' track shifted and sped up, its own obstacle.
inline PredictorConformanceOptions thread_track(const PredictorConformanceOptions& o, int variant) {
  PredictorConformanceOptions track = o;
  track.obstacle = o.obstacle + 1 + variant;
  track.start = o.start + Vec3(1.0, -0.5, 0.25) * variant;
  track.velocity = o.velocity * (1.0 + 0.25 * variant);
  return track;
}

/// What one instance forecasts for each thread track, after each of its measurements; `first`
/// is the track it starts with (the others follow in order). A throw or a missing filter is a
/// failure, reported by the caller.
struct TrackForecasts {
  std::vector<std::vector<Forecast>> per_track;
  std::string failure;
};

inline TrackForecasts follow_thread_tracks(Predictor& predictor, const Params& params,
                                           const PredictorConformanceOptions& o, int first) {
  TrackForecasts out;
  out.per_track.resize(kThreadTracks);
  try {
    predictor.configure(params, o.context);
    predictor.activate();
    for (int k = 0; k < kThreadTracks; ++k) {
      const int variant = (first + k) % kThreadTracks;
      const PredictorConformanceOptions track = thread_track(o, variant);
      std::unique_ptr<TrackFilter> filter = predictor.create_filter(track_measurement(track, 0));
      if (filter == nullptr) {
        out.failure = "create_filter() returned nullptr";
        break;
      }
      std::vector<Forecast>& forecasts = out.per_track[static_cast<std::size_t>(variant)];
      for (int m = 1; m < track.measurements; ++m) {
        const Measurement measurement = track_measurement(track, m);
        filter->update(measurement);
        forecasts.emplace_back();
        filter->forecast(measurement.time + 0.5 * track.period, forecasts.back());
      }
    }
    predictor.deactivate();
    predictor.cleanup();
  } catch (const std::exception& e) {
    out.failure = std::string("threw: ") + e.what();
  }
  return out;
}

/// The check `another_instance` asks for (PredictorConformanceOptions).
inline void expect_instances_forecast_at_once(const Params& params,
                                              const PredictorConformanceOptions& o) {
  const auto seen = alone_then_at_once<Predictor>(
      o.another_instance,
      [&](Predictor& predictor, int i) { return follow_thread_tracks(predictor, params, o, i); });
  if (!seen) return;
  if (!seen->alone.failure.empty()) {
    ADD_FAILURE() << "one instance following the thread tracks: " << seen->alone.failure;
    return;
  }
  const TrackForecasts& alone = seen->alone;
  for (int i = 0; i < kInstancesAtOnce; ++i) {
    const TrackForecasts& mine = seen->together[static_cast<std::size_t>(i)];
    EXPECT_EQ(mine.failure, "") << "instance " << i + 1 << " of " << kInstancesAtOnce
                                << " following its tracks at once with the others";
    for (std::size_t t = 0; mine.failure.empty() && t < alone.per_track.size(); ++t) {
      bool same = mine.per_track[t].size() == alone.per_track[t].size();
      for (std::size_t k = 0; same && k < alone.per_track[t].size(); ++k)
        same = identical(mine.per_track[t][k], alone.per_track[t][k]);
      EXPECT_TRUE(same) << "track " << t << ": instance " << i + 1 << " of " << kInstancesAtOnce
                        << ", following it at the same time as the others (plugin.hpp, "
                           "\"Threads\"), forecast otherwise than one instance alone: does the "
                           "predictor share state between instances?";
    }
  }
}

}  // namespace detail

/// Runs every check on `predictor` (a freshly constructed, unconfigured instance).
inline void expect_predictor_conforms(Predictor& predictor,
                                      PredictorConformanceOptions options = {}) {
  EXPECT_EQ(predictor.kind(), PluginKind::predictor);
  const std::optional<Params> params = conformance_params(predictor, options.params);
  if (!params) return;
  SilentLogger logger;
  if (options.context.logger == nullptr) options.context.logger = &logger;
  for (int cycle = 1; cycle <= 2; ++cycle) {
    SCOPED_TRACE("lifecycle cycle " + std::to_string(cycle) +
                 " (configure, activate, run, deactivate, cleanup)");
    try {
      predictor.configure(*params, options.context);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "configure() threw: " << e.what();
      return;
    }
    predictor.activate();
    detail::exercise_filter(predictor, options);
    predictor.deactivate();
    predictor.cleanup();
  }
  if (options.another_instance) detail::expect_instances_forecast_at_once(*params, options);
}

}  // namespace foresight::testing
