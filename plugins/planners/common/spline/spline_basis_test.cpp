#include "spline/spline_basis.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <random>
#include <stdexcept>

#include "spline/bspline_reference.hpp"
#include "spline/clamped_bspline.hpp"

namespace foresight::planners {
namespace {

constexpr unsigned kSeed = 20240611;
constexpr Basis kBases[] = {Basis::minvo, Basis::bezier, Basis::b_spline};

ControlPoints random_control_points(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  ControlPoints q(3, count);
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = coordinate(rng);
  return q;
}

Eigen::Vector4d cubic_powers(double u) { return {1.0, u, u * u, u * u * u}; }
Eigen::Vector3d quadratic_powers(double u) { return {1.0, u, u * u}; }

/// Barycentric coordinates of p in the simplex with vertices V (columns), least squares with the
/// affine row appended; also the residual (zero when p lies in the simplex's affine hull).
std::pair<Eigen::VectorXd, double> barycentric(const Eigen::Matrix3Xd& vertices, const Vec3& p) {
  Eigen::MatrixXd system(4, vertices.cols());
  system << vertices, Eigen::RowVectorXd::Ones(vertices.cols());
  Eigen::Vector4d target;
  target << p, 1.0;
  const Eigen::VectorXd weights = system.colPivHouseholderQr().solve(target);
  return {weights, (system * weights - target).norm()};
}

double tetrahedron_volume(const Eigen::Matrix<double, 3, 4>& v) {
  Eigen::Matrix3d edges;
  edges << v.col(1) - v.col(0), v.col(2) - v.col(0), v.col(3) - v.col(0);
  return std::abs(edges.determinant()) / 6.0;
}

TEST(SplineBasis, RejectsTooFewSegmentsAndSegmentsOutOfRange) {
  EXPECT_THROW(SplineBasis(2), std::invalid_argument);
  const SplineBasis basis(4);
  EXPECT_EQ(basis.num_control_points(), 7);
  EXPECT_THROW(basis.position_polynomial(4), std::out_of_range);
  EXPECT_THROW(basis.velocity_vertices(-1, Basis::minvo), std::out_of_range);
  EXPECT_THROW(basis.jerk(4), std::out_of_range);
}

TEST(SplineBasis, RejectsNoPiecesAndPiecesOutOfRange) {
  EXPECT_THROW(SplineBasis(4, 0), std::invalid_argument);
  const SplineBasis basis(4, 3);
  EXPECT_EQ(basis.num_pieces(), 12);
  EXPECT_EQ(basis.segment_of_piece(0), 0);
  EXPECT_EQ(basis.segment_of_piece(5), 1);
  EXPECT_EQ(basis.segment_of_piece(11), 3);
  EXPECT_THROW(basis.piece_vertices(12, Basis::minvo), std::out_of_range);
  EXPECT_THROW(basis.piece_vertices(-1, Basis::bezier), std::out_of_range);
}

TEST(SplineBasis, OnePiecePerSegmentIsTheSegmentItself) {
  const SplineBasis basis(5);
  for (int j = 0; j < 5; ++j)
    for (Basis b : kBases)
      EXPECT_EQ(basis.piece_vertices(j, b), basis.position_vertices(j, b)) << j;
}

// Piece s of P covers u in [s/P, (s+1)/P] of its segment: the Bezier vertices of a cubic are its
// ends and the de Casteljau points, so the first and last Bezier vertex of piece s are the curve at
// u = s/P and (s+1)/P, and every curve point of the piece lies in each basis's hull of the piece.
TEST(SplineBasis, EveryPieceLiesInTheHullOfItsVerticesAndStartsAndEndsOnTheCurve) {
  std::mt19937 rng(kSeed + 11);
  for (int pieces = 1; pieces <= 4; ++pieces) {
    const SplineBasis basis(4, pieces);
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    for (int c = 0; c < basis.num_pieces(); ++c) {
      const int j = basis.segment_of_piece(c);
      const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
      const Eigen::Matrix<double, 3, 4> position = w * basis.position_polynomial(j);
      const double u0 = static_cast<double>(c % pieces) / pieces;
      const double u1 = u0 + 1.0 / pieces;
      const Eigen::Matrix<double, 3, 4> bezier = w * basis.piece_vertices(c, Basis::bezier);
      EXPECT_LT((bezier.col(0) - position * cubic_powers(u0)).norm(), 1e-12) << "piece " << c;
      EXPECT_LT((bezier.col(3) - position * cubic_powers(u1)).norm(), 1e-12) << "piece " << c;
      for (Basis b : kBases) {
        const Eigen::Matrix<double, 3, 4> vertices = w * basis.piece_vertices(c, b);
        for (int k = 0; k <= 40; ++k) {
          const double u = u0 + (u1 - u0) * k / 40.0;
          const auto [weights, residual] = barycentric(vertices, position * cubic_powers(u));
          EXPECT_GE(weights.minCoeff(), -1e-9)
              << "seed " << kSeed + 11 << " " << to_string(b) << " pieces " << pieces << " piece "
              << c << " u " << u;
          EXPECT_LT(residual, 1e-9);
        }
      }
    }
  }
}

// Pieces buy tighter hulls. A simplex's volume is |det [V; 1']| / 6. With C the segment's power
// coefficients, [V; 1'] = [C; e0'] A^-1 for the segment and [C; e0'] T A^-1 for a piece, T the
// change of power basis u = (s + w) / P, lower triangular with diagonal P^-n (n = 0..3): every
// piece's MINVO or Bezier simplex has exactly P^-6 of its segment's volume, P^-5 for all P
// together.
TEST(SplineBasis, EachOfPPiecesHasThePowerMinusSixOfItsSegmentsVolume) {
  std::mt19937 rng(kSeed + 13);
  for (int pieces = 2; pieces <= 4; ++pieces) {
    const SplineBasis basis(5, pieces);
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    for (int c = 0; c < basis.num_pieces(); ++c) {
      const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(basis.segment_of_piece(c));
      for (Basis b : {Basis::minvo, Basis::bezier}) {
        const double segment =
            tetrahedron_volume(w * basis.position_vertices(basis.segment_of_piece(c), b));
        const double piece = tetrahedron_volume(w * basis.piece_vertices(c, b));
        EXPECT_NEAR(piece / segment, std::pow(pieces, -6.0), 1e-9)
            << to_string(b) << " pieces " << pieces << " piece " << c;
      }
    }
  }
}

TEST(SplineBasis, TrajectoryEqualsAnIndependentCoxDeBoorEvaluationEverywhere) {
  std::mt19937 rng(kSeed);
  const double t_start = 12.5;
  const double delta_t = 0.37;
  for (int num_pol = 3; num_pol <= 8; ++num_pol) {
    const SplineBasis basis(num_pol);
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    const Trajectory trajectory = to_trajectory(q, basis, t_start, delta_t);
    ASSERT_EQ(trajectory.pieces().size(), static_cast<std::size_t>(num_pol));
    const std::vector<double> knots = reference::clamped_cubic_knots(num_pol, t_start, delta_t);
    const int samples = 40 * num_pol;
    for (int s = 0; s <= samples; ++s) {
      const double t = t_start + num_pol * delta_t * s / samples;
      for (int order = 0; order <= 3; ++order) {
        const Vec3 expected = reference::evaluate_bspline(knots, q, 3, t, order);
        const double scale = std::pow(delta_t, -order);  // derivatives grow as 1 / delta_t^order
        EXPECT_LT((trajectory.derivative(t, order) - expected).norm(), 1e-9 * scale)
            << "seed " << kSeed << " num_pol " << num_pol << " t " << t << " order " << order;
      }
    }
  }
}

TEST(SplineBasis, TrajectoryIsTwiceContinuouslyDifferentiableAtTheJoins) {
  std::mt19937 rng(kSeed + 1);
  for (int num_pol = 3; num_pol <= 8; ++num_pol) {
    const SplineBasis basis(num_pol);
    const Trajectory trajectory =
        to_trajectory(random_control_points(basis.num_control_points(), rng), basis, 3.0, 0.5);
    for (int order = 0; order <= 2; ++order)
      EXPECT_LT(trajectory.largest_jump(order), 1e-11)
          << "seed " << kSeed + 1 << " num_pol " << num_pol << " order " << order;
    EXPECT_GT(trajectory.largest_jump(3), 1e-3) << "a cubic spline's jerk jumps at the joins";
  }
}

TEST(SplineBasis, EqualLastThreeControlPointsEndAtRest) {
  std::mt19937 rng(kSeed + 2);
  for (int num_pol = 3; num_pol <= 8; ++num_pol) {
    const SplineBasis basis(num_pol);
    ControlPoints q = random_control_points(basis.num_control_points(), rng);
    const Eigen::Index n = q.cols() - 1;
    q.col(n - 1) = q.col(n - 2);
    q.col(n) = q.col(n - 2);
    const Trajectory trajectory = to_trajectory(q, basis, 0.0, 0.4);
    const double t_end = trajectory.end_time();
    EXPECT_NEAR(t_end, num_pol * 0.4, 1e-12);
    EXPECT_LT((trajectory.position(t_end) - q.col(n)).norm(), 1e-12);
    for (int order = 1; order <= 2; ++order)
      EXPECT_LT(trajectory.derivative(t_end, order).norm(), 1e-11)
          << "seed " << kSeed + 2 << " num_pol " << num_pol << " order " << order;
  }
}

TEST(SplineBasis, InitialControlPointsReproduceTheStartState) {
  std::mt19937 rng(kSeed + 3);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  for (int num_pol : {3, 4, 5, 7}) {
    const SplineBasis basis(num_pol);
    const Vec3 p0(value(rng), value(rng), value(rng));
    const Vec3 v0(value(rng), value(rng), value(rng));
    const Vec3 a0(value(rng), value(rng), value(rng));
    const double delta_t = 0.25 + 0.1 * num_pol;
    ControlPoints q = random_control_points(basis.num_control_points(), rng);
    const std::array<Vec3, 3> start = initial_control_points(p0, v0, a0, delta_t);
    for (int i = 0; i < 3; ++i) q.col(i) = start[static_cast<std::size_t>(i)];

    const Eigen::Matrix<double, 3, 4> window = q.leftCols<4>();
    const Eigen::Matrix<double, 3, 4> in_u = window * basis.position_polynomial(0);
    EXPECT_LT((in_u.col(0) - p0).norm(), 1e-12) << "seed " << kSeed + 3 << " num_pol " << num_pol;
    EXPECT_LT((in_u.col(1) / delta_t - v0).norm(), 1e-12);
    EXPECT_LT((window * basis.acceleration_ends(0).col(0) / (delta_t * delta_t) - a0).norm(),
              1e-12);

    const TrajectoryPoint at_start = to_trajectory(q, basis, 1.0, delta_t).at(1.0);
    EXPECT_LT((at_start.position - p0).norm(), 1e-12);
    EXPECT_LT((at_start.velocity - v0).norm(), 1e-12);
    EXPECT_LT((at_start.acceleration - a0).norm(), 1e-12);
  }
}

TEST(SplineBasis, VelocityAccelerationAndJerkMatricesAreTheDerivatives) {
  std::mt19937 rng(kSeed + 4);
  const double delta_t = 0.6;
  for (int num_pol = 3; num_pol <= 7; ++num_pol) {
    const SplineBasis basis(num_pol);
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    const Trajectory trajectory = to_trajectory(q, basis, 0.0, delta_t);
    for (int j = 0; j < num_pol; ++j) {
      const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
      const double t0 = j * delta_t;
      const Eigen::Matrix<double, 3, 2> ends = w * basis.acceleration_ends(j) / (delta_t * delta_t);
      EXPECT_LT((ends.col(0) - trajectory.derivative(t0 + 1e-12, 2)).norm(), 1e-8)
          << "seed " << kSeed + 4 << " num_pol " << num_pol << " segment " << j;
      EXPECT_LT((ends.col(1) - trajectory.derivative(t0 + delta_t - 1e-12, 2)).norm(), 1e-8);
      const Vec3 jerk = w * basis.jerk(j) / std::pow(delta_t, 3);
      EXPECT_LT((jerk - trajectory.derivative(t0 + 0.5 * delta_t, 3)).norm(), 1e-9);
      for (Basis b : {Basis::minvo, Basis::bezier}) {
        const Eigen::Matrix3d vertices = w * basis.velocity_vertices(j, b) / delta_t;
        const Eigen::Matrix3d& a = b == Basis::minvo ? minvo_quadratic() : bernstein_quadratic();
        for (double u : {0.0, 0.25, 0.6, 1.0})
          EXPECT_LT((vertices * a * quadratic_powers(u) -
                     trajectory.derivative(t0 + std::min(u, 1.0 - 1e-12) * delta_t, 1))
                        .norm(),
                    1e-9)
              << to_string(b) << " num_pol " << num_pol << " segment " << j << " u " << u;
      }
    }
  }
}

TEST(SplineBasis, BsplineVelocityVerticesAreTheKnotFormulaControlPoints) {
  // v_i = 3 (q_{i+1} - q_i) / (t_{i+4} - t_{i+1}) in physical knots: these are the control points
  // of the degree-2 derivative spline, which the reference evaluates independently.
  std::mt19937 rng(kSeed + 5);
  const double delta_t = 0.45;
  const double t_start = 2.0;
  for (int num_pol = 3; num_pol <= 7; ++num_pol) {
    const SplineBasis basis(num_pol);
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    const std::vector<double> t = reference::clamped_cubic_knots(num_pol, t_start, delta_t);
    const auto knot = [&t](Eigen::Index i) { return t[static_cast<std::size_t>(i)]; };
    for (int j = 0; j < num_pol; ++j) {
      const Eigen::Matrix3d vertices =
          q.middleCols<4>(j) * basis.velocity_vertices(j, Basis::b_spline) / delta_t;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Index i = j + c;
        const Vec3 expected = 3.0 * (q.col(i + 1) - q.col(i)) / (knot(i + 4) - knot(i + 1));
        EXPECT_LT((vertices.col(c) - expected).norm(), 1e-12)
            << "seed " << kSeed + 5 << " num_pol " << num_pol << " segment " << j << " c " << c;
      }
    }
  }
}

TEST(SplineBasis, BsplineVerticesOfPositionAreTheControlPointsThemselves) {
  const SplineBasis basis(5);
  for (int j = 0; j < 5; ++j)
    EXPECT_EQ(basis.position_vertices(j, Basis::b_spline), Eigen::Matrix4d::Identity());
}

TEST(SplineBasis, BezierVerticesStartAndEndOnTheCurve) {
  std::mt19937 rng(kSeed + 6);
  const SplineBasis basis(6);
  const ControlPoints q = random_control_points(basis.num_control_points(), rng);
  for (int j = 0; j < 6; ++j) {
    const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
    const Eigen::Matrix<double, 3, 4> v = w * basis.position_vertices(j, Basis::bezier);
    const Eigen::Matrix<double, 3, 4> in_u = w * basis.position_polynomial(j);
    EXPECT_LT((v.col(0) - in_u * cubic_powers(0.0)).norm(), 1e-12) << "segment " << j;
    EXPECT_LT((v.col(3) - in_u * cubic_powers(1.0)).norm(), 1e-12) << "segment " << j;
  }
}

TEST(SplineBasis, EverySegmentLiesInTheHullOfItsVerticesInEveryBasis) {
  std::mt19937 rng(kSeed + 7);
  for (int num_pol = 3; num_pol <= 8; ++num_pol) {
    const SplineBasis basis(num_pol);
    for (int trial = 0; trial < 5; ++trial) {
      const ControlPoints q = random_control_points(basis.num_control_points(), rng);
      for (int j = 0; j < num_pol; ++j) {
        const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
        const Eigen::Matrix<double, 3, 4> position = w * basis.position_polynomial(j);
        const Eigen::Matrix<double, 4, 3> velocity_polynomial = [&] {
          Eigen::Matrix<double, 4, 3> d;
          for (int k = 0; k < 3; ++k)
            d.col(k) = (k + 1.0) * basis.position_polynomial(j).col(k + 1);
          return d;
        }();
        for (Basis b : kBases) {
          const Eigen::Matrix<double, 3, 4> vertices = w * basis.position_vertices(j, b);
          const Eigen::Matrix3d velocity_vertices = w * basis.velocity_vertices(j, b);
          for (int s = 0; s <= 50; ++s) {
            const double u = s / 50.0;
            const auto [weights, residual] = barycentric(vertices, position * cubic_powers(u));
            EXPECT_GE(weights.minCoeff(), -1e-9)
                << "seed " << kSeed + 7 << " " << to_string(b) << " num_pol " << num_pol
                << " segment " << j << " u " << u;
            EXPECT_LT(residual, 1e-9);
            const Vec3 velocity = w * velocity_polynomial * quadratic_powers(u);
            const auto [v_weights, v_residual] = barycentric(velocity_vertices, velocity);
            EXPECT_GE(v_weights.minCoeff(), -1e-9)
                << "seed " << kSeed + 7 << " velocity " << to_string(b) << " num_pol " << num_pol
                << " segment " << j << " u " << u;
            EXPECT_LT(v_residual, 1e-9);
          }
        }
      }
    }
  }
}

TEST(SplineBasis, MinvoTetrahedraAreSmallerThanBezierWhichAreSmallerThanBspline) {
  // The volume ratio between two bases is |det| of the conversion between their vertices, the
  // same for every control polygon. The MINVO paper's figures for cubics: Bezier 2.36 times and
  // (uniform) B-spline 254.9 times the MINVO volume. The clamped boundary segments' B-spline
  // polygons are tighter but still larger than the Bezier ones.
  std::mt19937 rng(kSeed + 8);
  const int num_pol = 7;
  const SplineBasis basis(num_pol);
  for (int trial = 0; trial < 20; ++trial) {
    const ControlPoints q = random_control_points(basis.num_control_points(), rng);
    for (int j = 0; j < num_pol; ++j) {
      const Eigen::Matrix<double, 3, 4> w = q.middleCols<4>(j);
      const double minvo = tetrahedron_volume(w * basis.position_vertices(j, Basis::minvo));
      const double bezier = tetrahedron_volume(w * basis.position_vertices(j, Basis::bezier));
      const double bspline = tetrahedron_volume(w);
      EXPECT_LT(minvo, bezier) << "seed " << kSeed + 8 << " segment " << j;
      EXPECT_LT(bezier, bspline) << "seed " << kSeed + 8 << " segment " << j;
      EXPECT_NEAR(bezier / minvo, 2.36, 0.005) << "seed " << kSeed + 8 << " segment " << j;
      if (j >= 2 && j <= num_pol - 3) {
        EXPECT_NEAR(bspline / minvo, 254.9, 0.1) << "seed " << kSeed + 8 << " segment " << j;
      }
    }
  }
}

TEST(SplineBasis, InteriorMinvoConvertersReproduceTheTabulatedRestMatrices) {
  // V_minvo = V_bspline * (A_bs_rest * inv(A_mv)): rows are B-spline points, columns MINVO ones.
  Eigen::Matrix4d position_rest;
  position_rest << 0.1837218992, 0.0570095409, -0.0154551557, -0.0053387944,  //
      0.7017652258, 0.6665738125, 0.2918718022, 0.1198516695,                 //
      0.1198516695, 0.2918718022, 0.6665738125, 0.7017652258,                 //
      -0.0053387944, -0.0154551557, 0.0570095409, 0.1837218992;
  Eigen::Matrix3d velocity_rest;
  velocity_rest << 0.5386751346, 0.0833333333, -0.0386751346,  //
      0.5, 0.8333333333, 0.5,                                  //
      -0.0386751346, 0.0833333333, 0.5386751346;
  const SplineBasis basis(7);
  for (int j = 2; j <= 4; ++j)
    EXPECT_LT((basis.position_vertices(j, Basis::minvo) - position_rest).cwiseAbs().maxCoeff(),
              1e-10)
        << "segment " << j << "\n"
        << basis.position_vertices(j, Basis::minvo);
  // The velocity converter acts on B-spline velocity points: the uniform quadratic B-spline basis
  // (an interior segment of any clamped quadratic) times inv(A_mv quadratic).
  const Eigen::Matrix3d uniform_quadratic = detail::clamped_segment_basis(2, 5, 2);
  const Eigen::Matrix3d converter = uniform_quadratic * minvo_quadratic().inverse();
  EXPECT_LT((converter - velocity_rest).cwiseAbs().maxCoeff(), 1e-10) << converter;
  // ... and the SplineBasis velocity vertices of an interior segment agree with it.
  for (int j = 2; j <= 4; ++j)
    EXPECT_LT((basis.velocity_vertices(j, Basis::b_spline) * converter -
               basis.velocity_vertices(j, Basis::minvo))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12)
        << "segment " << j;
}

TEST(SplineBasis, ToTrajectoryRejectsAWrongShapeOrTimeStep) {
  const SplineBasis basis(4);
  EXPECT_THAT([&] { to_trajectory(ControlPoints::Zero(3, 6), basis, 0.0, 0.5); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("needs 7")));
  EXPECT_THROW(to_trajectory(ControlPoints::Zero(3, 7), basis, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(to_trajectory(ControlPoints::Zero(3, 7), basis, NAN, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::planners
