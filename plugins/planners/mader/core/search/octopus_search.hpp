// OctopusSearch: MADER's initial guess, an A* over the free control points.
//
// From the fixed q_0, q_1, q_2 a node q_i expands into children q_{i+1} = q_i + (knot span) v / 3
// for velocities v sampled on a samples_x x samples_y x samples_z grid inside the per-axis window
// the velocity and acceleration limits allow (the last levels add what is needed to stop). A child
// is pruned if it leaves the planning sphere or falls in a voxel already expanded at its level
// (voxel size = min + fraction_voxel_size * (max - min) of the possible step lengths). Once a
// node has four control points, its newest segment must be separable from every obstacle hull of
// that interval (Separator), else it is dropped. Priority g + bias * h: g = summed control-point
// distances, h = distance to the goal. The search stops when a complete path reaches the goal
// within goal_tolerance, at the deadline, at max_expansions, or when the open list is empty; it
// then returns the complete path closest to the goal (or, with none complete, the closest
// partial one padded by repeating its last point, marked not collision-free).
//
// Deterministic for a seed: the sample order is shuffled with the given seed (MADER shuffles at
// random); the expansion budget, unlike the deadline, is the same on every machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "foresight/deadline.hpp"
#include "problem/spline_problem.hpp"

namespace foresight::mader {

struct OctopusOptions {
  int samples_x = 5;
  int samples_y = 5;
  int samples_z = 5;
  double fraction_voxel_size = 0.5;
  double bias = 1.0;
  double alpha_shrink = 0.95;
  double goal_tolerance = 0.05;
  std::size_t max_expansions = 20000;
};

struct SearchStats {
  std::size_t expansions = 0;
  std::size_t separations = 0;  ///< Separator calls
  bool timed_out = false;
  bool exhausted = false;  ///< the open list emptied
};

class OctopusSearch {
 public:
  explicit OctopusSearch(OctopusOptions options);
  /// The best guess found; nullopt when not even one child of q_2 is feasible.
  std::optional<SplineSolution> run(const SplineProblem& problem, const Deadline& deadline, std::uint64_t seed);
  const SearchStats& stats() const { return stats_; }

 private:
  OctopusOptions options_;
  SearchStats stats_;
};

}  // namespace foresight::mader
