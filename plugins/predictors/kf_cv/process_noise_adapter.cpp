#include "process_noise_adapter.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::kf_cv {

ProcessNoiseAdapter::ProcessNoiseAdapter(double q, const ProcessNoiseAdaptation& adaptation)
    : base_(q), adaptation_(adaptation) {
  reset();
}

void ProcessNoiseAdapter::reset() {
  density_ = Vec3::Constant(base_);
  mean_nis_ = Vec3::Ones();
}

void ProcessNoiseAdapter::observe(const Vec3& residual, const Vec3& prior_position_variance,
                                  const Vec3& measurement_variance, double dt) {
  if (!adaptation_.enabled || !(dt > 0.0)) return;
  const double weight = 1.0 - std::exp(-dt / adaptation_.time_constant);
  const double step = adaptation_.gain * dt / adaptation_.time_constant;
  for (int axis = 0; axis < 3; ++axis) {
    const double innovation_variance = prior_position_variance(axis) + measurement_variance(axis);
    const double nis = residual(axis) * residual(axis) / innovation_variance;
    mean_nis_(axis) += weight * (nis - mean_nis_(axis));
    // The exponent is bounded so that one wild measurement cannot overflow q.
    const double change = std::exp(std::clamp(step * (mean_nis_(axis) - 1.0), -1.0, 1.0));
    density_(axis) = std::clamp(density_(axis) * change, base_, base_ * adaptation_.max_scale);
  }
}

}  // namespace foresight::kf_cv
