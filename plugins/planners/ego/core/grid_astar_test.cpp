#include "grid_astar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight::ego {
namespace {

// Unit cells on the integer lattice (the grid starts at start - margin, both integer here), so
// the shortest lengths follow from counting straight (1) and diagonal (sqrt 2, sqrt 3) moves.
GridSearchSettings unit_cells() {
  GridSearchSettings settings;
  settings.resolution = 1.0;
  settings.margin = 2.0;
  return settings;
}

AxisAlignedBox box(const Vec3& center, const Vec3& half_extent) { return {center, half_extent}; }

TEST(GridAstar, FreeStraightLineIsTheDistance) {
  const GridPath path = grid_astar(Vec3(0, 0, 0), Vec3(3, 0, 0), {}, unit_cells());
  ASSERT_EQ(path.status, GridPathStatus::found);
  EXPECT_NEAR(path.length, 3.0, 1e-12);
  EXPECT_EQ(path.points.front(), Vec3(0, 0, 0));
  EXPECT_EQ(path.points.back(), Vec3(3, 0, 0));
}

TEST(GridAstar, FreeDiagonalTakesDiagonalMoves) {
  const GridPath path = grid_astar(Vec3(0, 0, 0), Vec3(2, 2, 0), {}, unit_cells());
  ASSERT_EQ(path.status, GridPathStatus::found);
  EXPECT_NEAR(path.length, 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(GridAstar, GoesAroundOneBlockedCellByTwoDiagonals) {
  // (2, 0, 0) blocked: the best way passes a neighbour of it, (2, 1, 0) for instance, one
  // straight move and one diagonal each way: 2 + 2 sqrt 2 (through (2, 1, 1) costs 2 + 2 sqrt 3).
  const GridPath path = grid_astar(Vec3(0, 0, 0), Vec3(4, 0, 0),
                                   {box(Vec3(2, 0, 0), Vec3::Constant(0.4))}, unit_cells());
  ASSERT_EQ(path.status, GridPathStatus::found);
  EXPECT_NEAR(path.length, 2.0 + 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(GridAstar, DetoursRoundTheOpenEndOfAWall) {
  // A wall at x = 2 over y in [-3, 1], z in [-3, 3] (the whole grid's height): the way is round its
  // +y end, through (2, 2, 0): from (0, 0, 0) two diagonals, then two diagonals down to (4, 0, 0).
  const GridPath path = grid_astar(Vec3(0, 0, 0), Vec3(4, 0, 0),
                                   {box(Vec3(2, -1, 0), Vec3(0.4, 2.0, 3.0))}, unit_cells());
  ASSERT_EQ(path.status, GridPathStatus::found);
  EXPECT_NEAR(path.length, 4.0 * std::sqrt(2.0), 1e-12);
}

TEST(GridAstar, KeepsTheInflationMinusHalfACellDiagonalFromEveryBox) {
  GridSearchSettings settings;
  settings.resolution = 0.1;
  settings.margin = 1.5;
  const double wanted = 0.2;
  settings.inflation = wanted + std::sqrt(3.0) / 2.0 * settings.resolution;
  const std::vector<AxisAlignedBox> boxes{box(Vec3(1.0, 0.1, 0.0), Vec3(0.2, 0.5, 0.5)),
                                          box(Vec3(2.0, -0.6, 0.2), Vec3(0.3, 0.4, 0.6)),
                                          box(Vec3(2.0, 0.7, -0.1), Vec3(0.3, 0.3, 0.6))};
  const Vec3 start(-0.5, 0.0, 0.0);
  const Vec3 goal(3.5, 0.0, 0.0);
  const GridPath path = grid_astar(start, goal, boxes, settings);
  ASSERT_EQ(path.status, GridPathStatus::found);
  // The first and last moves join the exact ends to their cells, which are clear of the boxes.
  for (std::size_t k = 2; k + 1 < path.points.size(); ++k)
    for (int s = 0; s <= 10; ++s) {
      const Vec3 p = path.points[k - 1] + (path.points[k] - path.points[k - 1]) * (s / 10.0);
      for (const AxisAlignedBox& b : boxes)
        EXPECT_GE(b.distance_to(p), wanted - 1e-9) << p.transpose();
    }
  EXPECT_GT(path.length, (goal - start).norm());
}

TEST(GridAstar, AWallAcrossTheWholeGridLeavesNoPath) {
  const GridPath path = grid_astar(Vec3(0, 0, 0), Vec3(4, 0, 0),
                                   {box(Vec3(2, 0, 0), Vec3(0.4, 5.0, 5.0))}, unit_cells());
  EXPECT_EQ(path.status, GridPathStatus::no_path);
  EXPECT_TRUE(path.points.empty());
}

TEST(GridAstar, BlockedEndsAreReported) {
  const std::vector<AxisAlignedBox> boxes{box(Vec3(0, 0, 0), Vec3::Constant(0.4))};
  EXPECT_EQ(grid_astar(Vec3(0, 0, 0), Vec3(3, 0, 0), boxes, unit_cells()).status,
            GridPathStatus::start_blocked);
  EXPECT_EQ(grid_astar(Vec3(3, 0, 0), Vec3(0, 0, 0), boxes, unit_cells()).status,
            GridPathStatus::goal_blocked);
}

TEST(GridAstar, RefusesAGridAboveTheCellLimit) {
  GridSearchSettings settings = unit_cells();
  settings.max_cells = 199;  // the free straight case needs 8 x 5 x 5 = 200 cells
  EXPECT_EQ(grid_astar(Vec3(0, 0, 0), Vec3(3, 0, 0), {}, settings).status,
            GridPathStatus::too_large);
  settings.max_cells = 200;
  EXPECT_EQ(grid_astar(Vec3(0, 0, 0), Vec3(3, 0, 0), {}, settings).status, GridPathStatus::found);
}

}  // namespace
}  // namespace foresight::ego
