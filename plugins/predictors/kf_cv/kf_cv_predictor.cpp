#include "kf_cv_predictor.hpp"

#include <string>
#include <utility>

#include "filter_settings.hpp"
#include "forecast_limit.hpp"
#include "kf_cv_filter.hpp"

namespace foresight::kf_cv {

void KfCvPredictor::configure(const Params& params, const PluginContext& context) {
  KfCvOptions options = kf_cv_options(params);
  // A forecast has l_max + 1 points at most (eq. 19's horizon, clamped).
  predictors::check_forecast_points("kf_cv", "l_max " + std::to_string(options.l_max),
                                    static_cast<double>(options.l_max) + 1.0, context.run);
  options_ = std::move(options);
}

std::unique_ptr<TrackFilter> KfCvPredictor::create_filter(const Measurement& first) {
  const KfCvOptions& options = options_.in("create_filter()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!predictors::measurement_noise(options, first)) return nullptr;
  return std::make_unique<KfCvFilter>(options, first);
}

}  // namespace foresight::kf_cv
