// The crossing layout of the paper's section V-C: determinism, and that every obstacle meets the
// agent's route when the nominal agent gets there.
#include "world/layout.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "world/analytic_motions.hpp"
#include "world/motion.hpp"
#include "world/rejection_message.hpp"

namespace foresight {

// For gtest's messages about parameterised tests.
void PrintTo(MotionKind kind, std::ostream* out) { *out << motion_kind_name(kind); }

namespace {

using ::testing::HasSubstr;

constexpr std::uint64_t kSeed = 20240611;

const Vec3 kStart(0.0, 0.0, 1.0);
const Vec3 kGoal(90.0, 0.0, 1.0);  // the paper's 90 m
const Vec3 kSlantedGoal(60.0, -45.0, 16.0);

/// Distance covered by time tau after departure: the inverse of nominal_arrival_time.
double nominal_distance(double tau, double speed, double acceleration) {
  const double cruise_time = speed / acceleration;
  if (tau <= cruise_time) return 0.5 * acceleration * tau * tau;
  return 0.5 * speed * cruise_time + speed * (tau - cruise_time);
}

CrossingLayoutSpec layout_of(MotionKind motion, int count = 8) {
  CrossingLayoutSpec layout;
  layout.motion = motion;
  layout.count = count;
  layout.speed = 3.0;
  return layout;
}

void expect_same(const ObstacleSpec& a, const ObstacleSpec& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.anchor, b.anchor);
  EXPECT_EQ(a.anchor_time, b.anchor_time);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.half_extent, b.half_extent);
}

TEST(NominalArrivalTime, AcceleratesThenCruises) {
  // 10 m/s reached after 0.5 s and 2.5 m at 20 m/s^2.
  EXPECT_DOUBLE_EQ(nominal_arrival_time(0.0, 10.0, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(nominal_arrival_time(1.0, 10.0, 20.0), std::sqrt(0.1));
  EXPECT_DOUBLE_EQ(nominal_arrival_time(2.5, 10.0, 20.0), 0.5);
  EXPECT_DOUBLE_EQ(nominal_arrival_time(90.0, 10.0, 20.0), 0.5 + 87.5 / 10.0);
}

TEST(NominalArrivalTime, RejectsBadArguments) {
  EXPECT_THROW(nominal_arrival_time(-1.0, 10.0, 20.0), std::invalid_argument);
  EXPECT_THROW(nominal_arrival_time(1.0, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(nominal_arrival_time(1.0, 10.0, -2.0), std::invalid_argument);
}

TEST(CrossingLayout, IsDeterministicForASeed) {
  for (const MotionKind kind : {MotionKind::straight, MotionKind::sinusoid,
                                MotionKind::vertical_wave, MotionKind::trefoil}) {
    const auto first = crossing_layout(layout_of(kind), kStart, kGoal, 2.0, kSeed);
    const auto second = crossing_layout(layout_of(kind), kStart, kGoal, 2.0, kSeed);
    ASSERT_EQ(first.size(), 8u);
    ASSERT_EQ(second.size(), 8u);
    for (std::size_t k = 0; k < first.size(); ++k) expect_same(first[k], second[k]);
  }
}

TEST(CrossingLayout, DiffersForAnotherSeed) {
  const auto first = crossing_layout(layout_of(MotionKind::trefoil), kStart, kGoal, 0.0, kSeed);
  const auto other = crossing_layout(layout_of(MotionKind::trefoil), kStart, kGoal, 0.0, kSeed + 1);
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_NE(first[k].anchor_time, other[k].anchor_time) << "obstacle " << k;
    EXPECT_NE(first[k].phase, other[k].phase) << "obstacle " << k;
  }
}

TEST(CrossingLayout, DrawsFromMt19937With53BitDoubles) {
  // The first draw sets obstacle 0's encounter fraction: first + span * u / count.
  const CrossingLayoutSpec layout = layout_of(MotionKind::vertical_wave);
  std::mt19937_64 engine(kSeed);
  const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  const double fraction = 0.2 + 0.6 * u / 8.0;
  const auto specs = crossing_layout(layout, kStart, kGoal, 0.0, kSeed);
  EXPECT_DOUBLE_EQ(specs[0].anchor_time, nominal_arrival_time(90.0 * fraction, 10.0, 20.0));
}

class CrossingLayoutMotionTest : public ::testing::TestWithParam<MotionKind> {};

TEST_P(CrossingLayoutMotionTest, EveryObstacleMeetsTheRouteWhenTheAgentGetsThere) {
  for (const Vec3& goal : {kGoal, kSlantedGoal}) {
    CrossingLayoutSpec layout = layout_of(GetParam(), 25);
    layout.first_id = 100;
    const double start_time = 1.5;
    const auto specs = crossing_layout(layout, kStart, goal, start_time, kSeed);
    ASSERT_EQ(specs.size(), 25u);
    const Vec3 direction = (goal - kStart).normalized();
    const double length = (goal - kStart).norm();
    double previous_time = start_time;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const ObstacleSpec& spec = specs[k];
      SCOPED_TRACE("seed " + std::to_string(kSeed) + ", obstacle " + std::to_string(k));
      EXPECT_EQ(spec.id, 100 + static_cast<ObstacleId>(k));
      EXPECT_EQ(spec.kind, GetParam());
      EXPECT_EQ(spec.half_extent, layout.half_extent);
      EXPECT_GT(spec.anchor_time, previous_time);
      previous_time = spec.anchor_time;

      const double distance = nominal_distance(spec.anchor_time - start_time, 10.0, 20.0);
      const double fraction = distance / length;
      EXPECT_GE(fraction, 0.2 + 0.6 * static_cast<double>(k) / 25.0 - 1e-12);
      EXPECT_LE(fraction, 0.2 + 0.6 * static_cast<double>(k + 1) / 25.0 + 1e-12);

      const Vec3 route_point = kStart + distance * direction;
      const Vec3 obstacle = make_motion(spec, "")->position(spec.anchor_time);
      EXPECT_LE((obstacle - route_point).norm(), layout.jitter + 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PaperMotions, CrossingLayoutMotionTest,
                         ::testing::Values(MotionKind::straight, MotionKind::sinusoid,
                                           MotionKind::vertical_wave, MotionKind::trefoil),
                         [](const auto& test_info) {
                           return std::string(motion_kind_name(test_info.param));
                         });

TEST(CrossingLayout, StraightLinesComeTowardsTheAgentWithinTheDeviation) {
  const auto specs =
      crossing_layout(layout_of(MotionKind::straight, 30), kStart, kSlantedGoal, 0.0, kSeed);
  const Vec3 reverse = (kStart - kSlantedGoal).normalized();
  for (const ObstacleSpec& spec : specs) {
    const Vec3 heading = spec.heading.normalized();
    EXPECT_NEAR(heading.z(), reverse.z(), 1e-12);
    const double horizontal_angle = std::acos(
        std::clamp(heading.head<2>().normalized().dot(reverse.head<2>().normalized()), -1.0, 1.0));
    EXPECT_LE(horizontal_angle, 0.35 + 1e-9);
  }
}

TEST(CrossingLayout, WavesCrossTheRouteGoingUpAndDown) {
  for (const MotionKind kind : {MotionKind::sinusoid, MotionKind::vertical_wave}) {
    const auto specs = crossing_layout(layout_of(kind, 30), kStart, kSlantedGoal, 0.0, kSeed);
    int up = 0;
    for (const ObstacleSpec& spec : specs) {
      EXPECT_TRUE(spec.phase == 0.0 || spec.phase == kPi) << spec.phase;
      up += spec.phase == 0.0 ? 1 : 0;
    }
    EXPECT_GT(up, 0) << "seed " << kSeed;
    EXPECT_LT(up, 30) << "seed " << kSeed;
  }
  const auto sinusoids =
      crossing_layout(layout_of(MotionKind::sinusoid), kStart, kSlantedGoal, 0.0, kSeed);
  const Vec3 reverse = kStart - kSlantedGoal;
  EXPECT_LT((sinusoids[0].heading - Vec3(reverse.x(), reverse.y(), 0.0).normalized()).norm(),
            1e-15);
}

TEST(CrossingLayout, ZeroObstaclesIsAnEmptyLayout) {
  EXPECT_TRUE(crossing_layout(layout_of(MotionKind::straight, 0), kStart, kGoal, 0.0, 1).empty());
}

std::string rejection(const CrossingLayoutSpec& layout, const Vec3& start = kStart,
                      const Vec3& goal = kGoal) {
  return testing::rejection_message([&] { crossing_layout(layout, start, goal, 0.0, kSeed); });
}

TEST(CrossingLayout, NamesTheFieldOfABadLayout) {
  CrossingLayoutSpec layout = layout_of(MotionKind::straight);
  layout.count = -1;
  EXPECT_THAT(rejection(layout), HasSubstr("crossing layout: count must be >= 0 (got -1)"));
  layout = layout_of(MotionKind::straight);
  layout.first_fraction = 0.9;
  EXPECT_THAT(rejection(layout), HasSubstr("first_fraction must be <= last_fraction (0.8)"));
  layout.first_fraction = -0.1;
  EXPECT_THAT(rejection(layout), HasSubstr("first_fraction must be in [0, 1]"));
  layout = layout_of(MotionKind::straight);
  layout.nominal_speed = 0.0;
  EXPECT_THAT(rejection(layout), HasSubstr("nominal_speed must be finite and > 0"));
  layout = layout_of(MotionKind::straight);
  layout.jitter = -1.0;
  EXPECT_THAT(rejection(layout), HasSubstr("jitter must be finite and >= 0"));
  layout = layout_of(MotionKind::expression);
  layout.speed = -3.0;
  EXPECT_THAT(rejection(layout), HasSubstr("crossing layout: speed must be finite and > 0"));
  layout = layout_of(MotionKind::straight);
  layout.lateral_offset = Draw{Draw::Kind::uniform, {1.0, -1.0}};
  EXPECT_THAT(rejection(layout), HasSubstr("lateral_offset must be a valid draw"));
  layout = layout_of(MotionKind::trefoil);
  layout.speed = -3.0;
  EXPECT_THAT(rejection(layout), HasSubstr("crossing layout: trefoil motion: speed must be"));
  layout = layout_of(MotionKind::vertical_wave);
  layout.shape.vertical_amplitude = 0.0;
  EXPECT_THAT(rejection(layout), HasSubstr("shape.vertical_amplitude must be finite and > 0"));
}

/// A circle of radius 3 m flown at 1.5 m/s on its own clock, as a layout's path.
CrossingLayoutSpec circling_layout() {
  CrossingLayoutSpec layout = layout_of(MotionKind::expression, 6);
  layout.path.expressions = {"3*cos(0.5*t)", "3*sin(0.5*t)", "0"};
  layout.speed = 3.0;  // twice its own speed
  return layout;
}

TEST(CrossingLayout, PlacesAPathOnTheRouteAtTheEncounterRetimedToTheSpeed) {
  const CrossingLayoutSpec layout = circling_layout();
  const auto specs = crossing_layout(layout, kStart, kGoal, 0.0, kSeed);
  ASSERT_EQ(specs.size(), 6u);
  for (const ObstacleSpec& spec : specs) {
    SCOPED_TRACE("obstacle " + std::to_string(spec.id));
    EXPECT_EQ(spec.kind, MotionKind::expression);
    EXPECT_TRUE(spec.path.anchored);
    const auto motion = make_motion(spec, "");
    const double distance = nominal_distance(spec.anchor_time, 10.0, 20.0);
    EXPECT_LE((motion->position(spec.anchor_time) - (kStart + distance * Vec3::UnitX())).norm(),
              layout.jitter + 1e-9);
    // Own time 0 falls on the encounter, where the circle moves along +y at 1.5 m/s; at twice
    // the speed, turned so that the path's x axis points back along the route (-x).
    EXPECT_LT((motion->velocity(spec.anchor_time) - Vec3(0.0, -3.0, 0.0)).norm(), 1e-4);
    for (double t = 0.0; t < 20.0; t += 1.3) EXPECT_NEAR(motion->velocity(t).norm(), 3.0, 1e-4);
  }
}

TEST(CrossingLayout, LateralOffsetsMoveTheEncounterSquareToTheRoute) {
  CrossingLayoutSpec layout = layout_of(MotionKind::straight, 5);
  const auto head_on = crossing_layout(layout, kStart, kGoal, 0.0, kSeed, 7);
  layout.lateral_offset = Draw::fixed(2.0);
  const auto fixed = crossing_layout(layout, kStart, kGoal, 0.0, kSeed, 7);
  layout.lateral_offset = Draw{Draw::Kind::uniform, {-1.0, 1.0}};
  const auto drawn = crossing_layout(layout, kStart, kGoal, 0.0, kSeed, 7);
  const auto redrawn = crossing_layout(layout, kStart, kGoal, 0.0, kSeed, 8);
  std::set<double> offsets;
  for (std::size_t k = 0; k < head_on.size(); ++k) {
    // Left of a route along +x is +y; nothing else moves (the offsets have a stream of their own).
    EXPECT_LT((fixed[k].anchor - head_on[k].anchor - Vec3(0.0, 2.0, 0.0)).norm(), 1e-12);
    EXPECT_EQ(drawn[k].anchor_time, head_on[k].anchor_time);
    EXPECT_EQ(drawn[k].heading, head_on[k].heading);
    const Vec3 shift = drawn[k].anchor - head_on[k].anchor;
    EXPECT_NEAR(shift.x(), 0.0, 1e-12);
    EXPECT_NEAR(shift.z(), 0.0, 1e-12);
    EXPECT_LE(std::abs(shift.y()), 1.0);
    EXPECT_NE(redrawn[k].anchor.y(), drawn[k].anchor.y());
    offsets.insert(shift.y());
  }
  EXPECT_EQ(offsets.size(), head_on.size());
  EXPECT_THAT(testing::rejection_message([&] {
                crossing_layout(layout, kStart, kStart + Vec3(0.0, 0.0, 30.0), 0.0, kSeed);
              }),
              HasSubstr("a vertical route"));
}

TEST(CrossingLayout, NeedsARoute) {
  EXPECT_THAT(rejection(layout_of(MotionKind::straight), kStart, kStart),
              HasSubstr("the agent's goal must be different from its start"));
  EXPECT_THAT(rejection(layout_of(MotionKind::sinusoid), kStart, kStart + Vec3(0.0, 0.0, 30.0)),
              HasSubstr("cannot cross a vertical route"));
}

}  // namespace
}  // namespace foresight
