// The parameters that shape the built-in predictors' forecast grid (step, horizon, margin),
// declared once for every predictor that has them, and the bound on the grid they may ask for. The
// grid itself is written with the SDK's foresight/forecast_grid.hpp.
//
// Every tracked obstacle gets a forecast on every replan of every agent, each point 96 bytes
// (mean and covariance) and, with a run_log output, one row of run.csv. kMaxForecastSteps is the
// range of the step counts a predictor declares (l_max): 10000 steps is 1000 s ahead at 0.1 s, or
// 10 s at 1 ms, beyond any planner's use (the paper's L_max is 200), while keeping a forecast under
// 1 MB. The points any forecast may have are the run's limits.max_forecast_samples, which every
// built-in predictor checks in configure() (forecast_limit.hpp).
#pragma once

#include <cstddef>
#include <string>

#include "foresight/errors.hpp"
#include "foresight/param_binding.hpp"

namespace foresight::predictors {

inline constexpr std::size_t kMaxForecastSteps = 10000;

template <typename Options, typename Path>
ParamSpec& add_forecast_step(ParamBinding<Options>& binding, Path path) {
  // Below a millisecond no sensing source has anything to say between grid points.
  return binding.add("forecast_step", path, "time between forecast grid points")
      .at_least(1e-3)
      .at_most(10.0)
      .in("s");
}

template <typename Options, typename Path>
ParamSpec& add_margin(ParamBinding<Options>& binding, Path path) {
  return binding
      .add("margin", path,
           "eps of the inflation rule, added to the box and sqrt(lambda_max(P)); 0 leaves safety "
           "margins to the planner, the same for every predictor")
      .at_least(0.0)
      .at_most(100.0)
      .in("m");
}

/// A fixed horizon; the grid it makes with forecast_step must also fit the run's
/// limits.max_forecast_samples (forecast_limit.hpp, checked in configure()).
template <typename Options, typename Path>
ParamSpec& add_horizon(ParamBinding<Options>& binding, Path path) {
  return binding.add("horizon", path, "how far ahead the forecast reaches")
      .greater_than(0.0)
      .at_most(600.0)
      .in("s");
}

}  // namespace foresight::predictors
