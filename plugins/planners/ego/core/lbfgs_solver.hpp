// minimise_free_points: Ceres' L-BFGS (GradientProblemSolver) over the free control points of a
// clamped plan, the optimiser EGO runs with its own L-BFGS header.
//
// q_0, q_1, q_2 hold the start state and q_{N-2} = q_{N-1} = q_N keep the end at rest. With a free
// end (EGO-Swarm, towards a local target) the free points are q_3 .. q_{N-2}, and moving the last
// one moves all three end points (its gradient is the sum of theirs); with a fixed end
// (EGO-Planner, on the goal) they are q_3 .. q_{N-3} and the end stays where the caller put it. A
// solve stops at EGO's relative test |g| <= tolerance * max(1, |x|), at max_iterations (which
// counts as a result, as in EGO), or when Ceres' own tolerances are met.
//
// Preconditioning: L-BFGS runs on y with x = L^-T y, where L L^T is the (constant) curvature of the
// jerk and terminal terms in the free points. The jerk's curvature in x spans orders of magnitude
// (a third difference over ~20 points), which cost L-BFGS ~70 iterations a solve to learn; in y
// those terms are |y|^2 and only the clearance and feasibility terms are left to learn (~8). The
// stop test is still EGO's, on d/dx and x.
#pragma once

#include "ego_options.hpp"
#include "spline_cost.hpp"

namespace foresight::ego {

struct SolverSettings {
  int max_iterations = 200;
  int memory = 16;
  double gradient_tolerance = 0.01;
};

struct SolveSummary {
  bool usable = false;  ///< false when Ceres could not produce a point (a numerical failure)
  int iterations = 0;
  int evaluations = 0;
  double cost = 0.0;
};

enum class EndCondition { free, fixed };

/// Minimises cost.weighted(weights, q) over the free points of q, in place. q must have
/// cost.basis->num_control_points() columns with its last three equal, and at least one free point
/// (4 segments for a fixed end, 3 for a free one).
SolveSummary minimise_free_points(const SplineCost& cost, const CostWeights& weights,
                                  EndCondition end, ControlPoints& q,
                                  const SolverSettings& settings);

}  // namespace foresight::ego
