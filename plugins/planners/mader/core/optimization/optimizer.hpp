// Optimizer: MADER's second stage, from the initial guess to the optimal control points.
//
// Two backends, chosen by the planner's `optimizer` parameter:
//   fixed_planes  the planes are fixed from the guess; the problem over the free control points is
//                 then convex (quadratic cost; linear plane, velocity, acceleration and jerk
//                 constraints; convex quadratic sphere constraints) and is solved to optimality.
//                 It needs a collision-free guess (what MADER's Gurobi backend does).
//   nlopt_joint   MADER's NLopt backend: control points and planes together (non-convex), with
//                 AUGLAG around a local method (LD_MMA by default) and analytic gradients; the best
//                 feasible iterate is kept when the deadline stops it.
// The problem's position bounds are linear rows for fixed_planes and NLopt's variable bounds for
// nlopt_joint (which starts from the guess moved into them).
// Both return solved = false, with a message, when they find no feasible solution.
#pragma once

#include <memory>
#include <string>

#include "foresight/deadline.hpp"
#include "problem/spline_problem.hpp"

namespace foresight::mader {

struct OptimizerResult {
  bool solved = false;
  SplineSolution solution;
  double cost = 0.0;
  int iterations = 0;
  std::string message;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual OptimizerResult optimize(const SplineProblem& problem, const SplineSolution& guess,
                                   const Deadline& deadline) = 0;
};

struct NloptJointOptions {
  std::string local_algorithm = "LD_MMA";
  double xtol_rel = 1e-13;
  double ftol_rel = 1e-10;
  double constraint_tolerance = 1e-6;
  /// NLopt's maxeval on AUGLAG and on the local method (0: none, as MADER): a budget that is the
  /// same on every machine, unlike the deadline.
  int max_evaluations = 0;
};

std::unique_ptr<Optimizer> make_fixed_planes_optimizer();
std::unique_ptr<Optimizer> make_nlopt_joint_optimizer(const NloptJointOptions& options);

}  // namespace foresight::mader
