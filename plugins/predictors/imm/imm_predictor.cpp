#include "imm_predictor.hpp"

#include <string>
#include <utility>

#include "filter_settings.hpp"
#include "forecast_limit.hpp"
#include "imm_filter.hpp"

namespace foresight::imm {

void ImmPredictor::configure(const Params& params, const PluginContext& context) {
  ImmOptions options = imm_options(params);
  // A forecast has l_max + 1 points at most (eq. 19's horizon, clamped).
  predictors::check_forecast_points("imm", "l_max " + std::to_string(options.shared.l_max),
                                    static_cast<double>(options.shared.l_max) + 1.0, context.run);
  options_ = std::move(options);
}

std::unique_ptr<TrackFilter> ImmPredictor::create_filter(const Measurement& first) {
  const ImmOptions& options = options_.in("create_filter()");
  // A measurement without a usable R cannot start a filter; the host counts it as invalid.
  if (!predictors::measurement_noise(options.shared, first)) return nullptr;
  return std::make_unique<ImmFilter>(options, first);
}

}  // namespace foresight::imm
