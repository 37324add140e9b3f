#include "metrics/run_metrics_recorder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/geometry.hpp"

namespace foresight {
namespace {

constexpr double kTolerance = 1e-3;  // m: the recorder's relative-motion tolerance

// Obstacles with motions given in closed form.
class FakeWorld final : public GroundTruth {
 public:
  struct Body {
    ObstacleId id = 0;
    Vec3 half_extent = Vec3::Constant(0.15);
    std::function<Vec3(double)> position;
    std::function<Vec3(double)> velocity;
  };

  void add(Body body) { bodies_.push_back(std::move(body)); }

  void add_straight(ObstacleId id, const Vec3& start, const Vec3& velocity,
                    const Vec3& half_extent = Vec3::Constant(0.15)) {
    add({id, half_extent, [=](double t) -> Vec3 { return start + velocity * t; },
         [=](double) -> Vec3 { return velocity; }});
  }

  std::size_t obstacle_count() const override { return bodies_.size(); }
  ObstacleTruth obstacle(std::size_t index, double t) const override {
    const Body& b = bodies_.at(index);
    return {b.id, b.position(t), b.velocity(t), b.half_extent};
  }
  std::optional<std::size_t> index_of(ObstacleId id) const override {
    for (std::size_t i = 0; i < bodies_.size(); ++i)
      if (bodies_[i].id == id) return i;
    return std::nullopt;
  }

 private:
  std::vector<Body> bodies_;
};

/// p(t) = start + velocity (t - t0) + acceleration (t - t0)^2 / 2 on [t0, t0 + duration].
Trajectory polynomial(double t0, double duration, const Vec3& start, const Vec3& velocity,
                      const Vec3& acceleration = Vec3::Zero()) {
  TrajectoryPiece piece;
  piece.start_time = t0;
  piece.duration = duration;
  piece.position.col(0) = start;
  piece.position.col(1) = velocity;
  piece.position.col(2) = 0.5 * acceleration;
  return Trajectory({piece});
}

AgentMetricsSetup agent_setup(const std::string& name, double radius = 0.15,
                              const Vec3& goal = Vec3(1000, 0, 0), double tolerance = 0.15) {
  return {name, radius, goal, tolerance};
}

/// Records [t0, t1] in steps of `step` (the last one shorter), as a runtime would.
void record_span(RunMetricsRecorder& recorder, double t0, double t1, double step,
                 const std::vector<Trajectory>& motions, const GroundTruth* world) {
  double a = t0;
  for (int k = 1; a < t1; ++k) {
    const double b = std::min(t1, t0 + k * step);
    recorder.record_interval(a, b, motions, world);
    a = b;
  }
}

AgentMetrics single_agent_run(const FakeWorld& world, const Trajectory& motion, double t1,
                              double step, double radius = 0.15) {
  RunMetricsRecorder recorder({agent_setup("a", radius)}, {}, 0.0);
  record_span(recorder, 0.0, t1, step, {motion}, &world);
  return recorder.finish(t1, false, {}, 1).agents.at(0);
}

TEST(RunMetricsRecorder, HeadOnPassMinSeparationIsTheLateralOffset) {
  // Agent at 2 m/s along +x, obstacle at 3 m/s along -x, 0.8 m to the side: they are abreast at
  // t = 10.37 / 5 = 2.074 s, between recording steps.
  FakeWorld world;
  world.add_straight(7, Vec3(5.37, 0.8, 0.0), Vec3(-3, 0, 0));
  const Trajectory agent = polynomial(0.0, 4.0, Vec3(-5, 0, 0), Vec3(2, 0, 0));
  for (double step : {0.01, 0.1, 0.5}) {
    const AgentMetrics m = single_agent_run(world, agent, 4.0, step);
    EXPECT_NEAR(m.min_obstacle_separation, 0.8, kTolerance) << "step " << step;
    // Surface to surface: 0.8 - box half 0.15 - radius 0.15.
    EXPECT_NEAR(m.min_obstacle_clearance, 0.5, kTolerance) << "step " << step;
    EXPECT_EQ(m.obstacle_collisions, 0);
    EXPECT_EQ(m.time_in_collision, 0.0);
  }
}

TEST(RunMetricsRecorder, ObstacleFasterThanTheStepIsCaught) {
  // 20 m/s, 0.01 s steps: the obstacle moves 0.2 m per step but the contact window is only
  // 2 (0.01 + 0.05) = 0.12 m long, so neither step end sees it.
  FakeWorld world;
  world.add_straight(1, Vec3(-0.1, 0, 0), Vec3(20, 0, 0), Vec3::Constant(0.01));
  const Trajectory agent = Trajectory::hold(0.0, Vec3::Zero());
  for (double t : {0.0, 0.01}) {
    const ObstacleTruth truth = world.obstacle(0, t);
    ASSERT_FALSE(sphere_intersects_box(Vec3::Zero(), 0.05, {truth.position, truth.half_extent}));
  }
  const AgentMetrics m = single_agent_run(world, agent, 0.01, 0.01, 0.05);
  EXPECT_EQ(m.obstacle_collisions, 1);
  EXPECT_NEAR(m.time_in_collision, 0.12 / 20.0, 1e-6);
  EXPECT_NEAR(m.min_obstacle_separation, 0.0, kTolerance);
  EXPECT_NEAR(m.min_obstacle_clearance, -0.05, kTolerance) << "centre inside the box: -radius";
}

TEST(RunMetricsRecorder, TimeInCollisionOfAConstantVelocityPassIsItsClosedForm) {
  // Lateral offset 0.25 with box half 0.15 and radius 0.15: contact while
  // |x| <= 0.15 + sqrt(0.15^2 - 0.1^2), the chord of the rounded box, crossed at 3 m/s.
  FakeWorld world;
  world.add_straight(1, Vec3(-2.0, 0.25, 0.0), Vec3(3, 0, 0));
  const Trajectory agent = Trajectory::hold(0.0, Vec3::Zero());
  const double expected = 2.0 * (0.15 + std::sqrt(0.15 * 0.15 - 0.1 * 0.1)) / 3.0;
  for (double step : {0.01, 0.1, 0.37, 2.0}) {
    const AgentMetrics m = single_agent_run(world, agent, 1.5, step);
    EXPECT_NEAR(m.time_in_collision, expected, 1e-4) << "step " << step;
    EXPECT_EQ(m.obstacle_collisions, 1) << "step " << step;
  }
}

TEST(RunMetricsRecorder, EachContactIsCountedOnceWhateverTheStep) {
  // x(t) = 2 cos(pi t): the obstacle sweeps through the agent twice per 2 s period, in contact
  // while |x| <= 0.3, i.e. for 2 asin(0.15) / pi s per pass. Three periods: six contacts.
  FakeWorld world;
  world.add({1, Vec3::Constant(0.15),
             [](double t) -> Vec3 { return Vec3(2 * std::cos(kPi * t), 0, 0); },
             [](double t) -> Vec3 { return Vec3(-2 * kPi * std::sin(kPi * t), 0, 0); }});
  const Trajectory agent = Trajectory::hold(0.0, Vec3::Zero());
  const double per_pass = 2.0 * std::asin(0.15) / kPi;
  for (double step : {0.01, 0.07, 0.5}) {
    const AgentMetrics m = single_agent_run(world, agent, 6.0, step);
    EXPECT_EQ(m.obstacle_collisions, 6) << "step " << step;
    EXPECT_NEAR(m.time_in_collision, 6 * per_pass, 1e-4) << "step " << step;
  }
}

TEST(RunMetricsRecorder, ContactAtTheStartCountsOnceAndLastsTheWholeRun) {
  FakeWorld world;
  world.add_straight(1, Vec3(0.1, 0, 0), Vec3::Zero());
  const AgentMetrics m = single_agent_run(world, Trajectory::hold(0.0, Vec3::Zero()), 1.0, 0.1);
  EXPECT_EQ(m.obstacle_collisions, 1);
  EXPECT_NEAR(m.time_in_collision, 1.0, 1e-12);
}

TEST(RunMetricsRecorder, SimultaneousContactsCountPerObstacleButTimeOnce) {
  FakeWorld world;
  world.add_straight(1, Vec3(-2.0, 0.0, 0.0), Vec3(3, 0, 0));
  world.add_straight(2, Vec3(-2.0, 0.0, 0.0), Vec3(3, 0, 0));
  const AgentMetrics m = single_agent_run(world, Trajectory::hold(0.0, Vec3::Zero()), 1.5, 0.1);
  EXPECT_EQ(m.obstacle_collisions, 2);
  EXPECT_NEAR(m.time_in_collision, 0.6 / 3.0, 1e-6);
}

TEST(RunMetricsRecorder, AgentsPassingCloserThanTheirRadiiCollideOnce) {
  for (double offset : {0.2, 0.5}) {
    RunMetricsRecorder recorder({agent_setup("a"), agent_setup("b")}, {}, 0.0);
    const std::vector<Trajectory> motions{
        polynomial(0.0, 3.0, Vec3(-3, 0, 0), Vec3(2, 0, 0)),
        polynomial(0.0, 3.0, Vec3(3.1, offset, 0), Vec3(-2, 0, 0))};
    record_span(recorder, 0.0, 3.0, 0.1, motions, nullptr);
    const RunMetrics run = recorder.finish(3.0, false, {}, 1);
    const int expected = offset < 0.3 ? 1 : 0;
    for (const AgentMetrics& m : run.agents) {
      EXPECT_NEAR(m.min_agent_separation, offset, kTolerance) << m.name;
      EXPECT_EQ(m.agent_collisions, expected) << m.name << " offset " << offset;
      EXPECT_EQ(m.min_obstacle_separation, std::numeric_limits<double>::infinity())
          << "no world, no obstacle";
    }
  }
}

/// Closest approach over [0, duration] of two bodies whose offset is d0 + dv t.
double closest_straight_approach(const Vec3& d0, const Vec3& dv, double duration) {
  const double speed_squared = dv.squaredNorm();
  const double t =
      speed_squared > 0.0 ? std::clamp(-d0.dot(dv) / speed_squared, 0.0, duration) : 0.0;
  return (d0 + dv * t).norm();
}

TEST(RunMetricsRecorder, SwarmMinimaAndContactsAreEveryPairsClosedForm) {
  // 40 agents on straight lines through a 12 m cube: the sweep scans only the near pairs, yet each
  // agent's closest approach is the closed-form minimum over all 39 others, and each pair closer
  // than 2 radii is one collision of both.
  constexpr int kAgents = 40;
  constexpr double kRadius = 0.4;
  constexpr double kDuration = 4.0;
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> place(-6.0, 6.0);
  std::uniform_real_distribution<double> speed(-2.5, 2.5);
  std::vector<Vec3> starts;
  std::vector<Vec3> velocities;
  std::vector<Trajectory> motions;
  std::vector<AgentMetricsSetup> setups;
  for (int i = 0; i < kAgents; ++i) {
    starts.emplace_back(place(generator), place(generator), place(generator));
    velocities.emplace_back(speed(generator), speed(generator), speed(generator));
    motions.push_back(polynomial(0.0, kDuration, starts.back(), velocities.back()));
    setups.push_back(agent_setup("a" + std::to_string(i), kRadius));
  }
  RunMetricsRecorder recorder(setups, {}, 0.0);
  record_span(recorder, 0.0, kDuration, 0.01, motions, nullptr);
  const RunMetrics run = recorder.finish(kDuration, false, {}, 1);

  int colliding_pairs = 0;
  for (int i = 0; i < kAgents; ++i) {
    double closest = std::numeric_limits<double>::infinity();
    int collisions = 0;
    for (int j = 0; j < kAgents; ++j) {
      if (j == i) continue;
      const double approach = closest_straight_approach(starts[i] - starts[j],
                                                        velocities[i] - velocities[j], kDuration);
      closest = std::min(closest, approach);
      collisions += approach < 2.0 * kRadius ? 1 : 0;
    }
    colliding_pairs += collisions;
    EXPECT_NEAR(run.agents[i].min_agent_separation, closest, kTolerance) << "agent " << i;
    EXPECT_EQ(run.agents[i].agent_collisions, collisions) << "agent " << i;
  }
  EXPECT_GT(colliding_pairs, 0) << "the draw should hold collisions to count";
}

TEST(RunMetricsRecorder, GoalTimeIsFoundInsideTheStep) {
  // From x = 0 at 2 m/s towards x = 10 with tolerance 0.15: reached at x = 9.85, 4.925 s after
  // the start at 1 s, inside the step [5.9, 6.0].
  RunMetricsRecorder recorder({agent_setup("a", 0.15, Vec3(10, 0, 0), 0.15)}, {}, 1.0);
  const Trajectory agent = polynomial(1.0, 10.0, Vec3::Zero(), Vec3(2, 0, 0));
  record_span(recorder, 1.0, 7.0, 0.1, {agent}, nullptr);
  EXPECT_TRUE(recorder.reached_goal(0));
  EXPECT_TRUE(recorder.all_reached_goal());
  const RunMetrics run = recorder.finish(7.0, false, {}, 42);
  const AgentMetrics& m = run.agents[0];
  EXPECT_NEAR(m.navigation_duration, 4.925, 1e-6);
  EXPECT_NEAR(m.path_length, 9.85, 1e-6) << "path length stops at the goal";
  EXPECT_NEAR(m.mean_velocity, 2.0, 1e-6);
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(run.success);
  EXPECT_EQ(run.seed, 42u);
  EXPECT_DOUBLE_EQ(run.duration, 6.0);
}

TEST(RunMetricsRecorder, PathLengthOfAnAcceleratingAgent) {
  // x = t^2 / 2 from rest; tolerance 0.5 around x = 8: reached at x = 7.5, t = sqrt(15).
  RunMetricsRecorder recorder({agent_setup("a", 0.15, Vec3(8, 0, 0), 0.5)}, {}, 0.0);
  const Trajectory agent = polynomial(0.0, 10.0, Vec3::Zero(), Vec3::Zero(), Vec3(1, 0, 0));
  record_span(recorder, 0.0, 5.0, 0.25, {agent}, nullptr);
  const AgentMetrics m = recorder.finish(5.0, false, {}, 1).agents[0];
  EXPECT_NEAR(m.navigation_duration, std::sqrt(15.0), 1e-6);
  EXPECT_NEAR(m.path_length, 7.5, 1e-6);
  EXPECT_NEAR(m.mean_velocity, 7.5 / std::sqrt(15.0), 1e-6);
}

TEST(RunMetricsRecorder, GoalCrossedBetweenStepsIsReached) {
  // 100 m/s: one 0.01 s step moves 1 m, far more than the 0.3 m wide goal region.
  RunMetricsRecorder recorder({agent_setup("a", 0.15, Vec3(10.55, 0, 0), 0.15)}, {}, 0.0);
  const Trajectory agent = polynomial(0.0, 1.0, Vec3::Zero(), Vec3(100, 0, 0));
  record_span(recorder, 0.0, 0.2, 0.01, {agent}, nullptr);
  const AgentMetrics m = recorder.finish(0.2, false, {}, 1).agents[0];
  EXPECT_TRUE(m.reached_goal);
  EXPECT_NEAR(m.navigation_duration, 10.4 / 100.0, 1e-6);
}

TEST(RunMetricsRecorder, UnreachedGoalOrACollisionMeansFailure) {
  FakeWorld world;
  world.add_straight(1, Vec3(3, 0, 0), Vec3::Zero());
  RunMetricsRecorder recorder(
      {agent_setup("hits", 0.15, Vec3(5, 0, 0)), agent_setup("short", 0.15, Vec3(0, 50, 0))}, {},
      0.0);
  const std::vector<Trajectory> motions{polynomial(0.0, 10.0, Vec3::Zero(), Vec3(1, 0, 0)),
                                        polynomial(0.0, 10.0, Vec3(0, 10, 0), Vec3(0, 1, 0))};
  record_span(recorder, 0.0, 6.0, 0.1, motions, &world);
  EXPECT_FALSE(recorder.all_reached_goal());
  const RunMetrics run = recorder.finish(6.0, true, {}, 1);
  EXPECT_TRUE(run.agents[0].reached_goal);
  EXPECT_EQ(run.agents[0].obstacle_collisions, 1);
  EXPECT_FALSE(run.agents[0].success);
  EXPECT_FALSE(run.agents[1].reached_goal);
  EXPECT_TRUE(std::isnan(run.agents[1].navigation_duration));
  EXPECT_TRUE(std::isnan(run.agents[1].mean_velocity));
  EXPECT_NEAR(run.agents[1].path_length, 6.0, 1e-9) << "the whole recorded path";
  EXPECT_FALSE(run.success);
  EXPECT_TRUE(run.timed_out);
}

Forecast forecast_of(const FakeWorld& world, ObstacleId id, double start, std::size_t points,
                     const std::function<Vec3(std::size_t)>& error_at) {
  Forecast f;
  f.obstacle = id;
  f.start_time = start;
  f.step = 0.1;
  const std::size_t index = *world.index_of(id);
  for (std::size_t k = 0; k < points; ++k) {
    f.means.push_back(world.obstacle(index, f.time_at(k)).position + error_at(k));
    f.covariances.push_back(Mat3::Identity());
  }
  return f;
}

TEST(RunMetricsRecorder, ForecastRmsePerLookahead) {
  FakeWorld world;
  world.add_straight(4, Vec3(1, 2, 3), Vec3(1, -1, 0.5));
  RunMetricsRecorder recorder({agent_setup("a")}, {0.0, 0.5, 1.0, 2.0}, 0.0);
  // Error 0.3 m up to k = 5, 0.4 m after; horizon 1 s (11 points).
  const auto stepped = [](std::size_t k) { return k <= 5 ? Vec3(0.3, 0, 0) : Vec3(0, 0.4, 0); };
  const auto constant = [](std::size_t) { return Vec3(0, 0, 0.4); };
  Forecast unknown = forecast_of(world, 4, 0.0, 3, constant);
  unknown.obstacle = 99;
  recorder.record_forecasts(
      {forecast_of(world, 4, 0.7, 11, stepped), forecast_of(world, 4, 1.3, 11, constant), unknown},
      world);
  const RunMetrics run = recorder.finish(2.0, false, {}, 1);
  const ForecastAccuracy& acc = run.forecast;
  ASSERT_EQ(acc.rmse.size(), 4u);
  EXPECT_EQ(acc.samples, (std::vector<std::size_t>{2, 2, 2, 0}));
  EXPECT_NEAR(acc.rmse[0], std::sqrt((0.09 + 0.16) / 2), 1e-9);
  EXPECT_NEAR(acc.rmse[1], std::sqrt((0.09 + 0.16) / 2), 1e-9);
  EXPECT_NEAR(acc.rmse[2], 0.4, 1e-9);
  EXPECT_TRUE(std::isnan(acc.rmse[3])) << "no forecast reached 2 s";
  EXPECT_EQ(recorder.unscored_forecasts(), 1u);
}

TEST(RunMetricsRecorder, ForecastCoverageCountsTruthsInsideTheOneAndTwoSigmaEllipsoids) {
  FakeWorld world;
  world.add_straight(4, Vec3(1, 2, 3), Vec3(1, -1, 0.5));
  RunMetricsRecorder recorder({agent_setup("a")}, {0.0}, 0.0);
  // One point each: the error e and the covariance P, with the Mahalanobis distance sqrt(e'P^-1 e).
  const auto one_point = [&](double start, const Vec3& error, const Mat3& covariance) {
    Forecast f = forecast_of(world, 4, start, 1, [&](std::size_t) { return error; });
    f.covariances[0] = covariance;
    return f;
  };
  const Mat3 unit = Mat3::Identity();
  recorder.record_forecasts(
      {one_point(0.1, Vec3(0.5, 0, 0), unit),                               // 0.5: both
       one_point(0.2, Vec3(0, 1.5, 0), unit),                               // 1.5: 2 sigma only
       one_point(0.3, Vec3(0, 0, 0.9), 0.04 * unit),                        // 4.5: neither
       one_point(0.4, Vec3(0.5, 0, 0), Vec3(0.01, 100, 100).asDiagonal()),  // 5: neither
       one_point(0.5, Vec3(0.3, 0, 0), Mat3::Zero()),  // singular, off: neither
       one_point(0.6, Vec3::Zero(), Mat3::Zero())},    // singular, exact: both
      world);
  const ForecastAccuracy acc = recorder.finish(1.0, false, {}, 1).forecast;
  ASSERT_EQ(acc.coverage_1sigma.size(), 1u);
  EXPECT_DOUBLE_EQ(acc.coverage_1sigma[0], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(acc.coverage_2sigma[0], 3.0 / 6.0);
}

TEST(RunMetricsRecorder, ForecastCoverageWithoutSamplesIsNaN) {
  RunMetricsRecorder recorder({agent_setup("a")}, {0.5}, 0.0);
  const ForecastAccuracy acc = recorder.finish(1.0, false, {}, 1).forecast;
  ASSERT_EQ(acc.coverage_1sigma.size(), 1u);
  EXPECT_TRUE(std::isnan(acc.coverage_1sigma[0]));
  EXPECT_TRUE(std::isnan(acc.coverage_2sigma[0]));
}

TEST(RunMetricsRecorder, LatencySummaryUsesNearestRank) {
  RunMetricsRecorder recorder({agent_setup("a"), agent_setup("b")}, {}, 0.0);
  std::vector<double> values;
  for (int k = 1; k <= 100; ++k) values.push_back(0.001 * k);
  std::mt19937_64 shuffler(7);
  std::shuffle(values.begin(), values.end(), shuffler);
  for (std::size_t k = 0; k < values.size(); ++k)
    recorder.record_replan(0, values[k], 2.0 * values[k], values[k], k % 10 != 0);
  for (double v : {0.3, 0.1, 0.2}) recorder.record_replan(1, v, v, v, true);

  const RunMetrics run = recorder.finish(1.0, false, {}, 1);
  const AgentMetrics& a = run.agents[0];
  EXPECT_EQ(a.replans, 100);
  EXPECT_EQ(a.replan_failures, 10);
  EXPECT_EQ(a.commits, 90);
  EXPECT_EQ(a.replan_latency.count, 100u);
  EXPECT_NEAR(a.replan_latency.mean, 0.0505, 1e-12);
  EXPECT_DOUBLE_EQ(a.replan_latency.median, 0.050);  // rank ceil(0.5 * 100) = 50
  EXPECT_DOUBLE_EQ(a.replan_latency.p99, 0.099);     // rank ceil(0.99 * 100) = 99
  EXPECT_DOUBLE_EQ(a.replan_latency.max, 0.100);
  EXPECT_DOUBLE_EQ(a.compute_latency.p99, 0.198);

  const AgentMetrics& b = run.agents[1];
  EXPECT_DOUBLE_EQ(b.replan_latency.median, 0.2);  // rank ceil(1.5) = 2
  EXPECT_DOUBLE_EQ(b.replan_latency.p99, 0.3);     // rank ceil(2.97) = 3
  EXPECT_NEAR(b.replan_latency.mean, 0.2, 1e-12);

  RunMetricsRecorder idle({agent_setup("c")}, {}, 0.0);
  const LatencySummary none = idle.finish(1.0, false, {}, 1).agents[0].replan_latency;
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.median) && std::isnan(none.p99) &&
              std::isnan(none.max));
}

TEST(RunMetricsRecorder, TrackingCountsPassThrough) {
  RunMetricsRecorder recorder({agent_setup("a")}, {}, 0.0);
  TrackingCounts counts;
  counts.measurements = 12;
  counts.tracks_dropped = 3;
  const RunMetrics run = recorder.finish(0.0, false, counts, 1);
  EXPECT_EQ(run.tracking.measurements, 12u);
  EXPECT_EQ(run.tracking.tracks_dropped, 3u);
}

TEST(RunMetricsRecorder, SameInputsGiveIdenticalMetrics) {
  FakeWorld world;
  world.add({1, Vec3::Constant(0.15),
             [](double t) -> Vec3 { return Vec3(2 * std::cos(kPi * t), 0.1, 0); },
             [](double t) -> Vec3 { return Vec3(-2 * kPi * std::sin(kPi * t), 0, 0); }});
  const Trajectory agent = polynomial(0.0, 5.0, Vec3(0, -1, 0), Vec3(0, 0.4, 0));
  const AgentMetrics first = single_agent_run(world, agent, 5.0, 0.01);
  const AgentMetrics second = single_agent_run(world, agent, 5.0, 0.01);
  EXPECT_EQ(first.min_obstacle_separation, second.min_obstacle_separation);
  EXPECT_EQ(first.min_obstacle_clearance, second.min_obstacle_clearance);
  EXPECT_EQ(first.time_in_collision, second.time_in_collision);
  EXPECT_EQ(first.obstacle_collisions, second.obstacle_collisions);
  EXPECT_GT(first.obstacle_collisions, 0);
}

TEST(RunMetricsRecorder, StaticBoxesAreObstacles) {
  // Through a 1 m box at 2 m/s along x: in contact while |x - 5| <= 0.5 + r.
  const double r = 0.15;
  StaticWorld walls;
  walls.boxes = {{Vec3(5.0, 0.0, 1.0), Vec3(0.5, 0.5, 0.5)}};
  RunMetricsRecorder recorder({agent_setup("a", r, Vec3(10.0, 0.0, 1.0))}, {}, 0.0, walls);
  const std::vector<Trajectory> motion{polynomial(0.0, 6.0, Vec3(0, 0, 1), Vec3(2, 0, 0))};
  record_span(recorder, 0.0, 5.0, 0.01, motion, nullptr);
  const AgentMetrics a = recorder.finish(5.0, false, {}, 1).agents[0];
  EXPECT_TRUE(a.reached_goal);
  EXPECT_EQ(a.obstacle_collisions, 1);
  EXPECT_NEAR(a.time_in_collision, (1.0 + 2.0 * r) / 2.0, 1e-6);
  EXPECT_NEAR(a.min_obstacle_clearance, -r, kTolerance);
  EXPECT_TRUE(std::isinf(a.min_obstacle_separation)) << "centre distances are for moving bodies";
  EXPECT_FALSE(a.success);
}

TEST(RunMetricsRecorder, LeavingTheBoundsIsCountedAndFails) {
  // Down through the floor at 1 m/s: the sphere touches z = 0 when its centre is at z = r.
  const double r = 0.15;
  StaticWorld floor;
  floor.bounds.min.z() = 0.0;
  RunMetricsRecorder recorder({agent_setup("a", r, Vec3(0.0, 0.0, -1.0))}, {}, 0.0, floor);
  record_span(recorder, 0.0, 2.0, 0.01, {polynomial(0.0, 3.0, Vec3(0, 0, 1), Vec3(0, 0, -1))},
              nullptr);
  const AgentMetrics a = recorder.finish(2.0, false, {}, 1).agents[0];
  EXPECT_TRUE(a.reached_goal);
  EXPECT_EQ(a.bounds_exits, 1);
  EXPECT_EQ(a.obstacle_collisions, 0);
  EXPECT_FALSE(a.success);
}

TEST(RunMetricsRecorder, EachExitFromABoxOfBoundsIsOne) {
  // Oscillating along x through the face x = 1 twice, and once through a corner (two faces).
  StaticWorld arena;
  arena.bounds.min = Vec3(-1.0, -1.0, 0.0);
  arena.bounds.max = Vec3(1.0, 1.0, 2.0);
  const double r = 0.1;
  RunMetricsRecorder recorder({agent_setup("a", r), agent_setup("b", r)}, {}, 0.0, arena);
  TrajectoryPiece wave;
  wave.start_time = 0.0;
  wave.duration = 10.0;
  // x(t) = 1 - 0.2 (t - 1)^2 (t - 3)^2: at the face (x = 1) at t = 1 and 3, inside between.
  wave.position.col(0) = Vec3(-0.8, 0.0, 1.0);
  wave.position.col(1) = Vec3(4.8, 0.0, 0.0);
  wave.position.col(2) = Vec3(-4.4, 0.0, 0.0);
  wave.position.col(3) = Vec3(1.6, 0.0, 0.0);
  wave.position.col(4) = Vec3(-0.2, 0.0, 0.0);
  const Trajectory corner = polynomial(0.0, 10.0, Vec3(0.0, 0.0, 1.0), Vec3(0.5, 0.5, 0.0));
  record_span(recorder, 0.0, 4.0, 0.01, {Trajectory({wave}), corner}, nullptr);
  const RunMetrics run = recorder.finish(4.0, false, {}, 1);
  EXPECT_EQ(run.agents[0].bounds_exits, 2);
  EXPECT_EQ(run.agents[1].bounds_exits, 1);
}

TEST(RunMetricsRecorder, ReportsTheThreadCpuTimeApartFromTheWallTime) {
  RunMetricsRecorder recorder({agent_setup("a")}, {}, 0.0);
  recorder.record_replan(0, 0.05, 0.004, 0.001, true);
  recorder.record_replan(0, 0.05, 0.008, 0.003, true);
  const AgentMetrics a = recorder.finish(1.0, false, {}, 1).agents[0];
  EXPECT_DOUBLE_EQ(a.compute_cpu_latency.median, 0.001);
  EXPECT_DOUBLE_EQ(a.compute_cpu_latency.max, 0.003);
  EXPECT_DOUBLE_EQ(a.compute_latency.max, 0.008);
  EXPECT_DOUBLE_EQ(a.replan_latency.median, 0.05);
}

/// `action` throws std::invalid_argument whose message mentions `mentions`.
#define EXPECT_INVALID(action, mentions) \
  EXPECT_THAT([&] { action; },           \
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(mentions)))

TEST(RunMetricsRecorder, RejectsBadSetupsAndInputs) {
  EXPECT_INVALID(RunMetricsRecorder({}, {}, 0.0), "no agents");
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x", 0.0)}, {}, 0.0), "radius");
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x", 0.1, Vec3(std::nan(""), 0, 0))}, {}, 0.0),
                 "goal");
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x", 0.1, Vec3::Zero(), -1)}, {}, 0.0),
                 "goal_tolerance");
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x")}, {0.5, -1.0}, 0.0), "lookaheads[1]");
  StaticWorld inverted;
  inverted.bounds.min.x() = 2.0;
  inverted.bounds.max.x() = 1.0;
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x")}, {}, 0.0, inverted), "bounds on axis 0");
  StaticWorld bad_box;
  bad_box.boxes = {{Vec3::Zero(), Vec3(-1.0, 1.0, 1.0)}};
  EXPECT_INVALID(RunMetricsRecorder({agent_setup("x")}, {}, 0.0, bad_box), "static box 0");

  RunMetricsRecorder recorder({agent_setup("x")}, {}, 0.0);
  const std::vector<Trajectory> one{Trajectory::hold(0.0, Vec3::Zero())};
  EXPECT_INVALID(recorder.record_interval(0.1, 0.2, one, nullptr), "contiguous");
  EXPECT_INVALID(recorder.record_interval(0.0, -0.1, one, nullptr), "ordered");
  EXPECT_INVALID(recorder.record_interval(0.0, 0.1, {}, nullptr), "0 motions for 1");
  EXPECT_INVALID(recorder.record_interval(0.0, 0.1, {Trajectory()}, nullptr), "empty");
  EXPECT_INVALID(recorder.record_replan(3, 0.1, 0.1, 0.1, true), "agent index 3");
  EXPECT_INVALID(recorder.record_replan(0, -0.1, 0.1, 0.1, true), "charged_latency");
  EXPECT_INVALID(recorder.record_replan(0, 0.1, std::nan(""), 0.1, true), "compute_seconds");
  EXPECT_INVALID(recorder.record_replan(0, 0.1, 0.1, -1.0, true), "cpu_seconds");
  EXPECT_INVALID(recorder.finish(-1.0, false, {}, 1), "end_time");

  FakeWorld broken;
  broken.add({5, Vec3::Constant(0.15), [](double) -> Vec3 { return Vec3(std::nan(""), 0, 0); },
              [](double) -> Vec3 { return Vec3::Zero(); }});
  EXPECT_INVALID(recorder.record_interval(0.0, 0.1, one, &broken), "obstacle 5");
}

}  // namespace
}  // namespace foresight
