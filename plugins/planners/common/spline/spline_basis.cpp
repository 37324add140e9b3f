// SplineBasis: per-segment matrices from the Cox-de Boor polynomials of the clamped knots.
//
// With M_j the segment's polynomial matrix (row r: the basis function of q_{j+r} in powers of u),
// derivatives in u are column shifts of M_j, and d/dt = (1 / delta_t) d/du. A basis A re-expresses
// the same polynomial through vertices: W M [1..u^n]' = V A [1..u^n]' gives V = W M A^-1.
// A piece [s/P, (s+1)/P] of the segment, reparametrised by w in [0, 1] (u = (s + w) / P), is the
// polynomial W M T_s [1..w^3]' with T_s the change of power basis, so its vertices are
// W M T_s A^-1.
#include "spline/spline_basis.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spline/clamped_bspline.hpp"

namespace foresight::planners {
namespace {

constexpr int kDegree = 3;

/// Coefficients of d/du of a polynomial matrix (columns are ascending powers of u).
Eigen::MatrixXd derivative(const Eigen::MatrixXd& polynomial) {
  Eigen::MatrixXd d(polynomial.rows(), polynomial.cols() - 1);
  for (Eigen::Index k = 0; k < d.cols(); ++k)
    d.col(k) = static_cast<double>(k + 1) * polynomial.col(k + 1);
  return d;
}

/// The B-spline velocity control points on segment j, times delta_t: v_i = 3 (q_{i+1} - q_i) /
/// (t_{i+4} - t_{i+1}) for i = j, j + 1, j + 2, with the knots in units of delta_t.
Eigen::Matrix<double, 4, 3> bspline_velocity_points(const std::vector<double>& knots, int segment) {
  Eigen::Matrix<double, 4, 3> v = Eigen::Matrix<double, 4, 3>::Zero();
  for (int c = 0; c < 3; ++c) {
    const auto i = static_cast<std::size_t>(segment + c);
    const double weight = kDegree / (knots[i + 4] - knots[i + 1]);
    v(c, c) = -weight;
    v(c + 1, c) = weight;
  }
  return v;
}

/// T with [1, u, u^2, u^3]' = T [1, w, w^2, w^3]' for u = (s + w) / P: entry (m, n) is the
/// coefficient of w^n in u^m, binomial(m, n) (s / P)^(m - n) (1 / P)^n.
Eigen::Matrix4d piece_reparametrisation(int s, int pieces) {
  const double offset = static_cast<double>(s) / pieces;
  const double scale = 1.0 / pieces;
  Eigen::Matrix4d t = Eigen::Matrix4d::Zero();
  for (int m = 0; m <= kDegree; ++m) {
    double binomial = 1.0;
    for (int n = 0; n <= m; ++n) {
      t(m, n) = binomial * std::pow(offset, m - n) * std::pow(scale, n);
      binomial = binomial * (m - n) / (n + 1);
    }
  }
  return t;
}

void check_index(int index, int count, const char* what) {
  if (index < 0 || index >= count)
    throw std::out_of_range(std::string("SplineBasis: ") + what + " " + std::to_string(index) +
                            " is outside [0, " + std::to_string(count - 1) + "]");
}

void check_segment(int segment, int num_pol) { check_index(segment, num_pol, "segment"); }

}  // namespace

SplineBasis::SplineBasis(int num_pol, int pieces_per_segment)
    : num_pol_(num_pol), pieces_per_segment_(pieces_per_segment) {
  if (num_pol < 3)
    throw std::invalid_argument("SplineBasis: num_pol must be >= 3, got " +
                                std::to_string(num_pol));
  if (pieces_per_segment < 1)
    throw std::invalid_argument("SplineBasis: pieces_per_segment must be >= 1, got " +
                                std::to_string(pieces_per_segment));
  const std::vector<double> knots = detail::clamped_uniform_knots(kDegree, num_pol);
  const Eigen::Matrix4d minvo_inverse = minvo_cubic().inverse();
  const Eigen::Matrix4d bezier_inverse = bernstein_cubic().inverse();
  const Eigen::Matrix3d minvo_velocity_inverse = minvo_quadratic().inverse();
  const Eigen::Matrix3d bezier_velocity_inverse = bernstein_quadratic().inverse();

  for (int j = 0; j < num_pol; ++j) {
    const Eigen::Matrix4d m = detail::clamped_segment_basis(kDegree, num_pol, j);
    const Eigen::Matrix<double, 4, 3> velocity = derivative(m);
    const Eigen::Matrix<double, 4, 2> acceleration = derivative(velocity);
    position_polynomial_.push_back(m);
    position_vertices_.push_back(
        {m * minvo_inverse, m * bezier_inverse, Eigen::Matrix4d::Identity()});
    velocity_vertices_.push_back({velocity * minvo_velocity_inverse,
                                  velocity * bezier_velocity_inverse,
                                  bspline_velocity_points(knots, j)});
    Eigen::Matrix<double, 4, 2> ends;
    ends << acceleration.col(0), acceleration.col(0) + acceleration.col(1);
    acceleration_ends_.push_back(ends);
    jerk_.push_back(derivative(acceleration));
    for (int s = 0; s < pieces_per_segment; ++s) {
      const Eigen::Matrix4d piece = m * piece_reparametrisation(s, pieces_per_segment);
      // The B-spline basis has no control points of its own for a piece: the segment's, whose
      // hull holds every piece of it, stand in.
      piece_vertices_.push_back(
          {piece * minvo_inverse, piece * bezier_inverse, Eigen::Matrix4d::Identity()});
    }
  }
}

const Eigen::Matrix4d& SplineBasis::piece_vertices(int piece, Basis basis) const {
  check_index(piece, num_pieces(), "piece");
  return piece_vertices_[static_cast<std::size_t>(piece)][static_cast<std::size_t>(basis)];
}

const Eigen::Matrix4d& SplineBasis::position_polynomial(int segment) const {
  check_segment(segment, num_pol_);
  return position_polynomial_[static_cast<std::size_t>(segment)];
}

const Eigen::Matrix4d& SplineBasis::position_vertices(int segment, Basis basis) const {
  check_segment(segment, num_pol_);
  return position_vertices_[static_cast<std::size_t>(segment)][static_cast<std::size_t>(basis)];
}

const Eigen::Matrix<double, 4, 3>& SplineBasis::velocity_vertices(int segment, Basis basis) const {
  check_segment(segment, num_pol_);
  return velocity_vertices_[static_cast<std::size_t>(segment)][static_cast<std::size_t>(basis)];
}

const Eigen::Matrix<double, 4, 2>& SplineBasis::acceleration_ends(int segment) const {
  check_segment(segment, num_pol_);
  return acceleration_ends_[static_cast<std::size_t>(segment)];
}

const Eigen::Vector4d& SplineBasis::jerk(int segment) const {
  check_segment(segment, num_pol_);
  return jerk_[static_cast<std::size_t>(segment)];
}

std::array<Vec3, 3> initial_control_points(const Vec3& p0, const Vec3& v0, const Vec3& a0,
                                           double delta_t) {
  // From the first segment's matrices: p(0) = q0, v(0) = 3 (q1 - q0) / dt, and
  // a(0) = (6 q0 - 9 q1 + 3 q2) / dt^2 (knots 0, 0, 0, 0, 1, 2, ... in units of dt).
  return {p0, p0 + delta_t / 3.0 * v0, p0 + delta_t * v0 + delta_t * delta_t / 3.0 * a0};
}

Trajectory to_trajectory(const ControlPoints& control_points, const SplineBasis& basis,
                         double t_start, double delta_t) {
  if (control_points.cols() != basis.num_control_points())
    throw std::invalid_argument("to_trajectory: " + std::to_string(control_points.cols()) +
                                " control points for a spline of " +
                                std::to_string(basis.num_pol()) + " segments (needs " +
                                std::to_string(basis.num_control_points()) + ")");
  if (!std::isfinite(t_start) || !std::isfinite(delta_t) || delta_t <= 0.0)
    throw std::invalid_argument("to_trajectory: need a finite t_start and delta_t > 0, got " +
                                std::to_string(t_start) + " and " + std::to_string(delta_t));
  std::vector<TrajectoryPiece> pieces(static_cast<std::size_t>(basis.num_pol()));
  for (int j = 0; j < basis.num_pol(); ++j) {
    TrajectoryPiece& piece = pieces[static_cast<std::size_t>(j)];
    // Durations from differences of the knot times, so that the last piece ends at exactly
    // t_start + num_pol delta_t (summing delta_t would drift by ulps and push t_end outside).
    piece.start_time = t_start + j * delta_t;
    piece.duration = (t_start + (j + 1) * delta_t) - piece.start_time;
    const Eigen::Matrix<double, 3, 4> in_u =
        control_points.middleCols<4>(j) * basis.position_polynomial(j);
    double scale = 1.0;  // u = tau / delta_t, so the coefficient of tau^k is c_k / delta_t^k
    for (int k = 0; k <= kDegree; ++k, scale /= delta_t)
      piece.position.col(k) = in_u.col(k) * scale;
  }
  return Trajectory(std::move(pieces));
}

}  // namespace foresight::planners
