#include "sim_mocap.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "foresight/errors.hpp"

namespace foresight {
namespace {

Vec3 as_vector(const std::vector<double>& values) { return Vec3(values[0], values[1], values[2]); }

MocapNoise noise_from(const Params& params) {
  const std::string& model = params.text("noise");
  MocapNoise noise;
  if (model == "isotropic") {
    const double sigma = params.real("sigma");
    noise.variance = Vec3::Constant(sigma * sigma);
  } else if (model == "per_axis") {
    noise.bias = as_vector(params.real_list("mean"));
    noise.variance = as_vector(params.real_list("variance"));
  } else if (model == "crazyflie") {
    noise.bias = kCrazyflieNoiseMean;
    noise.variance = kCrazyflieNoiseVariance;
  }
  return noise;
}

}  // namespace

ParamSchema SimMocap::parameters() const {
  return {
      ParamSpec::real("rate", 100.0, "measurements per second of every obstacle")
          .greater_than(0.0)
          .in("Hz"),
      ParamSpec::text("noise", "isotropic",
                      "noise model: none, isotropic (sigma), per_axis (mean, variance), or "
                      "crazyflie (the paper's measured per-axis mean and variance)")
          .one_of({"none", "isotropic", "per_axis", "crazyflie"}),
      ParamSpec::real("sigma", 0.2,
                      "isotropic noise standard deviation per axis (the paper's lowest level)")
          .at_least(0.0)
          .in("m"),
      ParamSpec::real_list("mean", {0.0, 0.0, 0.0}, "per_axis noise bias (x, y, z)")
          .sizes({3})
          .in("m"),
      ParamSpec::real_list("variance", {0.0, 0.0, 0.0}, "per_axis noise variances (x, y, z)")
          .sizes({3})
          .at_least(0.0)
          .in("m^2"),
      ParamSpec::boolean("report_covariance", true,
                         "report the noise variance as each measurement's covariance; false "
                         "reports zero (unknown), so predictors use their configured R"),
      ParamSpec::real("start_time", 0.0, "time of the first measurement").in("s"),
      ParamSpec::real("dropout_probability", 0.0,
                      "probability that a measurement is missing, independently of the others")
          .at_least(0.0)
          .at_most(1.0),
  };
}

void SimMocap::configure(const Params& params, const PluginContext& context) {
  if (context.world == nullptr)
    throw ConfigurationError(
        "sim_mocap measures the simulated world; this pipeline has none — add a `world:` "
        "section, or use `replay`");
  world_ = context.world;
  rate_ = params.real("rate");
  start_time_ = params.real("start_time");
  noise_ = noise_from(params);
  standard_deviation_ = noise_.variance.cwiseSqrt();
  report_covariance_ = params.boolean("report_covariance");
  dropout_probability_ = params.real("dropout_probability");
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
  const Mat3 covariance = report_covariance_ ? Mat3(noise_.variance.asDiagonal()) : Mat3::Zero();
  for (std::size_t index = 0; index < world.obstacle_count(); ++index) {
    const bool dropped = random_.uniform() < dropout_probability_;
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
