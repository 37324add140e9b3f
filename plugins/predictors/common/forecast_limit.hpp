// The run's limit on the points of one forecast (RunLimits::max_forecast_samples, the pipeline's
// limits.max_forecast_samples): every built-in predictor checks in configure() that the largest
// forecast its parameters allow fits, so that `foresight validate` refuses, say, a horizon of
// 600 s on a grid of 1 microsecond instead of a run that allocates it on every replan.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "foresight/errors.hpp"
#include "foresight/run_bounds.hpp"

namespace foresight::predictors {

/// Throws ConfigurationError when `points` (a double, so that no count overflows) exceeds the
/// limit; `predictor` names the plugin and `cause` the parameters, e.g. "l_max 100000".
inline void check_forecast_points(const std::string& predictor, const std::string& cause,
                                  double points, const RunBounds& run) {
  const std::int64_t limit = run.limits.max_forecast_samples;
  if (points <= static_cast<double>(limit)) return;
  std::ostringstream message;
  message << predictor << ": " << cause << " makes forecasts of up to " << points
          << " points, more than limits.max_forecast_samples (" << limit << ")";
  throw ConfigurationError(message.str());
}

/// The points of a grid reaching `horizon` at `step` (foresight/forecast_grid.hpp,
/// points_covering), as a double, so that a horizon of 1e7 s in steps of 1e-9 s does not overflow.
inline double points_covering_horizon(double horizon, double step) {
  return 1.0 + std::max(0.0, std::ceil(horizon / step - 1e-9));
}

/// check_forecast_points() for a fixed horizon on a grid of forecast_step: the cause names both
/// keys, e.g. "horizon 10 s at forecast_step 0.001 s".
inline void check_forecast_horizon(const std::string& predictor, double horizon, double step,
                                   const RunBounds& run) {
  std::ostringstream cause;
  cause << "horizon " << horizon << " s at forecast_step " << step << " s";
  check_forecast_points(predictor, cause.str(), points_covering_horizon(horizon, step), run);
}

}  // namespace foresight::predictors
