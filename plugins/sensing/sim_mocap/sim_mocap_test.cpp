#include "sim_mocap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/errors.hpp"
#include "foresight/testing/sensing_conformance.hpp"

namespace foresight {
namespace {

constexpr std::uint64_t kSeed = 20240611;

/// Obstacles in straight-line motion, position = origin + velocity * t, with ids 10, 11, ...
class LinearWorld final : public GroundTruth {
 public:
  explicit LinearWorld(std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      const double x = static_cast<double>(i);
      origins_.emplace_back(x, 2.0 * x, 1.0);
      velocities_.emplace_back(1.0, -0.5 * x, 0.25);
    }
  }
  std::size_t obstacle_count() const override { return origins_.size(); }
  ObstacleTruth obstacle(std::size_t index, double t) const override {
    ObstacleTruth truth;
    truth.id = 10 + static_cast<ObstacleId>(index);
    truth.position = origins_[index] + velocities_[index] * t;
    truth.velocity = velocities_[index];
    truth.half_extent = Vec3::Constant(0.15);
    return truth;
  }
  std::optional<std::size_t> index_of(ObstacleId id) const override {
    if (id < 10 || id >= 10 + static_cast<ObstacleId>(origins_.size())) return std::nullopt;
    return static_cast<std::size_t>(id - 10);
  }

 private:
  std::vector<Vec3> origins_;
  std::vector<Vec3> velocities_;
};

std::unique_ptr<SimMocap> configured(const GroundTruth* world,
                                     const std::map<std::string, ParamValue>& given,
                                     std::uint64_t seed = kSeed, const RunBounds& run = {}) {
  auto mocap = std::make_unique<SimMocap>();
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(mocap->parameters(), given, &issues);
  if (!params) throw std::logic_error(issues.front().message);
  PluginContext context;
  context.seed = seed;
  context.world = world;
  context.run = run;
  mocap->configure(*params, context);
  return mocap;
}

/// The message configure() refuses with; empty when it does not.
std::string refusal(const GroundTruth* world, const std::map<std::string, ParamValue>& given,
                    const RunBounds& run = {}) {
  try {
    configured(world, given, kSeed, run);
  } catch (const ConfigurationError& error) {
    return error.what();
  }
  return {};
}

std::vector<Measurement> poll_every(SimMocap& mocap, double step, double until) {
  std::vector<Measurement> out;
  const auto steps = static_cast<int>(std::llround(until / step));
  for (int i = 1; i <= steps; ++i) mocap.poll(step * i, out);
  return out;
}

/// Measurement minus truth, per axis, over many measurements.
struct ErrorStatistics {
  Vec3 mean = Vec3::Zero();
  Vec3 variance = Vec3::Zero();
  std::size_t count = 0;
};

ErrorStatistics error_statistics(const GroundTruth& world, const std::vector<Measurement>& ms) {
  ErrorStatistics stats;
  std::vector<Vec3> errors;
  for (const Measurement& m : ms)
    errors.push_back(m.position - world.obstacle(*world.index_of(m.obstacle), m.time).position);
  stats.count = errors.size();
  for (const Vec3& e : errors) stats.mean += e;
  stats.mean /= static_cast<double>(stats.count);
  for (const Vec3& e : errors) stats.variance += (e - stats.mean).cwiseAbs2();
  stats.variance /= static_cast<double>(stats.count - 1);
  return stats;
}

/// Sample mean within 5 standard errors of `mean`; (n - 1) s^2 / sigma^2 within 5 standard
/// deviations of its chi-square(n - 1) mean.
void expect_gaussian_errors(const ErrorStatistics& stats, const Vec3& mean, const Vec3& variance) {
  const double n = static_cast<double>(stats.count);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(stats.mean(axis), mean(axis), 5.0 * std::sqrt(variance(axis) / n))
        << "axis " << axis << ", seed " << kSeed;
    EXPECT_NEAR((n - 1.0) * stats.variance(axis) / variance(axis), n - 1.0,
                5.0 * std::sqrt(2.0 * (n - 1.0)))
        << "axis " << axis << ", seed " << kSeed;
  }
}

/// 20 s at 1 kHz of two obstacles: 40002 measurements.
std::vector<Measurement> many_measurements(const GroundTruth& world,
                                           const std::map<std::string, ParamValue>& given) {
  std::map<std::string, ParamValue> params = given;
  params.emplace("rate", 1000.0);
  const auto mocap = configured(&world, params);
  return poll_every(*mocap, 0.5, 20.0);
}

TEST(SimMocap, RefusesAPipelineWithoutAWorld) {
  try {
    configured(nullptr, {});
    FAIL() << "expected a ConfigurationError";
  } catch (const ConfigurationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("`world:`"), std::string::npos) << message;
    EXPECT_NE(message.find("`replay`"), std::string::npos) << message;
  }
}

// 1/30 is not a binary fraction: accumulating it would drift, computing k / 30 does not.
TEST(SimMocap, MeasuresEveryObstacleAtExactMultiplesOfThePeriod) {
  const LinearWorld world(3);
  const auto mocap = configured(&world, {{"rate", 30.0}, {"start_time", 0.5}, {"noise", "none"}});
  const std::vector<Measurement> ms = poll_every(*mocap, 0.1, 10.0);
  const std::size_t times = static_cast<std::size_t>(std::floor((10.0 - 0.5) * 30.0)) + 1;  // 286
  ASSERT_EQ(ms.size(), 3 * times);
  for (std::size_t k = 0; k < times; ++k) {
    for (std::size_t i = 0; i < 3; ++i) {
      const Measurement& m = ms[3 * k + i];
      EXPECT_EQ(m.time, 0.5 + static_cast<double>(k) / 30.0) << k;
      EXPECT_EQ(m.obstacle, static_cast<ObstacleId>(10 + i));
      EXPECT_EQ(m.position, world.obstacle(i, m.time).position);
      EXPECT_EQ(m.half_extent, Vec3::Constant(0.15));
      EXPECT_EQ(m.covariance, Mat3::Zero());
      EXPECT_EQ(measurement_defect(m), nullptr);
    }
  }
}

TEST(SimMocap, PollCoversTheHalfOpenWindowSinceTheLastPoll) {
  const LinearWorld world(1);
  const auto mocap = configured(&world, {{"rate", 10.0}, {"noise", "none"}});
  std::vector<Measurement> out;
  mocap->poll(0.2, out);  // t = 0, 0.1, 0.2: a time equal to `now` is included
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out.back().time, 0.2);
  out.clear();
  mocap->poll(0.2, out);  // nothing new
  EXPECT_TRUE(out.empty());
  mocap->poll(0.25, out);
  EXPECT_TRUE(out.empty());
  mocap->poll(0.3, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].time, 3.0 / 10.0);
}

TEST(SimMocap, PollRejectsANonFiniteTime) {
  const LinearWorld world(1);
  const auto mocap = configured(&world, {});
  std::vector<Measurement> out;
  EXPECT_THROW(mocap->poll(std::nan(""), out), std::invalid_argument);
}

TEST(SimMocap, IsotropicNoiseHasTheConfiguredSpread) {
  const LinearWorld world(2);
  const std::vector<Measurement> ms =
      many_measurements(world, {{"noise", "isotropic"}, {"sigma", 0.3}});
  ASSERT_EQ(ms.size(), 2u * 20001u);
  expect_gaussian_errors(error_statistics(world, ms), Vec3::Zero(), Vec3::Constant(0.09));
  EXPECT_TRUE(ms[0].covariance.isApprox(0.09 * Mat3::Identity(), 1e-15));
}

TEST(SimMocap, PerAxisNoiseHasTheConfiguredBiasAndVariances) {
  const LinearWorld world(2);
  const Vec3 mean(0.1, -0.2, 0.05);
  const Vec3 variance(0.01, 0.04, 0.0025);
  const std::vector<Measurement> ms =
      many_measurements(world, {{"noise", "per_axis"},
                                {"mean", std::vector<double>{0.1, -0.2, 0.05}},
                                {"variance", std::vector<double>{0.01, 0.04, 0.0025}}});
  expect_gaussian_errors(error_statistics(world, ms), mean, variance);
  // The covariance is the variance; the bias is not in it.
  EXPECT_EQ(ms[0].covariance, Mat3(variance.asDiagonal()));
}

TEST(SimMocap, CrazyflieNoiseIsThePapersMeasurement) {
  const LinearWorld world(2);
  const auto mocap = configured(&world, {{"noise", "crazyflie"}});
  EXPECT_EQ(mocap->noise().bias, Vec3(0.0232, 0.0278, 0.0053));
  EXPECT_EQ(mocap->noise().variance, Vec3(0.0197, 0.0215, 0.0034));
  const std::vector<Measurement> ms = many_measurements(world, {{"noise", "crazyflie"}});
  expect_gaussian_errors(error_statistics(world, ms), kCrazyflieNoiseMean, kCrazyflieNoiseVariance);
  EXPECT_EQ(ms[0].covariance, Mat3(Vec3(0.0197, 0.0215, 0.0034).asDiagonal()));
}

TEST(SimMocap, CovarianceCanBeWithheld) {
  const LinearWorld world(1);
  const auto mocap = configured(&world, {{"noise", "crazyflie"}, {"report_covariance", false}});
  std::vector<Measurement> out;
  mocap->poll(1.0, out);
  ASSERT_FALSE(out.empty());
  for (const Measurement& m : out) EXPECT_EQ(m.covariance, Mat3::Zero());
}

bool identical(const Measurement& a, const Measurement& b) {
  return a.obstacle == b.obstacle && a.time == b.time && a.position == b.position &&
         a.covariance == b.covariance && a.half_extent == b.half_extent;
}

TEST(SimMocap, SameSeedSameMeasurementsHoweverPollsAreSpaced) {
  const LinearWorld world(3);
  const std::map<std::string, ParamValue> params{{"sigma", 0.5}, {"dropout_probability", 0.1}};
  const std::vector<Measurement> fine = poll_every(*configured(&world, params), 0.01, 5.0);
  const std::vector<Measurement> coarse = poll_every(*configured(&world, params), 0.05, 5.0);
  ASSERT_EQ(fine.size(), coarse.size());
  for (std::size_t i = 0; i < fine.size(); ++i)
    ASSERT_TRUE(identical(fine[i], coarse[i])) << "measurement " << i << ", seed " << kSeed;

  const std::vector<Measurement> other =
      poll_every(*configured(&world, params, kSeed + 1), 0.05, 5.0);
  EXPECT_FALSE(other.size() == fine.size() && identical(other[0], fine[0]));
}

TEST(SimMocap, DropoutMissesTheConfiguredFractionAndKeepsTheOthersNoise) {
  const LinearWorld world(2);
  const double p = 0.25;
  const std::vector<Measurement> all = many_measurements(world, {{"sigma", 0.3}});
  const std::vector<Measurement> kept =
      many_measurements(world, {{"sigma", 0.3}, {"dropout_probability", p}});
  const double n = static_cast<double>(all.size());
  const double missing = 1.0 - static_cast<double>(kept.size()) / n;
  EXPECT_NEAR(missing, p, 5.0 * std::sqrt(p * (1.0 - p) / n)) << "seed " << kSeed;
  // Every kept measurement is the one the run without dropout made at that time.
  std::size_t j = 0;
  for (const Measurement& m : kept) {
    while (j < all.size() && !(all[j].time == m.time && all[j].obstacle == m.obstacle)) ++j;
    ASSERT_LT(j, all.size());
    EXPECT_TRUE(identical(all[j], m));
  }
}

TEST(SimMocap, DropoutOfOneMissesEverything) {
  const LinearWorld world(2);
  const auto mocap = configured(&world, {{"dropout_probability", 1.0}});
  std::vector<Measurement> out;
  mocap->poll(2.0, out);
  EXPECT_TRUE(out.empty());
}

// Issue 15, point 2: rate 1e308 or start_time -1e308 filled memory with measurements.
TEST(SimMocap, RefusesARunWithMoreMeasurementsThanItsLimit) {
  RunBounds run;  // 60 s; at most 10^7 measurements
  const LinearWorld five(5);
  EXPECT_EQ(refusal(&five, {{"rate", 100.0}}, run), "");
  EXPECT_EQ(refusal(&five, {{"rate", 10000.0}}, run), "") << "5 x 600001 measurements";
  // The largest rate on 20 obstacles: 20 x (60 s x 10 kHz + 1) = 12000020.
  const LinearWorld twenty(20);
  const std::string fast = refusal(&twenty, {{"rate", 10000.0}}, run);
  EXPECT_NE(fast.find("more than limits.max_measurements (10000000)"), std::string::npos) << fast;
  EXPECT_NE(fast.find("1.2e+07 measurements (20 obstacle(s) at 10000 Hz"), std::string::npos)
      << fast;
  // 5 obstacles x (60 s x 100 Hz + 1) = 30005 measurements: the limit is exact.
  run.limits.max_measurements = 30005;
  EXPECT_EQ(refusal(&five, {{"rate", 100.0}}, run), "");
  run.limits.max_measurements = 30004;
  EXPECT_NE(refusal(&five, {{"rate", 100.0}}, run), "");
  EXPECT_EQ(refusal(&five, {{"rate", 100.0}, {"start_time", 61.0}}, run), "")
      << "no measurement after the run's end";
}

TEST(SimMocap, SchemaRejectsOutOfRangeValues) {
  const SimMocap mocap;
  std::vector<ParamIssue> issues;
  EXPECT_FALSE(resolve(mocap.parameters(), {{"rate", 0.0}}, &issues));
  EXPECT_FALSE(resolve(mocap.parameters(), {{"noise", "gaussian"}}, &issues));
  EXPECT_FALSE(
      resolve(mocap.parameters(), {{"variance", std::vector<double>{0.1, -0.1, 0.1}}}, &issues));
  EXPECT_FALSE(resolve(mocap.parameters(), {{"mean", std::vector<double>{0.1, 0.1}}}, &issues));
  EXPECT_FALSE(resolve(mocap.parameters(), {{"dropout_probability", 1.5}}, &issues));
}

// Issue 15: values that validated, then filled memory with measurements within seconds.
TEST(SimMocap, RatesAndStartTimesThatWouldFloodTheRunAreRefusedByTheSchema) {
  const SimMocap mocap;
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
           {"rate", 1e308}, {"rate", 1e7}, {"start_time", -1e308}, {"start_time", -1.0}}) {
    std::vector<ParamIssue> issues;
    EXPECT_FALSE(resolve(mocap.parameters(), {{key, value}}, &issues)) << key << " " << value;
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_NE(issues[0].message.find("out of range"), std::string::npos) << issues[0].message;
  }
  std::vector<ParamIssue> issues;
  EXPECT_TRUE(resolve(mocap.parameters(), {{"rate", 1e4}, {"start_time", 0.0}}, &issues));
}

TEST(SimMocap, ConformsToTheSensingContract) {
  const LinearWorld world(2);
  SimMocap mocap;
  testing::SensingConformanceOptions options;
  options.params = {{"rate", 60.0}, {"dropout_probability", 0.1}};
  options.context.world = &world;
  options.context.seed = kSeed;
  testing::expect_sensing_conforms(mocap, options);
}

}  // namespace
}  // namespace foresight
