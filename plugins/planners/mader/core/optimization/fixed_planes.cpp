#include "optimization/fixed_planes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "optimization/optimizer.hpp"

namespace foresight::mader {
namespace {

/// Feasibility the backend promises on every constraint (in the model's units).
constexpr double kFeasibilityTolerance = 1e-6;

bool planes_have_shape(const SplineModel& model, const PlaneSet& planes) {
  if (planes.size() != model.problem().obstacles.size()) return false;
  return std::all_of(planes.begin(), planes.end(), [&](const std::vector<Plane>& row) {
    return row.size() == static_cast<std::size_t>(model.num_intervals());
  });
}

class FixedPlanesOptimizer final : public Optimizer {
 public:
  OptimizerResult optimize(const SplineProblem& problem, const SplineSolution& guess,
                           const Deadline& deadline) override {
    OptimizerResult result;
    const SplineModel model(problem);
    if (model.fixed_violation() > kFeasibilityTolerance) {
      result.message = "the start state exceeds the acceleration limit by " +
                       std::to_string(model.fixed_violation()) + " m/s^2";
      return result;
    }
    std::string reason;
    const std::optional<FixedPlanes> fixed = fix_planes(model, guess, reason);
    if (!fixed) {
      result.message = reason;
      return result;
    }
    const QcqpSolution solved = solve_qcqp(fixed->qcqp, fixed->start, deadline);
    result.iterations = solved.iterations;
    if (!solved.converged) {
      result.message = "the convex problem was not solved: " + solved.message;
      return result;
    }
    const Violation violation = model.violation_without_planes(solved.x);
    if (violation.max() > kFeasibilityTolerance) {
      result.message =
          "the convex solution violates a constraint by " + std::to_string(violation.max());
      return result;
    }
    std::optional<PlaneSet> planes = planes_along(model, fixed->normals, solved.x, reason);
    if (!planes) {
      result.message = reason;
      return result;
    }
    result.solved = true;
    result.cost = model.cost(solved.x);
    result.message = "optimal";
    result.solution.control_points = model.control_points(solved.x);
    result.solution.planes = std::move(*planes);
    result.solution.collision_free = true;
    result.solution.reached_goal = guess.reached_goal;
    return result;
  }
};

}  // namespace

std::optional<FixedPlanes> fix_planes(const SplineModel& model, const SplineSolution& guess,
                                      std::string& reason) {
  if (!guess.collision_free) {
    reason =
        "the guess is not collision-free, so it fixes no planes (MADER's Gurobi backend "
        "fails the replan here too)";
    return std::nullopt;
  }
  if (!planes_have_shape(model, guess.planes)) {
    reason = "the guess is marked collision-free but has no plane for every (obstacle, interval)";
    return std::nullopt;
  }
  FixedPlanes fixed;
  fixed.start = model.free_variables(guess.control_points);
  const auto& obstacles = model.problem().obstacles;
  PlaneSet widest(obstacles.size());
  fixed.normals.resize(obstacles.size());
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    for (int j = 0; j < model.num_intervals(); ++j) {
      const Vec3& normal = guess.planes[o][static_cast<std::size_t>(j)].normal;
      const double length = normal.norm();
      const Vec3 unit = length > 0.0 ? Vec3(normal / length) : Vec3::Zero();
      const double gap =
          length > 0.0 ? model.gap_along(unit, static_cast<int>(o), j, fixed.start) : 0.0;
      if (!(gap > 0.0) || !std::isfinite(gap)) {
        reason = "the guess's plane " + pair_name(o, static_cast<std::size_t>(j)) +
                 " does not separate its vertices from the hull";
        return std::nullopt;
      }
      // The plane with this normal whose own-side rows read n . q <= support - clearance.
      const double clearance = std::min(FixedPlanes::kClearance, gap);
      Plane row_plane;
      row_plane.normal = (2.0 / clearance) * unit;
      row_plane.offset = 1.0 - (2.0 / clearance) * model.support(unit, static_cast<int>(o), j);
      fixed.normals[o].push_back(unit);
      widest[o].push_back(row_plane);
    }
  }
  fixed.qcqp.H = model.cost_hessian();
  fixed.qcqp.g = model.cost_linear();
  const LinearRows& kinematic = model.kinematic_rows();
  const LinearRows& bounds = model.bound_rows();
  const LinearRows planes = model.plane_rows(widest);
  const Eigen::Index count = kinematic.size() + bounds.size() + planes.size();
  fixed.qcqp.rows.G.resize(count, model.num_variables());
  fixed.qcqp.rows.G << kinematic.G, bounds.G, planes.G;
  fixed.qcqp.rows.h.resize(count);
  fixed.qcqp.rows.h << kinematic.h, bounds.h, planes.h;
  fixed.qcqp.quadratic = model.sphere_constraints();
  return fixed;
}

std::optional<PlaneSet> planes_along(const SplineModel& model,
                                     const std::vector<std::vector<Vec3>>& normals,
                                     const Eigen::VectorXd& x, std::string& reason) {
  PlaneSet planes(normals.size());
  for (std::size_t o = 0; o < normals.size(); ++o) {
    for (std::size_t j = 0; j < normals[o].size(); ++j) {
      std::optional<Plane> plane =
          model.plane_along(normals[o][j], static_cast<int>(o), static_cast<int>(j), x);
      if (!plane) {
        reason = "the solution's interval " + std::to_string(j) +
                 " is not separated from obstacle " + std::to_string(o) + " along the fixed normal";
        return std::nullopt;
      }
      planes[o].push_back(*plane);
    }
  }
  return planes;
}

std::unique_ptr<Optimizer> make_fixed_planes_optimizer() {
  return std::make_unique<FixedPlanesOptimizer>();
}

}  // namespace foresight::mader
