#include "separation/separator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight::mader {
namespace {

constexpr std::uint64_t kSeparatorSeed = 918273;
using Points = Eigen::Matrix3Xd;

// ---- Independent references -------------------------------------------------------------------

/// The points a_i - b_j of the Minkowski difference.
Points minkowski_difference(const Points& a, const Points& b) {
  Points d(3, a.cols() * b.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    for (Eigen::Index j = 0; j < b.cols(); ++j) d.col(i * b.cols() + j) = a.col(i) - b.col(j);
  return d;
}

/// Distance from the origin to the simplex `s` (columns p0..pk, k <= 3) if the origin's projection
/// onto its affine hull lies inside it (weights >= -1e-12), else infinity. Affinely dependent
/// sets give infinity too: Caratheodory's theorem covers their hull with smaller subsets.
template <int K>
double distance_if_inside(const Eigen::Matrix<double, 3, K + 1>& s) {
  if constexpr (K == 0) {
    return s.col(0).norm();
  } else {
    Eigen::Matrix<double, 3, K> edges;
    for (int i = 0; i < K; ++i) edges.col(i) = s.col(i + 1) - s.col(0);
    const Eigen::Matrix<double, K, K> gram = edges.transpose() * edges;
    double scale = 1.0;
    for (int i = 0; i < K; ++i) scale *= gram(i, i);
    if (!(gram.determinant() > 1e-20 * scale)) return std::numeric_limits<double>::infinity();
    // Dynamic size: one LDLT instantiation serves K = 1, 2 and 3 (one per K cost seconds each).
    const Eigen::Matrix<double, K, 1> weights =
        Eigen::MatrixXd(gram).ldlt().solve(Eigen::VectorXd(-edges.transpose() * s.col(0)));
    if ((weights.array() < -1e-12).any() || weights.sum() > 1.0 + 1e-12)
      return std::numeric_limits<double>::infinity();
    return (s.col(0) + edges * weights).norm();
  }
}

/// Exact distance between the hulls of small sets: the minimum over every simplex of up to four
/// Minkowski-difference points of the distance to the origin's projection when it falls inside.
double enumerated_distance(const Points& a, const Points& b) {
  const Points d = minkowski_difference(a, b);
  const Eigen::Index n = d.cols();
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    best = std::min(best, distance_if_inside<0>(d.col(i)));
    for (Eigen::Index j = i + 1; j < n; ++j) {
      Eigen::Matrix<double, 3, 2> s2;
      s2 << d.col(i), d.col(j);
      best = std::min(best, distance_if_inside<1>(s2));
      for (Eigen::Index k = j + 1; k < n; ++k) {
        Eigen::Matrix<double, 3, 3> s3;
        s3 << d.col(i), d.col(j), d.col(k);
        best = std::min(best, distance_if_inside<2>(s3));
        for (Eigen::Index l = k + 1; l < n; ++l) {
          Eigen::Matrix<double, 3, 4> s4;
          s4 << d.col(i), d.col(j), d.col(k), d.col(l);
          best = std::min(best, distance_if_inside<3>(s4));
        }
      }
    }
  }
  return best;
}

/// Euclidean projection onto the probability simplex (sort-based).
Eigen::VectorXd project_to_simplex(const Eigen::VectorXd& x) {
  std::vector<double> u(x.data(), x.data() + x.size());
  std::sort(u.begin(), u.end(), std::greater<>());
  double sum = 0.0;
  double theta = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    sum += u[i];
    const double candidate = (sum - 1.0) / static_cast<double>(i + 1);
    if (u[i] - candidate > 0.0) theta = candidate;
  }
  return (x.array() - theta).max(0.0).matrix();
}

/// Bounds on the distance between the hulls of larger sets: accelerated projected gradient
/// (FISTA with restarts) on min |A x - B y|^2 over the two simplices. `upper` is |A x - B y| at
/// the best iterate; `lower` the separation its direction r proves, (min r.a - max r.b) / |r|.
struct DistanceBounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

DistanceBounds gradient_bounds(const Points& a_input, const Points& b_input, int iterations) {
  // The distance is translation invariant; centring keeps the Lipschitz constant (and the step)
  // independent of where the sets are.
  const Eigen::Vector3d centre = 0.5 * (a_input.rowwise().mean() + b_input.rowwise().mean());
  const Points a = a_input.colwise() - centre;
  const Points b = b_input.colwise() - centre;
  const Eigen::Index n = a.cols();
  const Eigen::Index m = b.cols();
  Eigen::MatrixXd matrix(3, n + m);
  matrix << a, -b;
  // M M' is 3 x 3 and symmetric positive semi-definite: its largest eigenvalue in closed form
  // (Eigen's general, non-symmetric eigensolver was half of this file's compile time).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> gram_solver;
  gram_solver.computeDirect(Eigen::Matrix3d(matrix * matrix.transpose()), Eigen::EigenvaluesOnly);
  const double lipschitz = 2.0 * gram_solver.eigenvalues().maxCoeff();
  const double step = 1.0 / lipschitz;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  Eigen::VectorXd y = Eigen::VectorXd::Constant(m, 1.0 / static_cast<double>(m));
  Eigen::VectorXd x_momentum = x;
  Eigen::VectorXd y_momentum = y;
  double t = 1.0;
  double previous = std::numeric_limits<double>::infinity();
  DistanceBounds bounds;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::Vector3d r_momentum = a * x_momentum - b * y_momentum;
    const Eigen::VectorXd x_next =
        project_to_simplex(x_momentum - step * 2.0 * a.transpose() * r_momentum);
    const Eigen::VectorXd y_next =
        project_to_simplex(y_momentum + step * 2.0 * b.transpose() * r_momentum);
    const Eigen::Vector3d r = a * x_next - b * y_next;
    const double f = r.squaredNorm();
    if (f > previous) {  // restart the momentum
      t = 1.0;
      x_momentum = x;
      y_momentum = y;
      previous = std::numeric_limits<double>::infinity();
      continue;
    }
    const double t_next = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * t * t));
    x_momentum = x_next + ((t - 1.0) / t_next) * (x_next - x);
    y_momentum = y_next + ((t - 1.0) / t_next) * (y_next - y);
    x = x_next;
    y = y_next;
    t = t_next;
    previous = f;
    const double norm = std::sqrt(f);
    bounds.upper = std::min(bounds.upper, norm);
    if (norm > 0.0) {
      const double proven =
          ((r.transpose() * a).minCoeff() - (r.transpose() * b).maxCoeff()) / norm;
      bounds.lower = std::max(bounds.lower, proven);
    }
    if (bounds.upper - std::max(bounds.lower, 0.0) <= 1e-12 * (1.0 + bounds.upper)) break;
  }
  return bounds;
}

// ---- Random cases --------------------------------------------------------------------------

struct Case {
  Points obstacle;
  Points own;
  double plane_gap = 0.0;  ///< the gap of the generating half-spaces (the hulls' is >= it)
  std::string description;
};

/// Points on the side u.x >= level of a plane (some exactly on it), in a random frame.
Points half_space_cloud(int count, const Eigen::Matrix3d& frame, double level, double side,
                        const Eigen::Vector3d& offset, int dimension, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::bernoulli_distribution on_plane(0.3);
  Points p(3, count);
  for (int i = 0; i < count; ++i) {
    const double depth = (i == 0 || on_plane(rng)) ? 0.0 : std::abs(normal(rng));
    Eigen::Vector3d local(level + side * depth, normal(rng), normal(rng));
    if (dimension < 3) local(2) = 0.0;  // coplanar
    if (dimension < 2) local(1) = 0.0;  // collinear
    p.col(i) = offset + frame * local;
  }
  if (count > 2) {
    std::uniform_int_distribution<int> pick(0, count - 1);
    p.col(pick(rng)) = p.col(pick(rng));  // a duplicate point
  }
  return p;
}

Case random_case(std::mt19937_64& rng, int max_size) {
  std::uniform_int_distribution<int> size(1, max_size);
  std::uniform_int_distribution<int> dimension(1, 3);
  const std::vector<double> gaps{-0.5, -0.05, 0.0, 0.0, 1e-7, 1e-4, 0.01, 0.3, 2.0};
  std::uniform_int_distribution<std::size_t> gap_index(0, gaps.size() - 1);
  std::bernoulli_distribution far_away(0.3);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  std::normal_distribution<double> normal;
  const Eigen::Matrix3d frame =
      Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
          .normalized()
          .toRotationMatrix();
  const Eigen::Vector3d offset =
      far_away(rng) ? Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng))
                    : Eigen::Vector3d::Zero();
  const double gap = gaps[gap_index(rng)];
  const int n = size(rng);
  const int m = size(rng);
  Case c;
  c.plane_gap = gap;
  c.obstacle = half_space_cloud(n, frame, 0.5 * gap, 1.0, offset, dimension(rng), rng);
  c.own = half_space_cloud(m, frame, -0.5 * gap, -1.0, offset, dimension(rng), rng);
  std::ostringstream description;
  description << "sizes " << n << " vs " << m << ", plane gap " << gap << ", offset "
              << offset.norm();
  c.description = description.str();
  return c;
}

/// The certificate: every obstacle point at >= 1 and every own point at <= -1, as evaluated in
/// floating point (the separator promises this without slack).
void expect_separates(const Plane& plane, const Points& obstacle, const Points& own) {
  for (Eigen::Index i = 0; i < obstacle.cols(); ++i)
    EXPECT_GE(plane.value(obstacle.col(i)), 1.0) << "obstacle point " << i;
  for (Eigen::Index i = 0; i < own.cols(); ++i)
    EXPECT_LE(plane.value(own.col(i)), -1.0) << "own point " << i;
}

// ---- Closed-form cases -----------------------------------------------------------------------

/// The 8 corners of the axis-aligned box [low, low + size].
Points box(const Eigen::Vector3d& low, const Eigen::Vector3d& size = Eigen::Vector3d::Ones()) {
  Points corners(3, 8);
  for (int i = 0; i < 8; ++i)
    corners.col(i) = low + Eigen::Vector3d((i & 1) ? size.x() : 0.0, (i & 2) ? size.y() : 0.0,
                                           (i & 4) ? size.z() : 0.0);
  return corners;
}

Points points(std::initializer_list<Eigen::Vector3d> list) {
  Points p(3, static_cast<Eigen::Index>(list.size()));
  Eigen::Index i = 0;
  for (const Eigen::Vector3d& x : list) p.col(i++) = x;
  return p;
}

// Own cube [0, 1]^3, obstacle cube [2, 3] x [0, 1]^2: closest faces x = 1 and x = 2, so the
// bisector is x = 1.5 and the +-1 form is 2 x - 3.
TEST(Separator, TwoUnitCubesOneMetreApart) {
  Separator separator;
  const Points own = box(Eigen::Vector3d::Zero());
  const Points obstacle = box(Eigen::Vector3d(2.0, 0.0, 0.0));
  EXPECT_NEAR(separator.distance(obstacle, own), 1.0, 1e-15);
  const std::optional<Plane> plane = separator.separate(obstacle, own);
  ASSERT_TRUE(plane.has_value());
  EXPECT_TRUE(plane->normal.isApprox(Eigen::Vector3d(2.0, 0.0, 0.0), 1e-12)) << plane->normal;
  EXPECT_NEAR(plane->offset, -3.0, 1e-12);
  expect_separates(*plane, obstacle, own);
}

// The point (1, 1, 1) is closest to the tetrahedron's face x + y + z = 1 at (1, 1, 1) / 3:
// distance 2 / sqrt(3), bisector x + y + z = 2, which already has values +-1 at the two points.
TEST(Separator, PointAndTetrahedron) {
  Separator separator;
  const Points tetrahedron = points({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const Points point = points({{1, 1, 1}});
  EXPECT_NEAR(separator.distance(point, tetrahedron), 2.0 / std::sqrt(3.0), 1e-15);
  const std::optional<Plane> plane = separator.separate(point, tetrahedron);
  ASSERT_TRUE(plane.has_value());
  EXPECT_TRUE(plane->normal.isApprox(Eigen::Vector3d::Ones(), 1e-12)) << plane->normal;
  EXPECT_NEAR(plane->offset, -2.0, 1e-12);
  expect_separates(*plane, point, tetrahedron);
}

TEST(Separator, ArgumentOrderFixesTheSides) {
  Separator separator;
  const Points a = box(Eigen::Vector3d::Zero());
  const Points b = box(Eigen::Vector3d(0.3, -2.5, 0.2));
  const std::optional<Plane> ab = separator.separate(a, b);
  const std::optional<Plane> ba = separator.separate(b, a);
  ASSERT_TRUE(ab && ba);
  EXPECT_TRUE(ab->normal.isApprox(-ba->normal, 1e-12));
  EXPECT_NEAR(ab->offset, -ba->offset, 1e-12);
  expect_separates(*ab, a, b);
  expect_separates(*ba, b, a);
}

TEST(Separator, IdenticalSetsIntersect) {
  Separator separator;
  const Points cloud = box(Eigen::Vector3d(-0.5, 3.0, 1.0), Eigen::Vector3d(0.2, 0.7, 1.3));
  EXPECT_FALSE(separator.separate(cloud, cloud).has_value());
  EXPECT_EQ(separator.distance(cloud, cloud), 0.0);
  const Points point = points({{4, 5, 6}});
  EXPECT_FALSE(separator.separate(point, point).has_value());
  EXPECT_EQ(separator.distance(point, point), 0.0);
}

TEST(Separator, NestedSetsIntersect) {
  Separator separator;
  const Points cube = box(Eigen::Vector3d::Zero());
  const Points inside =
      points({{0.2, 0.2, 0.2}, {0.4, 0.2, 0.2}, {0.2, 0.5, 0.2}, {0.2, 0.2, 0.6}});
  EXPECT_FALSE(separator.separate(cube, inside).has_value());
  EXPECT_FALSE(separator.separate(inside, cube).has_value());
  EXPECT_EQ(separator.distance(inside, cube), 0.0);
}

TEST(Separator, TouchingHullsAreRefused) {
  Separator separator;
  const Points own = box(Eigen::Vector3d::Zero());
  for (const Eigen::Vector3d& low : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1),
                                     Eigen::Vector3d(1, 0.5, -0.5), Eigen::Vector3d(0.25, -1, 0)}) {
    SCOPED_TRACE("obstacle cube at " + std::to_string(low.x()) + ", " + std::to_string(low.y()) +
                 ", " + std::to_string(low.z()));
    const Points obstacle = box(low);
    EXPECT_FALSE(separator.separate(obstacle, own).has_value());
    EXPECT_LE(separator.distance(obstacle, own), 1e-15);
  }
}

// Own cube [100, 101] x [-100, -99] x [100, 101] and an obstacle cube beyond x = 101 by `gap`:
// the double gap is exact (Sterbenz), the plane must hold without slack, and a gap below
// kMinimumGap is refused though distance() still reports it.
TEST(Separator, TinyGapsAtHundredMetres) {
  Separator separator;
  const Eigen::Vector3d low(100.0, -100.0, 100.0);
  const Points own = box(low);
  for (const double requested : {1e-3, 1e-6, 1e-8, 2e-9, 1e-10}) {
    SCOPED_TRACE("gap " + std::to_string(requested));
    const Points obstacle = box(low + Eigen::Vector3d(1.0 + requested, 0.3, -0.4));
    const double gap = obstacle.row(0).minCoeff() - own.row(0).maxCoeff();
    EXPECT_NEAR(separator.distance(obstacle, own), gap, 1e-13);
    const std::optional<Plane> plane = separator.separate(obstacle, own);
    ASSERT_EQ(plane.has_value(), gap > Separator::kMinimumGap);
    if (!plane) continue;
    expect_separates(*plane, obstacle, own);
    // The margin gives up a few ulps of the 100 m coordinates (~1.4e-12) for exactness.
    EXPECT_NEAR(2.0 / plane->normal.norm(), gap, 2e-12);
    EXPECT_TRUE(plane->normal.normalized().isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  }
}

TEST(Separator, DegenerateSets) {
  Separator separator;
  // A straight own segment's four control points (collinear) against a box 1 m away in x.
  const Points segment = points({{0, 0, 0}, {0, 0, 1.0 / 3.0}, {0, 0, 2.0 / 3.0}, {0, 0, 1}});
  const Points obstacle = box(Eigen::Vector3d(1.0, -0.5, 0.25), Eigen::Vector3d(1.0, 1.0, 2.0));
  EXPECT_NEAR(separator.distance(obstacle, segment), 1.0, 1e-15);
  std::optional<Plane> plane = separator.separate(obstacle, segment);
  ASSERT_TRUE(plane.has_value());
  expect_separates(*plane, obstacle, segment);
  // Coplanar sets in z = 0, apart in the plane: squares [0, 1]^2 and [2, 3] x [0.5, 1.5].
  const Points square = box(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 0.0));
  const Points shifted = box(Eigen::Vector3d(2.0, 0.5, 0.0), Eigen::Vector3d(1.0, 1.0, 0.0));
  EXPECT_NEAR(separator.distance(shifted, square), 1.0, 1e-15);
  // The same squares overlapping in their plane.
  const Points overlapping = box(Eigen::Vector3d(0.5, 0.5, 0.0), Eigen::Vector3d(1.0, 1.0, 0.0));
  EXPECT_FALSE(separator.separate(overlapping, square).has_value());
  // Every corner three times gives the cube's answer.
  Points repeated(3, 24);
  repeated << box(Eigen::Vector3d(2, 0, 0)), box(Eigen::Vector3d(2, 0, 0)),
      box(Eigen::Vector3d(2, 0, 0));
  EXPECT_NEAR(separator.distance(repeated, box(Eigen::Vector3d::Zero())), 1.0, 1e-15);
  // Two single points.
  EXPECT_NEAR(separator.distance(points({{1, 2, 3}}), points({{4, 6, 3}})), 5.0, 1e-15);
}

TEST(Separator, NonFinitePointsAreRefused) {
  Separator separator;
  const Points own = box(Eigen::Vector3d::Zero());
  Points obstacle = box(Eigen::Vector3d(3.0, 0.0, 0.0));
  obstacle(1, 5) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(separator.separate(obstacle, own).has_value());
  obstacle(1, 5) = 0.0;
  Points bad_own = own;
  bad_own(2, 0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(separator.separate(obstacle, bad_own).has_value());
}

TEST(Separator, EmptySetsAreRejected) {
  Separator separator;
  const Points empty(3, 0);
  const Points cube = box(Eigen::Vector3d::Zero());
  EXPECT_THROW(separator.separate(empty, cube), std::invalid_argument);
  EXPECT_THROW(separator.distance(cube, empty), std::invalid_argument);
}

TEST(Separator, CountsCalls) {
  Separator separator;
  const Points cube = box(Eigen::Vector3d::Zero());
  const Points far = box(Eigen::Vector3d(5, 5, 5));
  separator.separate(cube, far);
  separator.separate(cube, cube);
  separator.distance(cube, far);
  EXPECT_EQ(separator.calls(), 3u);
}

// apart() is separate()'s verdict: the box shortcut may skip GJK, never change the answer.
TEST(Separator, ApartIsSeparatesVerdict) {
  std::mt19937_64 rng(kSeparatorSeed + 2);
  Separator separator;
  int shortcuts = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Case c = random_case(rng, 6);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + c.description);
    const std::size_t calls = separator.calls();
    EXPECT_EQ(separator.apart(c.obstacle, c.own),
              separator.separate(c.obstacle, c.own).has_value());
    shortcuts += separator.calls() == calls + 1 ? 1 : 0;
  }
  EXPECT_GT(shortcuts, 20) << "the bounding boxes of some cases are apart";
  const Points cube = box(Eigen::Vector3d::Zero());
  EXPECT_FALSE(separator.apart(cube, cube));
  // Boxes a gap of kBoxGap / 2 apart: GJK decides (they are apart by more than kMinimumGap).
  std::size_t calls = separator.calls();
  EXPECT_TRUE(separator.apart(cube, box(Eigen::Vector3d(1.0 + 0.5 * kBoxGap, 0.0, 0.0))));
  EXPECT_EQ(separator.calls(), calls + 1) << "GJK ran";
  // Just over kBoxGap apart near kBoxGapCoordinates: the shortcut, and GJK agrees.
  const Points far = box(Eigen::Vector3d(kBoxGapCoordinates - 3.0, 0.0, 0.0));
  const Points beside = box(Eigen::Vector3d(kBoxGapCoordinates - 2.0 + 1.01e-6, 0.0, 0.0));
  calls = separator.calls();
  EXPECT_TRUE(separator.apart(far, beside));
  EXPECT_EQ(separator.calls(), calls) << "no GJK";
  EXPECT_TRUE(separator.separate(far, beside).has_value());
  // Beyond kBoxGapCoordinates GJK decides.
  const Points farther = box(Eigen::Vector3d(1e8, 0.0, 0.0));
  calls = separator.calls();
  separator.apart(farther, box(Eigen::Vector3d(1e8 + 1.0 + 1e-5, 0.0, 0.0)));
  EXPECT_EQ(separator.calls(), calls + 1) << "GJK ran";
  Points far_but_not_finite = box(Eigen::Vector3d(5.0, 0.0, 0.0));
  far_but_not_finite(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(separator.apart(far_but_not_finite, cube)) << "as separate() refuses it";
  EXPECT_THROW(separator.apart(Points(3, 0), cube), std::invalid_argument);
}

// ---- Against the references ------------------------------------------------------------------

TEST(Separator, AgreesWithEnumerationOnSmallSets) {
  std::mt19937_64 rng(kSeparatorSeed);
  Separator separator;
  int planes = 0;
  int refusals = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Case c = random_case(rng, 5);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", seed " + std::to_string(kSeparatorSeed) +
                 ": " + c.description);
    const double exact = enumerated_distance(c.obstacle, c.own);
    EXPECT_NEAR(separator.distance(c.obstacle, c.own), exact, 1e-9 * (1.0 + exact));
    const std::optional<Plane> plane = separator.separate(c.obstacle, c.own);
    if (plane) {
      ++planes;
      expect_separates(*plane, c.obstacle, c.own);
      EXPECT_LE(2.0 / plane->normal.norm(), exact + 1e-9 * (1.0 + exact)) << "wider than the gap";
      EXPECT_GE(2.0 / plane->normal.norm(), exact - 1e-9 * (1.0 + exact)) << "not max-margin";
    } else {
      ++refusals;
      EXPECT_LE(exact, Separator::kMinimumGap + 1e-9) << "refused, but the hulls are apart";
    }
  }
  EXPECT_GT(planes, 200);
  EXPECT_GT(refusals, 20);
}

// Larger sets, against the bracket [lower, upper] of a projected-gradient solution. Touching cases
// (plane gap 0) can leave the gradient method far from a common point, so only a clearly
// interpenetrating or separated case has to show one; all must not be provably apart.
TEST(Separator, AgreesWithGradientBoundsOnLargerSets) {
  std::mt19937_64 rng(kSeparatorSeed + 1);
  Separator separator;
  int planes = 0;
  int refusals = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Case c = random_case(rng, 40);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", seed " + std::to_string(kSeparatorSeed + 1) +
                 ": " + c.description);
    const DistanceBounds bounds = gradient_bounds(c.obstacle, c.own, 20000);
    const double distance = separator.distance(c.obstacle, c.own);
    EXPECT_GE(distance, bounds.lower - 1e-9);
    EXPECT_LE(distance, bounds.upper + 1e-9);
    const std::optional<Plane> plane = separator.separate(c.obstacle, c.own);
    if (plane) {
      ++planes;
      expect_separates(*plane, c.obstacle, c.own);
      EXPECT_LE(2.0 / plane->normal.norm(), bounds.upper + 1e-9) << "wider than the gap";
      EXPECT_GE(2.0 / plane->normal.norm(), bounds.lower - 1e-9 * (1.0 + bounds.lower))
          << "not max-margin";
    } else {
      ++refusals;
      EXPECT_LE(bounds.lower, Separator::kMinimumGap + 1e-9) << "refused, but provably apart";
      if (c.plane_gap != 0.0) {
        EXPECT_LE(bounds.upper, 1e-6) << "refused, no common point found";
      }
    }
  }
  EXPECT_GT(planes, 15);
  EXPECT_GT(refusals, 10);
}

}  // namespace
}  // namespace foresight::mader
