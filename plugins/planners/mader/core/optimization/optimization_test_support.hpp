// Shared by the optimisation tests and benchmark: replan problems like the planner's (obstacles
// whose constant-velocity forecasts cross the route), a collision-free guess for them, and a check
// of a solution against every constraint of spline_problem.hpp written straight from the contract
// (not through SplineModel), so it can catch the model's mistakes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "problem/spline_problem.hpp"
#include "separation/separator.hpp"

namespace foresight::mader::testing {

/// The octopus search's default goal tolerance: a solution "reaches" the goal within it.
inline constexpr double kGoalTolerance = 0.05;

/// A problem with the basis it points to.
struct Scenario {
  std::unique_ptr<planners::SplineBasis> basis;
  SplineProblem problem;
  SplineSolution guess;
  std::uint64_t seed = 0;
};

struct ScenarioOptions {
  int num_pol = 4;
  int pieces = 1;  ///< collision intervals per segment (SplineBasis::pieces_per_segment)
  int obstacles = 5;
  double duration = 2.4;  ///< num_pol intervals of duration / num_pol each
  Vec3 p0 = Vec3(0.0, 0.0, 1.0);
  Vec3 v0 = Vec3(1.0, 0.0, 0.0);
  Vec3 a0 = Vec3(0.0, 0.0, 0.0);
  Vec3 goal = Vec3(3.9, 0.0, 1.0);
  double own_radius = 0.1;
  /// Whether the guess must also satisfy the kinematic and sphere constraints (the search's
  /// guesses usually do), or only be collision-free.
  bool feasible_guess = true;
};

/// Vertices of boxes of half-side `half_side` centred at a and b (16 columns).
inline Eigen::Matrix3Xd swept_box(const Vec3& a, const Vec3& b, double half_side) {
  Eigen::Matrix3Xd vertices(3, 16);
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(i & 1 ? half_side : -half_side, i & 2 ? half_side : -half_side,
                      i & 4 ? half_side : -half_side);
    vertices.col(i) = a + corner;
    vertices.col(8 + i) = b + corner;
  }
  return vertices;
}

/// The own position vertices of collision interval c (segment c with one piece a segment).
inline Eigen::Matrix<double, 3, 4> own_vertices(const SplineProblem& problem,
                                                const planners::ControlPoints& points, int c) {
  const planners::SplineBasis& basis = *problem.basis;
  return points.middleCols<4>(basis.segment_of_piece(c)) *
         basis.piece_vertices(c, problem.hull_basis);
}

/// The guess's planes (Separator, max-margin) if every pair is separable, else nullopt.
inline std::optional<PlaneSet> separating_planes(const SplineProblem& problem,
                                                 const planners::ControlPoints& points) {
  Separator separator;
  PlaneSet planes(problem.obstacles.size());
  for (std::size_t o = 0; o < problem.obstacles.size(); ++o) {
    for (int j = 0; j < problem.basis->num_pieces(); ++j) {
      const auto plane = separator.separate(problem.obstacles[o][static_cast<std::size_t>(j)],
                                            own_vertices(problem, points, j));
      if (!plane) return std::nullopt;
      planes[o].push_back(*plane);
    }
  }
  return planes;
}

/// Control points for the start state with the free points q_3 .. q_{N-2} given.
inline planners::ControlPoints with_free_points(const SplineProblem& problem,
                                                const std::vector<Vec3>& free_points) {
  const int num_pol = problem.basis->num_pol();
  planners::ControlPoints points(3, num_pol + 3);
  const auto initial =
      planners::initial_control_points(problem.p0, problem.v0, problem.a0, problem.grid.delta_t);
  for (int i = 0; i < 3; ++i) points.col(i) = initial[static_cast<std::size_t>(i)];
  for (std::size_t b = 0; b < free_points.size(); ++b) {
    points.col(3 + static_cast<Eigen::Index>(b)) = free_points[b];
  }
  points.col(num_pol + 1) = points.col(num_pol);
  points.col(num_pol + 2) = points.col(num_pol);
  return points;
}

/// A guess bent sideways or up by `offset` in its middle, ending at the goal.
inline planners::ControlPoints bent_guess(const SplineProblem& problem, const Vec3& offset) {
  const int free = problem.basis->num_pol() - 2;
  std::vector<Vec3> points;
  const Vec3 start =
      planners::initial_control_points(problem.p0, problem.v0, problem.a0, problem.grid.delta_t)[2];
  for (int b = 0; b < free; ++b) {
    const double s = static_cast<double>(b + 1) / free;
    const double bend = b + 1 == free ? 0.0 : 1.0;
    points.push_back(start + s * (problem.goal - start) + bend * offset);
  }
  return with_free_points(problem, points);
}

/// The worst violation of any constraint of spline_problem.hpp (0 when none), with its name.
struct ContractCheck {
  double violation = 0.0;
  std::string worst = "none";
  void add(double value, const std::string& what) {
    if (value > violation) {
      violation = value;
      worst = what;
    }
  }
};

inline ContractCheck check_contract(const SplineProblem& problem, const SplineSolution& solution) {
  ContractCheck check;
  const planners::SplineBasis& basis = *problem.basis;
  const planners::ControlPoints& q = solution.control_points;
  const int num_pol = basis.num_pol();
  const double dt = problem.grid.delta_t;
  if (q.cols() != num_pol + 3) {
    check.add(1e300, "control point count");
    return check;
  }
  const auto initial = planners::initial_control_points(problem.p0, problem.v0, problem.a0, dt);
  for (int i = 0; i < 3; ++i) {
    check.add((q.col(i) - initial[static_cast<std::size_t>(i)]).norm(), "start state");
  }
  check.add((q.col(num_pol + 1) - q.col(num_pol)).norm(), "stop");
  check.add((q.col(num_pol + 2) - q.col(num_pol)).norm(), "stop");
  if (problem.position_bounds) {
    for (int i = 3; i <= num_pol; ++i) {
      const Vec3 below = problem.position_bounds->min() - q.col(i);
      const Vec3 above = q.col(i) - problem.position_bounds->max();
      check.add(below.cwiseMax(above).maxCoeff(), "bounds of control point " + std::to_string(i));
    }
  }
  const auto& limits = problem.limits;
  auto box = [&](const Eigen::MatrixXd& values, const Vec3& limit, const std::string& what) {
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      check.add((values.col(c).cwiseAbs() - limit).maxCoeff(), what);
    }
  };
  for (int j = 0; j < num_pol; ++j) {
    const std::string segment = " of segment " + std::to_string(j);
    const Eigen::Matrix<double, 3, 4> window = q.middleCols<4>(j);
    box(window * basis.velocity_vertices(j, problem.hull_basis) / dt, limits.v_max,
        "velocity" + segment);
    box(window * basis.acceleration_ends(j) / (dt * dt), limits.a_max, "acceleration" + segment);
    box(window * basis.jerk(j) / (dt * dt * dt), limits.j_max, "jerk" + segment);
  }
  for (int j = 0; j < basis.num_pieces(); ++j) {
    const Eigen::Matrix<double, 3, 4> vertices = own_vertices(problem, q, j);
    for (int k = 0; k < 4; ++k) {
      check.add((vertices.col(k) - problem.p0).norm() - problem.sphere_radius,
                "sphere of interval " + std::to_string(j));
    }
    for (std::size_t o = 0; o < problem.obstacles.size(); ++o) {
      const std::string pair = " plane (" + std::to_string(o) + ", " + std::to_string(j) + ")";
      if (solution.planes.size() != problem.obstacles.size() ||
          solution.planes[o].size() != static_cast<std::size_t>(basis.num_pieces())) {
        check.add(1e300, "missing" + pair);
        return check;
      }
      const Plane& plane = solution.planes[o][static_cast<std::size_t>(j)];
      for (int k = 0; k < 4; ++k) check.add(plane.value(vertices.col(k)) + 1.0, "own side" + pair);
      const Eigen::Matrix3Xd& hull = problem.obstacles[o][static_cast<std::size_t>(j)];
      for (Eigen::Index a = 0; a < hull.cols(); ++a) {
        check.add(1.0 - plane.value(hull.col(a)), "obstacle side" + pair);
      }
    }
  }
  return check;
}

/// Obstacles whose CV forecasts cross the route at random places and times, and the first
/// collision-free (and, if asked, feasible) guess among bent straight lines, trying further seeds
/// until one has one.
inline Scenario crossing_scenario(const ScenarioOptions& options, std::uint64_t seed) {
  for (std::uint64_t attempt = 0;; ++attempt) {
    Scenario scenario;
    scenario.seed = seed + 7919 * attempt;
    scenario.basis = std::make_unique<planners::SplineBasis>(options.num_pol, options.pieces);
    SplineProblem& problem = scenario.problem;
    problem.basis = scenario.basis.get();
    const double delta_t = options.duration / options.num_pol;
    problem.grid = IntervalGrid{0.0, delta_t, options.num_pol};
    problem.p0 = options.p0;
    problem.v0 = options.v0;
    problem.a0 = options.a0;
    problem.goal = options.goal;
    problem.limits.v_max = Vec3::Constant(3.5);
    problem.limits.a_max = Vec3(20.0, 20.0, 9.6);
    problem.limits.j_max = Vec3::Constant(30.0);

    std::mt19937_64 random(scenario.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double horizon = options.duration;
    for (int o = 0; o < options.obstacles; ++o) {
      const double along = 0.8 + 2.8 * unit(random);
      const Vec3 route = options.goal - options.p0;
      const Vec3 crossing =
          options.p0 + along / route.norm() * route + Vec3(0.0, 0.0, 0.4 * (unit(random) - 0.5));
      const double heading = 2.0 * M_PI * unit(random);
      const Vec3 velocity =
          (0.5 + 1.5 * unit(random)) *
          Vec3(0.3 * std::cos(heading), std::copysign(1.0, std::sin(heading)), 0.0);
      const double t_cross = horizon * unit(random);
      const double half_side = 0.2 + 0.2 * unit(random) + options.own_radius;
      IntervalHulls hulls;
      const IntervalGrid intervals = collision_grid(problem.grid, options.pieces);
      for (int j = 0; j < intervals.intervals; ++j) {
        const double t0 = intervals.start(j);
        const double t1 = intervals.end(j);
        // The forecast's uncertainty grows with time; its inflation is largest at the end.
        hulls.push_back(swept_box(crossing + (t0 - t_cross) * velocity,
                                  crossing + (t1 - t_cross) * velocity, half_side + 0.05 * t1));
      }
      problem.obstacles.push_back(std::move(hulls));
    }

    for (const double size : {0.0, 0.5, 1.0, 1.5, 2.0}) {
      for (const Vec3& direction : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
        SplineSolution& guess = scenario.guess;
        guess.control_points = bent_guess(problem, size * direction);
        if (auto planes = separating_planes(problem, guess.control_points)) {
          guess.planes = std::move(*planes);
          guess.collision_free = true;
          guess.reached_goal = true;
          if (!options.feasible_guess || check_contract(problem, guess).violation <= 1e-9) {
            return scenario;
          }
        }
        if (size == 0.0) break;
      }
    }
  }
}

/// Position bounds whose face x = 3 m stands 0.9 m short of the default goal (3.9, 0, 1): the
/// terminal cost presses the plan's end against that face.
inline Eigen::AlignedBox3d bounds_short_of_the_goal() {
  return {Vec3(-1.0, -2.0, -1.0), Vec3(3.0, 2.0, 3.0)};
}

/// crossing_scenario with the default options but for num_pol, the number of obstacles and the
/// collision intervals per segment.
inline Scenario scenario_for(int num_pol, int obstacles, std::uint64_t seed, int pieces = 1) {
  ScenarioOptions options;
  options.num_pol = num_pol;
  options.pieces = pieces;
  options.obstacles = obstacles;
  return crossing_scenario(options, seed);
}

}  // namespace foresight::mader::testing
