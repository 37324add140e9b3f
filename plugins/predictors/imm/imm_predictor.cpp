#include "imm/imm_predictor.hpp"

#include <stdexcept>
#include <string>

#include "common/forecast_limit.hpp"
#include "imm/imm_filter.hpp"
#include "kf_cv/kf_cv_filter.hpp"

namespace foresight::imm {

void ImmPredictor::configure(const Params& params, const PluginContext& context) {
  options_ = imm_options(params);
  // A forecast has l_max + 1 points at most (eq. 19's horizon, clamped).
  predictors::check_forecast_points("imm", "l_max " + std::to_string(options_->shared.l_max),
                                    static_cast<double>(options_->shared.l_max) + 1.0, context.run);
}

std::unique_ptr<TrackFilter> ImmPredictor::create_filter(const Measurement& first) {
  if (!options_) throw std::logic_error("imm: create_filter() called before configure()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!kf_cv::measurement_noise(options_->shared, first)) return nullptr;
  return std::make_unique<ImmFilter>(*options_, first);
}

}  // namespace foresight::imm
