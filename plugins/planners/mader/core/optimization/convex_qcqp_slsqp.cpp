#include <algorithm>
#include <exception>
#include <nlopt.hpp>
#include <vector>

#include "optimization/convex_qcqp.hpp"

namespace foresight::mader {
namespace {

struct SlsqpData {
  const ConvexQcqp* problem;
  Eigen::Index n;
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  const ConvexQcqp& problem = *static_cast<SlsqpData*>(data)->problem;
  const Eigen::Map<const Eigen::VectorXd> point(x, n);
  if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = problem.H * point + problem.g;
  return problem.objective(point);
}

void constraints(unsigned m, double* values, unsigned n, const double* x, double* gradient,
                 void* data) {
  const ConvexQcqp& problem = *static_cast<SlsqpData*>(data)->problem;
  const Eigen::Map<const Eigen::VectorXd> point(x, n);
  const Eigen::Index rows = problem.rows.size();
  Eigen::Map<Eigen::VectorXd> c(values, m);
  c.head(rows) = problem.rows.G * point - problem.rows.h;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor> jacobian(gradient, gradient != nullptr ? m : 0, n);
  if (gradient != nullptr) jacobian.topRows(rows) = problem.rows.G;
  for (std::size_t i = 0; i < problem.quadratic.size(); ++i) {
    const Eigen::Index r = rows + static_cast<Eigen::Index>(i);
    c[r] = problem.quadratic[i].value(point);
    if (gradient != nullptr) jacobian.row(r) = problem.quadratic[i].gradient(point).transpose();
  }
}

double max_violation(const ConvexQcqp& problem, const Eigen::VectorXd& x) {
  double worst = 0.0;
  if (problem.rows.size() > 0) worst = (problem.rows.G * x - problem.rows.h).maxCoeff();
  for (const QuadraticConstraint& constraint : problem.quadratic) {
    worst = std::max(worst, constraint.value(x));
  }
  return std::max(0.0, worst);
}

}  // namespace

QcqpSolution solve_qcqp_slsqp(const ConvexQcqp& problem, const Eigen::VectorXd& start,
                              const Deadline& deadline, const QcqpOptions& options) {
  const auto n = static_cast<unsigned>(start.size());
  const auto m =
      static_cast<unsigned>(problem.rows.size()) + static_cast<unsigned>(problem.quadratic.size());
  SlsqpData data{&problem, start.size()};
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  opt.set_min_objective(objective, &data);
  if (m > 0) {
    opt.add_inequality_mconstraint(constraints, &data, std::vector<double>(m, options.tolerance));
  }
  opt.set_ftol_rel(1e-15);
  opt.set_xtol_rel(1e-12);
  opt.set_maxeval(50 * options.max_iterations);
  const double remaining = deadline.remaining_seconds();
  if (remaining < 1e9) opt.set_maxtime(std::max(remaining, 1e-6));

  QcqpSolution solution;
  std::vector<double> x(start.data(), start.data() + start.size());
  double value = 0.0;
  try {
    const nlopt::result result = opt.optimize(x, value);
    solution.message =
        "NLopt: " + std::string(nlopt_result_to_string(static_cast<nlopt_result>(result)));
    solution.converged =
        result == nlopt::FTOL_REACHED || result == nlopt::XTOL_REACHED || result == nlopt::SUCCESS;
  } catch (const std::exception& error) {
    solution.message = std::string("NLopt: ") + error.what();
  }
  solution.x = Eigen::Map<const Eigen::VectorXd>(x.data(), start.size());
  solution.iterations = opt.get_numevals();
  solution.primal_residual = max_violation(problem, solution.x);
  solution.converged = solution.converged && solution.primal_residual <= options.tolerance;
  return solution;
}

}  // namespace foresight::mader
