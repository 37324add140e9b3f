#include "oracle.hpp"

#include <gtest/gtest.h>

#include "foresight/errors.hpp"
#include "foresight/testing/predictor_conformance.hpp"

namespace foresight::oracle {
namespace {

// A world of straight-line obstacles with the conformance track's motion.
class FakeWorld final : public GroundTruth {
 public:
  explicit FakeWorld(std::vector<testing::PredictorConformanceOptions> tracks)
      : tracks_(std::move(tracks)) {}
  std::size_t obstacle_count() const override { return tracks_.size(); }
  ObstacleTruth obstacle(std::size_t index, double t) const override {
    const auto& track = tracks_.at(index);
    return {track.obstacle, testing::track_position(track, t), track.velocity, track.half_extent};
  }
  std::optional<std::size_t> index_of(ObstacleId id) const override {
    for (std::size_t i = 0; i < tracks_.size(); ++i)
      if (tracks_[i].obstacle == id) return i;
    return std::nullopt;
  }

 private:
  std::vector<testing::PredictorConformanceOptions> tracks_;
};

testing::PredictorConformanceOptions track(ObstacleId id, const Vec3& velocity) {
  testing::PredictorConformanceOptions options;
  options.obstacle = id;
  options.velocity = velocity;
  options.half_extent = Vec3(0.1, 0.2, 0.3);
  return options;
}

Params defaults(const Predictor& predictor) {
  std::vector<ParamIssue> issues;
  return *resolve(predictor.parameters(), {}, &issues);
}

TEST(Oracle, Conforms) {
  testing::PredictorConformanceOptions options = track(7, Vec3(1.5, 0.5, -0.2));
  const FakeWorld world({track(2, Vec3(-1, 0, 0)), options});
  options.context.world = &world;
  OraclePredictor predictor;
  testing::expect_predictor_conforms(predictor, options);
}

TEST(Oracle, RefusesToConfigureWithoutASimulatedWorld) {
  OraclePredictor predictor;
  try {
    predictor.configure(defaults(predictor), PluginContext{});
    FAIL() << "configure() accepted a context without a world";
  } catch (const ConfigurationError& e) {
    EXPECT_NE(std::string(e.what()).find("PluginContext::world is null"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("use kf_cv or hold_last"), std::string::npos) << e.what();
  }
}

TEST(Oracle, ForecastsTheWorldsTruthWithZeroCovariance) {
  const FakeWorld world({track(2, Vec3(-1, 0, 0)), track(7, Vec3(1.5, 0.5, -0.2))});
  PluginContext context;
  context.world = &world;
  OraclePredictor predictor;
  predictor.configure(defaults(predictor), context);
  const auto filter =
      predictor.create_filter(testing::track_measurement(track(7, Vec3::Zero()), 0));
  Forecast f;
  filter->forecast(1.0, f);
  ASSERT_EQ(f.size(), 101u);  // the default 10 s horizon at 0.1 s
  for (std::size_t k = 0; k < f.size(); ++k) {
    const ObstacleTruth truth = world.obstacle(1, 1.0 + 0.1 * static_cast<double>(k));
    EXPECT_TRUE(f.means[k].isApprox(truth.position, 1e-12)) << "k = " << k;
    EXPECT_EQ(f.covariances[k], Mat3::Zero());
  }
  EXPECT_EQ(f.half_extent, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(filter->estimate().state.tail<3>(), Vec3(1.5, 0.5, -0.2));
}

TEST(Oracle, RefusesAnObstacleTheWorldDoesNotHave) {
  const FakeWorld world({track(2, Vec3(-1, 0, 0))});
  PluginContext context;
  context.world = &world;
  OraclePredictor predictor;
  predictor.configure(defaults(predictor), context);
  try {
    predictor.create_filter(testing::track_measurement(track(9, Vec3::Zero()), 0));
    FAIL() << "create_filter() accepted an unknown obstacle";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("id 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foresight::oracle
