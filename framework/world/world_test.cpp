// World: the GroundTruth over built motions, ids and the errors of build_world.
#include "world/world.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;

ObstacleSpec straight(ObstacleId id, const Vec3& anchor) {
  ObstacleSpec spec;
  spec.id = id;
  spec.kind = MotionKind::straight;
  spec.speed = 2.0;
  spec.anchor = anchor;
  spec.heading = Vec3::UnitY();
  spec.half_extent = Vec3(0.1, 0.2, 0.3);
  return spec;
}

std::string rejection(const std::vector<ObstacleSpec>& specs) {
  return testing::rejection_message([&specs] { build_world(specs, ""); });
}

TEST(World, ReportsEachObstacleTruth) {
  const World world =
      build_world({straight(7, Vec3(1.0, 0.0, 0.0)), straight(3, Vec3::Zero())}, "");
  ASSERT_EQ(world.obstacle_count(), 2u);
  const ObstacleTruth truth = world.obstacle(0, 1.5);
  EXPECT_EQ(truth.id, 7);
  EXPECT_EQ(truth.position, Vec3(1.0, 3.0, 0.0));
  EXPECT_EQ(truth.velocity, Vec3(0.0, 2.0, 0.0));
  EXPECT_EQ(truth.half_extent, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(world.obstacle(1, 0.0).id, 3);
}

TEST(World, MovesWithItsObstacles) {
  static_assert(std::is_move_constructible_v<World>);
  World built = build_world({straight(7, Vec3::Zero())}, "");
  const auto owned = std::make_unique<World>(std::move(built));
  EXPECT_EQ(owned->index_of(7), std::optional<std::size_t>(0));
  EXPECT_EQ(owned->obstacle(0, 1.0).position, Vec3(0.0, 2.0, 0.0));
}

/// A motion at 1 m/s along x that counts its evaluations.
class CountingMotion final : public Motion {
 public:
  explicit CountingMotion(int& evaluations) : evaluations_(evaluations) {}
  Vec3 position(double t) const override {
    ++evaluations_;
    return Vec3(t, 0.0, 0.0);
  }
  Vec3 velocity(double) const override { return Vec3::UnitX(); }

 private:
  int& evaluations_;
};

TEST(World, GivesAnInstantsAnswerAgainWithoutEvaluatingTheMotion) {
  int evaluations = 0;
  std::vector<World::Obstacle> obstacles;
  obstacles.push_back({5, Vec3::Zero(), std::make_unique<CountingMotion>(evaluations)});
  const World world(std::move(obstacles));
  EXPECT_EQ(world.obstacle(0, 1.0).position.x(), 1.0);
  EXPECT_EQ(world.obstacle(0, 2.0).position.x(), 2.0);
  EXPECT_EQ(world.obstacle(0, 1.0).position.x(), 1.0);
  EXPECT_EQ(world.obstacle(0, 2.0).position.x(), 2.0);
  EXPECT_EQ(evaluations, 2) << "the last two instants are kept";
  EXPECT_EQ(world.obstacle(0, 3.0).position.x(), 3.0);
  EXPECT_EQ(world.obstacle(0, 1.0).position.x(), 1.0);
  EXPECT_EQ(evaluations, 4) << "only the last two";
  EXPECT_EQ(world.obstacle(0, -0.0).position.x(), 0.0);
  EXPECT_EQ(world.obstacle(0, 0.0).position.x(), 0.0);
  EXPECT_EQ(evaluations, 6) << "-0 and 0 are two instants to a motion";
  EXPECT_EQ(world.position(0, 0.0).x(), 0.0);
  EXPECT_EQ(evaluations, 7) << "position() always evaluates";
}

TEST(World, FindsIndicesById) {
  const World world = build_world({straight(7, Vec3::Zero()), straight(3, Vec3::Zero())}, "");
  EXPECT_EQ(world.index_of(7), std::optional<std::size_t>(0));
  EXPECT_EQ(world.index_of(3), std::optional<std::size_t>(1));
  EXPECT_EQ(world.index_of(4), std::nullopt);
}

TEST(World, RejectsAnIndexOutOfRange) {
  const World world = build_world({straight(1, Vec3::Zero())}, "");
  EXPECT_THROW(world.obstacle(1, 0.0), std::out_of_range);
}

TEST(World, RejectsDuplicateIds) {
  EXPECT_THAT(
      rejection({straight(7, Vec3::Zero()), straight(2, Vec3::Zero()), straight(7, Vec3::Ones())}),
      HasSubstr("duplicate obstacle id 7 (obstacles #1 and #3)"));
}

TEST(World, NamesTheObstacleOfABadSpec) {
  ObstacleSpec spec = straight(4, Vec3::Zero());
  spec.speed = -1.0;
  EXPECT_THAT(rejection({straight(1, Vec3::Zero()), spec}),
              HasSubstr("obstacle 4: straight motion: speed must be finite and > 0 (got -1)"));
}

TEST(World, RejectsAMissingMotionOrANegativeSize) {
  std::vector<World::Obstacle> without_motion(1);
  without_motion[0].id = 2;
  EXPECT_THAT(
      [&] { World world(std::move(without_motion)); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("obstacle 2 has no motion")));
  ObstacleSpec spec = straight(5, Vec3::Zero());
  spec.half_extent.x() = -0.1;
  EXPECT_THAT(rejection({spec}), HasSubstr("obstacle 5: size must be finite and >= 0"));
}

ObstacleSpec expression(ObstacleId id, const std::string& x, const std::string& y = "0") {
  ObstacleSpec spec;
  spec.id = id;
  spec.kind = MotionKind::expression;
  spec.expressions = {x, y, "1"};
  return spec;
}

TEST(World, AnExpressionLeavingItsDomainIsAWorldFailureNamingTheAxis) {
  const World world = build_world({straight(1, Vec3::Zero()), expression(8, "sqrt(10 - t)")}, "");
  EXPECT_FALSE(world.first_failure());
  EXPECT_NO_THROW(world.obstacle(1, 9.99));  // the velocity's stencil reaches 2 ms ahead
  try {
    world.obstacle(1, 12.0);
    FAIL() << "no WorldEvaluationError";
  } catch (const WorldEvaluationError& error) {
    EXPECT_EQ(error.failure().index, 1u);
    EXPECT_EQ(error.failure().id, 8);
    EXPECT_EQ(error.failure().time, 12.0);
    EXPECT_EQ(error.failure().axis, 0);
    EXPECT_THAT(error.what(), HasSubstr("\"sqrt(10 - t)\" is not finite at t = 12"));
  }
  ASSERT_TRUE(world.first_failure());
  EXPECT_EQ(world.first_failure()->time, 12.0);
  EXPECT_THROW(world.obstacle(1, 13.0), WorldEvaluationError);
  EXPECT_EQ(world.first_failure()->time, 12.0) << "the first failure is kept";
}

TEST(World, AnOverflowingMotionIsAWorldFailureNotANonFiniteTruth) {
  const World world = build_world({expression(3, "1e300 * t * t")}, "");
  EXPECT_NO_THROW(world.obstacle(0, 1.0));
  try {
    world.obstacle(0, 1e10);
    FAIL() << "no WorldEvaluationError";
  } catch (const WorldEvaluationError& error) {
    EXPECT_EQ(error.failure().axis, 0) << "muparser's inf is the x axis' failure";
  }
}

TEST(World, AnAnalyticMotionOutsideTheConfigRangesFailsAsAWhole) {
  ObstacleSpec fast = straight(4, Vec3::Zero());
  fast.speed = 1e308;
  const World world = build_world({fast}, "");
  try {
    world.obstacle(0, 10.0);
    FAIL() << "no WorldEvaluationError";
  } catch (const WorldEvaluationError& error) {
    EXPECT_EQ(error.failure().axis, -1);
    EXPECT_THAT(error.what(), HasSubstr("position ["));
    EXPECT_THAT(error.what(), HasSubstr("is not finite (the motion's numbers overflow)"));
  }
}

TEST(World, KeepsNoAnswerFromAFailedEvaluation) {
  const World world = build_world({expression(1, "sqrt(3 - t)")}, "");
  EXPECT_THROW(world.obstacle(0, 5.0), WorldEvaluationError);
  EXPECT_THROW(world.obstacle(0, 5.0), WorldEvaluationError) << "asked again, it fails again";
  EXPECT_THROW(world.obstacle(0, 4.0), WorldEvaluationError);
  ASSERT_TRUE(world.first_failure());
  EXPECT_EQ(world.first_failure()->time, 5.0) << "the first failure stays the first";
  EXPECT_NO_THROW(world.obstacle(0, 1.0));
}

TEST(World, FirstFailureAtFindsTheEarliestTime) {
  const World world = build_world(
      {expression(1, "sqrt(5 - t)"), straight(2, Vec3::Zero()), expression(3, "sqrt(3 - t)")}, "");
  EXPECT_FALSE(first_failure_at(world, {0, 1, 2}, {0.0, 1.0, 2.0, 2.9}));
  const auto failure = first_failure_at(world, {0, 1, 2}, {0.0, 2.0, 4.0, 6.0});
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->id, 3);
  EXPECT_EQ(failure->time, 4.0);
  EXPECT_FALSE(first_failure_at(world, {1}, {0.0, 100.0}));
}

TEST(World, FirstFailureAtFindsAPositionOutsideTheCoordinateBound) {
  const World world =
      build_world({expression(1, "t"), expression(2, "0", "-1e6*t"), expression(3, "1e300*t")}, "");
  const auto failure = first_failure_at(world, {0, 1}, {0.0, 1.0, 2.0}, 1e6);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->id, 2);
  EXPECT_EQ(failure->time, 2.0);
  EXPECT_EQ(failure->axis, 1);
  EXPECT_THAT(failure->message, HasSubstr("y = -2000000 m at t = 2 is outside the world"));
  EXPECT_FALSE(first_failure_at(world, {0, 1}, {0.0, 1.0}, 1e6)) << "the bound is inclusive";
  EXPECT_FALSE(first_failure_at(world, {2}, {0.0, 1.0})) << "no bound by default";
}

TEST(World, DrawnParametersAreOneSamplePerSeed) {
  ObstacleSpec spec;
  spec.kind = MotionKind::expression;
  spec.expressions = {"a*t", "b", "0"};
  spec.parameters = {{"a", Draw{Draw::Kind::uniform, {1.0, 3.0}}},
                     {"b", Draw{Draw::Kind::choice, {-1.0, 1.0}}}};
  ObstacleSpec first = spec, again = spec, other = spec;
  draw_parameters(first, 5);
  draw_parameters(again, 5);
  draw_parameters(other, 6);
  for (const ObstacleSpec* drawn : {&first, &again, &other})
    for (const ExpressionParameter& parameter : drawn->parameters)
      EXPECT_TRUE(parameter.value.is_fixed());
  EXPECT_EQ(first.parameters[0].value.value(), again.parameters[0].value.value());
  EXPECT_NE(first.parameters[0].value.value(), other.parameters[0].value.value());
  const World world = build_world({first}, "");
  EXPECT_NEAR(world.obstacle(0, 2.0).position.x(), 2.0 * first.parameters[0].value.value(), 1e-12);
}

}  // namespace
}  // namespace foresight
