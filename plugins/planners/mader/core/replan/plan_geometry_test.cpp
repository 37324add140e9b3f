// record_geometry: the hulls and planes a replan records are the ones that show its candidate
// safe: each hull holds the candidate over its interval, and each plane has the hull on its
// negative side and the hull of what it was made for on its positive side.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "replan/replanner.hpp"
#include "separation/interval_hulls.hpp"
#include "separation/separator.hpp"

namespace foresight::mader {
namespace {

MaderOptions recording(OptimizerKind optimizer, bool record) {
  MaderOptions options;
  options.limits = {Vec3::Constant(10.0), Vec3::Constant(20.0), Vec3::Constant(30.0)};
  options.optimizer = optimizer;
  options.nlopt.max_evaluations = 3000;
  options.separation_pieces = 2;
  options.record_geometry = record;
  return options;
}

/// Hovering at (0, 0, 1) with its goal far along +x, an obstacle (id 7) standing 2 m ahead, a
/// static box 3 m ahead and to the side, and an uncommitted trajectory of agent 3 resting 1.5 m
/// ahead and 0.6 m to the other side.
struct Surroundings {
  PlanningProblem problem;
  std::vector<SharedTrajectory> agents;
};

Surroundings surroundings() {
  Surroundings s;
  PlanningProblem& p = s.problem;
  p.earliest_start = 0.05;
  p.radius = 0.15;
  p.goal = Vec3(90, 0, 1);
  p.committed = Trajectory::hold(0.0, Vec3(0, 0, 1));
  p.state.position = Vec3(0, 0, 1);
  Forecast obstacle;
  obstacle.obstacle = 7;
  obstacle.step = 0.1;
  obstacle.half_extent = Vec3::Constant(0.15);
  obstacle.means.assign(31, Vec3(2.0, 0.0, 1.0));
  obstacle.covariances.assign(31, Mat3::Identity() * 1e-4);
  p.obstacles.push_back(obstacle);
  p.static_boxes.push_back({Vec3(3.0, 0.8, 1.0), Vec3::Constant(0.2)});
  SharedTrajectory other;
  other.agent = 3;
  other.radius = 0.15;
  other.trajectory = Trajectory::hold(0.0, Vec3(1.5, -0.6, 1.0));
  s.agents.push_back(other);
  return s;
}

/// The collision intervals the hulls are recorded for.
IntervalGrid grid_of(const PlanGeometry& geometry) {
  const PlanHull& first = geometry.hulls.front();
  return {first.start, first.end - first.start, static_cast<int>(geometry.hulls.size())};
}

Eigen::Matrix3Xd columns(const std::vector<Vec3>& vertices) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) = vertices[i];
  return m;
}

/// The hull the plane was made for, rebuilt as the replan builds it.
IntervalHulls hulls_of(const SeparatingPlane& plane, const Surroundings& s,
                       const IntervalGrid& grid) {
  switch (plane.from) {
    case SeparatedFrom::obstacle:
      return obstacle_hulls(s.problem.obstacles.at(0), grid, s.problem.radius);
    case SeparatedFrom::static_box:
      return static_box_hulls(s.problem.static_boxes.at(static_cast<std::size_t>(plane.id)), grid,
                              s.problem.radius);
    case SeparatedFrom::agent:
      return agent_hulls(s.agents.at(0), grid, s.problem.radius);
  }
  return {};
}

class RecordedGeometry : public ::testing::TestWithParam<OptimizerKind> {};

TEST_P(RecordedGeometry, HullsHoldTheCandidateAndPlanesSeparateThemFromWhatTheyWereMadeFor) {
  const Surroundings s = surroundings();
  Replanner replanner(recording(GetParam(), true), 1);
  const PlanResult result =
      replanner.plan(s.problem, Deadline::in_seconds(5.0), ReplanRequest{&s.agents, 0.0});
  ASSERT_TRUE(has_solution(result.status)) << result.message;
  const Trajectory& t = result.trajectory;
  const PlanGeometry& geometry = result.geometry;
  // num_pol segments of two pieces each, end to end over the candidate.
  ASSERT_EQ(geometry.hulls.size(), 2u * static_cast<std::size_t>(MaderOptions{}.num_pol));
  EXPECT_NEAR(geometry.hulls.front().start, t.start_time(), 1e-12);
  EXPECT_NEAR(geometry.hulls.back().end, t.end_time(), 1e-9);

  Separator separator;
  for (const PlanHull& hull : geometry.hulls) {
    ASSERT_EQ(hull.vertices.size(), 4u);
    const Eigen::Matrix3Xd vertices = columns(hull.vertices);
    for (int k = 0; k <= 20; ++k) {
      const double time = hull.start + (hull.end - hull.start) * k / 20.0;
      const Vec3 sample = t.position(time);
      EXPECT_LE(separator.distance(vertices, sample), 1e-9)
          << "the sample at t = " << time << " is outside the hull of [" << hull.start << ", "
          << hull.end << "]";
    }
  }

  const IntervalGrid grid = grid_of(geometry);
  std::set<std::pair<SeparatedFrom, std::int64_t>> separated;
  for (const SeparatingPlane& plane : geometry.planes) {
    separated.insert({plane.from, plane.id});
    EXPECT_NEAR(plane.normal.norm(), 1.0, 1e-12);
    const PlanHull& own = geometry.hulls.at(static_cast<std::size_t>(plane.hull));
    for (const Vec3& v : own.vertices)
      EXPECT_LT(plane.normal.dot(v) + plane.offset, 0.0) << "own vertex of hull " << plane.hull;
    const Eigen::Matrix3Xd other =
        hulls_of(plane, s, grid).at(static_cast<std::size_t>(plane.hull));
    for (Eigen::Index v = 0; v < other.cols(); ++v)
      EXPECT_GT(plane.normal.dot(other.col(v)) + plane.offset, 0.0)
          << to_string(plane.from) << " " << plane.id << "'s vertex of interval " << plane.hull;
  }
  const std::set<std::pair<SeparatedFrom, std::int64_t>> expected{
      {SeparatedFrom::obstacle, 7}, {SeparatedFrom::static_box, 0}, {SeparatedFrom::agent, 3}};
  EXPECT_EQ(separated, expected);
  // One plane per interval for each of the three.
  EXPECT_EQ(geometry.planes.size(), 3 * geometry.hulls.size());
}

TEST_P(RecordedGeometry, IsEmptyUnlessAskedForAndChangesNoPlan) {
  const Surroundings s = surroundings();
  Replanner quiet(recording(GetParam(), false), 1);
  Replanner recorder(recording(GetParam(), true), 1);
  const ReplanRequest request{&s.agents, 0.0};
  const PlanResult plain = quiet.plan(s.problem, Deadline::in_seconds(5.0), request);
  const PlanResult recorded = recorder.plan(s.problem, Deadline::in_seconds(5.0), request);
  ASSERT_TRUE(has_solution(plain.status)) << plain.message;
  EXPECT_TRUE(plain.geometry.empty());
  EXPECT_FALSE(recorded.geometry.empty());
  ASSERT_EQ(plain.trajectory.pieces().size(), recorded.trajectory.pieces().size());
  for (std::size_t i = 0; i < plain.trajectory.pieces().size(); ++i)
    EXPECT_EQ(plain.trajectory.pieces()[i].position, recorded.trajectory.pieces()[i].position);
}

INSTANTIATE_TEST_SUITE_P(Optimizers, RecordedGeometry,
                         ::testing::Values(OptimizerKind::fixed_planes, OptimizerKind::nlopt_joint),
                         [](const auto& param_info) {
                           return param_info.param == OptimizerKind::fixed_planes ? "fixed_planes"
                                                                                  : "nlopt_joint";
                         });

}  // namespace
}  // namespace foresight::mader
