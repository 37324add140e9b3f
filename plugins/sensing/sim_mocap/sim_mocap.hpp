// SimMocap (plugin `sim_mocap`): simulated motion capture, the world's true obstacle positions plus
// sensor noise, at a fixed rate.
//
// Every obstacle of the world is measured at the times start_time + k / rate, k = 0, 1, ...;
// each time is computed from the integer k, never accumulated, so it is the same however poll()
// calls are spaced. Within one time, obstacles come in world index order.
//
// Noise models (parameter `noise`):
//   none       the truth itself
//   isotropic  zero-mean Gaussian, standard deviation `sigma` on each axis (the paper's
//              simulations use 0.2 to 0.5 m)
//   per_axis   Gaussian with bias `mean` and variances `variance`, per axis
//   crazyflie  per_axis with the paper's measured Crazyflie values (section IV-D): mean
//              (0.0232, 0.0278, 0.0053) m, variance (0.0197, 0.0215, 0.0034) m^2
// The reported covariance (report_covariance, default true) is the noise variance, diagonal. The
// bias is not in it: R states the spread of the noise, and a bias is an error the filter cannot
// know about. With report_covariance false, or noise none, the covariance is zero, which means
// "unknown" (measurement.hpp): predictors then use their configured R.
//
// `dropout_probability` drops each measurement independently, to exercise the track manager's
// grace period.
//
// Determinism: one std::mt19937_64 seeded with context.seed, drawn in measurement order (time,
// then obstacle index), through SeededRandom (its own uniform and Box-Muller normals, not the
// implementation-defined std:: distributions). Each measurement draws its dropout uniform and its
// three normals whether or not it is dropped and whatever the noise model, so the same seed gives
// the same numbers for every measurement that survives, at any dropout probability.
#pragma once

#include <cstdint>

#include "foresight/configured.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/sensing.hpp"
#include "seeded_random.hpp"

namespace foresight {

/// The paper's measured Crazyflie localisation error (section IV-D).
inline const Vec3 kCrazyflieNoiseMean(0.0232, 0.0278, 0.0053);      // m
inline const Vec3 kCrazyflieNoiseVariance(0.0197, 0.0215, 0.0034);  // m^2

/// Per-axis Gaussian noise: position error = bias + N(0, diag(variance)).
struct MocapNoise {
  Vec3 bias = Vec3::Zero();
  Vec3 variance = Vec3::Zero();
};

enum class NoiseModel { none, isotropic, per_axis, crazyflie };

/// The parameters, as sim_mocap_parameters() declares them; the initialisers are their defaults.
struct SimMocapOptions {
  double rate = 100.0;  ///< Hz
  NoiseModel noise = NoiseModel::isotropic;
  double sigma = 0.2;            ///< m, isotropic
  Vec3 mean = Vec3::Zero();      ///< m, per_axis
  Vec3 variance = Vec3::Zero();  ///< m^2, per_axis
  bool report_covariance = true;
  double start_time = 0.0;  ///< s
  double dropout_probability = 0.0;
};

ParamBinding<SimMocapOptions> sim_mocap_parameters();

class SimMocap final : public Sensing {
 public:
  ParamSchema parameters() const override;
  /// Throws ConfigurationError when the pipeline has no simulated world.
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override { world_.reset(); }
  /// Throws std::invalid_argument when `now` is not finite.
  void poll(double now, std::vector<Measurement>& out) override;

  const MocapNoise& noise() const { return noise_; }

 private:
  double time_of(std::uint64_t index) const {
    return options_.start_time + static_cast<double>(index) / options_.rate;
  }
  void measure_every_obstacle(const GroundTruth& world, double time, std::vector<Measurement>& out);

  Configured<const GroundTruth*> world_{"sim_mocap"};
  SimMocapOptions options_;
  MocapNoise noise_;
  Vec3 standard_deviation_ = Vec3::Zero();
  std::uint64_t next_index_ = 0;  ///< the first measurement time not yet delivered
  detail::SeededRandom random_;
};

}  // namespace foresight
