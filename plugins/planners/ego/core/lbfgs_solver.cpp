#include "lbfgs_solver.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <vector>

namespace foresight::ego {
namespace {

constexpr int kFixedStartPoints = 3;

/// The free points as a free_count x 3 matrix (one row per point: the layout the triangular
/// solves below want) and back: q_3 .. q_{N-2} (free end) or q_3 .. q_{N-3} (fixed end).
Eigen::Index free_count(const ControlPoints& q, EndCondition end) {
  return q.cols() - kFixedStartPoints - (end == EndCondition::free ? 2 : 3);
}

/// The curvature of the quadratic terms (smoothness, and the terminal pull on a free end) in the
/// free points, the same on every axis: d^2/dx^2 of their weighted sum, halved.
Eigen::MatrixXd quadratic_curvature(const SplineCost& cost, const CostWeights& weights,
                                    EndCondition end, Eigen::Index free) {
  // Which free point moves control point c (a free end moves the last three together).
  const auto free_index = [&](int c) -> Eigen::Index {
    const Eigen::Index i = c - kFixedStartPoints;
    if (i < 0) return -1;
    if (i < free) return i;
    return end == EndCondition::free ? free - 1 : -1;
  };
  Eigen::MatrixXd curvature = Eigen::MatrixXd::Zero(free, free);
  for (int j = 0; j < cost.basis->num_pol(); ++j) {
    Eigen::VectorXd row = Eigen::VectorXd::Zero(free);  // d(jerk_j)/dx on one axis
    for (int k = 0; k < 4; ++k)
      if (const Eigen::Index i = free_index(j + k); i >= 0) row(i) += cost.basis->jerk(j)(k);
    curvature += weights.smoothness * row * row.transpose();
  }
  if (end == EndCondition::free) curvature(free - 1, free - 1) += weights.terminal;
  return curvature;
}

/// The optimiser works on y with x = L^-T y, where L L^T is the curvature of the quadratic terms:
/// in y the jerk and terminal terms are |y|^2, perfectly conditioned, where in x the jerk's
/// curvature spans several orders of magnitude and L-BFGS needs many iterations to learn it.
class Preconditioner {
 public:
  explicit Preconditioner(const Eigen::MatrixXd& curvature) : factor_(curvature) {}

  bool valid() const { return factor_.info() == Eigen::Success; }
  /// x (free x 3) from y (free x 3).
  void to_x(const Eigen::Ref<const Eigen::MatrixX3d>& y, Eigen::Ref<Eigen::MatrixX3d> x) const {
    x = factor_.matrixU().solve(y);
  }
  /// y from x: L^T x.
  Eigen::MatrixX3d to_y(const Eigen::MatrixX3d& x) const { return factor_.matrixU() * x; }
  /// d/dy = L^-1 d/dx.
  void gradient_to_y(Eigen::Ref<Eigen::MatrixX3d> gradient) const {
    factor_.matrixL().solveInPlace(gradient);
  }

 private:
  Eigen::LLT<Eigen::MatrixXd> factor_;
};

/// The cost over y, with EGO's stop test measured in x: every evaluation with a gradient records
/// y, |d/dx| and |x|, which the stop test reads when the solver's point is the one recorded.
class FreePointsFunction final : public ceres::FirstOrderFunction {
 public:
  FreePointsFunction(const SplineCost& cost, const CostWeights& weights, EndCondition end,
                     const ControlPoints& start, const Preconditioner& preconditioner)
      : cost_(cost),
        weights_(weights),
        end_(end),
        preconditioner_(preconditioner),
        q_(start),
        gradient_(3, start.cols()),
        free_(free_count(start, end)),
        x_(free_, 3),
        recorded_y_(free_, 3) {}

  int NumParameters() const override { return static_cast<int>(3 * free_); }

  bool Evaluate(const double* y, double* value, double* gradient) const override {
    fill(y, q_);
    if (gradient == nullptr) {
      *value = cost_.weighted(weights_, q_, nullptr);
      return true;
    }
    gradient_.setZero();
    *value = cost_.weighted(weights_, q_, &gradient_);
    const Eigen::Index last = q_.cols() - 1;
    Eigen::Map<Eigen::MatrixX3d> g(gradient, free_, 3);
    g = gradient_.middleCols(kFixedStartPoints, free_).transpose();
    if (end_ == EndCondition::free)
      g.row(free_ - 1) += (gradient_.col(last - 1) + gradient_.col(last)).transpose();
    recorded_y_ = Eigen::Map<const Eigen::MatrixX3d>(y, free_, 3);
    recorded_gradient_norm_ = g.norm();
    recorded_x_norm_ = x_.norm();
    preconditioner_.gradient_to_y(g);
    return true;
  }

  /// q with its free points from y and the end copies updated.
  void fill(const double* y, ControlPoints& q) const {
    preconditioner_.to_x(Eigen::Map<const Eigen::MatrixX3d>(y, free_, 3), x_);
    const Eigen::Index last = q.cols() - 1;
    q.middleCols(kFixedStartPoints, free_) = x_.transpose();
    if (end_ == EndCondition::fixed) return;
    q.col(last - 1) = q.col(last - 2);
    q.col(last) = q.col(last - 2);
  }

  /// EGO's test |d/dx| <= tolerance * max(1, |x|) at y, when y is the last point evaluated with a
  /// gradient (the line search's accepted point); false otherwise.
  bool converged_at(const double* y, double tolerance) const {
    if (recorded_y_ != Eigen::Map<const Eigen::MatrixX3d>(y, free_, 3)) return false;
    return recorded_gradient_norm_ <= tolerance * std::max(1.0, recorded_x_norm_);
  }

 private:
  const SplineCost& cost_;
  const CostWeights& weights_;
  EndCondition end_;
  const Preconditioner& preconditioner_;
  // Scratch for one evaluation; Ceres' Evaluate is const and single-threaded here.
  mutable ControlPoints q_;
  mutable ControlPoints gradient_;
  Eigen::Index free_;
  mutable Eigen::MatrixX3d x_;
  mutable Eigen::MatrixX3d recorded_y_;
  mutable double recorded_gradient_norm_ = 0.0;
  mutable double recorded_x_norm_ = 0.0;
};

/// EGO's stop, read from the solver's state.
class RelativeGradientStop final : public ceres::IterationCallback {
 public:
  RelativeGradientStop(const FreePointsFunction& function, const std::vector<double>& y,
                       double tolerance)
      : function_(function), y_(y), tolerance_(tolerance) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return function_.converged_at(y_.data(), tolerance_) ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                                         : ceres::SOLVER_CONTINUE;
  }

 private:
  const FreePointsFunction& function_;
  const std::vector<double>& y_;
  double tolerance_;
};

}  // namespace

SolveSummary minimise_free_points(const SplineCost& cost, const CostWeights& weights,
                                  EndCondition end, ControlPoints& q,
                                  const SolverSettings& settings) {
  const Eigen::Index free = free_count(q, end);
  const Preconditioner preconditioner(quadratic_curvature(cost, weights, end, free));
  SolveSummary result;
  if (!preconditioner.valid())
    return result;  // the jerk curvature is positive definite for >= 1 free point
  auto* function = new FreePointsFunction(cost, weights, end, q, preconditioner);
  std::vector<double> y(static_cast<std::size_t>(3 * free));
  Eigen::Map<Eigen::MatrixX3d>(y.data(), free, 3) =
      preconditioner.to_y(q.middleCols(kFixedStartPoints, free).transpose());
  const ceres::GradientProblem problem(function);  // takes ownership

  RelativeGradientStop stop(*function, y, settings.gradient_tolerance);
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_lbfgs_rank = settings.memory;
  options.max_num_iterations = settings.max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.update_state_every_iteration = true;
  options.callbacks.push_back(&stop);

  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, y.data(), &summary);

  result.usable = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.evaluations = summary.num_cost_evaluations + summary.num_gradient_evaluations;
  result.cost = summary.final_cost;
  if (result.usable) function->fill(y.data(), q);
  return result;
}

}  // namespace foresight::ego
