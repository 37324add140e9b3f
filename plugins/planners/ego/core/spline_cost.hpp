// SplineCost: EGO's cost of the control points of one plan, term by term, with analytic gradients.
//
// The plan is a clamped uniform cubic B-spline (SplineBasis, plugins/planners/common/spline: one
// library for the B-spline maths of every planner) with segments of delta_t seconds from the
// replan's start time. Clamped,
// its first three control points encode the start state and its last three coincide, so it ends
// at rest where the host needs every committed trajectory to end. Terms (EGO-Swarm's, section 1.4
// of the reference notes):
//   smoothness   sum over segments of |W_j jerk_j|^2: the jerk times delta_t^3, which is EGO's
//   third
//                difference of the control points on the uniform interior;
//   feasibility  sum over the velocity B-spline's control points and the acceleration at the knots
//                (the extremes of a cubic's linear acceleration) of (|x_k| - limit)^2 above the
//                limit, per axis, with velocities times delta_t and accelerations times delta_t^2
//                (control-point units, as the smoothness term: EGO's own scaling, in m/s and
//                m/s^2, makes the acceleration term's curvature grow as delta_t^-4, which at the
//                paper's 10 m/s left L-BFGS hundreds of iterations from converging);
//   terminal     |q_end - local target|^2, the pull of the end towards the local target;
//   clearance    at samples_per_segment times per segment, EGO's cubic-quadratic penalty on the
//                clearance missing to each body there (obstacles on their forecasts, agents on
//                their trajectories, static boxes): the time-indexed penalty EGO-Planner-v2 uses
//                for predicted obstacles, where EGO-Swarm evaluates agents at control points only.
// Each term returns its value and, when `gradient` is non-null, adds scale * d(term)/dq to it (a
// matrix the size of q; the scale lets weighted() sum the terms without a temporary). Every term is
// a pure function of q: the times, the bodies at those times and the weights of the samples are
// fixed when the cost is built.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "clearance.hpp"
#include "ego_options.hpp"
#include "spline/spline_basis.hpp"

namespace foresight::ego {

using ControlPoints = planners::ControlPoints;

/// One instant of the plan at which clearance is penalised: position = W_segment * weights.
struct ClearanceSample {
  int segment = 0;
  Eigen::Vector4d weights = Eigen::Vector4d::Zero();
  double time = 0.0;
  std::size_t first_target = 0;  ///< the bodies at this time: targets[first_target, end_target)
  std::size_t end_target = 0;
};

struct SplineCost {
  const planners::SplineBasis* basis = nullptr;
  double delta_t = 0.1;
  double max_vel = 2.0;
  double max_acc = 3.0;
  Vec3 local_target = Vec3::Zero();
  std::vector<ClearanceSample> samples;
  std::vector<ClearanceTarget> targets;

  double smoothness(const ControlPoints& q, ControlPoints* gradient, double scale = 1.0) const;
  double feasibility(const ControlPoints& q, ControlPoints* gradient, double scale = 1.0) const;
  double terminal(const ControlPoints& q, ControlPoints* gradient, double scale = 1.0) const;
  double clearance(const ControlPoints& q, ControlPoints* gradient, double scale = 1.0) const;
  double weighted(const CostWeights& weights, const ControlPoints& q,
                  ControlPoints* gradient) const;
};

/// max|v_k| / max_vel and max|a_k| / max_acc over the spline's velocity control points and knot
/// accelerations, per axis (EGO's checkFeasibility).
struct LimitRatios {
  double velocity = 0.0;
  double acceleration = 0.0;

  /// Both within limit * (1 + tolerance).
  bool within(double tolerance) const {
    return velocity <= 1.0 + tolerance && acceleration <= 1.0 + tolerance;
  }
  /// The factor on the duration that brings both to their limits (velocity scales as its inverse,
  /// acceleration as its inverse square): EGO's ratio.
  double stretch() const;
};

LimitRatios limit_ratios(const SplineCost& cost, const ControlPoints& q);

/// The samples of segment j at u = (k + 1) / per_segment, k = 0 .. per_segment - 1, at times
/// t_start + (j + u) delta_t, without bodies (first_target = end_target = 0).
std::vector<ClearanceSample> clearance_samples(const planners::SplineBasis& basis, int per_segment,
                                               double t_start, double delta_t);

}  // namespace foresight::ego
