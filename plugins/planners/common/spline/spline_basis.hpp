// SplineBasis: everything a B-spline planner (mader, rmader, ego) needs to know about a clamped
// uniform cubic B-spline with num_pol segments, as constant matrices that act on a window of four
// control points.
//
// Control points are the columns q_0 .. q_N of a 3 x (num_pol + 3) matrix (N = num_pol + 2).
// Knots: t_start four times, t_start + k delta_t for k = 1 .. num_pol - 1, t_end four times.
// Segment j (0 <= j < num_pol) spans [t_start + j delta_t, t_start + (j + 1) delta_t] and depends
// on the window W_j = q.middleCols<4>(j). With u in [0, 1] the local parameter of segment j:
//   position      p(u)  = W_j * position_polynomial(j) * [1, u, u^2, u^3]'
//   vertices      V_j   = W_j * position_vertices(j, basis)           (3 x 4; p lies in their hull)
//   velocity      Vv_j  = W_j * velocity_vertices(j, basis) / delta_t (3 x 3; v lies in their hull)
//   acceleration  a at u = 0 and u = 1 = W_j * acceleration_ends(j) / delta_t^2   (3 x 2)
//   jerk          the constant jerk of segment j = W_j * jerk(j) / delta_t^3      (3 x 1)
//   pieces        piece s of segment j spans u in [s/P, (s+1)/P], P = pieces_per_segment;
//                 its vertices W_j * piece_vertices(j P + s, basis) hold p over that piece
//                 (3 x 4), so collision constraints can resolve time finer than a segment
// Every one is linear in the control points, which is what makes the fixed-plane problem convex.
// The per-segment matrices are derived for any num_pol >= 3 (Cox-de Boor on the clamped knots),
// not tabulated: the boundary segments of a clamped spline differ from the uniform interior ones.
//
// The start state fixes q_0, q_1, q_2 (initial_control_points) and the stop at the end makes
// q_{N-2} = q_{N-1} = q_N, so the free control points are q_3 .. q_{N-2} (num_pol - 2 of them).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "foresight/trajectory.hpp"
#include "spline/bases.hpp"

namespace foresight::planners {

using ControlPoints = Eigen::Matrix3Xd;

class SplineBasis {
 public:
  /// Throws std::invalid_argument for num_pol < 3 or pieces_per_segment < 1.
  explicit SplineBasis(int num_pol, int pieces_per_segment = 1);

  int num_pol() const { return num_pol_; }
  int num_control_points() const { return num_pol_ + 3; }
  int pieces_per_segment() const { return pieces_per_segment_; }
  int num_pieces() const { return num_pol_ * pieces_per_segment_; }
  /// The segment whose window W_j piece `piece` is a part of.
  int segment_of_piece(int piece) const { return piece / pieces_per_segment_; }

  /// The per-segment matrices of the comment above; a segment outside [0, num_pol) throws
  /// std::out_of_range.
  const Eigen::Matrix4d& position_polynomial(int segment) const;
  const Eigen::Matrix4d& position_vertices(int segment, Basis basis) const;
  const Eigen::Matrix<double, 4, 3>& velocity_vertices(int segment, Basis basis) const;
  const Eigen::Matrix<double, 4, 2>& acceleration_ends(int segment) const;
  const Eigen::Vector4d& jerk(int segment) const;
  /// Piece `piece` (0 <= piece < num_pieces(); segment segment_of_piece(piece)) as vertices of
  /// `basis`; with one piece per segment it equals position_vertices. A piece outside the range
  /// throws std::out_of_range.
  const Eigen::Matrix4d& piece_vertices(int piece, Basis basis) const;

 private:
  int num_pol_;
  int pieces_per_segment_;
  std::vector<Eigen::Matrix4d> position_polynomial_;
  std::vector<std::array<Eigen::Matrix4d, kBasisCount>> position_vertices_;
  std::vector<std::array<Eigen::Matrix<double, 4, 3>, kBasisCount>> velocity_vertices_;
  std::vector<Eigen::Matrix<double, 4, 2>> acceleration_ends_;
  std::vector<Eigen::Vector4d> jerk_;
  std::vector<std::array<Eigen::Matrix4d, kBasisCount>> piece_vertices_;
};

/// q_0, q_1, q_2 of a clamped uniform cubic B-spline starting at (p0, v0, a0).
std::array<Vec3, 3> initial_control_points(const Vec3& p0, const Vec3& v0, const Vec3& a0,
                                           double delta_t);

/// The B-spline as an SDK trajectory: one degree-3 piece per segment, exact (coefficients in
/// ascending powers of the time since the piece began). Throws std::invalid_argument unless there
/// are basis.num_control_points() columns and delta_t > 0.
Trajectory to_trajectory(const ControlPoints& control_points, const SplineBasis& basis,
                         double t_start, double delta_t);

}  // namespace foresight::planners
