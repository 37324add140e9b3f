#include "sim_mocap.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "foresight/errors.hpp"

namespace foresight {
namespace {

MocapNoise noise_from(const SimMocapOptions& options) {
  MocapNoise noise;
  switch (options.noise) {
    case NoiseModel::none:
      break;
    case NoiseModel::isotropic:
      noise.variance = Vec3::Constant(options.sigma * options.sigma);
      break;
    case NoiseModel::per_axis:
      noise.bias = options.mean;
      noise.variance = options.variance;
      break;
    case NoiseModel::crazyflie:
      noise.bias = kCrazyflieNoiseMean;
      noise.variance = kCrazyflieNoiseVariance;
      break;
  }
  return noise;
}

/// Refuses a run in which measurements at start_time + k / rate, of every obstacle, up to the
/// run's end, would be more than the run's limit.
void check_measurement_count(double rate, double start_time, std::size_t obstacles,
                             const RunBounds& run) {
  const double span = run.duration - start_time;
  const double times = span < 0.0 ? 0.0 : std::floor(span * rate) + 1.0;
  const double count = times * static_cast<double>(obstacles);
  if (count <= static_cast<double>(run.limits.max_measurements)) return;
  std::ostringstream message;
  message << "sim_mocap would take " << count << " measurements (" << obstacles
          << " obstacle(s) at " << rate << " Hz from start_time " << start_time
          << " s to the run's end at " << run.duration << " s), more than limits.max_measurements ("
          << run.limits.max_measurements
          << "): lower the rate, start later, shorten clock.max_duration or raise the limit";
  throw ConfigurationError(message.str());
}

}  // namespace

// rate and start_time bound the measurements: a poll at time t delivers (t - start_time) * rate
// times per obstacle, from start_time >= 0 on (an earlier start would deliver the whole history
// at once on the first poll), and 10 kHz is ten times any motion-capture system's rate. The noise
// is at most 100 m (the measurements stay finite for any filter).
ParamBinding<SimMocapOptions> sim_mocap_parameters() {
  ParamBinding<SimMocapOptions> p;
  p.add("rate", &SimMocapOptions::rate, "measurements per second of every obstacle")
      .greater_than(0.0)
      .at_most(1e4)
      .in("Hz");
  p.add("noise", &SimMocapOptions::noise,
        {{"none", NoiseModel::none},
         {"isotropic", NoiseModel::isotropic},
         {"per_axis", NoiseModel::per_axis},
         {"crazyflie", NoiseModel::crazyflie}},
        "noise model: none, isotropic (sigma), per_axis (mean, variance), or crazyflie (the "
        "paper's measured per-axis mean and variance)");
  p.add("sigma", &SimMocapOptions::sigma,
        "isotropic noise standard deviation per axis (the paper's lowest level)")
      .at_least(0.0)
      .at_most(100.0)
      .in("m");
  p.add("mean", &SimMocapOptions::mean, "per_axis noise bias (x, y, z)")
      .at_least(-100.0)
      .at_most(100.0)
      .in("m");
  p.add("variance", &SimMocapOptions::variance, "per_axis noise variances (x, y, z)")
      .at_least(0.0)
      .at_most(1e4)
      .in("m^2");
  p.add("report_covariance", &SimMocapOptions::report_covariance,
        "report the noise variance as each measurement's covariance; false reports zero "
        "(unknown), so predictors use their configured R");
  p.add("start_time", &SimMocapOptions::start_time, "time of the first measurement")
      .at_least(0.0)
      .at_most(1e6)
      .in("s");
  p.add("dropout_probability", &SimMocapOptions::dropout_probability,
        "probability that a measurement is missing, independently of the others")
      .at_least(0.0)
      .at_most(1.0);
  return p;
}

ParamSchema SimMocap::parameters() const { return sim_mocap_parameters().schema(); }

void SimMocap::configure(const Params& params, const PluginContext& context) {
  if (context.world == nullptr)
    throw ConfigurationError(
        "sim_mocap measures the simulated world; this pipeline has none — add a `world:` "
        "section, or use `replay`");
  world_ = context.world;
  options_ = sim_mocap_parameters().read(params);
  check_measurement_count(options_.rate, options_.start_time, context.world->obstacle_count(),
                          context.run);
  noise_ = noise_from(options_);
  standard_deviation_ = noise_.variance.cwiseSqrt();
  next_index_ = 0;
  random_ = detail::SeededRandom(context.seed);
}

void SimMocap::poll(double now, std::vector<Measurement>& out) {
  const GroundTruth& world = *world_.in("poll()");
  if (!std::isfinite(now))
    throw std::invalid_argument("sim_mocap: poll time " + std::to_string(now) + " is not finite");
  for (double time = time_of(next_index_); time <= now; time = time_of(++next_index_))
    measure_every_obstacle(world, time, out);
}

void SimMocap::measure_every_obstacle(const GroundTruth& world, double time,
                                      std::vector<Measurement>& out) {
  const Mat3 covariance =
      options_.report_covariance ? Mat3(noise_.variance.asDiagonal()) : Mat3::Zero();
  for (std::size_t index = 0; index < world.obstacle_count(); ++index) {
    const bool dropped = random_.uniform() < options_.dropout_probability;
    const Vec3 unit_noise(random_.normal(), random_.normal(), random_.normal());
    if (dropped) continue;
    const ObstacleTruth truth = world.obstacle(index, time);
    Measurement m;
    m.obstacle = truth.id;
    m.time = time;
    m.position = truth.position + noise_.bias + standard_deviation_.cwiseProduct(unit_noise);
    m.covariance = covariance;
    m.half_extent = truth.half_extent;
    out.push_back(m);
  }
}

}  // namespace foresight
