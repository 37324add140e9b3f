// KfCvPredictor: the `kf_cv` plugin, the paper's Probabilistic Obstacle Filter (POF). It makes one
// KfCvFilter per tracked obstacle, all with the options it was configured with.
#pragma once

#include <memory>

#include "foresight/configured.hpp"
#include "foresight/predictor.hpp"
#include "kf_cv_options.hpp"

namespace foresight::kf_cv {

class KfCvPredictor final : public Predictor {
 public:
  ParamSchema parameters() const override { return kf_cv_parameters().schema(); }
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override { options_.reset(); }
  /// Throws std::logic_error before configure(), std::invalid_argument as KfCvFilter does.
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override;

 private:
  Configured<KfCvOptions> options_{"kf_cv"};
};

}  // namespace foresight::kf_cv
