#include "optimization/joint_problem.hpp"

#include <limits>

namespace foresight::mader {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<double> with_unbounded_planes(const Eigen::VectorXd& x_bounds, int num_variables,
                                          double plane_bound) {
  std::vector<double> bounds(static_cast<std::size_t>(num_variables), plane_bound);
  Eigen::Map<Eigen::VectorXd>(bounds.data(), x_bounds.size()) = x_bounds;
  return bounds;
}

}  // namespace

JointProblem::JointProblem(const SplineModel& model)
    : model_(model),
      num_x_(model.num_variables()),
      num_pairs_(static_cast<int>(model.problem().obstacles.size()) * model.num_intervals()) {
  Eigen::Index count =
      model.kinematic_rows().size() + static_cast<Eigen::Index>(model.sphere_constraints().size());
  for (const IntervalHulls& hulls : model.problem().obstacles) {
    for (const Eigen::Matrix3Xd& hull : hulls) count += 4 + hull.cols();
  }
  num_constraints_ = static_cast<int>(count);
}

std::vector<double> JointProblem::pack(const Eigen::VectorXd& x, const PlaneSet& planes) const {
  model_.check_planes_shape(planes);
  std::vector<double> y(static_cast<std::size_t>(num_variables()));
  Eigen::Map<Eigen::VectorXd>(y.data(), num_x_) = x;
  for (std::size_t o = 0; o < planes.size(); ++o) {
    for (std::size_t j = 0; j < planes[o].size(); ++j) {
      const auto p = static_cast<int>(o) * model_.num_intervals() + static_cast<int>(j);
      Eigen::Map<Vec3>(y.data() + num_x_ + 3 * p) = planes[o][j].normal;
      y[static_cast<std::size_t>(num_x_ + 3 * num_pairs_ + p)] = planes[o][j].offset;
    }
  }
  return y;
}

std::vector<double> JointProblem::lower_bounds() const {
  return with_unbounded_planes(model_.lower_bounds(), num_variables(),
                               -std::numeric_limits<double>::infinity());
}

std::vector<double> JointProblem::upper_bounds() const {
  return with_unbounded_planes(model_.upper_bounds(), num_variables(),
                               std::numeric_limits<double>::infinity());
}

Eigen::VectorXd JointProblem::free_variables(const double* y) const {
  return Eigen::Map<const Eigen::VectorXd>(y, num_x_);
}

PlaneSet JointProblem::planes(const double* y) const {
  PlaneSet planes(model_.problem().obstacles.size());
  for (std::size_t o = 0; o < planes.size(); ++o) {
    for (int j = 0; j < model_.num_intervals(); ++j) {
      const int p = static_cast<int>(o) * model_.num_intervals() + j;
      Plane plane;
      plane.normal = Eigen::Map<const Vec3>(y + num_x_ + 3 * p);
      plane.offset = y[num_x_ + 3 * num_pairs_ + p];
      planes[o].push_back(plane);
    }
  }
  return planes;
}

double JointProblem::cost(const double* y, double* gradient) const {
  const Eigen::Map<const Eigen::VectorXd> x(y, num_x_);
  if (gradient != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(gradient, num_variables());
    g.head(num_x_) = model_.cost_hessian() * x + model_.cost_linear();
    g.tail(4 * num_pairs_).setZero();
  }
  return 0.5 * x.dot(model_.cost_hessian() * x) + model_.cost_linear().dot(x) +
         model_.cost_constant();
}

void JointProblem::constraints(const double* y, double* values, double* jacobian) const {
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(y, num_x_);
  Eigen::Map<Eigen::VectorXd> c(values, num_constraints_);
  Eigen::Map<RowMajorMatrix> J(jacobian, jacobian != nullptr ? num_constraints_ : 0,
                               num_variables());
  if (jacobian != nullptr) J.setZero();

  const LinearRows& rows = model_.kinematic_rows();
  Eigen::Index r = rows.size();
  c.head(r) = rows.G * x - rows.h;
  if (jacobian != nullptr) J.topLeftCorner(r, num_x_) = rows.G;
  for (const QuadraticConstraint& sphere : model_.sphere_constraints()) {
    c[r] = sphere.value(x);
    if (jacobian != nullptr) J.row(r).head(num_x_) = sphere.gradient(x).transpose();
    ++r;
  }

  const auto& obstacles = model_.problem().obstacles;
  Eigen::VectorXd gradient(num_x_);
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    for (int j = 0; j < model_.num_intervals(); ++j) {
      const int p = static_cast<int>(o) * model_.num_intervals() + j;
      const Eigen::Map<const Vec3> n(y + num_x_ + 3 * p);
      const double d = y[num_x_ + 3 * num_pairs_ + p];
      const int normal_column = num_x_ + 3 * p;
      const int offset_column = num_x_ + 3 * num_pairs_ + p;
      for (int k = 0; k < 4; ++k, ++r) {
        const AffinePoint& vertex = model_.vertex(j, k);
        const Vec3 q = vertex.at(x);
        c[r] = n.dot(q) + d + 1.0;
        if (jacobian == nullptr) continue;
        gradient.setZero();
        vertex.add_gradient(n, 1.0, gradient);
        J.row(r).head(num_x_) = gradient.transpose();
        J.row(r).segment<3>(normal_column) = q.transpose();
        J(r, offset_column) = 1.0;
      }
      const Eigen::Matrix3Xd& hull = obstacles[o][static_cast<std::size_t>(j)];
      for (Eigen::Index a = 0; a < hull.cols(); ++a, ++r) {
        c[r] = 1.0 - n.dot(hull.col(a)) - d;
        if (jacobian == nullptr) continue;
        J.row(r).segment<3>(normal_column) = -hull.col(a).transpose();
        J(r, offset_column) = -1.0;
      }
    }
  }
}

}  // namespace foresight::mader
