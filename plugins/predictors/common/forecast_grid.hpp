// The time grid every built-in predictor writes its forecast on, and the parameters that shape it.
//
// A forecast is filled in place on every replan, so prepare_forecast() only resizes the caller's
// vectors: once they have grown to the longest horizon used, forecasting allocates nothing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "foresight/forecast.hpp"
#include "foresight/params.hpp"

namespace foresight::predictors {

/// Sets the forecast's header and sizes its grid to `points` (>= 1) grid points.
inline void prepare_forecast(Forecast& out, ObstacleId obstacle, double start_time, double step,
                             std::size_t points, const Vec3& half_extent, double margin) {
  out.obstacle = obstacle;
  out.start_time = start_time;
  out.step = step;
  out.half_extent = half_extent;
  out.margin = margin;
  out.means.resize(points);
  out.covariances.resize(points);
}

/// Grid points k = 0..L with L = ceil(horizon / step): the grid reaches at least `horizon`.
/// The tolerance keeps a horizon that is a whole number of steps (2.0 / 0.1) from gaining a point.
inline std::size_t points_covering(double horizon, double step) {
  const double steps = std::ceil(horizon / step - 1e-9);
  return 1 + static_cast<std::size_t>(std::max(0.0, steps));
}

inline ParamSpec forecast_step_param() {
  return ParamSpec::real("forecast_step", 0.1, "time between forecast grid points")
      .greater_than(0.0)
      .at_most(10.0)
      .in("s");
}

inline ParamSpec margin_param() {
  return ParamSpec::real("margin", 0.0,
                         "eps of the inflation rule, added to the box and sqrt(lambda_max(P)); 0 "
                         "leaves safety margins to the planner, the same for every predictor")
      .at_least(0.0)
      .at_most(100.0)
      .in("m");
}

inline ParamSpec horizon_param(double default_seconds) {
  return ParamSpec::real("horizon", default_seconds, "how far ahead the forecast reaches")
      .greater_than(0.0)
      .at_most(600.0)
      .in("s");
}

}  // namespace foresight::predictors
