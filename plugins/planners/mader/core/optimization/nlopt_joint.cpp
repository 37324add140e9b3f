#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimization/joint_problem.hpp"
#include "optimization/optimizer.hpp"
#include "separation/separator.hpp"

namespace foresight::mader {
namespace {

struct NamedAlgorithm {
  const char* name;
  nlopt::algorithm algorithm;
};

// The local methods AUGLAG can run its unconstrained subproblems with (MADER's list).
constexpr NamedAlgorithm kLocalAlgorithms[] = {
    {"LD_MMA", nlopt::LD_MMA},
    {"LD_CCSAQ", nlopt::LD_CCSAQ},
    {"LD_SLSQP", nlopt::LD_SLSQP},
    {"LD_LBFGS", nlopt::LD_LBFGS},
    {"LD_TNEWTON", nlopt::LD_TNEWTON},
    {"LD_TNEWTON_PRECOND", nlopt::LD_TNEWTON_PRECOND},
    {"LD_TNEWTON_RESTART", nlopt::LD_TNEWTON_RESTART},
    {"LD_TNEWTON_PRECOND_RESTART", nlopt::LD_TNEWTON_PRECOND_RESTART},
    {"LD_VAR1", nlopt::LD_VAR1},
    {"LD_VAR2", nlopt::LD_VAR2},
    {"LN_COBYLA", nlopt::LN_COBYLA},
    {"LN_BOBYQA", nlopt::LN_BOBYQA},
    {"LN_NEWUOA", nlopt::LN_NEWUOA},
    {"LN_NEWUOA_BOUND", nlopt::LN_NEWUOA_BOUND},
    {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
    {"LN_SBPLX", nlopt::LN_SBPLX},
    {"LN_PRAXIS", nlopt::LN_PRAXIS},
};

nlopt::algorithm local_algorithm(const std::string& name) {
  std::string choices;
  for (const NamedAlgorithm& entry : kLocalAlgorithms) {
    if (name == entry.name) return entry.algorithm;
    choices += choices.empty() ? "" : ", ";
    choices += entry.name;
  }
  throw std::invalid_argument("nlopt_joint: unknown local algorithm '" + name +
                              "'; choose one of " + choices);
}

void check_options(const NloptJointOptions& options) {
  auto positive = [](double value, const char* what) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("nlopt_joint: ") + what + " must be finite and > 0");
    }
  };
  positive(options.xtol_rel, "xtol_rel");
  positive(options.ftol_rel, "ftol_rel");
  positive(options.constraint_tolerance, "constraint_tolerance");
  if (options.max_evaluations < 0) {
    throw std::invalid_argument("nlopt_joint: max_evaluations must be >= 0 (0: no limit)");
  }
}

bool usable(const Plane& plane) {
  return plane.normal.allFinite() && std::isfinite(plane.offset) && plane.normal.norm() > 0.0;
}

/// A plane with n . a + d = 1 at the hull's centroid and -1 at the own vertices' centroid: a
/// start for pairs no plane separates yet.
Plane centroid_plane(const Eigen::Matrix3Xd& hull, const Eigen::Matrix<double, 3, 4>& own) {
  const Vec3 obstacle_centre = hull.rowwise().mean();
  const Vec3 own_centre = own.rowwise().mean();
  Vec3 direction = obstacle_centre - own_centre;
  if (!(direction.norm() > 1e-9)) direction = Vec3::UnitX();
  Plane plane;
  plane.normal = 2.0 * direction / direction.squaredNorm();
  plane.offset = -plane.normal.dot(0.5 * (obstacle_centre + own_centre));
  return plane;
}

/// The guess's planes where it has usable ones, else the Separator's between the guess's vertices
/// and the hull, else the centroid plane.
PlaneSet start_planes(const SplineModel& model, const SplineSolution& guess,
                      const Eigen::VectorXd& x) {
  const auto& obstacles = model.problem().obstacles;
  const bool guess_has_planes =
      guess.planes.size() == obstacles.size() &&
      std::all_of(guess.planes.begin(), guess.planes.end(), [&](const std::vector<Plane>& row) {
        return row.size() == static_cast<std::size_t>(model.num_intervals());
      });
  Separator separator;
  PlaneSet planes(obstacles.size());
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    for (int j = 0; j < model.num_intervals(); ++j) {
      const auto jj = static_cast<std::size_t>(j);
      if (guess_has_planes && usable(guess.planes[o][jj])) {
        planes[o].push_back(guess.planes[o][jj]);
        continue;
      }
      Eigen::Matrix<double, 3, 4> own;
      for (int k = 0; k < 4; ++k) own.col(k) = model.vertex(j, k).at(x);
      const std::optional<Plane> separating = separator.separate(obstacles[o][jj], own);
      planes[o].push_back(separating ? *separating : centroid_plane(obstacles[o][jj], own));
    }
  }
  return planes;
}

/// Sees every point NLopt evaluates the constraints at and keeps the cheapest feasible one.
class BestFeasible {
 public:
  BestFeasible(const JointProblem& joint, double tolerance, const Deadline& deadline)
      : joint_(joint),
        tolerance_(tolerance),
        deadline_(deadline),
        values_(static_cast<std::size_t>(joint.num_constraints())) {}

  void observe(const double* y, const double* values) {
    const int m = joint_.num_constraints();
    const double violation = m > 0 ? *std::max_element(values, values + m) : 0.0;
    if (!(violation <= tolerance_)) return;
    const double cost = joint_.cost(y, nullptr);
    if (cost < cost_) {
      cost_ = cost;
      best_.assign(y, y + joint_.num_variables());
    }
  }
  void observe(const double* y) {
    joint_.constraints(y, values_.data(), nullptr);
    observe(y, values_.data());
  }

  const JointProblem& joint() const { return joint_; }
  const Deadline& deadline() const { return deadline_; }
  bool found() const { return !best_.empty(); }
  const std::vector<double>& best() const { return best_; }
  double cost() const { return cost_; }
  int evaluations = 0;

 private:
  const JointProblem& joint_;
  double tolerance_;
  const Deadline& deadline_;
  std::vector<double> values_;
  std::vector<double> best_;
  double cost_ = std::numeric_limits<double>::infinity();
};

double joint_objective(unsigned /*n*/, const double* y, double* gradient, void* data) {
  auto& tracker = *static_cast<BestFeasible*>(data);
  ++tracker.evaluations;
  if (tracker.deadline().expired()) throw nlopt::forced_stop();
  return tracker.joint().cost(y, gradient);
}

void joint_constraints(unsigned /*m*/, double* values, unsigned /*n*/, const double* y,
                       double* gradient, void* data) {
  auto& tracker = *static_cast<BestFeasible*>(data);
  tracker.joint().constraints(y, values, gradient);
  tracker.observe(y, values);
  if (tracker.deadline().expired()) throw nlopt::forced_stop();
}

class NloptJointOptimizer final : public Optimizer {
 public:
  explicit NloptJointOptimizer(const NloptJointOptions& options)
      : options_(options), local_(local_algorithm(options.local_algorithm)) {
    check_options(options);
  }

  OptimizerResult optimize(const SplineProblem& problem, const SplineSolution& guess,
                           const Deadline& deadline) override {
    const SplineModel model(problem);
    const JointProblem joint(model);
    // NLopt refuses a start outside the bounds; the search's guesses are inside them already.
    const Eigen::VectorXd x0 = model.free_variables(guess.control_points)
                                   .cwiseMax(model.lower_bounds())
                                   .cwiseMin(model.upper_bounds());
    std::vector<double> y = joint.pack(x0, start_planes(model, guess, x0));
    BestFeasible tracker(joint, options_.constraint_tolerance, deadline);
    tracker.observe(y.data());

    std::string outcome = "the deadline had passed before the start";
    if (!deadline.expired()) outcome = run(joint, tracker, deadline, y);
    tracker.observe(y.data());

    OptimizerResult result;
    result.iterations = tracker.evaluations;
    if (!tracker.found()) {
      result.message = "no feasible iterate (" + outcome + ")";
      return result;
    }
    const double* best = tracker.best().data();
    result.solved = true;
    result.cost = tracker.cost();
    result.message = outcome;
    result.solution.control_points = model.control_points(joint.free_variables(best));
    result.solution.planes = joint.planes(best);
    result.solution.collision_free = true;
    result.solution.reached_goal = guess.reached_goal;
    return result;
  }

 private:
  /// Runs AUGLAG from y (left at NLopt's final point); returns how it ended.
  std::string run(const JointProblem& joint, BestFeasible& tracker, const Deadline& deadline,
                  std::vector<double>& y) const {
    const auto n = static_cast<unsigned>(joint.num_variables());
    nlopt::opt local(local_, n);
    nlopt::opt outer(nlopt::AUGLAG, n);
    for (nlopt::opt* opt : {&local, &outer}) {
      opt->set_xtol_rel(options_.xtol_rel);
      opt->set_ftol_rel(options_.ftol_rel);
      if (options_.max_evaluations > 0) opt->set_maxeval(options_.max_evaluations);
      const double remaining = deadline.remaining_seconds();
      if (std::isfinite(remaining)) opt->set_maxtime(std::max(remaining, 1e-6));
    }
    outer.set_lower_bounds(joint.lower_bounds());  // AUGLAG hands them to the local method
    outer.set_upper_bounds(joint.upper_bounds());
    outer.set_local_optimizer(local);
    outer.set_min_objective(joint_objective, &tracker);
    outer.add_inequality_mconstraint(
        joint_constraints, &tracker,
        std::vector<double>(static_cast<std::size_t>(joint.num_constraints()),
                            options_.constraint_tolerance));
    double cost = 0.0;
    try {
      const nlopt::result result = outer.optimize(y, cost);
      return std::string("NLopt: ") + nlopt_result_to_string(static_cast<nlopt_result>(result));
    } catch (const nlopt::forced_stop&) {
      return "NLopt stopped at the deadline";
    } catch (const std::exception& error) {
      return std::string("NLopt: ") + error.what();
    }
  }

  NloptJointOptions options_;
  nlopt::algorithm local_;
};

}  // namespace

std::unique_ptr<Optimizer> make_nlopt_joint_optimizer(const NloptJointOptions& options) {
  return std::make_unique<NloptJointOptimizer>(options);
}

}  // namespace foresight::mader
