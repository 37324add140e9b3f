#include "kf_cv/kf_cv_predictor.hpp"

#include <stdexcept>
#include <string>

#include "common/forecast_limit.hpp"
#include "kf_cv/kf_cv_filter.hpp"

namespace foresight::kf_cv {

void KfCvPredictor::configure(const Params& params, const PluginContext& context) {
  options_ = kf_cv_options(params);
  // A forecast has l_max + 1 points at most (eq. 19's horizon, clamped).
  predictors::check_forecast_points("kf_cv", "l_max " + std::to_string(options_->l_max),
                                    static_cast<double>(options_->l_max) + 1.0, context.run);
}

std::unique_ptr<TrackFilter> KfCvPredictor::create_filter(const Measurement& first) {
  if (!options_) throw std::logic_error("kf_cv: create_filter() called before configure()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!measurement_noise(*options_, first)) return nullptr;
  return std::make_unique<KfCvFilter>(*options_, first);
}

}  // namespace foresight::kf_cv
