#include "search/octopus_search.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "separation/interval_hulls.hpp"
#include "spline/spline_basis.hpp"
#include "spline/time_allocation.hpp"

namespace foresight::mader {
namespace {

constexpr double kTolerance = OctopusSearch::kLimitTolerance;

/// One replan: a basis of its own, limits of a small quadrotor, delta_t from MADER's time
/// allocation (the time-optimal double integrator to the goal, times `factor_alloc`).
struct Scenario {
  std::shared_ptr<const planners::SplineBasis> basis;
  SplineProblem problem;

  Scenario(int num_pol, const Vec3& goal, double factor_alloc = 1.5,
           planners::Basis hull = planners::Basis::minvo)
      : basis(std::make_shared<planners::SplineBasis>(num_pol)) {
    problem.basis = basis.get();
    problem.hull_basis = hull;
    problem.goal = goal;
    problem.limits.v_max = Vec3::Constant(2.0);
    problem.limits.a_max = Vec3::Constant(4.0);
    problem.limits.j_max = Vec3::Constant(30.0);
    problem.sphere_radius = 4.0;
    set_start(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), factor_alloc);
  }

  void set_start(const Vec3& p0, const Vec3& v0, const Vec3& a0, double factor_alloc) {
    problem.p0 = p0;
    problem.v0 = v0;
    problem.a0 = a0;
    const double total =
        factor_alloc * planners::min_time_double_integrator(
                           p0, v0, problem.goal, problem.limits.v_max, problem.limits.a_max);
    problem.grid = {0.0, total / basis->num_pol(), basis->num_pol()};
  }
};

/// The 8 corners of a box, the same for every interval: a static obstacle.
IntervalHulls static_box(const Vec3& centre, const Vec3& half, int intervals) {
  Eigen::Matrix3Xd corners(3, 8);
  for (int k = 0; k < 8; ++k) {
    const Vec3 sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    corners.col(k) = centre + sign.cwiseProduct(half);
  }
  return IntervalHulls(static_cast<std::size_t>(intervals), corners);
}

std::string describe(const planners::ControlPoints& q) {
  std::ostringstream out;
  out << q.transpose();
  return out.str();
}

/// Every segment within the limits (velocity vertices in the problem's hull basis, acceleration
/// ends, jerk) and its position vertices within the sphere, all up to kLimitTolerance.
void expect_feasible(const SplineProblem& p, const planners::ControlPoints& q) {
  const planners::SplineBasis& basis = *p.basis;
  const double dt = p.grid.delta_t;
  ASSERT_EQ(q.cols(), basis.num_control_points());
  for (int j = 0; j < basis.num_pol(); ++j) {
    const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
    const Eigen::Matrix<double, 3, 3> v = w * basis.velocity_vertices(j, p.hull_basis) / dt;
    const Eigen::Matrix<double, 3, 2> a = w * basis.acceleration_ends(j) / (dt * dt);
    const Vec3 jerk = w * basis.jerk(j) / (dt * dt * dt);
    const Eigen::Matrix<double, 3, 4> x = w * basis.position_vertices(j, p.hull_basis);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(v.row(axis).cwiseAbs().maxCoeff(), p.limits.v_max[axis] * (1 + kTolerance))
          << "segment " << j << " axis " << axis << "\n"
          << describe(q);
      EXPECT_LE(a.row(axis).cwiseAbs().maxCoeff(), p.limits.a_max[axis] * (1 + kTolerance))
          << "segment " << j << " axis " << axis << "\n"
          << describe(q);
      EXPECT_LE(std::abs(jerk[axis]), p.limits.j_max[axis] * (1 + kTolerance))
          << "segment " << j << " axis " << axis << "\n"
          << describe(q);
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_LE((x.col(k) - p.p0).norm(), p.sphere_radius * (1 + kTolerance))
          << "segment " << j << " vertex " << k << "\n"
          << describe(q);
    }
  }
}

void expect_starts_and_stops(const SplineProblem& p, const planners::ControlPoints& q) {
  const std::array<Vec3, 3> start =
      planners::initial_control_points(p.p0, p.v0, p.a0, p.grid.delta_t);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(q.col(k), start[static_cast<std::size_t>(k)]) << k;
  const Eigen::Index n = q.cols() - 1;
  EXPECT_EQ(q.col(n), q.col(n - 1));
  EXPECT_EQ(q.col(n), q.col(n - 2));
}

/// Each plane has every obstacle vertex at >= 1 and every own vertex at <= -1.
void expect_planes_separate(const SplineProblem& p, const SplineSolution& s) {
  ASSERT_EQ(s.planes.size(), p.obstacles.size());
  for (std::size_t o = 0; o < p.obstacles.size(); ++o) {
    ASSERT_EQ(s.planes[o].size(), static_cast<std::size_t>(p.basis->num_pol()));
    for (int j = 0; j < p.basis->num_pol(); ++j) {
      const Plane& plane = s.planes[o][static_cast<std::size_t>(j)];
      const Eigen::Matrix3Xd& hull = p.obstacles[o][static_cast<std::size_t>(j)];
      for (Eigen::Index k = 0; k < hull.cols(); ++k) {
        EXPECT_GE(plane.value(hull.col(k)), 1.0 - 1e-9) << "obstacle " << o << " interval " << j;
      }
      const Eigen::Matrix<double, 3, 4> own =
          s.control_points.middleCols<4>(j) * p.basis->position_vertices(j, p.hull_basis);
      for (int k = 0; k < 4; ++k) {
        EXPECT_LE(plane.value(own.col(k)), -1.0 + 1e-9) << "obstacle " << o << " interval " << j;
      }
    }
  }
}

/// The spline sampled densely stays out of every static box (inflated by nothing).
void expect_clear_of_boxes(const SplineProblem& p, const planners::ControlPoints& q,
                           const std::vector<std::pair<Vec3, Vec3>>& boxes) {
  const Trajectory trajectory = planners::to_trajectory(q, *p.basis, 0.0, p.grid.delta_t);
  const double end = p.grid.delta_t * p.basis->num_pol();
  for (int k = 0; k <= 1000; ++k) {
    const double t = end * k / 1000.0;
    const Vec3 x = trajectory.position(t);
    for (const auto& [centre, half] : boxes) {
      EXPECT_TRUE(((x - centre).cwiseAbs() - half).maxCoeff() > 0.0)
          << "t " << t << " at " << x.transpose() << " inside the box at " << centre.transpose();
    }
  }
}

class FreeSpace : public ::testing::TestWithParam<int> {};

TEST_P(FreeSpace, ReachesTheGoalWithinTheLimits) {
  // 2.5 times the time-optimal duration: the clamped spline, the stop and the shrunk window need
  // more than the double integrator's bang-bang time to get there (num_pol 3 most of all).
  const int num_pol = GetParam();
  Scenario scenario(num_pol, Vec3(3.0, 1.0, 0.5), 2.5);
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 7);
  ASSERT_TRUE(s.has_value()) << "num_pol " << num_pol << " seed 7";
  EXPECT_TRUE(s->collision_free);
  EXPECT_TRUE(s->reached_goal) << describe(s->control_points);
  EXPECT_LE((s->control_points.rightCols<1>() - scenario.problem.goal).norm(),
            search.options().goal_tolerance);
  EXPECT_TRUE(s->planes.empty());
  expect_starts_and_stops(scenario.problem, s->control_points);
  expect_feasible(scenario.problem, s->control_points);
  EXPECT_GE(search.stats().expansions, 1u);
  EXPECT_EQ(search.stats().separations, 0u);
}

INSTANTIATE_TEST_SUITE_P(NumPol, FreeSpace, ::testing::Values(3, 4, 5, 6));

class HullBases : public ::testing::TestWithParam<planners::Basis> {};

TEST_P(HullBases, FeasibleInTheirOwnVertices) {
  Scenario scenario(4, Vec3(3.0, -1.0, 0.0), 1.5, GetParam());
  scenario.problem.obstacles.push_back(static_box(Vec3(1.5, -0.5, 0.0), Vec3(0.3, 0.3, 2.0), 4));
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 3);
  ASSERT_TRUE(s.has_value()) << to_string(GetParam());
  EXPECT_TRUE(s->collision_free);
  expect_feasible(scenario.problem, s->control_points);
  expect_planes_separate(scenario.problem, *s);
}

INSTANTIATE_TEST_SUITE_P(Bases, HullBases,
                         ::testing::Values(planners::Basis::minvo, planners::Basis::bezier,
                                           planners::Basis::b_spline));

/// A wall of three static columns across the straight line from the start to the goal.
Scenario wall_scenario(int num_pol, std::vector<std::pair<Vec3, Vec3>>& boxes) {
  Scenario scenario(num_pol, Vec3(3.5, 0.0, 0.0), 2.0);
  boxes = {{Vec3(1.8, -0.6, 0.0), Vec3(0.2, 0.3, 0.6)},
           {Vec3(1.8, 0.0, 0.0), Vec3(0.2, 0.3, 0.6)},
           {Vec3(1.8, 0.6, 0.0), Vec3(0.2, 0.3, 0.6)}};
  for (const auto& [centre, half] : boxes) {
    scenario.problem.obstacles.push_back(static_box(centre, half, num_pol));
  }
  return scenario;
}

class Wall : public ::testing::TestWithParam<int> {};

TEST_P(Wall, DetoursAndSeparatesFromEveryHull) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(GetParam(), boxes);
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 11);
  ASSERT_TRUE(s.has_value()) << "num_pol " << GetParam() << " seed 11";
  EXPECT_TRUE(s->collision_free) << describe(s->control_points);
  expect_starts_and_stops(scenario.problem, s->control_points);
  expect_feasible(scenario.problem, s->control_points);
  expect_planes_separate(scenario.problem, *s);
  expect_clear_of_boxes(scenario.problem, s->control_points, boxes);
  // The wall is in the way: the path leaves the straight line by more than the wall's half-width.
  EXPECT_GT(s->control_points.bottomRows<2>().colwise().norm().maxCoeff(), 0.5)
      << describe(s->control_points);
  EXPECT_GT(search.stats().separations, 0u);
}

INSTANTIATE_TEST_SUITE_P(NumPol, Wall, ::testing::Values(4, 5, 6));

TEST(Wall, TheStraightLineWouldHitIt) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(4, boxes);
  for (double s = 0.0; s <= 1.0; s += 0.01) {
    const Vec3 x = s * scenario.problem.goal;
    bool hit = false;
    for (const auto& [centre, half] : boxes)
      hit = hit || ((x - centre).cwiseAbs() - half).maxCoeff() <= 0.0;
    if (hit) return;
  }
  FAIL() << "the wall does not cross the straight line";
}

TEST(MovingObstacle, CrossingForecastIsAvoided) {
  Scenario scenario(4, Vec3(3.5, 0.0, 0.0), 2.0);
  // A box crossing the route at x = 1.8 from y = -2 at 1 m/s: it is on the line around t = 2 s.
  Forecast forecast;
  forecast.step = 0.1;
  forecast.half_extent = Vec3(0.2, 0.2, 0.2);
  forecast.margin = 0.05;
  for (int k = 0; k <= 60; ++k) {
    forecast.means.push_back(Vec3(1.8, -2.0 + 0.1 * k, 0.0));
    forecast.covariances.push_back(Mat3::Identity() * 1e-4 * (1 + k));
  }
  scenario.problem.obstacles.push_back(obstacle_hulls(forecast, scenario.problem.grid, 0.1));
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 5);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->collision_free);
  expect_feasible(scenario.problem, s->control_points);
  expect_planes_separate(scenario.problem, *s);
}

/// A slab across the route, wider than the planning sphere in y, that leaves a gap of 0.5 m below
/// the route's height and 0.9 m above it: unbounded, the shorter way is under it.
Scenario slab_scenario(std::vector<std::pair<Vec3, Vec3>>& boxes) {
  Scenario scenario(4, Vec3(3.5, 0.0, 0.0), 2.0);
  boxes = {{Vec3(1.8, 0.0, 0.2), Vec3(0.2, 5.0, 0.7)}};
  scenario.problem.obstacles.push_back(static_box(boxes[0].first, boxes[0].second, 4));
  return scenario;
}

/// A floor 0.3 m below the start: the way under the slab is closed.
Eigen::AlignedBox3d above_the_floor() { return {Vec3(-5.0, -5.0, -0.3), Vec3(5.0, 5.0, 3.0)}; }

double lowest_point(const SplineProblem& p, const planners::ControlPoints& q) {
  const Trajectory trajectory = planners::to_trajectory(q, *p.basis, 0.0, p.grid.delta_t);
  const double end = p.grid.delta_t * p.basis->num_pol();
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 1000; ++k)
    lowest = std::min(lowest, trajectory.position(end * k / 1000.0).z());
  return lowest;
}

TEST(Bounds, UnboundedTheSearchDodgesUnderTheSlab) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = slab_scenario(boxes);
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 4);
  ASSERT_TRUE(s.has_value());
  ASSERT_TRUE(s->collision_free) << describe(s->control_points);
  EXPECT_LT(lowest_point(scenario.problem, s->control_points), above_the_floor().min().z())
      << describe(s->control_points);
}

TEST(Bounds, BoundedTheSearchGoesOverTheSlabAndKeepsEveryPointInside) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  Scenario scenario = slab_scenario(boxes);
  scenario.problem.position_bounds = above_the_floor();
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 4);
  ASSERT_TRUE(s.has_value());
  ASSERT_TRUE(s->collision_free) << describe(s->control_points);
  for (Eigen::Index k = 0; k < s->control_points.cols(); ++k)
    EXPECT_TRUE(above_the_floor().contains(Vec3(s->control_points.col(k))))
        << k << "\n"
        << describe(s->control_points);
  EXPECT_GE(lowest_point(scenario.problem, s->control_points), above_the_floor().min().z());
  // Over the slab: above its top at z = 0.9.
  EXPECT_GT(s->control_points.row(2).maxCoeff(), 0.9) << describe(s->control_points);
  expect_feasible(scenario.problem, s->control_points);
  expect_planes_separate(scenario.problem, *s);
  expect_clear_of_boxes(scenario.problem, s->control_points, boxes);
}

TEST(Bounds, AGoalOutsideTheBoundsEndsOnTheirFaceNearestIt) {
  // Bounds 0.5 m short of the goal along x: the nearest candidate of the last level is on the
  // face x = 2.5, and the path ends there, within the goal tolerance of that face's nearest point.
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0), 2.5);
  scenario.problem.position_bounds =
      Eigen::AlignedBox3d(Vec3(-1.0, -1.0, -1.0), Vec3(2.5, 1.0, 1.0));
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 7);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->collision_free);
  EXPECT_FALSE(s->reached_goal);
  for (Eigen::Index k = 0; k < s->control_points.cols(); ++k)
    EXPECT_TRUE(scenario.problem.position_bounds->contains(Vec3(s->control_points.col(k))))
        << describe(s->control_points);
  EXPECT_LE((s->control_points.rightCols<1>() - Vec3(2.5, 0.0, 0.0)).norm(),
            search.options().goal_tolerance)
      << describe(s->control_points);
}

TEST(ImpossibleStart, TooFastToSlowDownGivesNoGuess) {
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0));
  scenario.problem.v0 = Vec3(20.0, 0.0, 0.0);  // ten times v_max
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 1);
  // Not even q_3 can be reached within the limits: no guess at all, rather than a bad one.
  EXPECT_FALSE(s.has_value());
  EXPECT_LE(search.stats().expansions, 1u);
}

TEST(ImpossibleStart, AccelerationBeyondTheLimitGivesNoGuess) {
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0));
  scenario.problem.a0 = Vec3(0.0, 50.0, 0.0);
  OctopusSearch search({});
  EXPECT_FALSE(search.run(scenario.problem, Deadline::never(), 1).has_value());
}

TEST(ImpossibleStart, InsideAnObstacleGivesNoGuess) {
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0));
  scenario.problem.obstacles.push_back(static_box(Vec3::Zero(), Vec3::Constant(0.5), 4));
  OctopusSearch search({});
  EXPECT_FALSE(search.run(scenario.problem, Deadline::never(), 1).has_value());
  EXPECT_TRUE(search.blocked_by(0));
  EXPECT_EQ(search.stats().separations, 0u)
      << "every child of q_2 starts deep inside the box: HullCores certifies it, no GJK needed";
  EXPECT_TRUE(search.stats().exhausted);
}

TEST(PartialPath, NoRoomToStopGivesThePaddedPartialPath) {
  // Intervals 0 and 1 are free; in 2 and 3 a huge box fills the whole sphere, so no path can end.
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0));
  IntervalHulls hulls = static_box(Vec3(0.0, 0.0, 0.0), Vec3::Constant(20.0), 4);
  hulls[0] = static_box(Vec3(0.0, 0.0, 50.0), Vec3::Constant(0.5), 1)[0];
  hulls[1] = hulls[0];
  scenario.problem.obstacles.push_back(hulls);
  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 2);
  ASSERT_TRUE(s.has_value());
  EXPECT_FALSE(s->collision_free);
  EXPECT_TRUE(s->planes.empty());
  expect_starts_and_stops(scenario.problem, s->control_points);
  // q_3 is the partial path's last point, repeated to the end.
  for (Eigen::Index k = 4; k < s->control_points.cols(); ++k) {
    EXPECT_EQ(s->control_points.col(k), s->control_points.col(3));
  }
  EXPECT_TRUE(search.stats().exhausted);
}

// HullCores and the pruning of nodes without a passing child only save Separator calls: the same
// hulls with one more vertex inside them (9 columns: no cores found) give the same search.
IntervalHulls without_cores(IntervalHulls hulls) {
  for (Eigen::Matrix3Xd& hull : hulls) {
    const Vec3 inside = hull.rowwise().mean();
    hull.conservativeResize(Eigen::NoChange, hull.cols() + 1);
    hull.col(hull.cols() - 1) = inside;
  }
  return hulls;
}

void expect_same_search_without_cores(const SplineProblem& problem, std::uint64_t seed) {
  SplineProblem plain = problem;
  for (IntervalHulls& hulls : plain.obstacles) hulls = without_cores(hulls);
  OctopusSearch with({});
  OctopusSearch without({});
  const std::optional<SplineSolution> a = with.run(problem, Deadline::never(), seed);
  const std::optional<SplineSolution> b = without.run(plain, Deadline::never(), seed);
  ASSERT_EQ(a.has_value(), b.has_value());
  EXPECT_EQ(with.stats().expansions, without.stats().expansions);
  EXPECT_EQ(without.stats().pruned, 0u);
  EXPECT_LT(with.stats().separations, without.stats().separations);
  if (!a) return;
  EXPECT_EQ(a->control_points, b->control_points);
  EXPECT_EQ(a->collision_free, b->collision_free);
  ASSERT_EQ(a->planes.size(), b->planes.size());
  for (std::size_t o = 0; o < a->planes.size(); ++o)
    for (std::size_t c = 0; c < a->planes[o].size(); ++c) {
      EXPECT_EQ(a->planes[o][c].normal, b->planes[o][c].normal);
      EXPECT_EQ(a->planes[o][c].offset, b->planes[o][c].offset);
    }
}

TEST(HullCores, TheWallGivesTheSameSearchWithoutThem) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  for (const int num_pol : {4, 5, 6}) {
    SCOPED_TRACE(num_pol);
    expect_same_search_without_cores(wall_scenario(num_pol, boxes).problem, 11);
  }
}

TEST(HullCores, AFailingSearchGivesTheSameAnswerWithFarFewerSeparations) {
  // The route is clear in interval 0; from interval 1 on, a wide uncertain forecast covers every
  // way forward, as the first retry of a failed replan sees it.
  Scenario scenario(4, Vec3(3.0, 0.0, 0.0));
  IntervalHulls hulls = static_box(Vec3(1.5, 0.0, 0.0), Vec3(1.8, 6.0, 6.0), 4);
  hulls[0] = static_box(Vec3(0.0, 0.0, 50.0), Vec3::Constant(0.5), 1)[0];
  scenario.problem.obstacles.push_back(hulls);
  scenario.problem.obstacles.push_back(static_box(Vec3(0.0, 30.0, 0.0), Vec3::Ones(), 4));
  expect_same_search_without_cores(scenario.problem, 3);

  OctopusSearch search({});
  const std::optional<SplineSolution> s = search.run(scenario.problem, Deadline::never(), 3);
  ASSERT_TRUE(s.has_value());
  EXPECT_FALSE(s->collision_free);
  EXPECT_TRUE(search.stats().exhausted);
  EXPECT_TRUE(search.blocked_by(0));
  EXPECT_FALSE(search.blocked_by(1)) << "30 m away, it refused nothing";
  // q_1 and q_2 are inside the box: every complete child of every q_3 meets it in interval 1, and
  // each q_3's 126 complete children are refused together.
  EXPECT_EQ(search.stats().pruned, search.stats().expansions - 1);
  EXPECT_EQ(search.stats().separations, 0u);
}

TEST(Determinism, SameSeedSameResultOnAFreshOrAReusedSearch) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(5, boxes);
  OctopusSearch reused({});
  const auto first = reused.run(scenario.problem, Deadline::never(), 99);
  const SearchStats first_stats = reused.stats();
  // Something else in between, to leave the pools in another state.
  const Scenario other(6, Vec3(-2.0, 2.0, 1.0));
  reused.run(other.problem, Deadline::never(), 5);
  const auto again = reused.run(scenario.problem, Deadline::in_seconds(100.0), 99);
  OctopusSearch fresh({});
  const auto third = fresh.run(scenario.problem, Deadline::never(), 99);
  ASSERT_TRUE(first && again && third);
  EXPECT_EQ(first->control_points, again->control_points);
  EXPECT_EQ(first->control_points, third->control_points);
  EXPECT_EQ(reused.stats().expansions, first_stats.expansions);
  EXPECT_EQ(reused.stats().separations, first_stats.separations);
  EXPECT_EQ(fresh.stats().expansions, first_stats.expansions);
  for (std::size_t o = 0; o < first->planes.size(); ++o) {
    for (std::size_t j = 0; j < first->planes[o].size(); ++j) {
      EXPECT_EQ(first->planes[o][j].normal, third->planes[o][j].normal);
      EXPECT_EQ(first->planes[o][j].offset, third->planes[o][j].offset);
    }
  }
}

TEST(Determinism, EverySeedGivesAFeasibleGuess) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(4, boxes);
  OctopusSearch search({});
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto s = search.run(scenario.problem, Deadline::never(), seed);
    ASSERT_TRUE(s.has_value()) << "seed " << seed;
    EXPECT_TRUE(s->collision_free) << "seed " << seed;
    expect_feasible(scenario.problem, s->control_points);
  }
}

TEST(Determinism, SeedsCanChangeTheGuess) {
  // The wall is symmetric in y and z, so samples tie; the seed's order breaks the ties.
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(4, boxes);
  OctopusSearch search({});
  std::vector<planners::ControlPoints> distinct;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto s = search.run(scenario.problem, Deadline::never(), seed);
    ASSERT_TRUE(s.has_value()) << "seed " << seed;
    bool seen = false;
    for (const planners::ControlPoints& q : distinct) seen = seen || q == s->control_points;
    if (!seen) distinct.push_back(s->control_points);
  }
  EXPECT_GE(distinct.size(), 2u);
}

TEST(Budget, ExpansionsStopAtTheLimitWhateverTheDeadline) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(6, boxes);
  OctopusOptions options;
  options.max_expansions = 5;
  OctopusSearch search(options);
  const auto bounded = search.run(scenario.problem, Deadline::never(), 4);
  EXPECT_EQ(search.stats().expansions, 5u);
  EXPECT_FALSE(search.stats().exhausted);
  EXPECT_FALSE(search.stats().timed_out);
  const auto with_deadline = search.run(scenario.problem, Deadline::in_seconds(1000.0), 4);
  EXPECT_EQ(search.stats().expansions, 5u);
  ASSERT_EQ(bounded.has_value(), with_deadline.has_value());
  if (bounded) {
    EXPECT_EQ(bounded->control_points, with_deadline->control_points);
  }

  options.max_expansions = 1;
  OctopusSearch root_only(options);
  root_only.run(scenario.problem, Deadline::never(), 4);
  EXPECT_EQ(root_only.stats().expansions, 1u);
}

TEST(Budget, AnExpiredDeadlineReturnsAtOnce) {
  std::vector<std::pair<Vec3, Vec3>> boxes;
  const Scenario scenario = wall_scenario(6, boxes);
  OctopusSearch search({});
  const auto begin = std::chrono::steady_clock::now();
  const auto s = search.run(scenario.problem, Deadline::in_seconds(-1.0), 4);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  EXPECT_FALSE(s.has_value());
  EXPECT_TRUE(search.stats().timed_out);
  EXPECT_EQ(search.stats().expansions, 0u);
  RecordProperty("expired_deadline_seconds", std::to_string(elapsed));
}

TEST(Budget, GenerousToleranceStopsAtTheFirstCompletePath) {
  Scenario scenario(6, Vec3(3.0, 1.0, 0.5));
  OctopusOptions options;
  options.goal_tolerance = 100.0;
  OctopusSearch search(options);
  const auto s = search.run(scenario.problem, Deadline::never(), 8);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->reached_goal);
  EXPECT_FALSE(search.stats().exhausted);
  // One expansion per level: q_2, q_3, q_4, q_5 (whose child completes the path).
  EXPECT_EQ(search.stats().expansions, 4u);
}

TEST(Validation, MalformedProblemsAreRefusedByName) {
  const Scenario good(4, Vec3(3.0, 0.0, 0.0));
  OctopusSearch search({});
  const auto refuses = [&](SplineProblem p, const std::string& field) {
    try {
      search.run(p, Deadline::never(), 0);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  SplineProblem p = good.problem;
  p.basis = nullptr;
  refuses(p, "basis");
  p = good.problem;
  p.grid.intervals = 3;
  refuses(p, "intervals");
  p = good.problem;
  p.grid.delta_t = 0.0;
  refuses(p, "delta_t");
  p = good.problem;
  p.v0.x() = std::numeric_limits<double>::quiet_NaN();
  refuses(p, "v0");
  p = good.problem;
  p.limits.j_max.z() = -1.0;
  refuses(p, "j_max");
  p = good.problem;
  p.sphere_radius = std::numeric_limits<double>::infinity();
  refuses(p, "sphere_radius");
  p = good.problem;
  p.obstacles.push_back(static_box(Vec3::Ones(), Vec3::Ones(), 3));
  refuses(p, "obstacles[0]");
  p = good.problem;
  p.obstacles.push_back(static_box(Vec3::Ones(), Vec3::Ones(), 4));
  p.obstacles[0][2](1, 3) = std::numeric_limits<double>::quiet_NaN();
  refuses(p, "obstacles[0][2]");
  p = good.problem;
  p.position_bounds = Eigen::AlignedBox3d(Vec3(0.0, 0.0, 1.0), Vec3(1.0, 1.0, 0.0));
  refuses(p, "position_bounds");
}

TEST(Validation, OptionsOutOfRangeAreRefusedByName) {
  const auto refuses = [](OctopusOptions o, const std::string& name) {
    try {
      OctopusSearch search(o);
      ADD_FAILURE() << "accepted a bad " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  OctopusOptions o;
  o.samples_y = 0;
  refuses(o, "samples");
  o = {};
  o.fraction_voxel_size = 1.5;
  refuses(o, "fraction_voxel_size");
  o = {};
  o.bias = -1.0;
  refuses(o, "bias");
  o = {};
  o.alpha_shrink = 0.0;
  refuses(o, "alpha_shrink");
  o = {};
  o.goal_tolerance = std::numeric_limits<double>::quiet_NaN();
  refuses(o, "goal_tolerance");
  o = {};
  o.max_expansions = 0;
  refuses(o, "max_expansions");
}

TEST(Validation, EmptyHullIsNothingToAvoid) {
  Scenario scenario(4, Vec3(3.0, 1.0, 0.5));
  scenario.problem.obstacles.push_back(IntervalHulls(4, Eigen::Matrix3Xd(3, 0)));
  OctopusSearch search({});
  const auto s = search.run(scenario.problem, Deadline::never(), 7);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->collision_free);
  expect_planes_separate(scenario.problem, *s);
}

}  // namespace
}  // namespace foresight::mader
