#include "separation/interval_hulls.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spline/bases.hpp"

namespace foresight::mader {
namespace {

/// Interior means within this fraction of max(1 m, the end centres' coordinates) of the chord
/// between the interval's end means are dropped (the deviation is added to the box instead).
constexpr double kCollinearTolerance = 1e-9;

void check_grid(const IntervalGrid& grid, double own_radius, const char* where) {
  const std::string prefix = std::string(where) + ": ";
  if (!std::isfinite(grid.t_start))
    throw std::invalid_argument(prefix + "grid t_start must be finite");
  if (!(grid.delta_t > 0.0) || !std::isfinite(grid.delta_t))
    throw std::invalid_argument(prefix + "grid delta_t must be finite and > 0, got " +
                                std::to_string(grid.delta_t));
  if (grid.intervals < 0)
    throw std::invalid_argument(prefix + "grid intervals must be >= 0, got " +
                                std::to_string(grid.intervals));
  if (!(own_radius >= 0.0) || !std::isfinite(own_radius))
    throw std::invalid_argument(prefix + "own radius must be finite and >= 0, got " +
                                std::to_string(own_radius));
}

void check_forecast(const Forecast& forecast) {
  const std::string prefix =
      "obstacle_hulls: forecast of obstacle " + std::to_string(forecast.obstacle) + ": ";
  if (forecast.means.empty()) throw std::invalid_argument(prefix + "no grid points");
  if (forecast.covariances.size() != forecast.means.size())
    throw std::invalid_argument(prefix + std::to_string(forecast.means.size()) + " means but " +
                                std::to_string(forecast.covariances.size()) + " covariances");
  if (!(forecast.step > 0.0) || !std::isfinite(forecast.step))
    throw std::invalid_argument(prefix + "step must be finite and > 0, got " +
                                std::to_string(forecast.step));
  if (!std::isfinite(forecast.start_time) || !std::isfinite(forecast.margin))
    throw std::invalid_argument(prefix + "start_time and margin must be finite");
  for (std::size_t k = 0; k < forecast.size(); ++k)
    if (!forecast.means[k].allFinite() || !forecast.covariances[k].allFinite())
      throw std::invalid_argument(prefix + "grid point " + std::to_string(k) +
                                  " has a non-finite mean or covariance");
  if (!forecast.half_extent.allFinite() || (forecast.half_extent.array() < 0.0).any())
    throw std::invalid_argument(prefix + "half_extent must be finite and >= 0");
}

/// The 8 corners of the box `centre` +- `half` for each centre, as columns.
Eigen::Matrix3Xd box_corners(const std::vector<Vec3>& centres, const Vec3& half) {
  Eigen::Matrix3Xd corners(3, 8 * static_cast<Eigen::Index>(centres.size()));
  Eigen::Index column = 0;
  for (const Vec3& centre : centres)
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                      (corner & 4) ? 1.0 : -1.0);
      corners.col(column++) = centre + sign.cwiseProduct(half);
    }
  return corners;
}

/// The largest distance from an interior centre to the segment between the first and last ones.
double deviation_from_chord(const std::vector<Vec3>& centres) {
  const Vec3& first = centres.front();
  const Vec3 chord = centres.back() - first;
  const double length2 = chord.squaredNorm();
  double deviation = 0.0;
  for (std::size_t i = 1; i + 1 < centres.size(); ++i) {
    const Vec3 offset = centres[i] - first;
    const double t = length2 > 0.0 ? std::clamp(offset.dot(chord) / length2, 0.0, 1.0) : 0.0;
    deviation = std::max(deviation, (offset - t * chord).norm());
  }
  return deviation;
}

/// Ends of the interval and the forecast grid times strictly inside it.
std::vector<double> sample_times(const Forecast& forecast, double t0, double t1) {
  std::vector<double> times{t0};
  for (std::size_t k = 0; k < forecast.size(); ++k) {
    const double t = forecast.time_at(k);
    if (t > t0 && t < t1) times.push_back(t);
  }
  times.push_back(t1);
  return times;
}

/// The inverse of the enclosing basis of each degree: MINVO for 2 and 3 (the smallest simplices
/// that enclose a quadratic or cubic segment), Bernstein otherwise (degree 1 is the chord in both).
const Eigen::MatrixXd& inverse_enclosing_basis(int degree) {
  static const std::array<Eigen::MatrixXd, TrajectoryPiece::kCoefficients> inverses = [] {
    std::array<Eigen::MatrixXd, TrajectoryPiece::kCoefficients> result;
    for (int n = 0; n <= TrajectoryPiece::kMaxDegree; ++n) {
      const Eigen::MatrixXd basis = n == 3   ? Eigen::MatrixXd(planners::minvo_cubic())
                                    : n == 2 ? Eigen::MatrixXd(planners::minvo_quadratic())
                                             : planners::bernstein(n);
      result[static_cast<std::size_t>(n)] = basis.inverse();
    }
    return result;
  }();
  return inverses[static_cast<std::size_t>(degree)];
}

/// Vertices whose hull holds the piece's polynomial over tau in [lo, hi], for the piece's actual
/// degree: the power coefficients in u = (tau - lo) / (hi - lo) times the inverse basis.
void append_enclosing_vertices(const TrajectoryPiece& piece, double lo, double hi,
                               std::vector<Vec3>& points) {
  int degree = TrajectoryPiece::kMaxDegree;
  while (degree > 0 && (piece.position.col(degree).array() == 0.0).all()) --degree;
  // Taylor shift to tau = lo (repeated synthetic division), then scale to u.
  Eigen::Matrix<double, 3, TrajectoryPiece::kCoefficients> c = piece.position;
  for (int i = 0; i < degree; ++i)
    for (int k = degree - 1; k >= i; --k) c.col(k) += lo * c.col(k + 1);
  double power = 1.0;
  for (int m = 0; m <= degree; ++m, power *= hi - lo) c.col(m) *= power;
  const Eigen::Matrix3Xd vertices = c.leftCols(degree + 1) * inverse_enclosing_basis(degree);
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) points.push_back(vertices.col(i));
}

void remove_exact_duplicates(std::vector<Vec3>& points) {
  std::vector<Vec3> unique;
  for (const Vec3& p : points)
    if (std::find(unique.begin(), unique.end(), p) == unique.end()) unique.push_back(p);
  points.swap(unique);
}

/// Vertices whose hull holds the trajectory over [t0, t1]. The held ends need no vertex of their
/// own when a piece contributes: they are points of the first or last piece's curve.
std::vector<Vec3> trajectory_points(const Trajectory& trajectory, double t0, double t1) {
  std::vector<Vec3> points;
  for (const TrajectoryPiece& piece : trajectory.pieces()) {
    const double lo = std::max(piece.start_time, t0);
    const double hi = std::min(piece.end_time(), t1);
    if (hi > lo) {
      append_enclosing_vertices(piece, lo - piece.start_time, hi - piece.start_time, points);
    } else if (piece.duration == 0.0 && piece.start_time >= t0 && piece.start_time <= t1) {
      points.push_back(piece.position.col(0));
    }
  }
  // Nothing overlaps: the interval lies wholly before the start or after the end, where the
  // trajectory holds one position.
  if (points.empty()) points.push_back(trajectory.position(t0));
  remove_exact_duplicates(points);
  return points;
}

}  // namespace

Vec3 uncertainty_half_widths(const Forecast& forecast, double t, UncertaintyInflation rule) {
  return rule == UncertaintyInflation::axes ? forecast.inflation_half_widths_at(t)
                                            : Vec3::Constant(forecast.inflation_radius_at(t));
}

IntervalHulls obstacle_hulls(const Forecast& forecast, const IntervalGrid& grid, double own_radius,
                             UncertaintyInflation rule) {
  check_grid(grid, own_radius, "obstacle_hulls");
  check_forecast(forecast);
  IntervalHulls hulls;
  hulls.reserve(static_cast<std::size_t>(grid.intervals));
  for (int j = 0; j < grid.intervals; ++j) {
    const std::vector<double> times = sample_times(forecast, grid.start(j), grid.end(j));
    // The covariance is linear between grid points: each P_ii is monotone there and lambda_max
    // is convex, so the largest inflation over the interval is at one of these times.
    std::vector<Vec3> centres;
    Vec3 inflation = Vec3::Zero();
    for (const double t : times) {
      centres.push_back(forecast.mean_at(t));
      inflation = inflation.cwiseMax(uncertainty_half_widths(forecast, t, rule));
    }
    Vec3 half = forecast.half_extent + Vec3::Constant(own_radius) + inflation;
    const double deviation = deviation_from_chord(centres);
    const double scale = std::max(
        {1.0, centres.front().cwiseAbs().maxCoeff(), centres.back().cwiseAbs().maxCoeff()});
    if (deviation <= kCollinearTolerance * scale) {
      half += Vec3::Constant(deviation);
      const bool at_rest = centres.front() == centres.back();
      centres = at_rest ? std::vector<Vec3>{centres.front()}
                        : std::vector<Vec3>{centres.front(), centres.back()};
    }
    hulls.push_back(box_corners(centres, half));
  }
  return hulls;
}

IntervalHulls agent_hulls(const SharedTrajectory& other, const IntervalGrid& grid,
                          double own_radius) {
  check_grid(grid, own_radius, "agent_hulls");
  const std::string prefix = "agent_hulls: agent " + std::to_string(other.agent) + ": ";
  if (other.trajectory.empty()) throw std::invalid_argument(prefix + "empty trajectory");
  if (!(other.radius >= 0.0) || !std::isfinite(other.radius))
    throw std::invalid_argument(prefix + "radius must be finite and >= 0, got " +
                                std::to_string(other.radius));
  const Vec3 half = Vec3::Constant(other.radius + own_radius);
  IntervalHulls hulls;
  hulls.reserve(static_cast<std::size_t>(grid.intervals));
  for (int j = 0; j < grid.intervals; ++j)
    hulls.push_back(
        box_corners(trajectory_points(other.trajectory, grid.start(j), grid.end(j)), half));
  return hulls;
}

IntervalHulls static_box_hulls(const AxisAlignedBox& box, const IntervalGrid& grid,
                               double own_radius) {
  check_grid(grid, own_radius, "static_box_hulls");
  if (!box.center.allFinite() || !box.half_extent.allFinite() ||
      (box.half_extent.array() < 0.0).any())
    throw std::invalid_argument("static_box_hulls: a static box needs a finite centre and size");
  const Eigen::Matrix3Xd corners =
      box_corners({box.center}, box.half_extent + Vec3::Constant(own_radius));
  return IntervalHulls(static_cast<std::size_t>(grid.intervals), corners);
}

IntervalHulls trajectory_hulls(const Trajectory& trajectory, const IntervalGrid& grid) {
  check_grid(grid, 0.0, "trajectory_hulls");
  if (trajectory.empty()) throw std::invalid_argument("trajectory_hulls: empty trajectory");
  IntervalHulls hulls;
  hulls.reserve(static_cast<std::size_t>(grid.intervals));
  for (int j = 0; j < grid.intervals; ++j) {
    const std::vector<Vec3> points = trajectory_points(trajectory, grid.start(j), grid.end(j));
    Eigen::Matrix3Xd vertices(3, static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      vertices.col(static_cast<Eigen::Index>(i)) = points[i];
    hulls.push_back(std::move(vertices));
  }
  return hulls;
}

}  // namespace foresight::mader
