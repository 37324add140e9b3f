// ImmPredictor: the `imm` plugin, an interacting multiple model predictor (cv, ca, ct). It makes
// one ImmFilter per tracked obstacle, all with the options it was configured with.
#pragma once

#include <memory>

#include "foresight/configured.hpp"
#include "foresight/predictor.hpp"
#include "imm_options.hpp"

namespace foresight::imm {

class ImmPredictor final : public Predictor {
 public:
  ParamSchema parameters() const override { return imm_parameters().schema(); }
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override { options_.reset(); }
  /// Throws std::logic_error before configure().
  std::unique_ptr<TrackFilter> create_filter(const Measurement& first) override;

 private:
  Configured<ImmOptions> options_{"imm"};
};

}  // namespace foresight::imm
