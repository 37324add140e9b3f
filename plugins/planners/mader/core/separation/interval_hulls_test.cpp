#include "separation/interval_hulls.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "separation/separator.hpp"
#include "spline/bases.hpp"

namespace foresight::mader {
namespace {

constexpr std::uint64_t kHullSeed = 31337;

/// A point is in the hull of `vertices` iff the hulls of {point} and the vertices are at distance
/// 0; 1e-9 m covers the rounding of vertices and samples.
bool in_hull(const Eigen::Matrix3Xd& vertices, const Vec3& point) {
  Separator separator;
  return separator.distance(vertices, point) <= 1e-9;
}

/// The centre of each group of 8 box corners, in order.
std::vector<Vec3> box_centres(const Eigen::Matrix3Xd& corners) {
  std::vector<Vec3> centres;
  for (Eigen::Index i = 0; i + 8 <= corners.cols(); i += 8)
    centres.push_back(corners.middleCols(i, 8).rowwise().mean());
  return centres;
}

Vec3 box_half_size(const Eigen::Matrix3Xd& corners) {
  return 0.5 *
         (corners.leftCols(8).rowwise().maxCoeff() - corners.leftCols(8).rowwise().minCoeff());
}

// ---- Obstacles ---------------------------------------------------------------------------------

constexpr double kInitialVariance = 0.01;
constexpr double kAccelNoise = 2.0;

/// The CV forecast with P(t) = (s0 + q t^3 / 3) I: means p0 + v t on a grid of `points` from t = 1.
Forecast cv_forecast(int points, const Vec3& p0 = Vec3(1.0, 2.0, 1.5),
                     const Vec3& v = Vec3(2.0, -1.0, 0.5)) {
  Forecast f;
  f.obstacle = 7;
  f.start_time = 1.0;
  f.step = 0.1;
  f.half_extent = Vec3(0.2, 0.3, 0.4);
  f.margin = 0.05;
  for (int k = 0; k < points; ++k) {
    const double t = k * f.step;
    f.means.push_back(p0 + t * v);
    f.covariances.push_back((kInitialVariance + kAccelNoise * t * t * t / 3.0) * Mat3::Identity());
  }
  return f;
}

TEST(ObstacleHulls, ConstantVelocityGivesTheTwoEndBoxesInflatedAtTheEnd) {
  const Forecast f = cv_forecast(21);
  const double own_radius = 0.1;
  const IntervalGrid grid{1.0, 0.5, 4};  // interval ends on grid points 0, 5, 10, 15, 20
  const IntervalHulls hulls = obstacle_hulls(f, grid, own_radius);
  ASSERT_EQ(hulls.size(), 4u);
  for (int j = 0; j < 4; ++j) {
    SCOPED_TRACE("interval " + std::to_string(j));
    ASSERT_EQ(hulls[j].cols(), 16);
    const std::vector<Vec3> centres = box_centres(hulls[j]);
    EXPECT_TRUE(centres[0].isApprox(f.means[5 * j], 1e-12));
    EXPECT_TRUE(centres[1].isApprox(f.means[5 * j + 5], 1e-12));
    const double t_end = 0.5 * (j + 1);  // since the forecast's start
    const double radius =
        f.margin + std::sqrt(kInitialVariance + kAccelNoise * std::pow(t_end, 3) / 3.0);
    EXPECT_TRUE(box_half_size(hulls[j]).isApprox(
        f.half_extent + Vec3::Constant(own_radius + radius), 1e-12))
        << box_half_size(hulls[j]).transpose();
  }
}

TEST(ObstacleHulls, AxesInflateByEachAxissDeviationAndBallByTheLargestEigenvalue) {
  Forecast f = cv_forecast(11);
  for (Mat3& p : f.covariances) p = Vec3(0.04, 0.09, 1.0).asDiagonal();
  const IntervalGrid grid{1.0, 0.5, 1};
  const Vec3 axes = box_half_size(obstacle_hulls(f, grid, 0.1, UncertaintyInflation::axes)[0]);
  const Vec3 ball = box_half_size(obstacle_hulls(f, grid, 0.1, UncertaintyInflation::ball)[0]);
  EXPECT_TRUE(
      axes.isApprox(f.half_extent + Vec3::Constant(0.1 + f.margin) + Vec3(0.2, 0.3, 1.0), 1e-12))
      << axes.transpose();
  EXPECT_TRUE(ball.isApprox(f.half_extent + Vec3::Constant(0.1 + f.margin + 1.0), 1e-12))
      << ball.transpose();
}

TEST(ObstacleHulls, CurvedMeansKeepEveryInteriorGridPoint) {
  Forecast f = cv_forecast(21);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double angle = 0.3 * static_cast<double>(k);
    f.means[k] = Vec3(std::cos(angle), std::sin(angle), 1.0);
  }
  // [1.05, 1.45] holds grid points 1.1 .. 1.4: 2 ends + 4 interior centres.
  const IntervalHulls hulls = obstacle_hulls(f, IntervalGrid{1.05, 0.4, 1}, 0.0);
  ASSERT_EQ(hulls[0].cols(), 8 * 6);
  const std::vector<Vec3> centres = box_centres(hulls[0]);
  EXPECT_TRUE(centres[0].isApprox(f.mean_at(1.05), 1e-12));
  for (int k = 1; k <= 4; ++k) EXPECT_TRUE(centres[k].isApprox(f.means[k], 1e-12)) << k;
  EXPECT_TRUE(centres[5].isApprox(f.mean_at(1.45), 1e-12));
}

// Collinear means that go out and back: the far point is beyond the chord between the interval's
// ends, so the shortcut must not drop it.
TEST(ObstacleHulls, CollinearButTurningBackKeepsTheFarPoint) {
  Forecast f = cv_forecast(4);
  f.means = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 0)};
  const IntervalHulls hulls = obstacle_hulls(f, IntervalGrid{1.0, 0.3, 1}, 0.0);
  EXPECT_EQ(hulls[0].cols(), 8 * 4);
  EXPECT_TRUE(in_hull(hulls[0], Vec3(2.0, 0.0, 0.0) + f.half_extent));
}

TEST(ObstacleHulls, TheLargestInflationInsideTheIntervalIsUsed) {
  Forecast f = cv_forecast(11);
  for (Mat3& p : f.covariances) p = 0.01 * Mat3::Identity();
  f.covariances[5] = 0.25 * Mat3::Identity();  // a peak inside [1.3, 1.7]
  const IntervalHulls hulls = obstacle_hulls(f, IntervalGrid{1.3, 0.4, 1}, 0.0);
  EXPECT_TRUE(
      box_half_size(hulls[0]).isApprox(f.half_extent + Vec3::Constant(f.margin + 0.5), 1e-12));
}

TEST(ObstacleHulls, BeyondTheForecastTheLastMeanIsHeld) {
  const Forecast f = cv_forecast(11);  // ends at t = 2
  const IntervalHulls hulls = obstacle_hulls(f, IntervalGrid{1.9, 0.3, 3}, 0.1);
  // [1.9, 2.2] runs into the held end: still one straight line, two boxes.
  ASSERT_EQ(hulls[0].cols(), 16);
  EXPECT_TRUE(box_centres(hulls[0])[1].isApprox(f.means.back(), 1e-12));
  // [2.2, 2.5] and [2.5, 2.8] are past the end: one box at the last mean, last inflation.
  for (int j = 1; j < 3; ++j) {
    ASSERT_EQ(hulls[j].cols(), 8) << j;
    EXPECT_TRUE(box_centres(hulls[j])[0].isApprox(f.means.back(), 1e-12));
    EXPECT_TRUE(box_half_size(hulls[j]).isApprox(
        f.half_extent + Vec3::Constant(0.1 + f.inflation_radius(10)), 1e-12));
  }
}

Forecast random_forecast(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Forecast f;
  f.start_time = 10.0 * uniform(rng);
  f.step = 0.05 + 0.1 * uniform(rng);
  f.half_extent = Vec3(uniform(rng), uniform(rng), uniform(rng)) * 0.4;
  f.margin = 0.1 * uniform(rng);
  const bool straight = uniform(rng) < 0.3;
  const Vec3 velocity(normal(rng), normal(rng), normal(rng));
  Vec3 position = Vec3(normal(rng), normal(rng), normal(rng)) * 50.0;
  const int points = 1 + static_cast<int>(25 * uniform(rng));
  for (int k = 0; k < points; ++k) {
    position += f.step * (straight ? velocity : Vec3(normal(rng), normal(rng), normal(rng)) * 3.0);
    Mat3 a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = 0.3 * normal(rng);
    f.means.push_back(position);
    f.covariances.push_back(a * a.transpose());
  }
  return f;
}

// The essential property: every point the obstacle's inflated box can occupy during an interval
// (the forecast's mean at t plus any offset within the box inflated at t) lies in that interval's
// hull, before, during and after the forecast's span.
TEST(ObstacleHulls, ContainTheInflatedObstacleOverEachInterval) {
  std::mt19937_64 rng(kHullSeed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const Forecast f = random_forecast(rng);
    const double own_radius = 0.2 * uniform(rng);
    const IntervalGrid grid{f.start_time + 2.0 * (uniform(rng) - 0.3), 0.05 + 0.5 * uniform(rng),
                            5};
    const UncertaintyInflation rule =
        trial % 2 == 0 ? UncertaintyInflation::axes : UncertaintyInflation::ball;
    const IntervalHulls hulls = obstacle_hulls(f, grid, own_radius, rule);
    ASSERT_EQ(hulls.size(), 5u);
    for (int j = 0; j < grid.intervals; ++j) {
      for (int sample = 0; sample < 40; ++sample) {
        const double t = grid.start(j) + uniform(rng) * grid.delta_t;
        const Vec3 half =
            f.half_extent + Vec3::Constant(own_radius) + uncertainty_half_widths(f, t, rule);
        const Vec3 unit(uniform(rng), uniform(rng), uniform(rng));
        // Half the samples on the box's corners, the hardest points to contain.
        const Vec3 corner = (sample % 2 == 0) ? (2.0 * unit - Vec3::Ones()).cwiseSign()
                                              : (2.0 * unit - Vec3::Ones()).eval();
        const Vec3 point = f.mean_at(t) + corner.cwiseProduct(half);
        ASSERT_TRUE(in_hull(hulls[j], point))
            << "trial " << trial << ", interval " << j << ", t " << t << ", seed " << kHullSeed;
      }
    }
  }
}

TEST(ObstacleHulls, RejectBadInput) {
  const IntervalGrid grid{0.0, 0.1, 2};
  Forecast empty;
  EXPECT_THROW(obstacle_hulls(empty, grid, 0.1), std::invalid_argument);
  Forecast mismatched = cv_forecast(5);
  mismatched.covariances.pop_back();
  EXPECT_THROW(obstacle_hulls(mismatched, grid, 0.1), std::invalid_argument);
  Forecast not_finite = cv_forecast(5);
  not_finite.covariances[2](1, 1) = std::nan("");
  EXPECT_THROW(obstacle_hulls(not_finite, grid, 0.1), std::invalid_argument);
  EXPECT_THROW(obstacle_hulls(cv_forecast(5), grid, -0.1), std::invalid_argument);
  EXPECT_THROW(obstacle_hulls(cv_forecast(5), IntervalGrid{0.0, 0.0, 2}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(obstacle_hulls(cv_forecast(5), IntervalGrid{0.0, 0.1, -1}, 0.1),
               std::invalid_argument);
  EXPECT_TRUE(obstacle_hulls(cv_forecast(5), IntervalGrid{0.0, 0.1, 0}, 0.1).empty());
}

// ---- Agents ------------------------------------------------------------------------------------

SharedTrajectory shared(Trajectory trajectory, double radius = 0.15) {
  SharedTrajectory s;
  s.agent = 3;
  s.radius = radius;
  s.trajectory = std::move(trajectory);
  return s;
}

TrajectoryPiece piece(double start, double duration,
                      const Eigen::Matrix<double, 3, Eigen::Dynamic>& coefficients) {
  TrajectoryPiece p;
  p.start_time = start;
  p.duration = duration;
  p.position.leftCols(coefficients.cols()) = coefficients;
  return p;
}

/// The power coefficients (ascending, in u on [0, 1]) that box centres V give in `basis`: V A.
Eigen::MatrixXd decoded(const Eigen::Matrix3Xd& corners, const Eigen::MatrixXd& basis) {
  const std::vector<Vec3> centres = box_centres(corners);
  Eigen::Matrix3Xd v(3, static_cast<Eigen::Index>(centres.size()));
  for (std::size_t i = 0; i < centres.size(); ++i) v.col(static_cast<Eigen::Index>(i)) = centres[i];
  return v * basis;
}

double tetrahedron_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return std::abs((b - a).dot((c - a).cross(d - a))) / 6.0;
}

// The moment curve x = tau, y = tau^2, z = tau^3 on [0, 1]: a cubic (the trailing coefficients are
// zero) gives its four MINVO vertices, which reproduce it in the MINVO basis and enclose 2.36x
// less volume than its Bezier points (0, 0, 0), (1/3, 0, 0), (2/3, 1/3, 0), (1, 1, 1).
TEST(StaticBoxHulls, EveryIntervalHoldsTheBoxGrownByTheOwnRadius) {
  const AxisAlignedBox tree{Vec3(2.0, -1.0, 2.0), Vec3(0.25, 0.25, 2.0)};
  const IntervalHulls hulls = static_box_hulls(tree, IntervalGrid{1.0, 0.5, 3}, 0.15);
  ASSERT_EQ(hulls.size(), 3u);
  for (const Eigen::Matrix3Xd& hull : hulls) {
    ASSERT_EQ(hull.cols(), 8);
    EXPECT_TRUE(box_centres(hull)[0].isApprox(tree.center, 1e-15));
    EXPECT_TRUE(box_half_size(hull).isApprox(tree.half_extent + Vec3::Constant(0.15), 1e-15));
  }
  EXPECT_THROW(static_box_hulls({Vec3::Zero(), Vec3(-1, 1, 1)}, IntervalGrid{1.0, 0.5, 3}, 0.15),
               std::invalid_argument);
}

TEST(AgentHulls, CubicPieceGivesItsFourMinvoVertices) {
  Eigen::Matrix<double, 3, 4> c;
  c << 0, 1, 0, 0,  //
      0, 0, 1, 0,   //
      0, 0, 0, 1;
  const IntervalHulls hulls =
      agent_hulls(shared(Trajectory({piece(0.0, 1.0, c)})), IntervalGrid{0.0, 1.0, 1}, 0.05);
  ASSERT_EQ(hulls[0].cols(), 32);
  EXPECT_TRUE(decoded(hulls[0], planners::minvo_cubic()).isApprox(c, 1e-12))
      << decoded(hulls[0], planners::minvo_cubic());
  EXPECT_TRUE(box_half_size(hulls[0]).isApprox(Vec3::Constant(0.2), 1e-12));
  const std::vector<Vec3> m = box_centres(hulls[0]);
  const double bezier = tetrahedron_volume(Vec3(0, 0, 0), Vec3(1.0 / 3.0, 0, 0),
                                           Vec3(2.0 / 3.0, 1.0 / 3.0, 0), Vec3(1, 1, 1));
  EXPECT_NEAR(bezier / tetrahedron_volume(m[0], m[1], m[2], m[3]), 2.36, 0.01);
}

// x = tau^2 restricted to tau in [2.5, 3] of a piece starting at 2: (0.5 + 0.5 u)^2 = 0.25 +
// 0.5 u + 0.25 u^2, so the three MINVO vertices decode to those coefficients.
TEST(AgentHulls, PartOfAPieceIsReparameterised) {
  Eigen::Matrix<double, 3, 3> c;
  c << 0, 0, 1,  //
      0, 0, 0,   //
      0, 0, 0;
  const IntervalHulls hulls =
      agent_hulls(shared(Trajectory({piece(2.0, 2.0, c)})), IntervalGrid{2.5, 0.5, 1}, 0.0);
  ASSERT_EQ(hulls[0].cols(), 24);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.row(0) << 0.25, 0.5, 0.25;
  EXPECT_TRUE(decoded(hulls[0], planners::minvo_quadratic()).isApprox(expected, 1e-12));
}

// Degrees other than 2 and 3 use the Bernstein points: x = tau^4, y = tau on [0, 1] give
// x = 0, 0, 0, 0, 1 and y = 0, 1/4, 1/2, 3/4, 1; a line gives its two end points.
TEST(AgentHulls, OtherDegreesGiveTheirBezierPoints) {
  Eigen::Matrix<double, 3, 5> quartic = Eigen::Matrix<double, 3, 5>::Zero();
  quartic(0, 4) = 1.0;
  quartic(1, 1) = 1.0;
  const IntervalHulls q =
      agent_hulls(shared(Trajectory({piece(0.0, 1.0, quartic)})), IntervalGrid{0.0, 1.0, 1}, 0.0);
  ASSERT_EQ(q[0].cols(), 40);
  const std::vector<Vec3> centres = box_centres(q[0]);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(centres[i].x(), i == 4 ? 1.0 : 0.0, 1e-15) << i;
    EXPECT_NEAR(centres[i].y(), 0.25 * i, 1e-15) << i;
  }
  Eigen::Matrix<double, 3, 2> line;
  line << 1, 2,  //
      0, -1,     //
      3, 0;
  const IntervalHulls l =
      agent_hulls(shared(Trajectory({piece(0.0, 2.0, line)})), IntervalGrid{0.5, 1.0, 1}, 0.0);
  ASSERT_EQ(l[0].cols(), 16);
  EXPECT_TRUE(box_centres(l[0])[0].isApprox(Vec3(2.0, -0.5, 3.0), 1e-15));
  EXPECT_TRUE(box_centres(l[0])[1].isApprox(Vec3(4.0, -1.5, 3.0), 1e-15));
}

// A cubic on [0, 1] seen through [0.5, 1.5]: its four vertices over [0.5, 1] already hold the end
// it keeps after t = 1; [1.5, 2.5] holds only the end position, [-1, -0.5] only the start.
TEST(AgentHulls, HeldEndsOutsideTheTrajectory) {
  Eigen::Matrix<double, 3, 4> c;
  c << 1, 2, -1, 0.5,  //
      0, 1, 1, -1,     //
      2, 0, 0, 0;
  const Trajectory trajectory({piece(0.0, 1.0, c)});
  const SharedTrajectory other = shared(trajectory, 0.1);
  const IntervalHulls hulls = agent_hulls(other, IntervalGrid{0.5, 1.0, 2}, 0.1);
  ASSERT_EQ(hulls[0].cols(), 32);
  EXPECT_TRUE(in_hull(hulls[0], trajectory.position(1.0) + Vec3(0.2, -0.2, 0.2)));
  ASSERT_EQ(hulls[1].cols(), 8);
  EXPECT_TRUE(box_centres(hulls[1])[0].isApprox(trajectory.position(1.0), 1e-15));
  const IntervalHulls before = agent_hulls(other, IntervalGrid{-1.0, 0.5, 1}, 0.1);
  ASSERT_EQ(before[0].cols(), 8);
  EXPECT_TRUE(box_centres(before[0])[0].isApprox(trajectory.position(0.0), 1e-15));
  const IntervalHulls hold =
      agent_hulls(shared(Trajectory::hold(3.0, Vec3(1, 2, 3))), IntervalGrid{2.0, 2.0, 1}, 0.1);
  ASSERT_EQ(hold[0].cols(), 8);
  EXPECT_TRUE(box_centres(hold[0])[0].isApprox(Vec3(1, 2, 3), 1e-15));
}

Trajectory random_trajectory(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> degree(0, TrajectoryPiece::kMaxDegree);
  std::vector<TrajectoryPiece> pieces;
  double t = 5.0 * uniform(rng);
  const int count = 1 + static_cast<int>(4 * uniform(rng));
  for (int i = 0; i < count; ++i) {
    TrajectoryPiece p;
    p.start_time = t;
    p.duration = uniform(rng) < 0.1 ? 0.0 : 0.1 + 0.9 * uniform(rng);
    const int n = degree(rng);
    for (int k = 0; k <= n; ++k)
      p.position.col(k) = Vec3(normal(rng), normal(rng), normal(rng)) * (k == 0 ? 10.0 : 2.0);
    pieces.push_back(p);
    t = p.end_time();
  }
  return Trajectory(std::move(pieces));
}

// Every point of the inflated sphere around the agent at any time of an interval lies in that
// interval's hull; degrees 0 to 7, zero-length pieces, intervals before, across and after.
TEST(AgentHulls, ContainTheInflatedAgentOverEachInterval) {
  std::mt19937_64 rng(kHullSeed + 1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 80; ++trial) {
    const SharedTrajectory other = shared(random_trajectory(rng), 0.3 * uniform(rng));
    const double own_radius = 0.2 * uniform(rng);
    const double span = other.trajectory.end_time() - other.trajectory.start_time();
    const IntervalGrid grid{other.trajectory.start_time() - 0.5 + uniform(rng),
                            0.1 + 0.4 * uniform(rng),
                            static_cast<int>(std::ceil((span + 1.5) / 0.1))};
    const IntervalHulls hulls = agent_hulls(other, grid, own_radius);
    for (int j = 0; j < grid.intervals; ++j) {
      for (int sample = 0; sample < 10; ++sample) {
        const double t = grid.start(j) + uniform(rng) * grid.delta_t;
        const Vec3 direction(normal(rng), normal(rng), normal(rng));
        const double reach = (other.radius + own_radius) * (sample % 2 == 0 ? 1.0 : uniform(rng));
        const Vec3 point = other.trajectory.position(t) + reach * direction.normalized();
        ASSERT_TRUE(in_hull(hulls[j], point))
            << "trial " << trial << ", interval " << j << ", t " << t << ", seed " << kHullSeed + 1;
      }
    }
  }
}

TEST(AgentHulls, RejectBadInput) {
  const IntervalGrid grid{0.0, 0.1, 2};
  EXPECT_THROW(agent_hulls(SharedTrajectory{}, grid, 0.1), std::invalid_argument);
  EXPECT_THROW(agent_hulls(shared(Trajectory::hold(0.0, Vec3::Zero()), -1.0), grid, 0.1),
               std::invalid_argument);
  EXPECT_THROW(agent_hulls(shared(Trajectory::hold(0.0, Vec3::Zero())), grid, std::nan("")),
               std::invalid_argument);
}

}  // namespace
}  // namespace foresight::mader
