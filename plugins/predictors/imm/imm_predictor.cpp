#include "imm_predictor.hpp"

#include "filter_settings.hpp"
#include "imm_filter.hpp"

namespace foresight::imm {

void ImmPredictor::configure(const Params& params, const PluginContext& /*context*/) {
  options_ = imm_options(params);
}

std::unique_ptr<TrackFilter> ImmPredictor::create_filter(const Measurement& first) {
  const ImmOptions& options = options_.in("create_filter()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!predictors::measurement_noise(options.shared, first)) return nullptr;
  return std::make_unique<ImmFilter>(options, first);
}

}  // namespace foresight::imm
