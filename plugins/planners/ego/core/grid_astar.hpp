// grid_astar: a shortest path between two points around axis-aligned boxes, by A* on a voxel grid.
//
// EGO-Planner builds its {p, v} pairs from an A* path around each colliding run of control points
// (rebound.hpp). This is that search for our static boxes, which are geometry rather than an
// occupancy map: the grid covers the two ends' bounding box grown by `margin`, a cell is blocked
// when its centre is within `inflation` of a box, moves go to the 26 neighbours at their
// Euclidean length, and the heuristic is the straight-line distance (admissible and consistent, so
// the path is a shortest one on the grid). The grid is bounded (EGO's search is too: a fixed pool
// around the two ends), so a detour wider than the margin is reported as no path.
//
// Between two free cell centres a straight move stays within sqrt(3)/2 resolution of one of them,
// so with inflation >= d + sqrt(3)/2 resolution every point of the path is at least d from every
// box.
#pragma once

#include <vector>

#include "foresight/geometry.hpp"

namespace foresight::ego {

struct GridSearchSettings {
  double resolution = 0.1;     ///< m: cell size (EGO's A* step)
  double margin = 1.5;         ///< m: the grid reaches this far beyond the two ends' bounding box
  double inflation = 0.0;      ///< m: a cell is blocked when its centre is this close to a box
  long max_cells = 2'000'000;  ///< a bigger grid is refused (too_large), not searched
};

enum class GridPathStatus {
  found,
  start_blocked,  ///< the start's cell is blocked
  goal_blocked,   ///< the goal's cell is blocked
  no_path,        ///< every way from start to goal inside the grid is blocked
  too_large,      ///< the grid would have more than max_cells cells
};

const char* to_string(GridPathStatus status);

struct GridPath {
  GridPathStatus status = GridPathStatus::no_path;
  /// start, the centres of the cells from the start's cell to the goal's, goal (found only); the
  /// cells are a shortest way between those two cells on the grid.
  std::vector<Vec3> points;
  double length = 0.0;  ///< along the points
};

GridPath grid_astar(const Vec3& start, const Vec3& goal, const std::vector<AxisAlignedBox>& boxes,
                    const GridSearchSettings& settings);

}  // namespace foresight::ego
