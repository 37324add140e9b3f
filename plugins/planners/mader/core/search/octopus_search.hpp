// OctopusSearch: MADER's initial guess, an A* over the free control points.
//
// From the fixed q_0, q_1, q_2 a node q_i expands into children q_{i+1} = q_i + (knot span) v / 3
// for velocities v sampled on a samples_x x samples_y x samples_z grid inside the per-axis window
// the velocity, acceleration and jerk limits allow (sampling_window.hpp; the last level adds what
// is needed to stop). Every child completes a segment (the window q_{i-2} .. q_{i+1}); it is
// pruned if it leaves the problem's position_bounds (when set: every free control point in the box
// keeps the spline in it), if that segment breaks a kinematic limit (velocity vertices in
// hull_basis, acceleration ends, jerk), leaves the planning sphere (the position vertices of its
// intervals, as the optimisers constrain them), or falls in a voxel already expanded at its
// level (voxel size = fraction_voxel_size * the spacing of q_2's sampled children, not MADER's
// min + fraction * (max - min) of their step lengths, which merges every lateral alternative at
// cruise speed). Every piece of a node's segment (one, or
// separation_pieces) must be separable from every obstacle hull of that piece's interval
// (Separator); that test runs when the node is taken from the open list, so the voxel keeps the
// best node that passes it. Before the Separator, the obstacle that last refused a segment of that
// interval is asked first, and HullCores may certify an intersection outright (a vertex or edge
// deep inside one of the hull's boxes): in a failing search nearly every segment is refused by the
// same obstacle, and GJK is slowest at proving an intersection. Neither changes an answer. Priority
// g + bias * h: g = summed control-point distances, h = distance to the goal.
//
// The last free point q_{N-2} completes the path (q_{N-1} = q_N = q_{N-2}, so the two final
// segments are checked too). Its candidates are not queued: the result is the complete path
// closest to the goal, so a node's complete children are tried nearest first and only while they
// beat the best complete path so far (which also stands in for voxel pruning at that level).
// Besides the samples, the window's point nearest the goal (within the bounds) is a candidate
// (MADER only samples): with it a search can meet goal_tolerance instead of spending its whole
// budget. A node none of whose complete children can pass is not tried child by child: each own
// vertex of the last three segments is affine in the child, so over the children's box it stays
// in a box, and if that box lies inside a core of an obstacle's hull (HullCores) every child
// fails. In a search that fails this is most of its work (125 x 126 complete children at the
// default samples).
//
// The search stops when a complete path reaches the goal within goal_tolerance, at the deadline,
// at max_expansions, or when the open list is empty; it then returns the complete path closest
// to the goal (collision-free, with its planes), or, with none complete, the closest partial one
// padded by repeating its last point, marked not collision-free.
//
// Deterministic for a seed: the sample order is shuffled with the given seed (MADER shuffles at
// random); the expansion budget, unlike the deadline, is the same on every machine. The node pool,
// open list and voxel set are kept between runs, so a steady stream of replans allocates only
// the returned solution.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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
  double alpha_shrink = 0.95;  ///< window shrink about its centre (MINVO hulls only)
  double goal_tolerance = 0.05;
  std::size_t max_expansions = 20000;
};

struct SearchStats {
  std::size_t expansions = 0;   ///< nodes taken from the open list and evaluated (q_2 included)
  std::size_t separations = 0;  ///< Separator calls
  std::size_t pruned = 0;       ///< nodes whose complete children were all refused at once
  bool timed_out = false;
  bool exhausted = false;  ///< the open list emptied
};

class OctopusSearch {
 public:
  /// Relative slack on every limit and on the sphere: samples on a window's edge meet a limit
  /// up to round-off.
  static constexpr double kLimitTolerance = 1e-9;

  /// Throws std::invalid_argument for options out of range (naming the option): samples >= 1
  /// (at most 10^6 in all), fraction_voxel_size in [0, 1], bias >= 0, alpha_shrink in (0, 1],
  /// goal_tolerance >= 0, max_expansions >= 1.
  explicit OctopusSearch(OctopusOptions options);
  ~OctopusSearch();
  OctopusSearch(OctopusSearch&&) noexcept;
  OctopusSearch& operator=(OctopusSearch&&) noexcept;

  /// The best guess found; nullopt when not even one child of q_2 is feasible. Throws
  /// std::invalid_argument for a malformed problem (no basis, a grid or hull count that does not
  /// match num_pol, non-finite or non-positive values, empty position_bounds), naming the field.
  std::optional<SplineSolution> run(const SplineProblem& problem, const Deadline& deadline,
                                    std::uint64_t seed);
  const SearchStats& stats() const { return stats_; }
  /// Whether obstacle `obstacle` (an index into the last run's problem.obstacles) refused a node
  /// or a complete child in the last run. Each refused segment is charged to one obstacle whose
  /// hull it meets. So a problem in which every charged obstacle keeps its hulls and each other
  /// obstacle's hulls only shrink (a subset of their old hulls) leads the search to the same
  /// nodes, the same stats and the same answer: the replanner uses this to skip retries with
  /// capped forecast uncertainty that cannot succeed.
  bool blocked_by(std::size_t obstacle) const;
  const OctopusOptions& options() const { return options_; }

 private:
  struct Workspace;

  OctopusOptions options_;
  SearchStats stats_;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace foresight::mader
