#include "grid_astar.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace foresight::ego {
namespace {

using Cell = Eigen::Array3i;

/// The grid's cells: an origin (the centre of cell 0), a size and the blocked flags.
class Grid {
 public:
  Grid(const Vec3& low, const Vec3& high, double resolution)
      : origin_(low), resolution_(resolution) {
    const Vec3 extent = (high - low) / resolution;
    for (int a = 0; a < 3; ++a) size_(a) = static_cast<int>(std::ceil(extent(a))) + 1;
  }

  long cell_count() const { return static_cast<long>(size_.cast<long>().prod()); }
  void allocate() { blocked_.assign(static_cast<std::size_t>(cell_count()), false); }

  Cell nearest(const Vec3& p) const {
    const Vec3 steps = ((p - origin_) / resolution_).array().round();
    return steps.cast<int>().array().max(0).min(size_ - 1);
  }
  Vec3 centre(const Cell& c) const { return origin_ + resolution_ * c.cast<double>().matrix(); }
  bool inside(const Cell& c) const { return (c >= 0).all() && (c < size_).all(); }
  std::size_t index(const Cell& c) const {
    return static_cast<std::size_t>((static_cast<long>(c(2)) * size_(1) + c(1)) * size_(0) + c(0));
  }
  Cell cell(std::size_t index) const {
    const auto i = static_cast<long>(index);
    const long x = i % size_(0);
    const long y = (i / size_(0)) % size_(1);
    return Cell(static_cast<int>(x), static_cast<int>(y),
                static_cast<int>(i / (static_cast<long>(size_(0)) * size_(1))));
  }
  bool blocked(const Cell& c) const { return blocked_[index(c)]; }

  /// Blocks every cell whose centre is within `inflation` of the box (only the cells of the box's
  /// grown bounding range are looked at).
  void block(const AxisAlignedBox& box, double inflation) {
    const Vec3 grown = box.half_extent + Vec3::Constant(inflation);
    const Cell low =
        ((box.center - grown - origin_) / resolution_).array().ceil().cast<int>().max(0);
    const Cell high =
        ((box.center + grown - origin_) / resolution_).array().floor().cast<int>().min(size_ - 1);
    for (int z = low(2); z <= high(2); ++z)
      for (int y = low(1); y <= high(1); ++y)
        for (int x = low(0); x <= high(0); ++x) {
          const Cell c(x, y, z);
          if (box.distance_to(centre(c)) <= inflation) blocked_[index(c)] = true;
        }
  }

 private:
  Vec3 origin_;
  double resolution_;
  Cell size_ = Cell::Zero();
  std::vector<bool> blocked_;
};

GridPath with_status(GridPathStatus status) {
  GridPath path;
  path.status = status;
  return path;
}

/// start, the cells from start_cell to goal_cell by the parents, goal.
GridPath traced(const Grid& grid, const std::vector<std::size_t>& parent, std::size_t start_cell,
                std::size_t goal_cell, const Vec3& start, const Vec3& goal) {
  std::vector<Vec3> cells;
  for (std::size_t i = goal_cell; i != start_cell; i = parent[i])
    cells.push_back(grid.centre(grid.cell(i)));
  cells.push_back(grid.centre(grid.cell(start_cell)));
  std::reverse(cells.begin(), cells.end());
  GridPath path;
  path.status = GridPathStatus::found;
  path.points.push_back(start);
  path.points.insert(path.points.end(), cells.begin(), cells.end());
  path.points.push_back(goal);
  for (std::size_t k = 1; k < path.points.size(); ++k)
    path.length += (path.points[k] - path.points[k - 1]).norm();
  return path;
}

}  // namespace

const char* to_string(GridPathStatus status) {
  switch (status) {
    case GridPathStatus::found:
      return "found";
    case GridPathStatus::start_blocked:
      return "the start is blocked";
    case GridPathStatus::goal_blocked:
      return "the goal is blocked";
    case GridPathStatus::no_path:
      return "no path inside the grid";
    case GridPathStatus::too_large:
      return "the grid is too large";
  }
  return "unknown";
}

GridPath grid_astar(const Vec3& start, const Vec3& goal, const std::vector<AxisAlignedBox>& boxes,
                    const GridSearchSettings& settings) {
  const Vec3 margin = Vec3::Constant(settings.margin);
  Grid grid(start.cwiseMin(goal) - margin, start.cwiseMax(goal) + margin, settings.resolution);
  if (grid.cell_count() > settings.max_cells) return with_status(GridPathStatus::too_large);
  grid.allocate();
  for (const AxisAlignedBox& box : boxes) grid.block(box, settings.inflation);
  const Cell start_cell = grid.nearest(start);
  const Cell goal_cell = grid.nearest(goal);
  if (grid.blocked(start_cell)) return with_status(GridPathStatus::start_blocked);
  if (grid.blocked(goal_cell)) return with_status(GridPathStatus::goal_blocked);

  const auto cells = static_cast<std::size_t>(grid.cell_count());
  const Vec3 goal_centre = grid.centre(goal_cell);
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(cells, 0);
  std::vector<bool> closed(cells, false);
  using Entry = std::pair<double, std::size_t>;  // (cost so far + heuristic, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t first = grid.index(start_cell);
  const std::size_t last = grid.index(goal_cell);
  cost[first] = 0.0;
  open.emplace((grid.centre(start_cell) - goal_centre).norm(), first);
  while (!open.empty()) {
    const std::size_t current = open.top().second;
    open.pop();
    if (closed[current]) continue;
    if (current == last) return traced(grid, parent, first, last, start, goal);
    closed[current] = true;
    const Cell c = grid.cell(current);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n = c + Cell(dx, dy, dz);
          if ((dx == 0 && dy == 0 && dz == 0) || !grid.inside(n) || grid.blocked(n)) continue;
          const std::size_t next = grid.index(n);
          const double step =
              settings.resolution * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
          if (closed[next] || cost[current] + step >= cost[next]) continue;
          cost[next] = cost[current] + step;
          parent[next] = current;
          open.emplace(cost[next] + (grid.centre(n) - goal_centre).norm(), next);
        }
  }
  return with_status(GridPathStatus::no_path);
}

}  // namespace foresight::ego
