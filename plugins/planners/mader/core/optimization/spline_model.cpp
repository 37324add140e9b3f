#include "optimization/spline_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace foresight::mader {
namespace {

// A window weight this much smaller than the window's largest is rounding in the basis matrices.
constexpr double kNegligibleWeight = 1e-12;

void check_problem(const SplineProblem& problem) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("SplineProblem: " + what);
  };
  if (problem.basis == nullptr) fail("basis is null");
  const int num_pol = problem.basis->num_pol();
  if (problem.grid.intervals != num_pol) {
    fail("grid.intervals = " + std::to_string(problem.grid.intervals) +
         " but the basis has num_pol = " + std::to_string(num_pol));
  }
  if (!(problem.grid.delta_t > 0.0) || !std::isfinite(problem.grid.delta_t)) {
    fail("grid.delta_t must be finite and > 0");
  }
  if (!(problem.sphere_radius > 0.0) || !std::isfinite(problem.sphere_radius)) {
    fail("sphere_radius must be finite and > 0");
  }
  if (!(problem.terminal_weight >= 0.0) || !std::isfinite(problem.terminal_weight)) {
    fail("terminal_weight must be finite and >= 0");
  }
  const auto& limits = problem.limits;
  if (!(limits.v_max.minCoeff() > 0.0 && limits.a_max.minCoeff() > 0.0 &&
        limits.j_max.minCoeff() > 0.0)) {
    fail("every kinematic limit (v_max, a_max, j_max per axis) must be > 0");
  }
  if (!problem.p0.allFinite() || !problem.v0.allFinite() || !problem.a0.allFinite() ||
      !problem.goal.allFinite()) {
    fail("p0, v0, a0 and goal must be finite");
  }
  if (problem.position_bounds &&
      !(problem.position_bounds->min().allFinite() && problem.position_bounds->max().allFinite() &&
        !problem.position_bounds->isEmpty())) {
    fail("position_bounds must be finite with min <= max on every axis");
  }
  const int pieces = problem.basis->num_pieces();
  for (std::size_t o = 0; o < problem.obstacles.size(); ++o) {
    if (problem.obstacles[o].size() != static_cast<std::size_t>(pieces)) {
      fail("obstacle " + std::to_string(o) + " has " + std::to_string(problem.obstacles[o].size()) +
           " interval hulls, expected the basis's " + std::to_string(pieces) + " pieces");
    }
    for (std::size_t j = 0; j < problem.obstacles[o].size(); ++j) {
      const Eigen::Matrix3Xd& hull = problem.obstacles[o][j];
      if (hull.cols() == 0 || !hull.allFinite()) {
        fail("hull " + pair_name(o, j) + " must have at least one vertex, all finite");
      }
    }
  }
}

}  // namespace

Vec3 AffinePoint::at(const Eigen::VectorXd& x) const {
  Vec3 point = constant;
  for (Eigen::Index b = 0; b < weights.size(); ++b) point += weights[b] * x.segment<3>(3 * b);
  return point;
}

void AffinePoint::add_gradient(const Vec3& direction, double scale,
                               Eigen::Ref<Eigen::VectorXd> gradient) const {
  for (Eigen::Index b = 0; b < weights.size(); ++b) {
    gradient.segment<3>(3 * b) += (scale * weights[b]) * direction;
  }
}

double Violation::max() const { return std::max({planes, sphere, bounds, kinematics, fixed}); }

SplineModel::SplineModel(const SplineProblem& problem) : problem_(&problem) {
  check_problem(problem);
  const planners::SplineBasis& basis = *problem.basis;
  num_segments_ = basis.num_pol();
  num_intervals_ = basis.num_pieces();
  num_free_points_ = num_segments_ - 2;
  const double dt = problem.grid.delta_t;
  const auto initial = planners::initial_control_points(problem.p0, problem.v0, problem.a0, dt);
  fixed_points_.assign(initial.begin(), initial.end());

  const int n = num_variables();
  hessian_ = Eigen::MatrixXd::Zero(n, n);
  linear_ = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < num_segments_; ++j) add_cost_term(combine(j, basis.jerk(j)), 1.0);
  AffinePoint terminal;
  terminal.constant = -problem.goal;
  terminal.weights = Eigen::VectorXd::Unit(num_free_points_, num_free_points_ - 1);
  add_cost_term(terminal, problem.terminal_weight);

  std::vector<Eigen::VectorXd> rows;
  std::vector<double> bounds;
  const auto& limits = problem.limits;
  for (int c = 0; c < num_intervals_; ++c) {
    const Eigen::Matrix4d& position = basis.piece_vertices(c, problem.hull_basis);
    for (int k = 0; k < 4; ++k) {
      vertices_.push_back(combine(basis.segment_of_piece(c), position.col(k)));
      sphere_.push_back(sphere_constraint(vertices_.back()));
    }
  }
  for (int j = 0; j < num_segments_; ++j) {
    const Eigen::Matrix<double, 4, 3>& velocity = basis.velocity_vertices(j, problem.hull_basis);
    for (int k = 0; k < 3; ++k) {
      add_box_rows(combine(j, velocity.col(k) / dt), limits.v_max, rows, bounds);
    }
    const Eigen::Matrix<double, 4, 2>& acceleration = basis.acceleration_ends(j);
    for (int k = 0; k < 2; ++k) {
      add_box_rows(combine(j, acceleration.col(k) / (dt * dt)), limits.a_max, rows, bounds);
    }
    add_box_rows(combine(j, basis.jerk(j) / (dt * dt * dt)), limits.j_max, rows, bounds);
  }
  kinematic_rows_.G.resize(static_cast<Eigen::Index>(rows.size()), n);
  kinematic_rows_.h.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    kinematic_rows_.G.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
    kinematic_rows_.h[static_cast<Eigen::Index>(r)] = bounds[r];
  }
  set_position_bounds();
}

void SplineModel::set_position_bounds() {
  const int n = num_variables();
  lower_ = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  upper_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  bound_rows_.G.resize(0, n);
  bound_rows_.h.resize(0);
  if (!problem_->position_bounds) return;
  for (int b = 0; b < num_free_points_; ++b) {
    lower_.segment<3>(3 * b) = problem_->position_bounds->min();
    upper_.segment<3>(3 * b) = problem_->position_bounds->max();
  }
  bound_rows_.G.resize(2 * n, n);
  bound_rows_.G << Eigen::MatrixXd::Identity(n, n), -Eigen::MatrixXd::Identity(n, n);
  bound_rows_.h.resize(2 * n);
  bound_rows_.h << upper_, -lower_;
}

AffinePoint SplineModel::combine(int segment, const Eigen::Vector4d& window_weights) const {
  AffinePoint point;
  point.weights = Eigen::VectorXd::Zero(num_free_points_);
  const double negligible = kNegligibleWeight * window_weights.cwiseAbs().maxCoeff();
  for (int k = 0; k < 4; ++k) {
    const double w = window_weights[k];
    if (std::abs(w) <= negligible) continue;
    const int index = segment + k;
    if (index < 3) {
      point.constant += w * fixed_points_[static_cast<std::size_t>(index)];
    } else {
      point.weights[std::min(index - 3, num_free_points_ - 1)] += w;
    }
  }
  return point;
}

void SplineModel::add_cost_term(const AffinePoint& term, double weight) {
  // |c + sum_b w_b x_b|^2: Hessian block (b, b') = 2 w_b w_b' I, gradient block b = 2 w_b c.
  for (int b = 0; b < num_free_points_; ++b) {
    for (int b2 = 0; b2 < num_free_points_; ++b2) {
      hessian_.block<3, 3>(3 * b, 3 * b2).diagonal().array() +=
          2.0 * weight * term.weights[b] * term.weights[b2];
    }
    linear_.segment<3>(3 * b) += 2.0 * weight * term.weights[b] * term.constant;
  }
  constant_ += weight * term.constant.squaredNorm();
}

QuadraticConstraint SplineModel::sphere_constraint(const AffinePoint& vertex) const {
  // (|a + B x|^2 - R^2) / (2R) with a = constant - p0 and B x = sum_b w_b x_b.
  const double radius = problem_->sphere_radius;
  const Vec3 a = vertex.constant - problem_->p0;
  QuadraticConstraint constraint;
  constraint.P = Eigen::MatrixXd::Zero(num_variables(), num_variables());
  constraint.q = Eigen::VectorXd::Zero(num_variables());
  for (int b = 0; b < num_free_points_; ++b) {
    for (int b2 = 0; b2 < num_free_points_; ++b2) {
      constraint.P.block<3, 3>(3 * b, 3 * b2).diagonal().array() =
          vertex.weights[b] * vertex.weights[b2] / radius;
    }
  }
  vertex.add_gradient(a, 1.0 / radius, constraint.q);
  constraint.r = (a.squaredNorm() - radius * radius) / (2.0 * radius);
  return constraint;
}

void SplineModel::add_box_rows(const AffinePoint& point, const Vec3& limit,
                               std::vector<Eigen::VectorXd>& rows, std::vector<double>& bounds) {
  const bool depends_on_x = point.weights.cwiseAbs().maxCoeff() > 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (!depends_on_x) {
      fixed_violation_ = std::max(fixed_violation_, std::abs(point.constant[axis]) - limit[axis]);
      continue;
    }
    for (const double sign : {1.0, -1.0}) {
      Eigen::VectorXd row = Eigen::VectorXd::Zero(num_variables());
      point.add_gradient(sign * Vec3::Unit(axis), 1.0, row);
      rows.push_back(std::move(row));
      bounds.push_back(limit[axis] - sign * point.constant[axis]);
    }
  }
}

Eigen::VectorXd SplineModel::free_variables(const planners::ControlPoints& control_points) const {
  if (control_points.cols() != num_segments_ + 3) {
    throw std::invalid_argument(
        "SplineModel: " + std::to_string(control_points.cols()) +
        " control points, expected num_pol + 3 = " + std::to_string(num_segments_ + 3));
  }
  Eigen::VectorXd x(num_variables());
  for (int b = 0; b < num_free_points_; ++b) x.segment<3>(3 * b) = control_points.col(3 + b);
  return x;
}

planners::ControlPoints SplineModel::control_points(const Eigen::VectorXd& x) const {
  planners::ControlPoints points(3, num_segments_ + 3);
  for (int i = 0; i < 3; ++i) points.col(i) = fixed_points_[static_cast<std::size_t>(i)];
  for (int b = 0; b < num_free_points_; ++b) points.col(3 + b) = x.segment<3>(3 * b);
  points.col(num_segments_ + 1) = points.col(num_segments_);
  points.col(num_segments_ + 2) = points.col(num_segments_);
  return points;
}

double SplineModel::cost(const Eigen::VectorXd& x) const {
  return 0.5 * x.dot(hessian_ * x) + linear_.dot(x) + constant_;
}

Eigen::VectorXd SplineModel::cost_gradient(const Eigen::VectorXd& x) const {
  return hessian_ * x + linear_;
}

void SplineModel::check_planes_shape(const PlaneSet& planes) const {
  const auto& obstacles = problem_->obstacles;
  if (planes.size() != obstacles.size()) {
    throw std::invalid_argument("SplineModel: " + std::to_string(planes.size()) +
                                " plane lists for " + std::to_string(obstacles.size()) +
                                " obstacles");
  }
  for (std::size_t o = 0; o < planes.size(); ++o) {
    if (planes[o].size() != static_cast<std::size_t>(num_intervals_)) {
      throw std::invalid_argument("SplineModel: obstacle " + std::to_string(o) + " has " +
                                  std::to_string(planes[o].size()) +
                                  " planes, expected one per interval, " +
                                  std::to_string(num_intervals_));
    }
  }
}

LinearRows SplineModel::plane_rows(const PlaneSet& planes) const {
  check_planes_shape(planes);
  LinearRows rows;
  const Eigen::Index count = static_cast<Eigen::Index>(4 * planes.size()) * num_intervals_;
  rows.G = Eigen::MatrixXd::Zero(count, num_variables());
  rows.h.resize(count);
  Eigen::Index r = 0;
  for (std::size_t o = 0; o < planes.size(); ++o) {
    for (int j = 0; j < num_intervals_; ++j) {
      const Plane& plane = planes[o][static_cast<std::size_t>(j)];
      const double length = plane.normal.norm();
      if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(plane.offset)) {
        throw std::invalid_argument("SplineModel: plane " + pair_name(o, j) +
                                    " needs a finite, non-zero normal and a finite offset");
      }
      const Vec3 unit = plane.normal / length;
      for (int k = 0; k < 4; ++k, ++r) {
        const AffinePoint& v = vertex(j, k);
        Eigen::VectorXd row = Eigen::VectorXd::Zero(num_variables());
        v.add_gradient(unit, 1.0, row);
        rows.G.row(r) = row.transpose();
        rows.h[r] = (-1.0 - plane.offset) / length - unit.dot(v.constant);
      }
    }
  }
  return rows;
}

Violation SplineModel::violation_without_planes(const Eigen::VectorXd& x) const {
  Violation result;
  result.fixed = std::max(0.0, fixed_violation_);
  if (kinematic_rows_.size() > 0) {
    result.kinematics = std::max(0.0, (kinematic_rows_.G * x - kinematic_rows_.h).maxCoeff());
  }
  for (const AffinePoint& v : vertices_) {
    result.sphere =
        std::max(result.sphere, (v.at(x) - problem_->p0).norm() - problem_->sphere_radius);
  }
  if (bound_rows_.size() > 0) {
    result.bounds = std::max(0.0, (bound_rows_.G * x - bound_rows_.h).maxCoeff());
  }
  return result;
}

Violation SplineModel::violation(const Eigen::VectorXd& x, const PlaneSet& planes) const {
  check_planes_shape(planes);
  Violation result = violation_without_planes(x);
  for (std::size_t o = 0; o < planes.size(); ++o) {
    for (int j = 0; j < num_intervals_; ++j) {
      const Plane& plane = planes[o][static_cast<std::size_t>(j)];
      for (int k = 0; k < 4; ++k) {
        result.planes = std::max(result.planes, plane.value(vertex(j, k).at(x)) + 1.0);
      }
      const Eigen::Matrix3Xd& hull = problem_->obstacles[o][static_cast<std::size_t>(j)];
      const double lowest = (plane.normal.transpose() * hull).minCoeff() + plane.offset;
      result.planes = std::max(result.planes, 1.0 - lowest);
    }
  }
  return result;
}

double SplineModel::support(const Vec3& unit_normal, int obstacle, int interval) const {
  const Eigen::Matrix3Xd& hull =
      problem_->obstacles[static_cast<std::size_t>(obstacle)][static_cast<std::size_t>(interval)];
  return (unit_normal.transpose() * hull).minCoeff();
}

double SplineModel::gap_along(const Vec3& unit_normal, int obstacle, int interval,
                              const Eigen::VectorXd& x) const {
  double own = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) own = std::max(own, unit_normal.dot(vertex(interval, k).at(x)));
  return support(unit_normal, obstacle, interval) - own;
}

std::optional<Plane> SplineModel::plane_along(const Vec3& direction, int obstacle, int interval,
                                              const Eigen::VectorXd& x) const {
  const double length = direction.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  const Vec3 unit = direction / length;
  const double gap = gap_along(unit, obstacle, interval, x);
  if (!(gap > 0.0) || !std::isfinite(gap)) return std::nullopt;
  const double scale = 2.0 / gap;
  Plane plane;
  plane.normal = scale * unit;
  plane.offset = 1.0 - scale * support(unit, obstacle, interval);
  return plane;
}

std::string pair_name(std::size_t obstacle, std::size_t interval) {
  return "(obstacle " + std::to_string(obstacle) + ", interval " + std::to_string(interval) + ")";
}

}  // namespace foresight::mader
