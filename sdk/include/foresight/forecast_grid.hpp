// Forecast grid: filling a reused Forecast's header and sizing its grid, the way every built-in
// predictor writes its forecasts.
//
// A forecast is filled in place on every replan (TrackFilter::forecast), so prepare_forecast()
// only resizes the caller's vectors: once they have grown to the longest horizon used,
// forecasting allocates nothing. The caller then writes means[k] and covariances[k] for every k.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "foresight/forecast.hpp"

namespace foresight {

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

}  // namespace foresight
