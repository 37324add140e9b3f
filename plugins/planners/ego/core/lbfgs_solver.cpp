#include "lbfgs_solver.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <vector>

namespace foresight::ego {
namespace {

constexpr int kFixedStartPoints = 3;

/// Free variables x <-> control points: x holds q_3 .. q_{N-2} (free end) or q_3 .. q_{N-3}
/// (fixed end) column by column.
class FreePointsFunction final : public ceres::FirstOrderFunction {
 public:
  FreePointsFunction(const SplineCost& cost, const CostWeights& weights, EndCondition end, const ControlPoints& start)
      : cost_(cost), weights_(weights), end_(end), q_(start), gradient_(3, start.cols()) {}

  int NumParameters() const override { return static_cast<int>(3 * free_count()); }

  bool Evaluate(const double* x, double* value, double* gradient) const override {
    fill(x, q_);
    if (gradient == nullptr) {
      *value = cost_.weighted(weights_, q_, nullptr);
      return true;
    }
    gradient_.setZero();
    *value = cost_.weighted(weights_, q_, &gradient_);
    const Eigen::Index last = q_.cols() - 1;
    Eigen::Map<Eigen::Matrix3Xd> g(gradient, 3, free_count());
    g = gradient_.middleCols(kFixedStartPoints, free_count());
    if (end_ == EndCondition::free) g.col(free_count() - 1) += gradient_.col(last - 1) + gradient_.col(last);
    return true;
  }

  /// q with its free points from x and the end copies updated.
  void fill(const double* x, ControlPoints& q) const {
    const Eigen::Index last = q.cols() - 1;
    q.middleCols(kFixedStartPoints, free_count()) = Eigen::Map<const Eigen::Matrix3Xd>(x, 3, free_count());
    if (end_ == EndCondition::fixed) return;
    q.col(last - 1) = q.col(last - 2);
    q.col(last) = q.col(last - 2);
  }

  Eigen::Index free_count() const {
    return q_.cols() - kFixedStartPoints - (end_ == EndCondition::free ? 2 : 3);
  }

 private:
  const SplineCost& cost_;
  const CostWeights& weights_;
  EndCondition end_;
  // Scratch for one evaluation; Ceres' Evaluate is const and single-threaded here.
  mutable ControlPoints q_;
  mutable ControlPoints gradient_;
};

/// EGO's stop: |g| <= tolerance * max(1, |x|), with x read from the solver's state.
class RelativeGradientStop final : public ceres::IterationCallback {
 public:
  RelativeGradientStop(const std::vector<double>& x, double tolerance) : x_(x), tolerance_(tolerance) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    const double x_norm = Eigen::Map<const Eigen::VectorXd>(x_.data(), static_cast<Eigen::Index>(x_.size())).norm();
    return summary.gradient_norm <= tolerance_ * std::max(1.0, x_norm) ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                                                       : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::vector<double>& x_;
  double tolerance_;
};

}  // namespace

SolveSummary minimise_free_points(const SplineCost& cost, const CostWeights& weights, EndCondition end,
                                  ControlPoints& q, const SolverSettings& settings) {
  auto* function = new FreePointsFunction(cost, weights, end, q);
  const Eigen::Index free_count = function->free_count();
  std::vector<double> x(static_cast<std::size_t>(3 * free_count));
  Eigen::Map<Eigen::Matrix3Xd>(x.data(), 3, free_count) = q.middleCols(kFixedStartPoints, free_count);
  const ceres::GradientProblem problem(function);  // takes ownership

  RelativeGradientStop stop(x, settings.gradient_tolerance);
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_lbfgs_rank = settings.memory;
  options.max_num_iterations = settings.max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.update_state_every_iteration = true;
  options.callbacks.push_back(&stop);

  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, x.data(), &summary);

  SolveSummary result;
  result.usable = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.evaluations = summary.num_cost_evaluations + summary.num_gradient_evaluations;
  result.cost = summary.final_cost;
  if (result.usable) function->fill(x.data(), q);
  return result;
}

}  // namespace foresight::ego
