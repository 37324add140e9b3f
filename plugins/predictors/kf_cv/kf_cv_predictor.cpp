#include "kf_cv_predictor.hpp"

#include "filter_settings.hpp"
#include "kf_cv_filter.hpp"

namespace foresight::kf_cv {

void KfCvPredictor::configure(const Params& params, const PluginContext& /*context*/) {
  options_ = kf_cv_options(params);
}

std::unique_ptr<TrackFilter> KfCvPredictor::create_filter(const Measurement& first) {
  const KfCvOptions& options = options_.in("create_filter()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!predictors::measurement_noise(options, first)) return nullptr;
  return std::make_unique<KfCvFilter>(options, first);
}

}  // namespace foresight::kf_cv
