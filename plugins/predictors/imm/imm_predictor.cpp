#include "imm/imm_predictor.hpp"

#include "imm/imm_filter.hpp"
#include "kf_cv/kf_cv_filter.hpp"

namespace foresight::imm {

void ImmPredictor::configure(const Params& params, const PluginContext& /*context*/) {
  options_ = imm_options(params);
}

std::unique_ptr<TrackFilter> ImmPredictor::create_filter(const Measurement& first) {
  const ImmOptions& options = options_.in("create_filter()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!kf_cv::measurement_noise(options.shared, first)) return nullptr;
  return std::make_unique<ImmFilter>(options, first);
}

}  // namespace foresight::imm
