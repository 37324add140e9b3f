// potential_field: a third-party planner written against the Foresight SDK alone.
//
// Each replan walks down a potential field from the committed state at earliest_start: the goal
// pulls with unit strength; every obstacle box (at its forecast position when the walk gets there)
// and every other agent pushes within `influence` metres with Khatib's gain (1/d - 1/influence) /
// d^2. `lookahead` metres of 0.25 m steps give a sub-goal, and the candidate is the SDK's
// minimum-jerk flight to rest there within v_max and a_max (foresight/minimum_jerk.hpp): it
// continues the committed trajectory and ends at rest, as the host requires. Where the field
// cancels, it stops.
#pragma once

#include <foresight/geometry.hpp>
#include <foresight/minimum_jerk.hpp>
#include <foresight/param_binding.hpp>
#include <foresight/planner.hpp>

namespace example {

using namespace foresight;

/// The parameters, declared once in declared(); the initialisers are the defaults (no jerk limit).
struct PotentialFieldSettings {
  KinematicLimits limits{3.0, 4.0};  ///< v_max, a_max
  double lookahead = 3.0;
  double influence = 2.0;
  double gain = 4.0;
};

inline ParamBinding<PotentialFieldSettings> declared() {
  using S = PotentialFieldSettings;
  ParamBinding<S> p;
  p.add("v_max", member(&S::limits, &KinematicLimits::max_speed), "largest speed")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m/s");
  p.add("a_max", member(&S::limits, &KinematicLimits::max_acceleration), "largest acceleration")
      .greater_than(0.0)
      .at_most(1000.0)
      .in("m/s^2");
  p.add("lookahead", &S::lookahead, "walk to sub-goal").greater_than(0.0).at_most(100.0).in("m");
  p.add("influence", &S::influence, "reach of repulsion").greater_than(0.0).at_most(100.0).in("m");
  p.add("gain", &S::gain, "strength of repulsion").at_least(0.0).at_most(1000.0);
  return p;
}

class PotentialFieldPlanner final : public Planner {
 public:
  ParamSchema parameters() const override { return declared().schema(); }

  void configure(const Params& params, const PluginContext&) override {
    settings_ = declared().read(params);
  }

  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override {
    PlanResult result;
    if (!problem.goal.allFinite() || problem.committed.empty() ||
        !std::isfinite(problem.earliest_start) || !(problem.radius >= 0.0)) {
      result.status = PlanStatus::invalid_input;
      result.message = "a goal, earliest_start or radius that is not finite, or nothing committed";
      return result;
    }
    const TrajectoryPoint from = problem.committed.at(problem.earliest_start);
    const Vec3 sub_goal = walk(problem, from.position, from.time);
    std::optional<Trajectory> flight = flight_to_rest(from, sub_goal, settings_.limits, deadline);
    if (!flight) flight = stop_at_rest(from, settings_.limits, deadline);
    if (!flight) {
      result.status = PlanStatus::infeasible;
      result.message = "no flight or stop to rest within v_max and a_max";
      return result;
    }
    result.status = sub_goal == problem.goal ? PlanStatus::exact : PlanStatus::approximate;
    result.trajectory = *flight;
    return result;
  }

 private:
  static constexpr double kStep = 0.25;  // m per step of the walk

  /// Repulsion from the nearest point `near` at distance d (0 beyond the influence).
  Vec3 push(const Vec3& p, const Vec3& near, double d) const {
    if (!(d > 1e-6) || d >= settings_.influence) return Vec3::Zero();
    return settings_.gain * (1.0 / d - 1.0 / settings_.influence) / (d * d) * (p - near) / d;
  }

  Vec3 force(const PlanningProblem& problem, const Vec3& p, double t) const {
    const Vec3 to_goal = problem.goal - p;
    Vec3 f = to_goal.norm() > 1.0 ? to_goal.normalized() : to_goal;
    for (const Forecast& obstacle : problem.obstacles) {
      if (obstacle.means.empty() || !obstacle.mean_at(t).allFinite()) continue;
      const AxisAlignedBox box{obstacle.mean_at(t),
                               obstacle.half_extent + Vec3::Constant(problem.radius)};
      f += push(p, box.closest_point(p), box.distance_to(p));
    }
    for (const SharedTrajectory& other : problem.others) {
      if (other.trajectory.empty()) continue;
      const Vec3 centre = other.trajectory.position(t);
      const double d = (p - centre).norm() - other.radius - problem.radius;
      f += push(p, centre + (p - centre).normalized() * (other.radius + problem.radius), d);
    }
    return f;
  }

  /// Steps down the field for `lookahead` metres (or to the goal), as fast as v_max allows.
  Vec3 walk(const PlanningProblem& problem, Vec3 p, double t) const {
    for (double walked = 0.0; walked < settings_.lookahead; walked += kStep) {
      if ((problem.goal - p).norm() <= kStep) return problem.goal;
      const Vec3 f = force(problem, p, t);
      if (f.norm() < 1e-3) break;  // a minimum of the field: stop here
      p += kStep * f.normalized();
      t += kStep / settings_.limits.max_speed;
    }
    return p;
  }

  PotentialFieldSettings settings_;
};

}  // namespace example
