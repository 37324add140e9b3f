#include "optimization/convex_qcqp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace foresight::mader {
namespace {

/// Keeps s and z this fraction away from their boundary in every step.
constexpr double kFractionToBoundary = 0.99;

/// The largest step in (0, 1] with v + step * dv >= (1 - kFractionToBoundary) v.
double step_to_boundary(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double step = 1.0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (dv[i] < 0.0) step = std::min(step, -kFractionToBoundary * v[i] / dv[i]);
  }
  return step;
}

/// Constraint values c(x) (rows first, then the quadratic constraints) and their Jacobian, into
/// buffers allocated once: the rows' part of the Jacobian is G and is written only once.
class Constraints {
 public:
  Constraints(const ConvexQcqp& problem, Eigen::Index n)
      : problem_(problem),
        rows_(problem.rows.size()),
        count_(rows_ + static_cast<Eigen::Index>(problem.quadratic.size())),
        product_(n) {}

  Eigen::Index count() const { return count_; }

  void initialise_jacobian(Eigen::MatrixXd& jacobian) const {
    if (rows_ > 0) jacobian.topRows(rows_) = problem_.rows.G;
  }

  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) {
    if (rows_ > 0) {
      values.head(rows_).noalias() = problem_.rows.G * x;
      values.head(rows_) -= problem_.rows.h;
    }
    for (std::size_t i = 0; i < problem_.quadratic.size(); ++i) {
      const QuadraticConstraint& constraint = problem_.quadratic[i];
      const Eigen::Index r = rows_ + static_cast<Eigen::Index>(i);
      product_.noalias() = constraint.P * x;
      values[r] = 0.5 * x.dot(product_) + constraint.q.dot(x) + constraint.r;
      jacobian.row(r) = (product_ + constraint.q).transpose();
    }
  }

  /// H + sum_i z_i P_i: the Hessian of the Lagrangian.
  void lagrangian_hessian(const Eigen::VectorXd& z, Eigen::MatrixXd& hessian) const {
    hessian = problem_.H;
    for (std::size_t i = 0; i < problem_.quadratic.size(); ++i) {
      hessian += z[rows_ + static_cast<Eigen::Index>(i)] * problem_.quadratic[i].P;
    }
  }

 private:
  const ConvexQcqp& problem_;
  Eigen::Index rows_;
  Eigen::Index count_;
  Eigen::VectorXd product_;
};

QcqpSolution unconstrained(const ConvexQcqp& problem) {
  QcqpSolution solution;
  solution.x = problem.H.ldlt().solve(-problem.g);
  solution.dual_residual = (problem.H * solution.x + problem.g).lpNorm<Eigen::Infinity>();
  solution.converged = solution.x.allFinite();
  solution.iterations = 1;
  solution.message = solution.converged ? "optimal" : "the cost is unbounded below";
  return solution;
}

}  // namespace

QcqpSolution solve_qcqp(const ConvexQcqp& problem, const Eigen::VectorXd& start,
                        const Deadline& deadline, const QcqpOptions& options) {
  const Eigen::Index n = start.size();
  Constraints constraints(problem, n);
  const Eigen::Index m = constraints.count();
  if (m == 0) return unconstrained(problem);
  const Eigen::Index rows = problem.rows.size();

  // Every buffer is allocated here, none in the iterations.
  QcqpSolution solution;
  Eigen::VectorXd x = start;
  Eigen::VectorXd c(m);
  Eigen::MatrixXd J(m, n);
  constraints.initialise_jacobian(J);
  constraints.evaluate(x, c, J);
  Eigen::VectorXd s = (-c).cwiseMax(1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Ones(m);
  Eigen::MatrixXd W(n, n), K(n, n), DJ(m, n);
  Eigen::LDLT<Eigen::MatrixXd> factor(n);
  Eigen::VectorXd gradient(n), r_d(n), rhs(n), dx(n);
  Eigen::VectorXd r_p(m), r_c(m), d(m), scaled(m), dz(m), ds(m), dz_aff(m), ds_aff(m);

  // One Newton direction for the complementarity residual `complementarity` (s o z minus the
  // target), from the reduced system (W + J' D J) dx = -(r_d + J' (D r_p - complementarity / s))
  // with D = z / s; then dz = D (J dx + r_p) - complementarity / s and ds from the third row.
  auto direction = [&](const Eigen::VectorXd& complementarity) {
    scaled = d.cwiseProduct(r_p) - complementarity.cwiseQuotient(s);
    rhs = -r_d;
    rhs.noalias() -= J.transpose() * scaled;
    dx = factor.solve(rhs);
    dz.noalias() = J * dx;
    dz = d.cwiseProduct(dz + r_p) - complementarity.cwiseQuotient(s);
    ds = -(complementarity + s.cwiseProduct(dz)).cwiseQuotient(z);
  };

  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    gradient.noalias() = problem.H * x;
    gradient += problem.g;
    r_d = gradient;
    r_d.noalias() += J.transpose() * z;
    r_p = c + s;
    const double mu = s.dot(z) / static_cast<double>(m);
    solution.iterations = iteration;
    solution.primal_residual = std::max(0.0, c.maxCoeff());
    solution.dual_residual = r_d.lpNorm<Eigen::Infinity>();
    const double dual_scale = std::max(1.0, gradient.lpNorm<Eigen::Infinity>());
    if (r_p.lpNorm<Eigen::Infinity>() <= options.tolerance &&
        solution.dual_residual <= options.tolerance * dual_scale && mu <= options.tolerance) {
      solution.converged = true;
      solution.message = "optimal";
      break;
    }
    if (iteration == options.max_iterations || deadline.expired() || !x.allFinite()) {
      solution.message = !x.allFinite()       ? "the iterates diverged"
                         : deadline.expired() ? "the deadline passed"
                                              : "no convergence within the iteration limit "
                                                "(most likely infeasible)";
      break;
    }

    constraints.lagrangian_hessian(z, W);
    d = z.cwiseQuotient(s);
    DJ.noalias() = d.asDiagonal() * J;
    K = W;
    K.noalias() += J.transpose() * DJ;
    factor.compute(K);

    // Mehrotra: an affine-scaling predictor sets the centring, the corrector adds its
    // second-order term.
    r_c = s.cwiseProduct(z);
    direction(r_c);
    const double affine_step = std::min(step_to_boundary(s, ds), step_to_boundary(z, dz));
    const double mu_affine =
        (s + affine_step * ds).dot(z + affine_step * dz) / static_cast<double>(m);
    const double sigma = std::pow(mu_affine / mu, 3);
    ds_aff = ds;
    dz_aff = dz;
    r_c += ds_aff.cwiseProduct(dz_aff);
    r_c.array() -= sigma * mu;
    direction(r_c);

    const double step = std::min(step_to_boundary(s, ds), step_to_boundary(z, dz));
    x += step * dx;
    s += step * ds;
    z += step * dz;
    constraints.evaluate(x, c, J);
  }
  solution.x = x;
  solution.row_multipliers = z.head(rows);
  solution.quadratic_multipliers = z.tail(m - rows);
  return solution;
}

}  // namespace foresight::mader
